//===- explicit_automaton.cpp - Breadth-first exploration of a netlist ----===//
//
// See explicit_automaton.hpp for what a state, an input and a transition are.
// Per state, a decision tree over the input variables is grown by three-valued
// evaluation of the netlist (0, 1, X): a node is split on an unknown variable in
// the cone of an unknown output or next register until everything observable is
// known; each leaf is then run through the NetlistSimulator.
//
//===----------------------------------------------------------------------===//
#include "rtgen/automaton/explicit_automaton.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

namespace rtgen {
namespace {

constexpr std::uint8_t kX = 2;
constexpr std::uint32_t kNoVar = 0xFFFFFFFFu;

std::uint64_t saturating_pow2(std::size_t exponent) {
  if (exponent >= 64) return std::numeric_limits<std::uint64_t>::max();
  return std::uint64_t{1} << exponent;
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max() : a + b;
}

std::string state_key(const std::vector<std::uint8_t>& registers) {
  return std::string(registers.begin(), registers.end());
}

class Explorer {
public:
  Explorer(const KirProgram& program, const Netlist& netlist, const ExploreOptions& options, DiagEngine& diags)
      : program_(program), netlist_(netlist), options_(options), diags_(diags), simulator_(program, netlist) {}

  std::optional<ExplicitAutomaton> run() {
    if (!setup()) return std::nullopt;
    simulator_.reset();
    const std::vector<std::uint8_t> initial = simulator_.registers();
    automaton_.initial = add_state(initial);
    for (std::uint32_t s = 0; s < automaton_.states.size(); ++s) {
      if (automaton_.states.size() > options_.max_states) {
        return fail("the automaton has more than " + std::to_string(options_.max_states) +
                               " states (the state cap: rtgen --max-states N, ExploreOptions::max_states)");
      }
      if (!explore_state(s)) return std::nullopt;
    }
    if (automaton_.states.size() > options_.max_states) {
      return fail("the automaton has more than " + std::to_string(options_.max_states) +
                             " states (the state cap: rtgen --max-states N, ExploreOptions::max_states)");
    }
    automaton_.first_transition.push_back(static_cast<std::uint32_t>(automaton_.transitions.size()));
    return std::move(automaton_);
  }

private:
  std::nullopt_t fail(const std::string& message) {
    diags_.error("automaton", program_.body ? program_.body->origin : SourceRange{}, "explicit automaton: " + message);
    return std::nullopt;
  }

  // --- the input variables ---------------------------------------------------

