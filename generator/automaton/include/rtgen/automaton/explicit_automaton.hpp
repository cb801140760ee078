//===- explicit_automaton.hpp - The netlist as an explicit automaton -*- C++ -*-===//
//
// An opt-in view of a compiled program: the reachable control states of its
// netlist, found breadth-first with the NetlistSimulator, and the transitions
// between them. Used for inspection (Graphviz, CADP's .aut), for counting states,
// for checking two programs trace-equivalent, and as one more engine
// (AutomatonEngine) that must agree with the others instant by instant.
//
// States. A state is the register vector of the netlist (boot, pause and exec
// registers); the condition values are *not* part of it. The state after
// termination (every register 0) is a sink with one self-loop doing nothing.
//
// Inputs. The alphabet is a set of binary input variables (InputVar):
//   Signal s   presence of the Input signal s: STOP, and VAL_c, "a new value of
//              condition c arrives";
//   Value c    the *current* value of condition c in this instant (the new one when
//              VAL_c is present, else the remembered one);
//   Done x     DONE_x. Only enumerated in states where the register of exec x is
//              set: an exec that is not running ignores DONE_x (the netlist gates
//              DONE_x with that register), so it is canonically 0.
// So a condition contributes four alternatives: (no new value, reads 0), (no new
// value, reads 1), (new value 0), (new value 1). The simulator is fed "reads v"
// by always passing value_present = 1 with value v and the presence signal VAL_c
// separately: the netlist reads VAL_c only through the signal and the value only
// through its Value gate, so this is exactly the instant with that view.
//
// Transitions. From a state, the input space is split by a decision tree: the
// netlist is first evaluated in three-valued logic with every variable unknown; as
// long as an output or a next register is unknown, an unknown variable it depends
// on is split (0 then 1). Each leaf is a cube of valuations with one reaction,
// computed by the NetlistSimulator on the cube's representative (unknowns 0) and
// checked against the three-valued result. Leaves with the same (outputs, next
// state) are one transition, labelled with their cubes and the number of
// canonical valuations they cover. The tree is kept: AutomatonEngine walks it.
//
// Determinism. States are numbered in breadth-first order, transitions grouped by
// source state in the order their first leaf appears in the tree; the same program
// always gives the same automaton and the same exports, byte for byte.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_AUTOMATON_EXPLICIT_AUTOMATON_H_
#define RTGEN_AUTOMATON_EXPLICIT_AUTOMATON_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/netlist.hpp"
#include "rtgen/ir/reaction.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

struct ExploreOptions {
  std::size_t max_states = 100000;
  std::size_t max_transitions = 5000000;
  /// Leaves of all decision trees together (each leaf is a cube of one transition);
  /// bounds the memory of programs whose transitions need many cubes.
  std::size_t max_cubes = 20000000;
};

enum class InputVarKind : std::uint8_t { Signal, Value, Done };

struct InputVar {
  InputVarKind kind = InputVarKind::Signal;
  std::uint32_t index = 0;  ///< SignalId, ConditionId or ExecId
  std::string name;         ///< STOP, VAL_c, c, DONE_x
};

struct InputLiteral {
  std::uint32_t var = 0;  ///< index into ExplicitAutomaton::inputs
  bool value = false;
  bool operator==(const InputLiteral& other) const = default;
};

/// The valuations that give every listed variable its value (sorted by var); the
/// others are free (among the variables enumerated in the source state).
using InputCube = std::vector<InputLiteral>;

struct AutomatonTransition {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  std::vector<InputCube> inputs;      ///< disjoint cubes; their union is the label
  std::uint64_t valuation_count = 0;  ///< canonical valuations covered (saturates)
  std::vector<ExecId> started;        ///< increasing
  std::vector<ExecId> killed;         ///< increasing
  std::vector<SignalId> emitted;      ///< output signals, increasing
  bool terminated = false;
};

/// A node of a state's decision tree. A reference is a node index, or a transition
/// index with kLeafBit set.
struct DecisionNode {
  static constexpr std::uint32_t kLeafBit = 0x80000000u;
  std::uint32_t var = 0;
  std::uint32_t next[2] = {0, 0};  ///< the variable is 0 / 1
};

