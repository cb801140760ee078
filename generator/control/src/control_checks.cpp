//===- control_checks.cpp - What --control cannot generate yet ------------===//
#include "control_checks.hpp"

namespace rtgen {
namespace {

class ControlChecks {
 public:
  ControlChecks(const ControlContext& context, DiagEngine& diags) : context_(context), diags_(diags) {}

  bool run() {
    for (const TaskSpec& task : context_.tasks.tasks) {
      if (task.control) check_task(task);
    }
    return ok_;
  }

 private:
  void unsupported(const SourceRange& range, const std::string& message) {
    diags_.error("unsupported-control", range, message);
    ok_ = false;
  }

  void check_task(const TaskSpec& task) {
    const ControlSpec& c = *task.control;
    const TaskFunctionKind kind = c.task_function.kind;
    if (!c.force_sensor.empty() && !manipulator(kind)) {
      unsupported(c.force_sensor_range, "a force_sensor is read by manipulator tasks only");
    }
    if (kind == TaskFunctionKind::ContourFollowing) check_contour(c);
    if (manipulator(kind)) {
      check_manipulator(task);
      return;
    }
    for (const MonitorSpec& m : c.monitors) {
      if (m.kind != MonitorKind::Watchdog) {
        unsupported(m.range, "monitor '" + std::string(monitor_kind_name(m.kind)) + "' is not supported yet on a " +
                                 std::string(task_function_kind_name(kind)) + " task");
      }
    }
  }

  void check_manipulator(const TaskSpec& task) {
    const ControlSpec& c = *task.control;
    const TaskFunctionKind kind = c.task_function.kind;
    const SourceRange where = c.task_function.range.begin.valid() ? c.task_function.range : c.range;
    const RobotModel* robot = context_.robot_of(task);
    if (robot == nullptr) {
      unsupported(where, "task '" + task.name + "': no robot model for its resource");
      return;
    }
    if (kind != TaskFunctionKind::JointTracking && robot->dof() != 6) {
      unsupported(where, "control kind '" + std::string(task_function_kind_name(kind)) +
                             "' is supported for 6-joint robots only yet");
    }
    if (kind == TaskFunctionKind::JointTracking && c.task_function.goal.empty()) {
      unsupported(where, "task '" + task.name + "': joint_tracking needs a goal");
    }
    if ((kind == TaskFunctionKind::Se3Tracking || kind == TaskFunctionKind::Redundant) && !c.task_function.pose) {
      unsupported(where, "task '" + task.name + "': " + std::string(task_function_kind_name(kind)) + " needs a pose");
    }
    if (kind != TaskFunctionKind::JointTracking && c.trajectory &&
        c.trajectory->kind == TrajectoryKind::ReferenceModel) {
      unsupported(c.trajectory->range, "trajectory 'reference_model' is supported for joint_tracking only yet");
    }
    for (const MonitorSpec& m : c.monitors) {
      if (m.kind == MonitorKind::Singularity && robot->dof() != 6) {
        unsupported(m.range, "monitor 'singularity' is supported for 6-joint robots only yet");
      }
    }
  }

  // contour_following: the ContourFollowing block runs with CONT.NEW only, and has no target.
  void check_contour(const ControlSpec& c) {
    if (c.law && c.law->kind != LawKind::Newton) {
      unsupported(c.law->range, "contour_following is generated with the CONT.NEW law (kind: newton) only");
    }
    for (const MonitorSpec& m : c.monitors) {
      if (m.kind == MonitorKind::TargetReached) {
        unsupported(m.range,
                    "monitor 'target_reached' does not apply to a contour_following task (no target; "
                    "use back_to_initial)");
      }
    }
  }

  const ControlContext& context_;
  DiagEngine& diags_;
  bool ok_ = true;
};

}  // namespace

bool check_control(const ControlContext& context, DiagEngine& diags) { return ControlChecks(context, diags).run(); }

}  // namespace rtgen