  bool setup() {
    if (netlist_.signal_wire.size() < program_.signals.size() || netlist_.exec_start.size() < program_.execs.size() ||
        netlist_.exec_kill.size() < program_.execs.size()) {
      fail("the netlist does not match the program (interface sizes differ)");
      return false;
    }
    std::vector<bool> live_signal(program_.signals.size(), false);
    std::vector<bool> live_value(program_.conditions.size(), false);
    std::vector<bool> live_done(program_.execs.size(), false);
    for (Wire w : netlist_.order) {
      const Gate& gate = netlist_.gates[w];
      if (gate.op == GateOp::Input && gate.index < live_signal.size()) live_signal[gate.index] = true;
      if (gate.op == GateOp::Value && gate.index < live_value.size()) live_value[gate.index] = true;
      if (gate.op == GateOp::Done && gate.index < live_done.size()) live_done[gate.index] = true;
    }
    std::vector<std::uint32_t> signal_var(program_.signals.size(), kNoVar);
    std::vector<std::uint32_t> value_var(program_.conditions.size(), kNoVar);
    std::vector<std::uint32_t> done_var(program_.execs.size(), kNoVar);
    auto& vars = automaton_.inputs;
    for (std::uint32_t s = 0; s < program_.signals.size(); ++s) {
      if (!live_signal[s] || program_.signals[s].kind != SignalKind::Input) continue;
      signal_var[s] = static_cast<std::uint32_t>(vars.size());
      vars.push_back({InputVarKind::Signal, s, program_.signals[s].name});
    }
    for (std::uint32_t c = 0; c < program_.conditions.size(); ++c) {
      if (!live_value[c]) continue;
      value_var[c] = static_cast<std::uint32_t>(vars.size());
      vars.push_back({InputVarKind::Value, c, program_.conditions[c].name});
    }
    for (std::uint32_t x = 0; x < program_.execs.size(); ++x) {
      if (!live_done[x]) continue;
      done_var[x] = static_cast<std::uint32_t>(vars.size());
      vars.push_back({InputVarKind::Done, x, "DONE_" + program_.execs[x].instance});
    }
    if (vars.size() >= DecisionNode::kLeafBit) {
      fail("too many input variables");
      return false;
    }

    automaton_.exec_register.assign(program_.execs.size(), kNoId);
    for (std::uint32_t r = 0; r < netlist_.registers.size(); ++r) {
      const Register& reg = netlist_.registers[r];
      if (reg.kind != RegisterKind::Exec || reg.origin == nullptr) continue;
      if (reg.origin->exec < program_.execs.size()) automaton_.exec_register[reg.origin->exec] = r;
    }
    for (std::uint32_t x = 0; x < program_.execs.size(); ++x) {
      if (done_var[x] != kNoVar && automaton_.exec_register[x] == kNoId) {
        fail("exec " + program_.execs[x].instance + " reads DONE but has no register");
        return false;
      }
    }

    // Which variable each leaf gate reads.
    gate_var_.assign(netlist_.gates.size(), kNoVar);
    for (Wire w : netlist_.order) {
      const Gate& gate = netlist_.gates[w];
      if (gate.op == GateOp::Input && gate.index < signal_var.size()) gate_var_[w] = signal_var[gate.index];
      if (gate.op == GateOp::Value && gate.index < value_var.size()) gate_var_[w] = value_var[gate.index];
      if (gate.op == GateOp::Done && gate.index < done_var.size()) gate_var_[w] = done_var[gate.index];
    }

    // What is observable: outputs, started/killed, terminated, next registers.
    for (std::size_t s = 0; s < program_.signals.size(); ++s) {
      if (program_.signals[s].kind == SignalKind::Output) observed_.push_back(netlist_.signal_wire[s]);
    }
    for (std::size_t x = 0; x < program_.execs.size(); ++x) {
      observed_.push_back(netlist_.exec_start[x]);
      observed_.push_back(netlist_.exec_kill[x]);
    }
    observed_.push_back(netlist_.terminated);
    for (const Register& reg : netlist_.registers) observed_.push_back(reg.next);

    tern_.assign(netlist_.gates.size(), 0);
    for (std::size_t w = 0; w < netlist_.gates.size(); ++w) {
      if (netlist_.gates[w].op == GateOp::Const1) tern_[w] = 1;
    }
    unknown_.resize(vars.size() + 1);
    mark_.assign(netlist_.gates.size(), 0);
    assignment_.assign(vars.size(), kX);
    return true;
  }

  std::uint32_t add_state(const std::vector<std::uint8_t>& registers) {
    const auto [it, inserted] =
        index_.emplace(state_key(registers), static_cast<std::uint32_t>(automaton_.states.size()));
    if (inserted) automaton_.states.push_back(registers);
    return it->second;
  }

  // --- one state ---------------------------------------------------------------

  bool explore_state(std::uint32_t s) {
    state_ = automaton_.states[s];
    state_index_ = s;
    automaton_.first_transition.push_back(static_cast<std::uint32_t>(automaton_.transitions.size()));
    by_reaction_.clear();
    // The variables of this state: every signal and value, DONE of running execs.
    enumerated_ = 0;
    for (std::uint32_t v = 0; v < automaton_.inputs.size(); ++v) {
      const InputVar& var = automaton_.inputs[v];
      if (var.kind == InputVarKind::Done && !state_[automaton_.exec_register[var.index]]) {
        assignment_[v] = 0;  // not running: DONE is ignored, canonically absent
      } else {
        assignment_[v] = kX;
        ++enumerated_;
      }
    }
    std::optional<std::uint32_t> root = grow(0);
    if (!root) return false;
    automaton_.decision_root.push_back(*root);
    return true;
  }

  /// Grows the subtree of the current partial assignment; returns its reference.
  /// Only the gates unknown at the parent can change (three-valued evaluation is
  /// monotonic), so each level re-evaluates just those, in evaluation order.
  std::optional<std::uint32_t> grow(std::size_t depth) {
    evaluate(depth == 0 ? netlist_.order : unknown_[depth - 1], unknown_[depth]);
    const std::uint32_t var = split_variable();
    if (var == kNoVar) return leaf();
    const std::uint32_t node = static_cast<std::uint32_t>(automaton_.decision_nodes.size());
    automaton_.decision_nodes.push_back({var, {0, 0}});
    for (std::uint8_t value = 0; value < 2; ++value) {
      assignment_[var] = value;
      const std::optional<std::uint32_t> child = grow(depth + 1);
      if (!child) return std::nullopt;
      automaton_.decision_nodes[node].next[value] = *child;
    }
    assignment_[var] = kX;
    return node;
  }

