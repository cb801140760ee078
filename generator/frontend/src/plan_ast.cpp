//===- plan_ast.cpp - Abstract syntax of the plan language ----------------===//
#include "rtgen/frontend/plan_ast.hpp"

namespace rtgen {

std::string_view plan_keyword(PlanKind kind) {
  switch (kind) {
    case PlanKind::TaskRef: return "";
    case PlanKind::Nothing: return "NOTHING";
    case PlanKind::Seq: return "SEQ";
    case PlanKind::Par: return "PAR";
    case PlanKind::Cond: return "COND";
    case PlanKind::Loop: return "LOOP";
    case PlanKind::AsLongAs: return "AS-LONG-AS";
    case PlanKind::Until: return "UNTIL";
    case PlanKind::When: return "WHEN";
    case PlanKind::Whenever: return "WHENEVER";
    case PlanKind::Assoc: return "ASSOC";
    case PlanKind::UntilR: return "UNTIL-R";
    case PlanKind::Block: return "BLOCK";
    case PlanKind::Unblock: return "UNBLOCK";
    case PlanKind::WeakError: return "WEAK-ERROR";
    case PlanKind::StrongError: return "STRONG-ERROR";
    case PlanKind::FatalError: return "FATAL-ERROR";
    case PlanKind::Cascade: return "CASCADE";
  }
  return "";
}

bool PlanNode::has_condition() const {
  switch (kind) {
    case PlanKind::Cond:
    case PlanKind::Until:
    case PlanKind::When:
    case PlanKind::Whenever:
    case PlanKind::UntilR: return true;
    default: return false;
  }
}

const Declaration* PlanFile::find_plan(std::string_view name) const {
  for (const Declaration& decl : declarations) {
    if (decl.kind == Declaration::Kind::Plan && decl.name == name) return &decl;
  }
  return nullptr;
}

const Declaration* PlanFile::find_preced(std::string_view name) const {
  for (const Declaration& decl : declarations) {
    if (decl.kind == Declaration::Kind::Preced && decl.name == name) return &decl;
  }
  return nullptr;
}

namespace {

bool same_condition(const Condition& a, const Condition& b) {
  return a.is_true == b.is_true && a.negated == b.negated && a.name == b.name;
}

}  // namespace

bool same_structure(const PlanNode& a, const PlanNode& b) {
  if (a.kind != b.kind || a.name != b.name || a.children.size() != b.children.size()) {
    return false;
  }
  if (a.has_condition() && !same_condition(a.condition, b.condition)) return false;
  for (std::size_t i = 0; i < a.children.size(); ++i) {
    if (!same_structure(*a.children[i], *b.children[i])) return false;
  }
  return true;
}

bool same_structure(const PlanFile& a, const PlanFile& b) {
  if (a.declarations.size() != b.declarations.size()) return false;
  for (std::size_t i = 0; i < a.declarations.size(); ++i) {
    const Declaration& da = a.declarations[i];
    const Declaration& db = b.declarations[i];
    if (da.kind != db.kind || da.name != db.name) return false;
    if ((da.body == nullptr) != (db.body == nullptr)) return false;
    if (da.body && !same_structure(*da.body, *db.body)) return false;
  }
  if ((a.body == nullptr) != (b.body == nullptr)) return false;
  return a.body == nullptr || same_structure(*a.body, *b.body);
}

}  // namespace rtgen
