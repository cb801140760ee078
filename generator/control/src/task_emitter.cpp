//===- task_emitter.cpp - One emitter per task-function kind --------------===//
#include "task_emitter.hpp"

#include "rtgen/control/expr_emitter.hpp"

namespace rtgen {

TaskEmitter task_emitter(TaskFunctionKind kind) {
  switch (kind) {
    case TaskFunctionKind::JointTracking: return {"control_joint.cpp.tpl", &emit_joint_task};
    case TaskFunctionKind::Se3Tracking: return {"control_se3.cpp.tpl", &emit_se3_task};
    case TaskFunctionKind::Redundant: return {"control_redundant.cpp.tpl", &emit_redundant_task};
    case TaskFunctionKind::ContourFollowing: return {"control_contour.cpp.tpl", &emit_contour_task};
    case TaskFunctionKind::Conveyor: return {"control_conveyor.cpp.tpl", &emit_conveyor_task};
    default: return {"control_discrete.cpp.tpl", &emit_discrete_task};
  }
}

std::string period_member(const ControlSpec& control) {
  return render_lines("control_task_parts.cpp.tpl", "period", {{"PERIOD", unsigned_literal(control.period)}});
}

}  // namespace rtgen