  void evaluate(const std::vector<Wire>& gates, std::vector<Wire>& unknown) {
    unknown.clear();
    for (Wire w : gates) {
      const Gate& gate = netlist_.gates[w];
      std::uint8_t v = 0;
      switch (gate.op) {
        case GateOp::Const0: v = 0; break;
        case GateOp::Const1: v = 1; break;
        case GateOp::Input:
        case GateOp::Value:
        case GateOp::Done: v = gate_var_[w] == kNoVar ? 0 : assignment_[gate_var_[w]]; break;
        case GateOp::Reg: v = state_[gate.index]; break;
        case GateOp::And: {
          v = 1;
          for (Wire in : gate.ins) {
            if (tern_[in] == 0) {
              v = 0;
              break;
            }
            if (tern_[in] == kX) v = kX;
          }
          break;
        }
        case GateOp::Or: {
          v = 0;
          for (Wire in : gate.ins) {
            if (tern_[in] == 1) {
              v = 1;
              break;
            }
            if (tern_[in] == kX) v = kX;
          }
          break;
        }
        case GateOp::Not: v = tern_[gate.ins[0]] == kX ? kX : static_cast<std::uint8_t>(!tern_[gate.ins[0]]); break;
      }
      tern_[w] = v;
      if (v == kX) unknown.push_back(w);
    }
  }

  /// The least unknown variable in the cone of an unknown observable, or kNoVar.
  std::uint32_t split_variable() {
    std::uint32_t best = kNoVar;
    ++epoch_;
    stack_.clear();
    for (Wire w : observed_) {
      if (tern_[w] == kX && mark_[w] != epoch_) {
        mark_[w] = epoch_;
        stack_.push_back(w);
      }
    }
    while (!stack_.empty()) {
      const Wire w = stack_.back();
      stack_.pop_back();
      const Gate& gate = netlist_.gates[w];
      if (gate_var_[w] != kNoVar) {
        best = std::min(best, gate_var_[w]);
        continue;
      }
      for (Wire in : gate.ins) {
        if (tern_[in] == kX && mark_[in] != epoch_) {
          mark_[in] = epoch_;
          stack_.push_back(in);
        }
      }
    }
    return best;
  }

  std::optional<std::uint32_t> leaf() {
    if (++automaton_.cube_count > options_.max_cubes) {
      fail("the automaton needs more than " + std::to_string(options_.max_cubes) +
                      " input cubes (ExploreOptions::max_cubes)");
      return std::nullopt;
    }
    // The representative: unknowns 0; every condition's value given as current.
    InstantInput input = InstantInput::empty_for(program_);
    std::fill(input.value_present.begin(), input.value_present.end(), 1);
    InputCube cube;
    for (std::uint32_t v = 0; v < automaton_.inputs.size(); ++v) {
      const InputVar& var = automaton_.inputs[v];
      const std::uint8_t a = assignment_[v];
      const bool enumerated = !(var.kind == InputVarKind::Done && !state_[automaton_.exec_register[var.index]]);
      if (a != kX && enumerated) cube.push_back({v, a == 1});
      const std::uint8_t bit = a == 1 ? 1 : 0;
      switch (var.kind) {
        case InputVarKind::Signal: input.signal_present[var.index] = bit; break;
        case InputVarKind::Value: input.value[var.index] = bit; break;
        case InputVarKind::Done: input.done[var.index] = bit; break;
      }
    }
    simulator_.set_registers(state_);
    const InstantOutput output = simulator_.react(input);
    const std::vector<std::uint8_t>& next = simulator_.registers();

    // The three-valued evaluation decided all of these; the simulator must agree.
    bool agree = tern_[netlist_.terminated] == (output.terminated ? 1 : 0);
    for (std::size_t s = 0; s < program_.signals.size() && agree; ++s) {
      if (program_.signals[s].kind == SignalKind::Output) agree = tern_[netlist_.signal_wire[s]] == output.emitted[s];
    }
    for (std::size_t x = 0; x < program_.execs.size() && agree; ++x) {
      agree = tern_[netlist_.exec_start[x]] == output.started[x] && tern_[netlist_.exec_kill[x]] == output.killed[x];
    }
    for (std::size_t r = 0; r < netlist_.registers.size() && agree; ++r) agree = tern_[netlist_.registers[r].next] == next[r];
    if (!agree) {
      fail("internal error: three-valued evaluation disagrees with the simulator in state s" +
                      std::to_string(state_index_));
      return std::nullopt;
    }

    std::string key = state_key(next);
    key.push_back('|');
    key.append(output.emitted.begin(), output.emitted.end());
    key.append(output.started.begin(), output.started.end());
    key.append(output.killed.begin(), output.killed.end());
    key.push_back(output.terminated ? 1 : 0);
    const std::uint64_t count = saturating_pow2(enumerated_ - cube.size());

    const auto found = by_reaction_.find(key);
    if (found != by_reaction_.end()) {
      AutomatonTransition& t = automaton_.transitions[found->second];
      t.inputs.push_back(std::move(cube));
      t.valuation_count = saturating_add(t.valuation_count, count);
      return found->second | DecisionNode::kLeafBit;
    }
    if (automaton_.transitions.size() >= options_.max_transitions) {
      fail("the automaton has more than " + std::to_string(options_.max_transitions) +
                      " transitions (ExploreOptions::max_transitions)");
      return std::nullopt;
    }
    const std::vector<std::uint8_t> next_copy = next;
    if (index_.find(state_key(next_copy)) == index_.end() && automaton_.states.size() >= options_.max_states) {
      fail("the automaton has more than " + std::to_string(options_.max_states) +
                      " states (the state cap: rtgen --max-states N, ExploreOptions::max_states)");
      return std::nullopt;
    }
    AutomatonTransition t;
    t.from = state_index_;
    t.to = add_state(next_copy);
    t.inputs.push_back(std::move(cube));
    t.valuation_count = count;
    for (std::uint32_t x = 0; x < program_.execs.size(); ++x) {
      if (output.started[x]) t.started.push_back(x);
      if (output.killed[x]) t.killed.push_back(x);
    }
    for (std::uint32_t s = 0; s < program_.signals.size(); ++s) {
      if (output.emitted[s]) t.emitted.push_back(s);
    }
    t.terminated = output.terminated;
    const std::uint32_t index = static_cast<std::uint32_t>(automaton_.transitions.size());
    automaton_.transitions.push_back(std::move(t));
    by_reaction_.emplace(std::move(key), index);
    return index | DecisionNode::kLeafBit;
  }