struct ExplicitAutomaton {
  std::vector<InputVar> inputs;
  std::vector<std::vector<std::uint8_t>> states;  ///< register vectors
  std::uint32_t initial = 0;
  std::vector<AutomatonTransition> transitions;    ///< grouped by `from`, states in order
  std::vector<std::uint32_t> first_transition;     ///< by state, plus one: transitions of s are [f[s], f[s+1])
  std::vector<std::uint32_t> decision_root;        ///< by state: reference (see DecisionNode)
  std::vector<DecisionNode> decision_nodes;
  std::vector<std::uint32_t> exec_register;        ///< by ExecId: its register (kNoId when none)
  std::size_t cube_count = 0;                      ///< leaves of all decision trees

  /// The variable values of `t`'s representative: its first cube, free variables 0.
  std::vector<std::uint8_t> representative(const AutomatonTransition& t) const;
  /// The transition taken in `state` under `valuation` (by var; variables the state
  /// does not enumerate are ignored).
  std::uint32_t transition_for(std::uint32_t state, const std::vector<std::uint8_t>& valuation) const;
  /// The outputs of a transition in the engines' dense form.
  InstantOutput output_of(const KirProgram& program, const AutomatonTransition& t) const;
};

/// Explores the reachable states of `netlist` (compiled from `program`). On a cap
/// exceeded, or an inconsistency of the netlist, returns std::nullopt and reports
/// an error (tag "automaton", at the plan's body) to `diags`.
std::optional<ExplicitAutomaton> explore_automaton(const KirProgram& program, const Netlist& netlist,
                                                   const ExploreOptions& options, DiagEngine& diags);

/// Classes of behaviourally equivalent states (bisimulation: for every input the same
/// outputs and equivalent successors). Several register vectors may behave alike,
/// e.g. a precedence point's dialogue in different pauses, or a STOP request no one
/// reads. Classes are numbered by their first state.
struct AutomatonPartition {
  std::vector<std::uint32_t> block_of;  ///< by state
  std::uint32_t block_count = 0;
};
AutomatonPartition equivalent_states(const ExplicitAutomaton& automaton);

/// The quotient automaton: one state per class, with the register vector and the
/// decision tree of its first state, transitions to classes. Same traces.
ExplicitAutomaton minimize_automaton(const ExplicitAutomaton& automaton);

/// Label of a transition: the inputs present in its representative (STOP, DONE_x,
/// VAL_c=v for a new value, c for a condition that reads 1 without a new value),
/// then " / ", then the outputs as format_outputs writes them (trailing blanks
/// trimmed). E.g. "DONE_T1 / START_T2".
std::string transition_label(const KirProgram& program, const ExplicitAutomaton& automaton,
                             const AutomatonTransition& t);

/// Graphviz: nodes s0..sN (initial: bold, sink: doublecircle), one edge a transition.
std::string to_dot(const KirProgram& program, const ExplicitAutomaton& automaton);

/// Aldebaran (CADP): `des (initial, nb_transitions, nb_states)` then one
/// `(from, "label", to)` line a transition.
std::string to_aut(const KirProgram& program, const ExplicitAutomaton& automaton);

/// Runs a program through its explored automaton. The remembered condition values
/// (false before the first one) are kept by the engine, as in the simulator.
class AutomatonEngine : public ReactiveEngine {
public:
  /// `program` and `automaton` must outlive the engine.
  AutomatonEngine(const KirProgram& program, const ExplicitAutomaton& automaton);
  void reset() override;
  InstantOutput react(const InstantInput& input) override;

  std::uint32_t state() const { return state_; }

private:
  const KirProgram& program_;
  const ExplicitAutomaton& automaton_;
  std::uint32_t state_ = 0;
  std::vector<std::uint8_t> values_;     // remembered condition values
  std::vector<std::uint8_t> valuation_;  // by var, this instant
};

/// Trace equivalence of two programs' automata (both deterministic): every input
/// sequence, matched by name (STOP, VAL_c, c, DONE_x), gives the same outputs
/// (format_outputs) in both. Explores the product of the two; on a difference
/// returns false and sets `*why` to a shortest distinguishing input sequence.
bool automata_trace_equivalent(const KirProgram& program_a, const ExplicitAutomaton& a,
                               const KirProgram& program_b, const ExplicitAutomaton& b,
                               std::string* why = nullptr);

}  // namespace rtgen

#endif  // RTGEN_AUTOMATON_EXPLICIT_AUTOMATON_H_
