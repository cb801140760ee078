//===- task_emitter.hpp - One emitter per task-function kind -*- C++ -*-===//
//
// The control class of a robot-task is control_task.hpp.tpl (declaration) and
// the kind's templates/control_<kind>.cpp.tpl (definitions). What differs per
// kind (its placeholders, its private members, the end of its class comment) is
// made by the kind's TaskEmitter, in <kind>_task_emitter.cpp beside the text it
// uses, templates/control_<kind>_parts.cpp.tpl. The four manipulator kinds share
// the gains, tolerances and termination of ManipulatorTaskEmitter.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_TASK_EMITTER_H_
#define RTGEN_CONTROL_TASK_EMITTER_H_

#include <cstddef>
#include <string>

#include "control_context.hpp"

namespace rtgen {

/// What an emitter adds to the class of one task.
struct TaskEmission {
  TemplateValues values;  ///< placeholders of the kind's template
  std::string members;    ///< private members (MEMBERS of control_task.hpp.tpl)
  std::string summary;    ///< the class comment, "<kind> on <resource>" and what follows
};

/// The emitter of a task-function kind: templates/<cpp_template> holds the class's
/// definitions, `emit` fills its placeholders, members and class comment.
struct TaskEmitter {
  const char* cpp_template;
  void (*emit)(const TaskSpec& task, const ControlContext& context, TaskEmission& out);
};

/// The emitter of a kind (grippers and fixtures share the discrete one).
TaskEmitter task_emitter(TaskFunctionKind kind);

/// One per kind, each in <kind>_task_emitter.cpp.
void emit_joint_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out);
void emit_se3_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out);
void emit_redundant_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out);
void emit_contour_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out);
void emit_conveyor_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out);
void emit_discrete_task(const TaskSpec& task, const ControlContext& context, TaskEmission& out);

/// `kPeriod`, the first member of every control class.
std::string period_member(const ControlSpec& control);

/// What the four arm kinds differ in, for the part they share.
struct ManipulatorKind {
  std::size_t gain_rows = 6;  ///< rows of the task error and of the gains
  bool has_duration = true;   ///< a trajectory of fixed length: kDuration
  MonitorKind tolerance = MonitorKind::TargetReached;  ///< its threshold is kTargetTolerance
  const char* ending = "reports its termination when its target is reached.";  ///< without post-conditions
  std::string motion;         ///< what the task moves along (class comment)
};

/// The law of a manipulator task, as its kind's emitter sees it.
struct ManipulatorLaw {
  const RobotModel& robot;
  std::string arm;  ///< the robot's adapter namespace
  LawSpec law;
  TrajectorySpec trajectory;
  bool newton;  ///< CONT.NEW (else CONT.GRA)
};

/// The shared part before the kind's own (manipulator_task_emitter.cpp): gains,
/// model settings, kDuration, kTargetTolerance, termination, goal pose.
ManipulatorLaw begin_manipulator_task(const TaskSpec& task, const ControlContext& context, const ManipulatorKind& kind,
                                      TaskEmission& out);
/// The shared part after it: the model cache, left_home_, the force sensor.
void end_manipulator_task(const TaskSpec& task, const ControlContext& context, const ManipulatorLaw& law,
                          TaskEmission& out);
/// "quintic <duration> s" or "reference model": the motion along the task's trajectory.
std::string trajectory_motion(const ControlSpec& control);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_TASK_EMITTER_H_
