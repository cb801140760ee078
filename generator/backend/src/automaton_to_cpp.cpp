//===- automaton_to_cpp.cpp - The explicit automaton as table-driven C++ --===//
#include "rtgen/backend/automaton_to_cpp.hpp"

#include <algorithm>

#include "automaton_interface.hpp"
#include "rtgen/emit/cpp_identifier.hpp"
#include "rtgen/emit/templates.hpp"

namespace rtgen {
namespace {

constexpr std::size_t kMax16 = 0x7fffu;       // 16-bit references with a leaf bit
constexpr std::size_t kMax32 = 0x7fffffffu;

class TableEmitter {
public:
  TableEmitter(const KirProgram& program, const ExplicitAutomaton& automaton, const CppEmitOptions& options)
      : program_(program), automaton_(automaton), options_(options) {}

  std::optional<std::vector<GeneratedFile>> run(DiagEngine& diags) {
    const std::size_t largest = std::max(automaton_.decision_nodes.size(), automaton_.transitions.size());
    if (largest > kMax32 || automaton_.states.size() > 0xffffu) {
      diags.error("table-backend", program_.body ? program_.body->origin : SourceRange{},
                  "--backend table: the automaton is too large for its tables (" +
                      std::to_string(automaton_.states.size()) + " states, " +
                      std::to_string(automaton_.transitions.size()) + " transitions); use the circuit backend");
      return std::nullopt;
    }
    wide_ = largest > kMax16;
    const std::string base = cpp_identifier(options_.app) + "_automaton";
    std::map<std::string, std::string> values = automaton_interface_values(program_, options_, base);
    values["STATE_SIZE"] = "inline constexpr std::uint16_t kStateCount = " + std::to_string(automaton_.states.size()) + ";";
    values["STATE_FIELDS"] = "  std::uint16_t current;  ///< state of the explicit automaton";
    std::vector<GeneratedFile> files;
    files.push_back({base + ".hpp", render_template(get_template("automaton.hpp.tpl"), values)});
    values["HEADER"] = base + ".hpp";
    values["STATE_COUNT"] = std::to_string(automaton_.states.size());
    values["TRANSITION_COUNT"] = std::to_string(automaton_.transitions.size());
    values["VARIABLE_COUNT"] = std::to_string(automaton_.inputs.size());
    values["VARIABLE_ARRAY"] = array_size(automaton_.inputs.size());
    values["VARIABLE_NAMES"] = variable_names();
    values["NODE_ARRAY"] = array_size(automaton_.decision_nodes.size());
    values["NODES"] = nodes();
    values["ROOTS"] = roots();
    values["TRANSITIONS"] = transitions();
    values["INITIAL"] = std::to_string(automaton_.initial) + "u";
    values["REFERENCE_TYPE"] = wide_ ? "std::uint32_t" : "std::uint16_t";
    values["LEAF_BIT"] = wide_ ? "0x80000000u" : "0x8000u";
    values["STATE_TYPE"] = "std::uint16_t";
    values["RESET_VALUES"] = reset_values();
    values["VALUES"] = new_values();
    values["VARIABLES"] = variables();
    files.push_back({base + ".cpp", render_template(get_template("automaton_table.cpp.tpl"), values)});
    return files;
  }

private:
  static std::string reference(std::uint32_t ref) {
    if (ref & DecisionNode::kLeafBit) return "kLeaf | " + std::to_string(ref & ~DecisionNode::kLeafBit) + "u";
    return std::to_string(ref) + "u";
  }

  bool wide_ = false;  // 32-bit references

  std::string variable_names() const {
    std::string names;
    for (std::size_t v = 0; v < automaton_.inputs.size(); ++v) names += (v ? ", " : "") + automaton_.inputs[v].name;
    return names.empty() ? "none" : names;
  }

  std::string nodes() const {
    if (automaton_.decision_nodes.empty()) return "    {0u, {0u, 0u}},";
    std::string out;
    for (const DecisionNode& node : automaton_.decision_nodes) {
      out += "    {" + std::to_string(node.var) + "u, {" + reference(node.next[0]) + ", " + reference(node.next[1]) +
             "}},\n";
    }
    out.pop_back();
    return out;
  }

  std::string roots() const {
    std::string out;
    for (std::size_t s = 0; s < automaton_.decision_root.size(); ++s) {
      out += "    " + reference(automaton_.decision_root[s]) + ",  // s" + std::to_string(s) + "\n";
    }
    out.pop_back();
    return out;
  }

  std::string flags(const std::vector<ExecId>& execs) const {
    std::vector<bool> set(std::max<std::size_t>(program_.execs.size(), 1), false);
    for (ExecId x : execs) set[x] = true;
    std::string out = "{";
    for (std::size_t x = 0; x < set.size(); ++x) out += std::string(x ? ", " : "") + (set[x] ? "true" : "false");
    return out + "}";
  }

  std::string transitions() const {
    const SignalId error = program_.find_interface_signal("ERROR");
    std::string out;
    for (const AutomatonTransition& t : automaton_.transitions) {
      const bool emits_error =
          error != kNoId && std::find(t.emitted.begin(), t.emitted.end(), error) != t.emitted.end();
      out += "    {" + std::to_string(t.to) + "u, " + (emits_error ? "true" : "false") + ", " +
             (t.terminated ? "true" : "false") + ", " + flags(t.started) + ", " + flags(t.killed) + "},  // " +
             transition_label(program_, automaton_, t) + "\n";
    }
    out.pop_back();
    return out;
  }

  std::string reset_values() const {
    std::string out = condition_value_resets(program_);
    out.pop_back();
    return out;
  }

  std::string new_values() const {
    return condition_value_updates(program_) + "  static_cast<void>(in.stop);\n  static_cast<void>(in.done);";
  }

  std::string signal_presence(SignalId signal) const {
    for (std::size_t c = 0; c < program_.conditions.size(); ++c) {
      if (program_.conditions[c].presence == signal) return "in.value_present[" + condition_index(program_, c) + "]";
    }
    return "in.stop";
  }

  std::string variables() const {
    std::string out;
    for (std::size_t v = 0; v < automaton_.inputs.size(); ++v) {
      const InputVar& var = automaton_.inputs[v];
      std::string value;
      switch (var.kind) {
        case InputVarKind::Signal: value = signal_presence(var.index); break;
        case InputVarKind::Value: value = "state.value[" + condition_index(program_, var.index) + "]"; break;
        case InputVarKind::Done: value = "in.done[" + exec_index(program_, var.index) + "]"; break;
      }
      out += "  variable[" + std::to_string(v) + "] = " + value + ";  // " + var.name + "\n";
    }
    if (automaton_.inputs.empty()) out += "  variable[0] = false;\n";
    out.pop_back();
    return out;
  }

  const KirProgram& program_;
  const ExplicitAutomaton& automaton_;
  const CppEmitOptions& options_;
};

}  // namespace

std::optional<std::vector<GeneratedFile>> automaton_to_cpp(const KirProgram& program,
                                                           const ExplicitAutomaton& automaton,
                                                           const CppEmitOptions& options, DiagEngine& diags) {
  return TableEmitter(program, automaton, options).run(diags);
}

}  // namespace rtgen
