//===- plan_checker.hpp - Semantic checks of a plan -----------*- C++ -*-===//
//
// Runs, in order, the checks of docs/diagnostics.md on a parsed plan and its task
// model; each check lives in its own file under src/check/:
//
//   resolve_names            undefined / duplicate names; what each TaskRef means;
//                            AS-LONG-AS / UNTIL take robot-tasks; CASCADE takes
//                            compound tasks
//   check_recursion          recursive PLAN definitions; expansion size and depth
//   check_cascade            no precedence point under CASCADE
//   check_precedence         BLOCK never unblocked, UNBLOCK never blocked, unused
//                            points, BLOCK that must wait for its own UNBLOCK
//   check_instantaneous_loops LOOP bodies that can end in the instant they start
//   check_resource_conflicts two tasks of one resource that may run in parallel
//
// Later checks run only when the earlier ones found no error (they rely on names
// being resolved and on the expansion being finite).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CHECK_PLAN_CHECKER_H_
#define RTGEN_CHECK_PLAN_CHECKER_H_

#include "rtgen/frontend/plan_ast.hpp"
#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

struct PlanCheckOptions {
  std::size_t max_expanded_nodes = 500000;  ///< after compound tasks are expanded
  std::size_t max_expanded_depth = 2000;
};

/// Resolves names in `plan` (TaskRef::ref) and reports every problem to `diags`.
/// Returns true when no error was found.
bool check_plan(PlanFile& plan, const TaskModel& model, DiagEngine& diags,
                const PlanCheckOptions& options = {});

}  // namespace rtgen

#endif  // RTGEN_CHECK_PLAN_CHECKER_H_
