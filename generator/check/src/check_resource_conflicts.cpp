//===- check_resource_conflicts.cpp - One resource, one task at a time ----===//
//
// Two occurrences of robot-tasks on the same resource may run at the same time
// when their deepest common construct runs its arguments in parallel (PAR,
// CASCADE, AS-LONG-AS, UNTIL, ASSOC, UNTIL-R) and no precedence point orders
// them. That is a warning (the report's own plans never do it, but a plan may
// rely on conditions that exclude it), naming both tasks.
//
//===----------------------------------------------------------------------===//
#include <map>
#include <set>

#include "rtgen/check/plan_checks.hpp"

namespace rtgen {
namespace {

bool runs_arguments_in_parallel(PlanKind kind) {
  switch (kind) {
    case PlanKind::Par:
    case PlanKind::Cascade:
    case PlanKind::AsLongAs:
    case PlanKind::Until:
    case PlanKind::Assoc:
    case PlanKind::UntilR: return true;
    default: return false;
  }
}

}  // namespace

bool check_resource_conflicts(const ExpandedPlan& expanded, const TaskModel& model, DiagEngine& diags) {
  std::map<std::string, std::vector<std::int32_t>> by_resource;
  for (std::size_t i = 0; i < expanded.instances().size(); ++i) {
    const PlanNode& node = *expanded.instances()[i].node;
    if (node.kind != PlanKind::TaskRef || node.ref != RefKind::RobotTask) continue;
    const TaskSpec* task = model.find_task(node.name);
    if (task != nullptr && !task->resource.empty()) by_resource[task->resource].push_back(static_cast<std::int32_t>(i));
  }
  std::set<std::pair<const PlanNode*, const PlanNode*>> reported;
  for (const auto& [resource, sites] : by_resource) {
    for (std::size_t i = 0; i < sites.size(); ++i) {
      for (std::size_t j = i + 1; j < sites.size(); ++j) {
        const std::int32_t a = sites[i];
        const std::int32_t b = sites[j];
        const std::int32_t common = expanded.common_ancestor(a, b);
        if (!runs_arguments_in_parallel(expanded.at(common).node->kind)) continue;
        if (expanded.must_end_before(a, b) || expanded.must_end_before(b, a)) continue;
        const PlanNode* first = expanded.at(a).node;
        const PlanNode* second = expanded.at(b).node;
        if (!reported.insert({first, second}).second) continue;
        const std::string message =
            first->name == second->name
                ? "robot-task '" + first->name + "' may run twice at the same time on resource '" + resource + "'"
                : "robot-tasks '" + first->name + "' and '" + second->name + "' of resource '" + resource +
                      "' may run at the same time";
        Diagnostic& diag = diags.warning("resource-conflict", first->name_range, message);
        diag.notes.push_back({second->name_range, "'" + second->name + "' is here, in a parallel branch"});
        const PlanNode& construct = *expanded.at(common).node;
        diag.notes.push_back({construct.range, "both run in parallel under this " +
                                                   std::string(plan_keyword(construct.kind))});
      }
    }
  }
  return true;
}

}  // namespace rtgen
