//===- plan_to_kir.hpp - Plans become kernel Esterel ----------*- C++ -*-===//
//
// Translates a checked plan and its task model into the kernel IR, following the
// schemes of report §3.5 (plans, conditions, the robot-task skeleton of §2.2.6)
// and §3.6.4 (errors), with the corrections recorded in docs/semantics.md
// ("Translation"). Every node keeps the plan source range it comes from.
//
//   KirProgram program = plan_to_kir(app.plan, app.tasks, "cell43_par");
//
// Interface of the program: input STOP, VAL_<c> per condition used, DONE_<x> per
// exec instance; output ERROR (fatal error, §3.6.4), START_/KILL_<x>, and the
// program's termination. Exec instances are named after their procedure, with
// _1, _2 ... appended when a procedure is called from several places.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_COMPILE_PLAN_TO_KIR_H_
#define RTGEN_COMPILE_PLAN_TO_KIR_H_

#include <string>
#include <vector>

#include "rtgen/frontend/plan_ast.hpp"
#include "rtgen/ir/kir.hpp"
#include "rtgen/spec/task_model.hpp"

namespace rtgen {

/// The whole application as one program (CASCADE as a PAR of its compound tasks).
KirProgram plan_to_kir(const PlanFile& plan, const TaskModel& model, const std::string& name);

/// For a CASCADE body: one program per compound task, each with the full
/// interface of the application (report §3.5.1: one module per compound task).
/// Empty when the body is not a CASCADE.
std::vector<KirProgram> cascade_units(const PlanFile& plan, const TaskModel& model, const std::string& name);

}  // namespace rtgen

#endif  // RTGEN_COMPILE_PLAN_TO_KIR_H_
