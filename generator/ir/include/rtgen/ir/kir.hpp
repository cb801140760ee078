//===- kir.hpp - Kernel IR: the pure Esterel kernel plus exec -*- C++ -*-===//
//
// The program a plan means (report §3.5, §3.6.4), in the kernel of pure Esterel:
//
//   Nothing                     terminates at once
//   Pause                       pauses one instant, then terminates
//   Emit S                      emits S, terminates at once
//   Present S [then] [else]     tests the presence of S in this instant
//   IfValue c [then] [else]     tests the current value of condition c (the last
//                               value received; false before the first one),
//                               negated when `negated`
//   Suspend S [body]            non-immediate: in an instant after the first one
//                               where S is present, body is frozen (the statement
//                               pauses; nothing in body runs)
//   Abort S [body]              strong (weak=false) or weak abort; immediate or not.
//                               Strong: at an instant where S is present (the first
//                               one too when immediate) body does not run and the
//                               statement terminates. Weak: body runs in that
//                               instant, then the statement terminates, unless body
//                               exits a trap (the exit wins).
//   Trap T [body]               catches `Exit T`: the trap terminates (body killed)
//   Exit T                      exits the enclosing trap T (outer traps win over
//                               inner ones when several exits happen at once)
//   Loop [body]                 restarts body in the instant it terminates; a body
//                               that can terminate at once is an error
//   Seq [p1, p2, ...]           sequence
//   Par [p1, p2, ...]           parallel: terminates when all have terminated
//   Signal S [body]             declares local signal S (a fresh incarnation each
//                               time the statement is entered)
//   Exec x                      asynchronous call: start x; terminates in a later
//                               instant where its termination input DONE_x is
//                               present; killed when preempted.
//
// Exec outputs of an instant (every engine agrees on these rules):
//   started(x)  x was entered in this instant and is still running at its end
//               (an exec entered and preempted in the same instant is never
//               started and never killed);
//   killed(x)   x was running at the start of the instant, did not terminate by
//               DONE_x (a DONE_x on a strongly aborted exec does not count), and is
//               not running any more at the end of the instant through its old
//               start. If x is killed and entered again in the same instant, both
//               killed(x) and started(x) hold: kill first, then start.
//
// Interface of a program: input signals (STOP), one boolean-valued input per
// condition (presence VAL_c and value), one termination input per exec (DONE_x);
// outputs: output signals (ERROR), started/killed per exec, and `terminated` in the
// instant the program terminates (then it is dead: later instants do nothing).
//
// Ids: every Signal declaration declares its own SignalId, every Trap its own
// TrapId, every Exec node its own ExecId (an exec *instance*), so no scoping is
// needed to read the IR. Nodes carry the plan source range they come from.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_KIR_H_
#define RTGEN_IR_KIR_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rtgen/support/source_manager.hpp"

namespace rtgen {

using SignalId = std::uint32_t;
using TrapId = std::uint32_t;
using ExecId = std::uint32_t;
using ConditionId = std::uint32_t;
inline constexpr std::uint32_t kNoId = 0xFFFFFFFFu;

enum class KirKind {
  Nothing,
  Pause,
  Emit,
  Present,
  IfValue,
  Suspend,
  Abort,
  Trap,
  Exit,
  Loop,
  Seq,
  Par,
  Signal,
  Exec,
};

struct KirNode {
  KirKind kind = KirKind::Nothing;
  /// Present/IfValue: [then, else]; Suspend/Abort/Trap/Loop/Signal: [body];
  /// Seq/Par: the parts (at least one).
  std::vector<std::unique_ptr<KirNode>> children;
  SignalId signal = kNoId;      ///< Emit, Present, Suspend, Abort: the signal; Signal: the declared one
  TrapId trap = kNoId;          ///< Trap: the declared trap; Exit: its target
  ExecId exec = kNoId;          ///< Exec
  ConditionId condition = kNoId;  ///< IfValue
  bool negated = false;         ///< IfValue: test NOT c
  bool immediate = false;       ///< Abort
  bool weak = false;            ///< Abort
  SourceRange origin;           ///< the plan text this node comes from
  std::string note;             ///< what the node is for, e.g. "post-conditions of RAmoveToLH"
};

using KirNodePtr = std::unique_ptr<KirNode>;

enum class SignalKind { Input, Output, Local };

struct KirSignal {
  std::string name;
  SignalKind kind = SignalKind::Local;
};

struct KirCondition {
  std::string name;            ///< the condition of the spec
  SignalId presence = kNoId;   ///< the Input signal VAL_<name>: a new value arrives
};

enum class ExecRole { Control, Sensor, Handler };

struct KirExec {
  std::string instance;   ///< unique name: START_<instance>, KILL_<instance>, DONE_<instance>
  std::string procedure;  ///< the procedure it calls (several instances may share one)
  ExecRole role = ExecRole::Control;
  std::string task;       ///< the robot-task it belongs to ("" for none)
  SourceRange origin;
};

struct KirTrap {
  std::string name;
};

struct KirProgram {
  std::string name;
  std::vector<KirSignal> signals;
  std::vector<KirCondition> conditions;
  std::vector<KirExec> execs;
  std::vector<KirTrap> traps;
  KirNodePtr body;

  SignalId add_signal(std::string signal_name, SignalKind kind);
  TrapId add_trap(std::string trap_name);
  /// Id of the input or output signal called `signal_name`, or kNoId.
  SignalId find_interface_signal(const std::string& signal_name) const;
  ConditionId find_condition(const std::string& condition_name) const;
  ExecId find_exec(const std::string& instance) const;
  std::vector<SignalId> input_signals() const;
  std::vector<SignalId> output_signals() const;
};

/// Node constructors, for the translation and for tests.
namespace kir {
KirNodePtr nothing();
KirNodePtr pause();
KirNodePtr emit(SignalId signal);
KirNodePtr present(SignalId signal, KirNodePtr then_part, KirNodePtr else_part);
KirNodePtr if_value(ConditionId condition, bool negated, KirNodePtr then_part, KirNodePtr else_part);
KirNodePtr suspend(SignalId signal, KirNodePtr body);
KirNodePtr abort(SignalId signal, KirNodePtr body, bool immediate, bool weak);
KirNodePtr trap(TrapId trap, KirNodePtr body);
KirNodePtr exit(TrapId trap);
KirNodePtr loop(KirNodePtr body);
KirNodePtr seq(std::vector<KirNodePtr> parts);
KirNodePtr par(std::vector<KirNodePtr> parts);
KirNodePtr signal(SignalId signal, KirNodePtr body);
KirNodePtr exec(ExecId exec);
/// Seq/Par of two parts.
KirNodePtr seq(KirNodePtr first, KirNodePtr second);
KirNodePtr par(KirNodePtr first, KirNodePtr second);
}  // namespace kir

/// Number of nodes (the "program size" bounds are stated in).
std::size_t kir_size(const KirNode& node);

/// True when `node` may terminate in the instant it is entered (conservative).
bool kir_may_terminate_instantly(const KirNode& node);

}  // namespace rtgen

#endif  // RTGEN_IR_KIR_H_
