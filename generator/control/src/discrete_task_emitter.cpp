//===- discrete_task_emitter.cpp - gripper and fixture: open/close, lock --===//
//
// templates/control_discrete.cpp.tpl: a kPosition command (1 open / unlock, 0
// close / lock) every period; the call ends kDiscreteSettleSeconds after its
// start. Text: control_discrete_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "task_emitter.hpp"

namespace rtgen {

void emit_discrete_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  const TaskFunctionSpec& tf = task.control->task_function;
  const bool one = tf.action == "open" || tf.action == "unlock";
  out.values["ACTION"] = tf.action;
  out.summary += ", " + tf.action + "; ends kDiscreteSettleSeconds after its start.";
  out.members += render_lines("control_discrete_parts.cpp.tpl", "members",
                              {{"SETPOINT", one ? "1.0" : "0.0"},
                               {"ACTION", tf.action},
                               {"TF_LOCATION", context.location(tf.range)}});
}

}  // namespace rtgen
