//===- plan_printer.cpp - Canonical text of a plan ------------------------===//
#include "rtgen/frontend/plan_printer.hpp"

#include <vector>

namespace rtgen {
namespace {

constexpr std::size_t kLineWidth = 78;

std::string flat(const PlanNode& node);

std::string flat_arguments(const PlanNode& node) {
  std::string out;
  if (node.has_condition()) out += print_condition(node.condition);
  for (const PlanNodePtr& child : node.children) {
    if (!out.empty()) out += ", ";
    out += flat(*child);
  }
  return out;
}

// The one-line form of a node.
std::string flat(const PlanNode& node) {
  switch (node.kind) {
    case PlanKind::TaskRef: return node.name;
    case PlanKind::Nothing: return "NOTHING";
    case PlanKind::Block:
    case PlanKind::Unblock: return std::string(plan_keyword(node.kind)) + "(" + node.name + ")";
    default: return std::string(plan_keyword(node.kind)) + "(" + flat_arguments(node) + ")";
  }
}

void print_into(const PlanNode& node, std::size_t indent, std::string& out) {
  const std::string one_line = flat(node);
  if (indent + one_line.size() <= kLineWidth || node.children.empty()) {
    out += one_line;
    return;
  }
  const std::string inner(indent + 2, ' ');
  out += plan_keyword(node.kind);
  out += "(\n";
  bool first = true;
  if (node.has_condition()) {
    out += inner + print_condition(node.condition);
    first = false;
  }
  for (const PlanNodePtr& child : node.children) {
    if (!first) out += ",\n";
    out += inner;
    print_into(*child, indent + 2, out);
    first = false;
  }
  out += ")";
}

}  // namespace

std::string print_condition(const Condition& condition) {
  if (condition.is_true) return "TRUE";
  return condition.negated ? "NOT " + condition.name : condition.name;
}

std::string print_plan(const PlanNode& node, std::size_t indent) {
  std::string out;
  print_into(node, indent, out);
  return out;
}

std::string print_plan_file(const PlanFile& file) {
  std::string out;
  for (const Declaration& decl : file.declarations) {
    if (decl.kind == Declaration::Kind::Preced) {
      out += "PRECED " + decl.name + ".\n";
      continue;
    }
    const std::string head = "PLAN " + decl.name + " : ";
    const std::string body = print_plan(*decl.body, 0);
    if (head.size() + body.size() <= kLineWidth && body.find('\n') == std::string::npos) {
      out += head + body + ".\n";
    } else {
      out += "PLAN " + decl.name + " :\n  " + print_plan(*decl.body, 2) + ".\n";
    }
  }
  if (!file.declarations.empty()) out += "\n";
  if (file.body) out += print_plan(*file.body, 0);
  out += ".\nEND.\n";
  return out;
}

}  // namespace rtgen
