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

class JointTaskEmitter final : public ManipulatorTaskEmitter {
 public:
  const char* cpp_template() const override { return "control_joint.cpp.tpl"; }

 protected:
  std::size_t task_rows(const RobotModel& robot) const override { return robot.dof(); }

  void emit_law(const TaskSpec& task, const ManipulatorLaw& m, const ControlContext& context,
                TaskEmission& out) const override {
    const TaskFunctionSpec& tf = task.control->task_function;
    TemplateValues& v = out.values;
    const TemplateValues arm = {{"ARM", m.arm}};
    v["GOAL_Q"] = "{" + literal_list(tf.goal) + "}";
    if (m.trajectory.kind == TrajectoryKind::Quintic) {
      v["TRAJECTORY_INIT"] = "";
      v["TRAJECTORY_START"] = render_section(kParts, "quintic_start");
      v["TRAJECTORY_SAMPLE"] = render_section(kParts, "quintic_sample");
    } else {
      const TemplateValues reference = {{"OMEGA", double_literal(m.trajectory.omega)},
                                        {"ZETA", double_literal(m.trajectory.zeta)}};
      v["TRAJECTORY_INIT"] = render_section(kParts, "reference_model_init", reference) + "\n      ";
      v["TRAJECTORY_START"] = render_section(kParts, "reference_model_start");
      v["TRAJECTORY_SAMPLE"] = render_section(kParts, "reference_model_sample");
    }
    const bool quintic = m.trajectory.kind == TrajectoryKind::Quintic;
    out.members += render_lines(
        kParts, "members",
        {{"ARM", m.arm},
         {"TF_LOCATION", context.location(tf.range)},
         {"TRAJECTORY_MEMBER", render_section(kParts, quintic ? "quintic_member" : "reference_model_member", arm)}});
    v["LAW_STEP"] = m.newton ? render_section("control_task_parts.cpp.tpl", "newton_step", {{"REFERENCE", "reference"}})
                             : render_section("control_task_parts.cpp.tpl", "gradient_step", arm);
  }
};

}  // namespace

const TaskEmitter& joint_task_emitter() { return emitter_instance<JointTaskEmitter>(); }

}  // namespace rtgen
