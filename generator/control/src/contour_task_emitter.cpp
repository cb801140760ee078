//===- contour_task_emitter.cpp - contour_following (report §4.5, App. D) -===//
//
// templates/control_contour.cpp.tpl: the ContourFollowing block with the
// constants of ContourFollowingConfig folded from the spec, the held attitude and
// the law state. Text: control_contour_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "control_contour_parts.cpp.tpl";

std::string constant(const std::string& name, double value, const std::string& what) {
  return render_lines(kParts, "constant", {{"NAME", name}, {"VALUE", double_literal(value)}, {"WHAT", what}});
}

// orientation: hold (the attitude measured at start) or the spec's axis-angle.
void held_attitude(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  const TaskFunctionSpec& tf = task.control->task_function;
  TemplateValues& v = out.values;
  if (tf.hold_orientation) {
    v["HELD_ORIENTATION"] = "start_pose_.r";
    v["HELD_TEXT"] = "orientation: hold (the attitude measured at start)";
    v["HELD_DEFINITION"] = "";
    return;
  }
  Pose held;
  for (int i = 0; i < 4; ++i) held.rotation[i] = tf.orientation[i];
  out.members += render_lines(kParts, "held_member");
  v["HELD_ORIENTATION"] = "held_orientation()";
  v["HELD_TEXT"] = "orientation: the spec's (" + context.location(tf.range) + ")";
  v["HELD_DEFINITION"] =
      "\n" + render_lines(kParts, "held_definition",
                          {{"CLASS", control_class_name(task)},
                           {"AXIS_ANGLE", literal_list(std::vector<double>(tf.orientation, tf.orientation + 4))},
                           {"TF_LOCATION", context.location(tf.range)},
                           {"ROTATION", rotation_initializer(held)}});
}

// What the task moves along, for the class comment.
std::string contour_motion(const TaskFunctionSpec& tf) {
  return "f_d " + double_literal(tf.force) + " N, v_d " + double_literal(tf.velocity) + " m/s along [" +
         literal_list({tf.direction[0], tf.direction[1], tf.direction[2]}) + "]";
}

}  // namespace

void emit_contour_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out) {
  const ManipulatorKind kind{.has_duration = false,
                             .tolerance = MonitorKind::BackToInitial,
                             .ending = "reports its termination when back at its initial contact point.",
                             .motion = contour_motion(task.control->task_function)};
  const ManipulatorLaw m = begin_manipulator_task(task, context, kind, out);
  const TaskFunctionSpec& tf = task.control->task_function;
  TemplateValues& v = out.values;
  const std::string tf_location = context.location(tf.range);
  std::string& members = out.members;
  members += render_lines(kParts, "location", {{"TF_LOCATION", tf_location}});
  members += constant("kForce", tf.force, "f_d: desired normal force (N)");
  members += constant("kVelocity", tf.velocity, "v_d: contouring speed (m/s)");
  members += constant("kForceCompliance", tf.normal_gain / tf.stiffness,
                      "normal_gain " + double_literal(tf.normal_gain) + " / stiffness " +
                          double_literal(tf.stiffness) + " N/m (m/N)");
  members += constant("kForceIntegral", tf.force_integral, "force_integral (1/s)");
  members += constant("kIntegralLimit", 2.0 * tf.force, "|I| clamp: 2 f_d x 1 s (N s)");
  members += constant("kBeta", tf.beta, "beta of eq. 25");
  members += constant("kNormalFilter", tf.normal_filter, "normal_filter: time constant of N_c (s)");
  members += constant("kMinForce", tf.min_force, "min_force: no contact below (N)");
  members += constant("kMinSpeed", 1.0e-3, "f_T = 0 below this tool speed (m/s, eq. 18)");
  members += constant("kNormalGate", tf.normal_gate, "normal_gate: N_c held while |<v, f>| > gate |v| |f|");
  members += render_lines(kParts, "config_member");
  v["DIRECTION"] = "{" + literal_list({tf.direction[0], tf.direction[1], tf.direction[2]}) + "}";
  v["TF_LOCATION"] = tf_location;
  v["LAW_LOCATION"] = context.location(task.control->law ? task.control->law->range : task.control->range);
  held_attitude(task, context, out);
  members += render_lines(kParts, "law_members", {{"ARM", m.arm}});
  end_manipulator_task(task, context, m, out);
}

}  // namespace rtgen
