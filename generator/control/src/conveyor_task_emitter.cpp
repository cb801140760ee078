//===- conveyor_task_emitter.cpp - conveyor: a belt at the spec's speed ---===//
//
// templates/control_conveyor.cpp.tpl: a kVelocity command every period; the call
// never ends by itself. Text: control_conveyor_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {

void emit_conveyor_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  const std::string speed = double_literal(task.control->task_function.speed);
  out.summary += ", velocity " + speed + " m/s; ends by its post-conditions.";
  out.members += render_lines("control_conveyor_parts.cpp.tpl", "members",
                              {{"SPEED", speed}, {"TF_LOCATION", context.location(task.control->task_function.range)}});
}

}  // namespace rtgen
