//===- joint_task_emitter.cpp - joint_tracking (TF.TT.JS) -----------------===//
//
// templates/control_joint.cpp.tpl: a quintic (QuinticTrajectory) or reference-model
// (SecondOrderReference) joint trajectory to the spec's goal, CONT.NEW
// (newton_control) or CONT.GRA (gradient_control). Text: control_joint_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "control_joint_parts.cpp.tpl";

// TRAJECTORY_INIT, _START, _SAMPLE and the trajectory member of the trajectory's kind.
std::string trajectory_values(const ManipulatorLaw& m, TemplateValues& v) {
  const TemplateValues arm = {{"ARM", m.arm}};
  if (m.trajectory.kind == TrajectoryKind::Quintic) {
    v["TRAJECTORY_INIT"] = "";
    v["TRAJECTORY_START"] = render_section(kParts, "quintic_start");
    v["TRAJECTORY_SAMPLE"] = render_section(kParts, "quintic_sample");
    return render_section(kParts, "quintic_member", arm);
  }
  const TemplateValues reference = {{"OMEGA", double_literal(m.trajectory.omega)},
                                    {"ZETA", double_literal(m.trajectory.zeta)}};
  v["TRAJECTORY_INIT"] = render_section(kParts, "reference_model_init", reference) + "\n      ";
  v["TRAJECTORY_START"] = render_section(kParts, "reference_model_start");
  v["TRAJECTORY_SAMPLE"] = render_section(kParts, "reference_model_sample");
  return render_section(kParts, "reference_model_member", arm);
}

}  // namespace

void emit_joint_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  const ManipulatorKind kind{.gain_rows = context.robot_of(task)->dof(), .motion = trajectory_motion(*task.control)};
  const ManipulatorLaw m = begin_manipulator_task(task, context, kind, out);
  const TaskFunctionSpec& tf = task.control->task_function;
  out.values["GOAL_Q"] = "{" + literal_list(tf.goal) + "}";
  const std::string trajectory_member = trajectory_values(m, out.values);
  out.members += render_lines(kParts, "members",
                              {{"ARM", m.arm},
                               {"TF_LOCATION", context.location(tf.range)},
                               {"TRAJECTORY_MEMBER", trajectory_member}});
  out.values["LAW_STEP"] = m.newton ? render_section("control_task_parts.cpp.tpl", "newton_step",
                                                     {{"REFERENCE", "reference"}})
                                    : render_section("control_task_parts.cpp.tpl", "gradient_step", {{"ARM", m.arm}});
  end_manipulator_task(task, context, m, out);
}

}  // namespace rtgen
