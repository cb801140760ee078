//===- plan_checks.hpp - The individual plan checks -----------*- C++ -*-===//
//
// Entry points of the checks run by check_plan() (plan_checker.hpp), exposed so
// that each can be tested alone. Every check reports to `diags` and returns true
// when it found no error.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CHECK_PLAN_CHECKS_H_
#define RTGEN_CHECK_PLAN_CHECKS_H_

#include "rtgen/check/expanded_plan.hpp"
#include "rtgen/check/plan_checker.hpp"

namespace rtgen {

bool resolve_names(PlanFile& plan, const TaskModel& model, DiagEngine& diags);
bool check_recursion(const PlanFile& plan, const PlanCheckOptions& options, DiagEngine& diags);
bool check_cascade(const PlanFile& plan, const ExpandedPlan& expanded, DiagEngine& diags);
bool check_precedence(const PlanFile& plan, const ExpandedPlan& expanded, DiagEngine& diags);
bool check_instantaneous_loops(const PlanFile& plan, const TaskModel& model, DiagEngine& diags);
bool check_resource_conflicts(const ExpandedPlan& expanded, const TaskModel& model, DiagEngine& diags);
bool check_cpp_names(const TaskModel& model, DiagEngine& diags);
/// Warnings only (negated-at-start).
void check_start_reads(const PlanFile& plan, const ExpandedPlan& expanded, const TaskModel& model,
                       DiagEngine& diags);

/// True when `node` may terminate in the instant it starts, not counting an
/// ambient STOP request (see docs/semantics.md, "Instantaneous plans").
bool may_be_instantaneous(const PlanNode& node, const PlanFile& plan, const TaskModel& model);

}  // namespace rtgen

#endif  // RTGEN_CHECK_PLAN_CHECKS_H_
