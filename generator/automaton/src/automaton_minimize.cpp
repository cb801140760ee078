//===- automaton_minimize.cpp - Equivalent states of an explicit automaton -===//
//
// Moore-style partition refinement. The signature of a state under a partition is
// its decision tree turned into a reduced ordered decision diagram whose leaves
// are (outputs, class of the target): the trees are ordered (along a path the
// split variables increase: exploration splits the least unknown variable and the
// unknown cone only shrinks), so with hash-consing equal functions get equal ids.
// Refinement stops when the number of classes no longer grows.
//
//===----------------------------------------------------------------------===//
#include "rtgen/automaton/explicit_automaton.hpp"

#include <map>
#include <tuple>

namespace rtgen {
namespace {

using OutputKey = std::tuple<std::vector<ExecId>, std::vector<ExecId>, std::vector<SignalId>, bool>;

/// Output class of every transition.
std::vector<std::uint32_t> output_classes(const ExplicitAutomaton& automaton) {
  std::map<OutputKey, std::uint32_t> ids;
  std::vector<std::uint32_t> classes;
  classes.reserve(automaton.transitions.size());
  for (const AutomatonTransition& t : automaton.transitions) {
    const auto [it, inserted] =
        ids.emplace(OutputKey{t.started, t.killed, t.emitted, t.terminated}, static_cast<std::uint32_t>(ids.size()));
    classes.push_back(it->second);
  }
  return classes;
}

class Signatures {
public:
  Signatures(const ExplicitAutomaton& automaton, const std::vector<std::uint32_t>& outputs)
      : automaton_(automaton), outputs_(outputs) {}

  /// Ids of the states' behaviours under `block_of` (equal id: equal behaviour).
  std::vector<std::uint64_t> of_states(const std::vector<std::uint32_t>& block_of) {
    block_of_ = &block_of;
    terminals_.clear();
    nodes_.clear();
    std::vector<std::uint64_t> ids;
    ids.reserve(automaton_.states.size());
    for (std::uint32_t s = 0; s < automaton_.states.size(); ++s) ids.push_back(convert(automaton_.decision_root[s]));
    return ids;
  }

private:
  // Terminal ids are even, node ids odd.
  std::uint64_t convert(std::uint32_t ref) {
    if (ref & DecisionNode::kLeafBit) {
      const std::uint32_t t = ref & ~DecisionNode::kLeafBit;
      const auto key = std::make_pair(outputs_[t], (*block_of_)[automaton_.transitions[t].to]);
      const auto [it, inserted] = terminals_.emplace(key, 2 * terminals_.size());
      return it->second;
    }
    const DecisionNode& node = automaton_.decision_nodes[ref];
    const std::uint64_t low = convert(node.next[0]);
    const std::uint64_t high = convert(node.next[1]);
    if (low == high) return low;
    const auto [it, inserted] = nodes_.emplace(std::make_tuple(node.var, low, high), 2 * nodes_.size() + 1);
    return it->second;
  }

  const ExplicitAutomaton& automaton_;
  const std::vector<std::uint32_t>& outputs_;
  const std::vector<std::uint32_t>* block_of_ = nullptr;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> terminals_;
  std::map<std::tuple<std::uint32_t, std::uint64_t, std::uint64_t>, std::uint64_t> nodes_;
};

}  // namespace

AutomatonPartition equivalent_states(const ExplicitAutomaton& automaton) {
  AutomatonPartition partition;
  partition.block_of.assign(automaton.states.size(), 0);
  partition.block_count = automaton.states.empty() ? 0 : 1;
  const std::vector<std::uint32_t> outputs = output_classes(automaton);
  Signatures signatures(automaton, outputs);
  for (;;) {
    const std::vector<std::uint64_t> ids = signatures.of_states(partition.block_of);
    std::map<std::uint64_t, std::uint32_t> renumber;
    std::vector<std::uint32_t> next(automaton.states.size(), 0);
    for (std::uint32_t s = 0; s < automaton.states.size(); ++s) {
      next[s] = renumber.emplace(ids[s], static_cast<std::uint32_t>(renumber.size())).first->second;
    }
    const std::uint32_t count = static_cast<std::uint32_t>(renumber.size());
    partition.block_of = std::move(next);
    if (count == partition.block_count) break;
    partition.block_count = count;
  }
  return partition;
}

ExplicitAutomaton minimize_automaton(const ExplicitAutomaton& automaton) {
  const AutomatonPartition partition = equivalent_states(automaton);
  const std::vector<std::uint32_t> outputs = output_classes(automaton);
  ExplicitAutomaton quotient;
  quotient.inputs = automaton.inputs;
  quotient.exec_register = automaton.exec_register;
  std::vector<std::uint32_t> first(partition.block_count, kNoId);
  for (std::uint32_t s = 0; s < automaton.states.size(); ++s) {
    if (first[partition.block_of[s]] == kNoId) first[partition.block_of[s]] = s;
  }
  quotient.initial = automaton.states.empty() ? 0 : partition.block_of[automaton.initial];
  for (std::uint32_t b = 0; b < partition.block_count; ++b) {
    const std::uint32_t r = first[b];
    quotient.states.push_back(automaton.states[r]);
    quotient.first_transition.push_back(static_cast<std::uint32_t>(quotient.transitions.size()));
    // Transitions of r, merged by (outputs, target class).
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> merged;
    std::map<std::uint32_t, std::uint32_t> renamed;  // old transition -> new
    for (std::uint32_t t = automaton.first_transition[r]; t < automaton.first_transition[r + 1]; ++t) {
      const AutomatonTransition& old = automaton.transitions[t];
      const std::uint32_t to = partition.block_of[old.to];
      const auto [it, inserted] =
          merged.emplace(std::make_pair(outputs[t], to), static_cast<std::uint32_t>(quotient.transitions.size()));
      if (inserted) {
        AutomatonTransition copy = old;
        copy.from = b;
        copy.to = to;
        quotient.transitions.push_back(std::move(copy));
      } else {
        AutomatonTransition& into = quotient.transitions[it->second];
        into.inputs.insert(into.inputs.end(), old.inputs.begin(), old.inputs.end());
        const std::uint64_t sum = into.valuation_count + old.valuation_count;
        into.valuation_count = sum < into.valuation_count ? ~std::uint64_t{0} : sum;
      }
      renamed[t] = it->second;
    }
    // r's decision tree, leaves renamed.
    const auto copy_tree = [&](auto&& self, std::uint32_t ref) -> std::uint32_t {
      if (ref & DecisionNode::kLeafBit) return renamed.at(ref & ~DecisionNode::kLeafBit) | DecisionNode::kLeafBit;
      const DecisionNode& node = automaton.decision_nodes[ref];
      const std::uint32_t index = static_cast<std::uint32_t>(quotient.decision_nodes.size());
      quotient.decision_nodes.push_back({node.var, {0, 0}});
      const std::uint32_t low = self(self, node.next[0]);
      const std::uint32_t high = self(self, node.next[1]);
      quotient.decision_nodes[index].next[0] = low;
      quotient.decision_nodes[index].next[1] = high;
      return index;
    };
    quotient.decision_root.push_back(copy_tree(copy_tree, automaton.decision_root[r]));
  }
  quotient.first_transition.push_back(static_cast<std::uint32_t>(quotient.transitions.size()));
  for (const AutomatonTransition& t : quotient.transitions) quotient.cube_count += t.inputs.size();
  return quotient;
}

}  // namespace rtgen
