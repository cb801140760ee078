//===- task_model_validation.hpp - Cross-references of a spec -*- C++ -*-===//
//
// After loading: every task's resource exists, every condition reference names a
// declared condition, monitors raise `computed` conditions and every computed
// condition is raised, task functions fit their resource kind, manipulators name
// a loaded robot model (when `robots` is given) and gains fit its joint count.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SPEC_TASK_MODEL_VALIDATION_H_
#define RTGEN_SPEC_TASK_MODEL_VALIDATION_H_

#include <vector>

#include "rtgen/spec/robot_model.hpp"
#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

/// `robots` holds every robot model loaded for this spec; when `robots_loaded`
/// is false, robot references are not checked (no model was available).
void validate_task_model(const TaskModel& model, const std::vector<RobotModel>& robots,
                         bool robots_loaded, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_SPEC_TASK_MODEL_VALIDATION_H_
