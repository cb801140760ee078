//===- automaton_export.cpp - Graphviz and Aldebaran (.aut) views ---------===//
//
// Both exports are pure functions of the automaton: states in their order,
// transitions in their order, labels from the transition's representative
// valuation (only what is present) and its outputs. Same automaton, same bytes.
//
//===----------------------------------------------------------------------===//
#include "rtgen/automaton/explicit_automaton.hpp"

#include <algorithm>

namespace rtgen {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out.push_back('\\');
    out.push_back(ch);
  }
  return out + "\"";
}

bool is_sink(const ExplicitAutomaton& automaton, std::uint32_t s) {
  const std::vector<std::uint8_t>& regs = automaton.states[s];
  return std::all_of(regs.begin(), regs.end(), [](std::uint8_t r) { return r == 0; });
}

}  // namespace

std::string transition_label(const KirProgram& program, const ExplicitAutomaton& automaton,
                             const AutomatonTransition& t) {
  const std::vector<std::uint8_t> valuation = automaton.representative(t);
  // Conditions whose new value is present: written VAL_c=v, their value not again.
  std::vector<int> new_value(program.conditions.size(), -1);  // -1: no new value
  std::vector<int> current(program.conditions.size(), -1);  // -1: the value is not an input
  for (std::size_t v = 0; v < automaton.inputs.size(); ++v) {
    const InputVar& var = automaton.inputs[v];
    if (var.kind == InputVarKind::Value) current[var.index] = valuation[v];
  }
  std::vector<std::string> words;
  for (std::size_t v = 0; v < automaton.inputs.size(); ++v) {
    const InputVar& var = automaton.inputs[v];
    if (!valuation[v]) continue;
    switch (var.kind) {
      case InputVarKind::Signal: {
        std::string word = var.name;
        for (std::size_t c = 0; c < program.conditions.size(); ++c) {
          if (program.conditions[c].presence == var.index) {
            new_value[c] = 1;
            if (current[c] >= 0) word += current[c] ? "=1" : "=0";
          }
        }
        words.push_back(word);
        break;
      }
      case InputVarKind::Value:
        if (new_value[var.index] < 0) words.push_back(var.name);
        break;
      case InputVarKind::Done: words.push_back(var.name); break;
    }
  }
  std::string label;
  for (const std::string& word : words) label += word + " ";
  label += "/";
  const std::string outputs = format_outputs(program, automaton.output_of(program, t));
  if (!outputs.empty()) label += " " + outputs;
  return label;
}

std::string to_dot(const KirProgram& program, const ExplicitAutomaton& automaton) {
  std::string out = "digraph " + quoted(program.name.empty() ? std::string("automaton") : program.name) + " {\n";
  out += "  // " + std::to_string(automaton.states.size()) + " states, " +
         std::to_string(automaton.transitions.size()) + " transitions\n";
  out += "  node [shape=circle];\n";
  for (std::uint32_t s = 0; s < automaton.states.size(); ++s) {
    out += "  s" + std::to_string(s);
    std::string attributes;
    if (s == automaton.initial) attributes += "style=bold";
    if (is_sink(automaton, s)) attributes += std::string(attributes.empty() ? "" : ", ") + "shape=doublecircle";
    if (!attributes.empty()) out += " [" + attributes + "]";
    out += ";\n";
  }
  for (const AutomatonTransition& t : automaton.transitions) {
    out += "  s" + std::to_string(t.from) + " -> s" + std::to_string(t.to) +
           " [label=" + quoted(transition_label(program, automaton, t)) + "];\n";
  }
  out += "}\n";
  return out;
}

std::string to_aut(const KirProgram& program, const ExplicitAutomaton& automaton) {
  std::string out = "des (" + std::to_string(automaton.initial) + ", " + std::to_string(automaton.transitions.size()) +
                    ", " + std::to_string(automaton.states.size()) + ")\n";
  for (const AutomatonTransition& t : automaton.transitions) {
    out += "(" + std::to_string(t.from) + ", " + quoted(transition_label(program, automaton, t)) + ", " +
           std::to_string(t.to) + ")\n";
  }
  return out;
}

}  // namespace rtgen
