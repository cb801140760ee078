//===- plan_checker.cpp - Semantic checks of a plan -----------------------===//
#include "rtgen/check/plan_checker.hpp"

#include "rtgen/check/plan_checks.hpp"

namespace rtgen {

bool check_plan(PlanFile& plan, const TaskModel& model, DiagEngine& diags, const PlanCheckOptions& options) {
  const std::size_t errors_before = diags.error_count();
  if (!resolve_names(plan, model, diags)) return false;
  if (!check_recursion(plan, options, diags)) return false;
  const ExpandedPlan expanded(plan);
  check_cascade(plan, expanded, diags);
  check_precedence(plan, expanded, diags);
  check_instantaneous_loops(plan, model, diags);
  check_resource_conflicts(expanded, model, diags);
  check_start_reads(plan, expanded, model, diags);
  check_cpp_names(model, diags);
  return diags.error_count() == errors_before;
}

}  // namespace rtgen
