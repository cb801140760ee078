//===- redundant_task_emitter.cpp - redundant (TF.RT, TF.RT.NS.JL) --------===//
//
// templates/control_redundant.cpp.tpl: the position of the last link's frame as
// main task (m = 3) along a QuinticPoseTrajectory, the joint-limit cost as
// secondary goal weighted by alpha. Text: control_redundant_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {

void emit_redundant_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  const TaskFunctionSpec& tf = task.control->task_function;
  const ManipulatorLaw m = begin_manipulator_task(task, context, {.motion = trajectory_motion(*task.control)}, out);
  out.members += render_lines("control_redundant_parts.cpp.tpl", "members",
                              {{"ARM", m.arm}, {"ALPHA", double_literal(tf.alpha)}});
  out.values["GRADIENT"] = render_section("control_redundant_parts.cpp.tpl",
                                          tf.joint_limit_cost ? "joint_limit_gradient" : "no_gradient",
                                          {{"ARM", m.arm}});
  out.values["LAW_STEP"] = m.newton ? render_section("control_task_parts.cpp.tpl", "newton_step",
                                                     {{"REFERENCE", "desired"}})
                                    : render_section("control_task_parts.cpp.tpl", "gradient_step", {{"ARM", m.arm}});
  end_manipulator_task(task, context, m, out);
}

}  // namespace rtgen
