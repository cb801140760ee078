//===- conveyor_task_emitter.cpp - conveyor: a belt at the spec's speed ---===//
//
// templates/control_conveyor.cpp.tpl: a kVelocity command every period; the call
// never ends by itself. Text: control_conveyor_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {
namespace {

class ConveyorTaskEmitter final : public TaskEmitter {
 public:
  const char* cpp_template() const override { return "control_conveyor.cpp.tpl"; }

  void emit(const TaskSpec& task, const ControlContext& context, TaskEmission& out) const override {
    const TaskFunctionSpec& tf = task.control->task_function;
    out.summary += ", velocity " + double_literal(tf.speed) + " m/s; ends by its post-conditions.";
    out.members += render_lines("control_conveyor_parts.cpp.tpl", "members",
                                {{"SPEED", double_literal(tf.speed)}, {"TF_LOCATION", context.location(tf.range)}});
  }
};

}  // namespace

const TaskEmitter& conveyor_task_emitter() { return emitter_instance<ConveyorTaskEmitter>(); }

}  // namespace rtgen
