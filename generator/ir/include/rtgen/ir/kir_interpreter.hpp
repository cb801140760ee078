//===- kir_interpreter.hpp - Reference interpreter of the kernel IR -*- C++ -*-===//
//
// The oracle the other engines (circuit, generated C++, explicit automaton) are
// tested against: a direct reading of the semantics in kir.hpp, sharing no code
// with any compiler.
//
// State between instants: which Pause and Exec nodes are alive (selected), the
// last value of each condition, whether the body was entered and whether it is
// dead. Everything else is recomputed in each instant.
//
// One instant is a sequence of passes over the program (surface of the body in the
// first instant, depth afterwards) in Esterel v5's constructive semantics. Every
// pass evaluates each statement it reaches with the signal statuses known so far
// (present / absent / unknown) and returns, for each statement, the set of
// completion codes it CAN return and, when it is surely executed and its code is
// determined, the code it MUST return. A surely executed emit makes its signal
// present at once; at the end of a pass every signal that no reached emit CAN
// emit becomes absent. The pass in which every tested status was already decided
// is the reaction. A pass that decides nothing new while some tested status is
// still unknown means the program is not constructive in this instant.
//
// Local signal incarnations: a `Signal S` statement creates a fresh S each time it
// is entered. An execution of a statement in an instant is identified by its
// node and its context: the chain of loop-body executions ((loop, resumed body) or
// (loop, fresh body)) from the root down to it. Outside loops the node alone
// identifies it: every other statement executes each of its children at most once
// per execution. Each execution of a Signal statement gets its own status cell;
// statements inside it see the cell of the execution they run in.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_KIR_INTERPRETER_H_
#define RTGEN_IR_KIR_INTERPRETER_H_

#include <cstddef>
#include <cstdint>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/reaction.hpp"

namespace rtgen {

class KirInterpreter : public ReactiveEngine {
public:
  /// Keeps a reference: `program` must outlive the interpreter and must not change
  /// (reset() reads its structure again).
  explicit KirInterpreter(const KirProgram& program);

  void reset() override;
  InstantOutput react(const InstantInput& input) override;

  /// Empty unless the last reaction failed: not constructive (a causality cycle:
  /// the message names the signals whose status could not be decided), an
  /// instantaneous loop, or a malformed program. The output of that reaction is
  /// then all false and the interpreter stays in the state it was in before it.
  const std::string& error() const { return error_; }

private:
  enum class Status : std::uint8_t { Unknown, Present, Absent };

  /// What a statement does in one pass: the completion codes it can return
  /// (bit k = code k) and, when surely executed and known, the code it must return.
  struct Completion {
    std::uint64_t can = 0;
    int must = -1;  ///< -1: not determined
  };

  struct Node {
    const KirNode* kir = nullptr;
    std::vector<int> children;
    int end = 0;        ///< one past the last node of the subtree, in preorder
    int exit_code = 0;  ///< Exit: 2 + the number of traps between it and its target
  };

  int build(const KirNode& node, std::vector<TrapId>& traps, std::size_t depth);
  Completion run_pass();
  Completion eval(int n, bool depth, bool sure, int context);
  Completion eval_node(int n, bool depth, bool sure, int context);
  Completion eval_loop(int n, bool depth, bool sure, int context);
  Completion eval_seq(int n, bool depth, bool sure, int context);
  Completion eval_par(int n, bool depth, bool sure, int context);
  Completion eval_weak_abort(int n, bool depth, bool sure, int context);
  bool selected(int n) const;
  int selected_child(int n);
  Status test(SignalId signal);
  void emit(SignalId signal, bool sure);
  int loop_context(int parent, int loop_node, int fresh);
  int incarnation(int context, int signal_node);
  void check_loop_body(int loop_node, const Completion& body, bool sure);

  const KirProgram& program_;
  std::vector<Node> nodes_;  ///< preorder; nodes_[0] is the body (when there is one)
  std::string malformed_;    ///< why the program cannot be run ("" when it can)

  // --- state between instants -------------------------------------------------
  bool entered_ = false;              ///< the body was entered in an earlier instant
  bool dead_ = false;                 ///< the program has terminated
  std::vector<std::uint8_t> active_;  ///< by node: Pause/Exec nodes alive
  std::vector<std::uint8_t> value_;   ///< by ConditionId: last value received
  std::string error_;

  // --- one instant ------------------------------------------------------------
  const InstantInput* input_ = nullptr;
  std::vector<int> active_before_;            ///< prefix sums of active_, for selected()
  std::vector<std::uint8_t> current_value_;   ///< by ConditionId
  /// By node, its executions met in this instant, as (context, kind, id): for a Loop
  /// (parent context, 0 resumed / 1 fresh body, context of that body); for a Signal
  /// (context, 0, cell). Few per node: a linear search finds them.
  std::vector<std::vector<std::array<int, 3>>> executions_;
  int context_count_ = 0;
  std::vector<Status> status_;   ///< by cell; cells 0..signals-1 are the undeclared signals
  std::vector<int> binding_;     ///< by SignalId: the cell a statement of the current scope uses

  // --- one pass ---------------------------------------------------------------
  std::vector<std::uint8_t> can_emit_;        ///< by cell
  std::vector<std::uint8_t> undecided_seen_;  ///< by SignalId: tested while unknown
  std::vector<SignalId> undecided_;           ///< same, in order of first test
  std::vector<std::pair<int, bool>> next_active_;  ///< (node, entered in this instant)
  std::vector<std::uint8_t> done_;            ///< by ExecId: terminated by DONE_x
  bool progress_ = false;
  bool maybe_instant_loop_ = false;  ///< a loop body entered here may terminate at once
  int instant_loop_ = -1;            ///< a loop body entered here surely terminates at once
  std::string internal_error_;       ///< a broken invariant (a bug of this interpreter)
};

}  // namespace rtgen

#endif  // RTGEN_IR_KIR_INTERPRETER_H_
