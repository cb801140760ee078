//===- check_cascade.cpp - CASCADE branches do not communicate ------------===//
//
// Report §3.3.3: CASCADE compiles each compound task separately, so its branches
// may not talk through precedence points (the only internal dialogue of the
// language). Every BLOCK/UNBLOCK reached from a CASCADE body is an error.
//
//===----------------------------------------------------------------------===//
#include "rtgen/check/plan_checks.hpp"

namespace rtgen {

bool check_cascade(const PlanFile& plan, const ExpandedPlan& expanded, DiagEngine& diags) {
  if (!plan.body || plan.body->kind != PlanKind::Cascade) return true;
  bool ok = true;
  for (const PlanInstance& instance : expanded.instances()) {
    const PlanKind kind = instance.node->kind;
    if (kind != PlanKind::Block && kind != PlanKind::Unblock) continue;
    const std::int32_t branch = expanded.child_towards(0, static_cast<std::int32_t>(&instance - expanded.instances().data()));
    Diagnostic& diag = diags.error("cascade", instance.node->range,
                                   std::string(plan_keyword(kind)) + "(" + instance.node->name +
                                       ") under CASCADE: the branches of a CASCADE are compiled apart and "
                                       "cannot synchronise through precedence points");
    diag.notes.push_back({expanded.at(branch).node->range,
                          "in compound task '" + expanded.at(branch).node->name + "' of the CASCADE"});
    diag.notes.push_back({plan.body->range, "use PAR instead of CASCADE to keep the precedence point"});
    ok = false;
  }
  return ok;
}

}  // namespace rtgen
