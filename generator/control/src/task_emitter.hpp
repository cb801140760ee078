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

class TaskEmitter {
 public:
  virtual ~TaskEmitter() = default;
  /// templates/<name> of the class's definitions.
  virtual const char* cpp_template() const = 0;
  /// Fills `out` for `task` (whose control section is of this emitter's kind).
  virtual void emit(const TaskSpec& task, const ControlContext& context, TaskEmission& out) const = 0;
};

/// The emitter of a kind (grippers and fixtures share the discrete one).
const TaskEmitter& task_emitter(TaskFunctionKind kind);

const TaskEmitter& joint_task_emitter();
const TaskEmitter& se3_task_emitter();
const TaskEmitter& redundant_task_emitter();
const TaskEmitter& contour_task_emitter();
const TaskEmitter& conveyor_task_emitter();
const TaskEmitter& discrete_task_emitter();

/// The one instance of an emitter class (what the kinds' accessors return).
template <class Emitter>
const TaskEmitter& emitter_instance() {
  static const Emitter emitter;
  return emitter;
}

/// `kPeriod`, the first member of every control class.
std::string period_member(const ControlSpec& control);

/// The law of a manipulator task, as its kind's emitter sees it.
struct ManipulatorLaw {
  const RobotModel& robot;
  std::string arm;  ///< the robot's adapter namespace
  LawSpec law;
  TrajectorySpec trajectory;
  bool newton;  ///< CONT.NEW (else CONT.GRA)
};

/// joint_tracking, se3_tracking, redundant, contour_following: an arm in torque.
class ManipulatorTaskEmitter : public TaskEmitter {
 public:
  void emit(const TaskSpec& task, const ControlContext& context, TaskEmission& out) const final;

 protected:
  /// The kind's own placeholders and members, between the shared ones.
  virtual void emit_law(const TaskSpec& task, const ManipulatorLaw& law, const ControlContext& context,
                        TaskEmission& out) const = 0;
  /// Rows of the task error (the gains' size): 6 for a task in SE(3).
  virtual std::size_t task_rows(const RobotModel& robot) const;
  /// What the task moves along, for the class comment.
  virtual std::string motion_text(const TaskFunctionSpec& tf, const TrajectorySpec& trajectory) const;
  /// How a task without post-conditions ends, for the class comment.
  virtual std::string ending_text() const;
  /// The monitor whose threshold is kTargetTolerance.
  virtual MonitorKind tolerance_monitor() const;
  /// Whether the class has a kDuration (a trajectory of fixed length).
  virtual bool has_duration() const;
};

}  // namespace rtgen

#endif  // RTGEN_CONTROL_TASK_EMITTER_H_
