//===- automaton_equivalence.cpp - Trace equivalence of two automata ------===//
//
// Both automata are deterministic and complete, so trace equivalence is the
// absence of a reachable pair of states of their product where some input gives
// different outputs. Inputs are matched by variable name; the two decision trees
// of a pair are walked together under one partial assignment, so every input
// class that matters to either side is visited once.
//
//===----------------------------------------------------------------------===//
#include "rtgen/automaton/explicit_automaton.hpp"

#include <deque>
#include <map>

namespace rtgen {
namespace {

constexpr std::uint8_t kUnset = 2;

class Product {
public:
  Product(const KirProgram& pa, const ExplicitAutomaton& a, const KirProgram& pb, const ExplicitAutomaton& b)
      : pa_(pa), a_(a), pb_(pb), b_(b) {
    std::map<std::string, std::uint32_t> by_name;
    const auto unite = [&](const ExplicitAutomaton& automaton, std::vector<std::uint32_t>& map) {
      for (const InputVar& var : automaton.inputs) {
        const auto [it, inserted] = by_name.emplace(var.name, static_cast<std::uint32_t>(names_.size()));
        if (inserted) names_.push_back(var.name);
        map.push_back(it->second);
      }
    };
    unite(a, a_var_);
    unite(b, b_var_);
    assignment_.assign(names_.size(), kUnset);
  }

  bool run(std::string* why) {
    visit({a_.initial, b_.initial}, kNone, "");
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      current_ = i;
      if (!walk(a_.decision_root[pairs_[i].a], b_.decision_root[pairs_[i].b], why)) return false;
    }
    return true;
  }

private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct Pair {
    std::uint32_t a;
    std::uint32_t b;
  };

  void visit(Pair pair, std::size_t parent, std::string input) {
    const std::uint64_t key = (std::uint64_t{pair.a} << 32) | pair.b;
    if (seen_.emplace(key, pairs_.size()).second) {
      pairs_.push_back(pair);
      parent_.push_back(parent);
      input_.push_back(std::move(input));
    }
  }

  std::uint32_t resolve(const ExplicitAutomaton& automaton, const std::vector<std::uint32_t>& map, std::uint32_t ref) const {
    while ((ref & DecisionNode::kLeafBit) == 0) {
      const DecisionNode& node = automaton.decision_nodes[ref];
      const std::uint8_t value = assignment_[map[node.var]];
      if (value == kUnset) return ref;
      ref = node.next[value];
    }
    return ref;
  }

  std::string assignment_text() const {
    std::string text;
    for (std::size_t v = 0; v < names_.size(); ++v) {
      if (assignment_[v] == kUnset) continue;
      text += (text.empty() ? "" : " ") + names_[v] + "=" + (assignment_[v] ? "1" : "0");
    }
    return "[" + text + "]";
  }

  bool walk(std::uint32_t ra, std::uint32_t rb, std::string* why) {
    ra = resolve(a_, a_var_, ra);
    rb = resolve(b_, b_var_, rb);
    std::uint32_t split = kNoId;
    if ((ra & DecisionNode::kLeafBit) == 0) split = a_var_[a_.decision_nodes[ra].var];
    else if ((rb & DecisionNode::kLeafBit) == 0) split = b_var_[b_.decision_nodes[rb].var];
    if (split == kNoId) {
      const AutomatonTransition& ta = a_.transitions[ra & ~DecisionNode::kLeafBit];
      const AutomatonTransition& tb = b_.transitions[rb & ~DecisionNode::kLeafBit];
      const std::string oa = format_outputs(pa_, a_.output_of(pa_, ta));
      const std::string ob = format_outputs(pb_, b_.output_of(pb_, tb));
      if (oa != ob) {
        if (why) {
          std::string path;
          std::vector<std::string> steps;
          for (std::size_t p = current_; p != kNone && parent_[p] != kNone; p = parent_[p]) steps.push_back(input_[p]);
          for (auto it = steps.rbegin(); it != steps.rend(); ++it) path += *it + " ";
          *why = "after inputs " + (path.empty() ? std::string("(none) ") : path) + "then " + assignment_text() +
                 ": first gives '" + oa + "', second gives '" + ob + "'";
        }
        return false;
      }
      visit({ta.to, tb.to}, current_, assignment_text());
      return true;
    }
    for (std::uint8_t value = 0; value < 2; ++value) {
      assignment_[split] = value;
      if (!walk(ra, rb, why)) return false;
    }
    assignment_[split] = kUnset;
    return true;
  }

  const KirProgram& pa_;
  const ExplicitAutomaton& a_;
  const KirProgram& pb_;
  const ExplicitAutomaton& b_;
  std::vector<std::string> names_;
  std::vector<std::uint32_t> a_var_;
  std::vector<std::uint32_t> b_var_;
  std::vector<std::uint8_t> assignment_;
  std::vector<Pair> pairs_;
  std::vector<std::size_t> parent_;
  std::vector<std::string> input_;
  std::map<std::uint64_t, std::size_t> seen_;
  std::size_t current_ = 0;
};

}  // namespace

bool automata_trace_equivalent(const KirProgram& program_a, const ExplicitAutomaton& a, const KirProgram& program_b,
                               const ExplicitAutomaton& b, std::string* why) {
  Product product(program_a, a, program_b, b);
  return product.run(why);
}

}  // namespace rtgen