  const KirProgram& program_;
  const Netlist& netlist_;
  const ExploreOptions& options_;
  DiagEngine& diags_;
  NetlistSimulator simulator_;
  ExplicitAutomaton automaton_;
  std::unordered_map<std::string, std::uint32_t> index_;  // register vector -> state
  std::vector<std::uint32_t> gate_var_;
  std::vector<Wire> observed_;

  // Per state.
  std::vector<std::uint8_t> state_;
  std::uint32_t state_index_ = 0;
  std::size_t enumerated_ = 0;
  std::vector<std::uint8_t> assignment_;  // by var: 0, 1, kX
  std::unordered_map<std::string, std::uint32_t> by_reaction_;  // (next, outputs) -> transition

  // Scratch.
  std::vector<std::uint8_t> tern_;
  std::vector<std::vector<Wire>> unknown_;  // by depth: the gates still unknown there
  std::vector<std::uint32_t> mark_;
  std::uint32_t epoch_ = 0;
  std::vector<Wire> stack_;
};

}  // namespace

std::vector<std::uint8_t> ExplicitAutomaton::representative(const AutomatonTransition& t) const {
  std::vector<std::uint8_t> valuation(inputs.size(), 0);
  if (!t.inputs.empty()) {
    for (const InputLiteral& literal : t.inputs.front()) valuation[literal.var] = literal.value ? 1 : 0;
  }
  return valuation;
}

std::uint32_t ExplicitAutomaton::transition_for(std::uint32_t state, const std::vector<std::uint8_t>& valuation) const {
  std::uint32_t ref = decision_root[state];
  while ((ref & DecisionNode::kLeafBit) == 0) {
    const DecisionNode& node = decision_nodes[ref];
    ref = node.next[valuation[node.var] ? 1 : 0];
  }
  return ref & ~DecisionNode::kLeafBit;
}

InstantOutput ExplicitAutomaton::output_of(const KirProgram& program, const AutomatonTransition& t) const {
  InstantOutput output = InstantOutput::empty_for(program);
  for (ExecId x : t.started) output.started[x] = 1;
  for (ExecId x : t.killed) output.killed[x] = 1;
  for (SignalId s : t.emitted) output.emitted[s] = 1;
  output.terminated = t.terminated;
  return output;
}

std::optional<ExplicitAutomaton> explore_automaton(const KirProgram& program, const Netlist& netlist,
                                                   const ExploreOptions& options, DiagEngine& diags) {
  Explorer explorer(program, netlist, options, diags);
  return explorer.run();
}

}  // namespace rtgen
