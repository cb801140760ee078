//===- task_monitors.cpp - The monitors of a control class ----------------===//
#include "task_monitors.hpp"

#include "rtgen/control/expr_emitter.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "control_monitor_parts.cpp.tpl";

// The processing the task's observers attach to a condition (report §2.2.6).
std::string processing_text(const TaskSpec& task, const std::string& condition) {
  for (const ConditionRef& p : task.post) {
    if (p.name == condition) return "post-condition";
  }
  for (const ObserverSpec& o : task.observers) {
    if (o.condition.name == condition) return "observer type " + std::to_string(o.type);
  }
  for (const ConditionRef& e : task.errors) {
    if (e.name == condition) return "error condition";
  }
  return "not watched by this task";
}

// |f| of the task's force sensor, for force_threshold (contour_following reads
// the force for its law: force_norm is already there).
std::string force_norm_code(const TaskSpec& task, const ControlContext& context) {
  const ControlSpec& c = *task.control;
  bool needed = false;
  for (const MonitorSpec& m : c.monitors) {
    needed = needed || (m.kind == MonitorKind::ForceThreshold && context.in_automaton.count(m.raises));
  }
  if (!needed || c.force_sensor.empty() || c.task_function.kind == TaskFunctionKind::ContourFollowing) return "";
  return render_lines(kParts, "force_norm",
                      {{"SENSOR", c.force_sensor}, {"SENSOR_LOCATION", context.location(c.force_sensor_range)}});
}

// The published level of monitor `m`, as a C++ expression over the step's norms.
std::string monitor_expr(const TaskSpec& task, const MonitorSpec& m, const ControlContext& context,
                         std::string& comment) {
  const std::string th = double_literal(m.threshold);
  switch (m.kind) {
    case MonitorKind::TargetReached:
      return "(goal_norm < " + th + ") && (speed_norm < " + th + ")";
    case MonitorKind::Watchdog:
      return "t > " + th;
    case MonitorKind::TrackingError:
      return "tracking_norm > " + th;
    case MonitorKind::JointLimits:
      return arm_namespace(*context.robot_of(task)) + "::limit_distance(q) < " + th;
    case MonitorKind::Singularity:
      return "std::fabs(" + arm_namespace(*context.robot_of(task)) + "::jacobian_determinant(model_.at(q))) < " + th;
    case MonitorKind::BackToInitial:
      return "left_home_ && (home_norm < " + th + ")";
    case MonitorKind::ForceThreshold:
      if (!task.control->force_sensor.empty()) return "force_norm > " + th;
      comment = render_lines(kParts, "no_force_sensor");
      return "false";
  }
  return "false";
}

// The first back_to_initial monitor sets left_home_ (contour_following updates
// it itself, with kTargetTolerance = the same radius).
std::string left_home_code(const TaskSpec& task) {
  if (task.control->task_function.kind == TaskFunctionKind::ContourFollowing) return "";
  for (const MonitorSpec& m : task.control->monitors) {
    if (m.kind == MonitorKind::BackToInitial) {
      return render_lines(kParts, "left_home", {{"RADIUS", double_literal(m.threshold)}});
    }
  }
  return "";
}

std::string unread_code(const MonitorSpec& m, const ControlContext& context) {
  return render_lines(
      kParts, "unread",
      {{"WHERE", context.location(m.range)}, {"KIND", std::string(monitor_kind_name(m.kind))}, {"RAISES", m.raises}});
}

}  // namespace

std::string monitor_reset_code(const TaskSpec& task, const ControlContext& context) {
  std::string out;
  for (const MonitorSpec& m : task.control->monitors) {
    if (!context.in_automaton.count(m.raises)) {
      out += unread_code(m, context);
      continue;
    }
    out +=
        render_lines(kParts, "reset",
                     {{"CONDITION", ControlContext::condition_expr(m.raises)}, {"WHERE", context.location(m.range)}});
  }
  return out;
}

std::string monitor_step_code(const TaskSpec& task, const ControlContext& context) {
  std::string out = force_norm_code(task, context);
  bool back_home = false;
  for (const MonitorSpec& m : task.control->monitors) {
    if (!context.in_automaton.count(m.raises)) {
      out += unread_code(m, context);
      continue;
    }
    back_home = back_home || m.kind == MonitorKind::BackToInitial;
    std::string comment;
    const std::string expr = monitor_expr(task, m, context, comment);
    out += comment;
    out += render_lines(kParts, "publish",
                        {{"WHERE", context.location(m.range)},
                         {"KIND", std::string(monitor_kind_name(m.kind))},
                         {"RAISES", m.raises},
                         {"PROCESSING", processing_text(task, m.raises)},
                         {"CONDITION", ControlContext::condition_expr(m.raises)},
                         {"EXPR", expr}});
  }
  if (back_home) out += left_home_code(task);
  if (manipulator(task.control->task_function.kind)) return out + render_section(kParts, "unused_norms");
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace rtgen
