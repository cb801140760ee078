//===- netlist.hpp - Synchronous circuit: gates and registers -*- C++ -*-===//
//
// The compiled form of a kernel program (kir_to_netlist): boolean gates over
// inputs and registers, evaluated once per instant in topological order, and
// registers updated at the end of the instant. Its size is linear in the kernel
// program (docs/compiler.md); the generated C++ is a direct transcription.
//
//   Gate op     operands
//   Const0/1    -
//   Input       index: SignalId of an Input signal (presence)
//   Value       index: ConditionId (the condition's current value)
//   Done        index: ExecId (DONE_x)
//   Reg         index: register number (its value at the start of the instant)
//   And/Or      ins (≥ 2)
//   Not         ins[0]
//
// The builder folds constants and shares structurally equal gates. Placeholder
// gates (an Or whose inputs are added later) stand for signals and kill wires
// whose drivers are found after their readers; a cycle through them is a
// causality error, reported by topological_order().
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_NETLIST_H_
#define RTGEN_IR_NETLIST_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/reaction.hpp"

namespace rtgen {

using Wire = std::uint32_t;

enum class GateOp : std::uint8_t { Const0, Const1, Input, Value, Done, Reg, And, Or, Not };

struct Gate {
  GateOp op = GateOp::Const0;
  std::uint32_t index = 0;
  std::vector<Wire> ins;
  const KirNode* origin = nullptr;  ///< the kernel statement this gate belongs to
  std::string label;                ///< e.g. "signal GO_prec", for diagnostics and comments
};

enum class RegisterKind : std::uint8_t { Boot, Pause, Exec };

struct Register {
  RegisterKind kind = RegisterKind::Pause;
  const KirNode* origin = nullptr;
  Wire next = 0;  ///< value at the start of the next instant
  bool initial = false;
};

struct Netlist {
  std::vector<Gate> gates;
  std::vector<Register> registers;
  std::vector<Wire> signal_wire;  ///< by SignalId: Output signals' presence (others unused)
  std::vector<Wire> exec_start;   ///< by ExecId
  std::vector<Wire> exec_kill;    ///< by ExecId
  Wire terminated = 0;
  std::vector<Wire> order;        ///< gates in evaluation order (after finish())

  /// Gates reachable from registers and outputs, in evaluation order; std::nullopt
  /// when they form a cycle, with `cycle` set to the gates of one cycle.
  std::optional<std::vector<Wire>> topological_order(std::vector<Wire>* cycle) const;
  std::size_t live_gate_count() const { return order.size(); }
};

/// Builds a Netlist with constant folding and structural sharing.
class NetlistBuilder {
public:
  NetlistBuilder();

  Wire zero() const { return 0; }
  Wire one() const { return 1; }
  Wire input(SignalId signal);
  Wire value(ConditionId condition);
  Wire done(ExecId exec);
  Wire reg(std::uint32_t index);
  Wire and_(Wire a, Wire b);
  Wire or_(Wire a, Wire b);
  Wire not_(Wire a);
  Wire and_(const std::vector<Wire>& ins);
  Wire or_(const std::vector<Wire>& ins);

  /// An Or gate whose inputs are given later with add_to().
  Wire placeholder(std::string label, const KirNode* origin);
  void add_to(Wire placeholder, Wire input);

  std::uint32_t add_register(RegisterKind kind, const KirNode* origin, bool initial);

  /// Sets the origin of gates created from now on.
  void set_origin(const KirNode* origin) { origin_ = origin; }

  /// Resolves placeholders, computes the evaluation order; false on a cycle.
  bool finish(std::vector<Wire>* cycle);

  Netlist& netlist() { return netlist_; }

private:
  Wire add(GateOp op, std::uint32_t index, std::vector<Wire> ins);
  bool is_const(Wire w, bool value) const;
  bool has_complementary_pair(const std::vector<Wire>& sorted) const;

  Netlist netlist_;
  std::map<std::tuple<GateOp, std::uint32_t, std::vector<Wire>>, Wire> shared_;
  std::vector<bool> is_placeholder_;
  const KirNode* origin_ = nullptr;
};

/// The same circuit with constants propagated through resolved placeholders, x∧¬x
/// and x∨¬x folded, single-input gates forwarded, equal gates shared again and
/// dead gates dropped (wires are renumbered; registers and outputs keep
/// their meaning). Behaviour is unchanged instant by instant.
Netlist simplify_netlist(const Netlist& netlist);

/// Runs a netlist instant by instant (the in-process "circuit" engine; also what
/// the explicit automaton explores).
class NetlistSimulator : public ReactiveEngine {
public:
  NetlistSimulator(const KirProgram& program, const Netlist& netlist);
  void reset() override;
  InstantOutput react(const InstantInput& input) override;

  /// The register vector (the control state) and the condition values.
  const std::vector<std::uint8_t>& registers() const { return registers_; }
  void set_registers(const std::vector<std::uint8_t>& registers) { registers_ = registers; }

private:
  const KirProgram& program_;
  const Netlist& netlist_;
  std::vector<std::uint8_t> registers_;
  std::vector<std::uint8_t> values_;  // condition values
  std::vector<std::uint8_t> wires_;
};

}  // namespace rtgen

#endif  // RTGEN_IR_NETLIST_H_
