//===- expr_emitter.cpp - Symbolic expressions as straight-line C++ -------===//
#include "rtgen/control/expr_emitter.hpp"

#include <charconv>
#include <cmath>

namespace rtgen {
namespace {

// C++ precedence levels of what we print.
constexpr int kAdditive = 1;
constexpr int kMultiplicative = 2;
constexpr int kUnary = 3;
constexpr int kPrimary = 4;

class Emitter {
public:
  explicit Emitter(const ExprGraph& graph)
      : graph_(graph), reachable_(graph.size(), false), uses_(graph.size(), 0), names_(graph.size()) {}

  EmittedCode run(const std::vector<ExprAssignment>& outputs) {
    count_uses(outputs);
    EmittedCode out;
    read_inputs(out);
    std::uint32_t label = 0;
    std::size_t temporaries = 0;
    for (ExprId id = 0; id < graph_.size(); ++id) {
      if (!reachable_[id]) continue;
      count_operation(graph_.node(id).op, out.stats);
      if (!is_leaf(id) && uses_[id] >= 2) {
        comment_label(graph_.node(id).label, label, out.text);
        const std::string text = expression(id).text;
        names_[id] = "t" + std::to_string(++temporaries);
        out.text += "  const double " + names_[id] + " = " + text + ";\n";
      }
    }
    for (const ExprAssignment& assignment : outputs) {
      if (!assignment.comment.empty()) out.text += "  // " + assignment.comment + "\n";
      out.text += "  " + assignment.target + " = " + expression(assignment.value.id()).text + ";\n";
    }
    return out;
  }

private:
  struct Printed {
    std::string text;
    int precedence;
  };

  void count_uses(const std::vector<ExprAssignment>& outputs) {
    for (const ExprAssignment& assignment : outputs) {
      reachable_[assignment.value.id()] = true;
      ++uses_[assignment.value.id()];
    }
    // Operands are older than their users: one pass from the newest node down.
    for (ExprId id = static_cast<ExprId>(graph_.size()); id-- > 0;) {
      if (!reachable_[id]) continue;
      const ExprNode& node = graph_.node(id);
      if (is_leaf(id)) continue;
      mark(node.lhs);
      if (node.op != ExprOp::Neg) mark(node.rhs);
    }
  }

  void mark(ExprId id) {
    reachable_[id] = true;
    ++uses_[id];
  }

  void read_inputs(EmittedCode& out) {
    std::vector<bool> read(graph_.inputs().size(), false);
    for (ExprId id = 0; id < graph_.size(); ++id) {
      if (reachable_[id] && graph_.node(id).op == ExprOp::Input) read[graph_.node(id).input] = true;
    }
    for (std::size_t i = 0; i < read.size(); ++i) {
      if (!read[i]) continue;
      const ExprInput& input = graph_.inputs()[i];
      out.text += "  const double " + input.name + " = " + input.source + ";\n";
      out.inputs_read.push_back(input.source);
    }
  }

  bool is_leaf(ExprId id) const {
    const ExprOp op = graph_.node(id).op;
    return op == ExprOp::Constant || op == ExprOp::Input;
  }

  static void count_operation(ExprOp op, EmitStats& stats) {
    if (op == ExprOp::Mul) ++stats.multiplications;
    if (op == ExprOp::Add || op == ExprOp::Sub) ++stats.additions;
    if (op == ExprOp::Neg) ++stats.negations;
  }

  void comment_label(std::uint32_t label, std::uint32_t& current, std::string& text) const {
    if (label == current || graph_.labels()[label].empty()) return;
    current = label;
    text += "  // " + graph_.labels()[label] + "\n";
  }

  // The operand printed so that it binds at least as tightly as `needed`.
  std::string operand(ExprId id, int needed) {
    Printed printed = expression(id);
    return printed.precedence >= needed ? printed.text : "(" + printed.text + ")";
  }

  Printed expression(ExprId id) {
    const ExprNode& node = graph_.node(id);
    if (!names_[id].empty()) return {names_[id], kPrimary};
    switch (node.op) {
      case ExprOp::Constant:
        return {double_literal(node.value), kPrimary};
      case ExprOp::Input:
        return {graph_.inputs()[node.input].name, kPrimary};
      case ExprOp::Neg:
        return {"-" + operand(node.lhs, kUnary), kUnary};
      case ExprOp::Mul:
        return {operand(node.lhs, kMultiplicative) + " * " + operand(node.rhs, kUnary), kMultiplicative};
      case ExprOp::Add:
        return {operand(node.lhs, kAdditive) + " + " + operand(node.rhs, kMultiplicative), kAdditive};
      case ExprOp::Sub:
        return {operand(node.lhs, kAdditive) + " - " + operand(node.rhs, kMultiplicative), kAdditive};
    }
    return {"0.0", kPrimary};
  }

  const ExprGraph& graph_;
  std::vector<bool> reachable_;
  std::vector<std::uint32_t> uses_;
  std::vector<std::string> names_;
};

}  // namespace

std::string double_literal(double value) {
  if (value == 0.0) return "0.0";
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, std::fabs(value));
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return value < 0.0 ? "(-" + text + ")" : text;
}

EmittedCode emit_straight_line(const ExprGraph& graph, const std::vector<ExprAssignment>& outputs) {
  return Emitter(graph).run(outputs);
}

}  // namespace rtgen
