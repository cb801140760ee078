//===- se3_task_emitter.cpp - se3_tracking (TF.TT.SE3) --------------------===//
//
// templates/control_se3.cpp.tpl: a QuinticPoseTrajectory from the pose measured
// at start to the spec's pose; CONT.NEW by TaskSpaceNewton, or CONT.GRA in task
// space. Text: control_se3_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "task_emitter.hpp"

namespace rtgen {

void emit_se3_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  constexpr const char* parts = "control_se3_parts.cpp.tpl";
  const ManipulatorLaw m = begin_manipulator_task(task, context, {.motion = trajectory_motion(*task.control)}, out);
  const TemplateValues arm = {{"ARM", m.arm}};
  out.values["LAW_INIT"] = m.newton ? render_section(parts, "newton_init") + "\n      " : "";
  out.values["LAW_START"] = render_section(parts, m.newton ? "newton_start" : "gradient_start", arm);
  out.values["LAW_STEP"] = render_section(parts, m.newton ? "newton_step" : "gradient_step", arm);
  const std::string law_member = m.newton ? render_lines(parts, "newton_member", arm) : "";
  out.members += render_lines(parts, "members", {{"ARM", m.arm}, {"LAW_MEMBER", law_member}});
  end_manipulator_task(task, context, m, out);
}

}  // namespace rtgen
