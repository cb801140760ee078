//===- automaton_engine.cpp - Running a program through its automaton -----===//
//
// Each instant: the input is read as the exploration's variables (signal
// presences, each condition's current value -- the new one when it arrives, else
// the remembered one --, DONE_x), the state's decision tree picks the transition,
// and the transition gives the outputs and the next state. DONE of an exec that
// is not running is never tested by the tree, so it is ignored, as in the netlist.
//
//===----------------------------------------------------------------------===//
#include "rtgen/automaton/explicit_automaton.hpp"

namespace rtgen {
namespace {

std::uint8_t flag(const std::vector<std::uint8_t>& flags, std::size_t i) {
  return i < flags.size() && flags[i] ? 1 : 0;
}

}  // namespace

AutomatonEngine::AutomatonEngine(const KirProgram& program, const ExplicitAutomaton& automaton)
    : program_(program), automaton_(automaton) {
  reset();
}

void AutomatonEngine::reset() {
  state_ = automaton_.initial;
  values_.assign(program_.conditions.size(), 0);
  valuation_.assign(automaton_.inputs.size(), 0);
}

InstantOutput AutomatonEngine::react(const InstantInput& input) {
  for (std::size_t c = 0; c < values_.size(); ++c) {
    if (flag(input.value_present, c)) values_[c] = flag(input.value, c);
  }
  for (std::size_t v = 0; v < automaton_.inputs.size(); ++v) {
    const InputVar& var = automaton_.inputs[v];
    switch (var.kind) {
      case InputVarKind::Signal: valuation_[v] = flag(input.signal_present, var.index); break;
      case InputVarKind::Value: valuation_[v] = values_[var.index]; break;
      case InputVarKind::Done: valuation_[v] = flag(input.done, var.index); break;
    }
  }
  const AutomatonTransition& t = automaton_.transitions[automaton_.transition_for(state_, valuation_)];
  state_ = t.to;
  return automaton_.output_of(program_, t);
}

}  // namespace rtgen
