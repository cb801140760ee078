//===- task_emitter.cpp - One emitter per task-function kind --------------===//
#include "task_emitter.hpp"

#include "rtgen/control/expr_emitter.hpp"

namespace rtgen {

const TaskEmitter& task_emitter(TaskFunctionKind kind) {
  switch (kind) {
    case TaskFunctionKind::JointTracking:
      return joint_task_emitter();
    case TaskFunctionKind::Se3Tracking:
      return se3_task_emitter();
    case TaskFunctionKind::Redundant:
      return redundant_task_emitter();
    case TaskFunctionKind::ContourFollowing:
      return contour_task_emitter();
    case TaskFunctionKind::Conveyor:
      return conveyor_task_emitter();
    default:
      return discrete_task_emitter();
  }
}

std::string period_member(const ControlSpec& control) {
  return render_lines("control_task_parts.cpp.tpl", "period", {{"PERIOD", unsigned_literal(control.period)}});
}

}  // namespace rtgen
