//===- manipulator_task_emitter.cpp - What the arm kinds share ------------===//
//
// Gains (CONT.NEW / CONT.GRA), the model parts' settings, kPeriod, kDuration,
// kTargetTolerance, the termination without post-conditions and the goal pose;
// then the kind's own part (emit_law); then left_home_ and the force sensor.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "control_task_parts.cpp.tpl";

std::string mass_name(MassModel m) {
  return m == MassModel::Full ? "kFull" : (m == MassModel::Diagonal ? "kDiagonal" : "kConstant");
}

std::string nonlinear_name(NonlinearModel m) {
  return m == NonlinearModel::Full ? "kFull" : (m == NonlinearModel::Gravity ? "kGravity" : "kNone");
}

std::vector<double> gains_or_ones(const std::vector<double>& g, std::size_t n) {
  return g.empty() ? std::vector<double>(n, 1.0) : g;
}

double monitor_threshold(const TaskSpec& task, MonitorKind kind) {
  for (const MonitorSpec& m : task.control->monitors) {
    if (m.kind == kind) return m.threshold;
  }
  return -1.0;
}

std::string gains_members(const ManipulatorLaw& m, std::size_t rows, const ControlContext& context) {
  const std::string n = std::to_string(rows);
  const TemplateValues v = {{"LAW_LOCATION", context.location(m.law.range)},
                            {"ROWS", n},
                            {"K", double_literal(m.law.k)},
                            {"MU", double_literal(m.law.mu)},
                            {"VEC", "rtgen_rt::control::JointVec<" + n + "U>"},
                            {"G", "{" + literal_list(gains_or_ones(m.law.G, rows)) + "}"},
                            {"D", "{" + literal_list(gains_or_ones(m.law.D, rows)) + "}"}};
  return render_lines(kParts, m.newton ? "newton_gains" : "gradient_gains", v);
}

// GOAL_P, GOAL_R and POSE_TEXT of a task with a pose (se3_tracking, redundant).
void pose_values(const TaskFunctionSpec& tf, const ControlContext& context, TemplateValues& v) {
  std::string pose_text;
  if (tf.pose) {
    const Pose& p = *tf.pose;
    const std::string position = literal_list({p.position[0], p.position[1], p.position[2]});
    v["GOAL_P"] = "{" + position + "}";
    v["GOAL_R"] = rotation_initializer(p);
    pose_text = "position [" + position + "], rotation [" +
                literal_list({p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3]}) + "] " +
                context.location(tf.range);
  }
  v["POSE_TEXT"] = pose_text;
}

}  // namespace

ManipulatorLaw begin_manipulator_task(const TaskSpec& task, const ControlContext& context, const ManipulatorKind& kind,
                                      TaskEmission& out) {
  const ControlSpec& c = *task.control;
  const RobotModel& robot = *context.robot_of(task);
  const ManipulatorLaw m{robot, arm_namespace(robot), c.law ? *c.law : LawSpec{},
                         c.trajectory ? *c.trajectory : TrajectorySpec{}, !c.law || c.law->kind == LawKind::Newton};
  TemplateValues& v = out.values;
  v["ARM"] = m.arm;
  v["MASS"] = mass_name(m.law.mass_model);
  v["NONLINEAR"] = nonlinear_name(m.law.nonlinear_model);
  v["MODEL_TEXT"] = "mass_model " + v["MASS"] + ", nonlinear_model " + v["NONLINEAR"] + ", every " +
                    std::to_string(m.law.model_period) + " ticks";
  out.summary += " (" + robot.name + "), " + kind.motion + ", " + (m.newton ? "CONT.NEW" : "CONT.GRA") + "; " +
                 (task.post.empty() ? kind.ending : "ends by its post-conditions.");
  if (kind.has_duration) {
    out.members += render_lines(kParts, "duration", {{"DURATION", double_literal(m.trajectory.duration)}});
  }
  const double tol = monitor_threshold(task, kind.tolerance);
  out.members += render_lines(kParts, "target_tolerance",
                              {{"TOLERANCE", tol > 0.0 ? double_literal(tol) : "kDefaultTargetTolerance"}});
  out.members += gains_members(m, kind.gain_rows, context);
  v["DONE"] = render_section(kParts, task.post.empty() ? "done_when_reached" : "done_by_post");
  pose_values(c.task_function, context, v);
  return m;
}

void end_manipulator_task(const TaskSpec& task, const ControlContext& context, const ManipulatorLaw& m,
                          TaskEmission& out) {
  const ControlSpec& c = *task.control;
  out.members += render_lines(kParts, "left_home_member", {{"ARM", m.arm}});
  if (!c.force_sensor.empty()) {
    out.members += render_lines(kParts, "force_sensor_members",
                                {{"SENSOR_ID", unsigned_literal(context.sensor_index(c.force_sensor))},
                                 {"SENSOR", c.force_sensor},
                                 {"SENSOR_LOCATION", context.location(c.force_sensor_range)}});
  }
}

std::string trajectory_motion(const ControlSpec& control) {
  const TrajectorySpec trajectory = control.trajectory ? *control.trajectory : TrajectorySpec{};
  if (trajectory.kind == TrajectoryKind::Quintic) return "quintic " + double_literal(trajectory.duration) + " s";
  return "reference model";
}

}  // namespace rtgen
