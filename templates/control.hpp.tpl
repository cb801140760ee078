// {{BANNER}}
//
// Control laws of application '{{APP}}' (docs/control-codegen.md): one
// rtgen_rt::Activity per robot-task with a control section, its constants folded
// from the task spec. A manipulator law has two parts (ExecutionMachine::add_job):
// part 0 refreshes its model M^, N^ every model_period ticks, part 1 computes
// the torque every period ticks. Monitors publish their computed conditions
// through ActivityContext::publish. Embedded subset: no heap, no exceptions, no
// RTTI, bounded loops.
#ifndef {{GUARD}}
#define {{GUARD}}

#include <cstdint>

#include "rtgen_rt/activity.hpp"
#include "rtgen_rt/activity_context.hpp"
#include "rtgen_rt/control/contour_following.hpp"
#include "rtgen_rt/control/gradient_control.hpp"
#include "rtgen_rt/control/joint_tracking_task.hpp"
#include "rtgen_rt/control/joint_vector.hpp"
#include "rtgen_rt/control/newton_control.hpp"
#include "rtgen_rt/control/redundant_task.hpp"
#include "rtgen_rt/control/se3.hpp"
#include "rtgen_rt/control/se3_tracking_task.hpp"
#include "rtgen_rt/control/se3_trajectory.hpp"
#include "rtgen_rt/control/small_matrix.hpp"
#include "rtgen_rt/control/task_space_newton.hpp"
#include "rtgen_rt/control/trajectory.hpp"
#include "rtgen_rt/hal_types.hpp"
#include "rtgen_rt/position_hold.hpp"
#include "rtgen_rt/resource_table.hpp"
#include "rtgen_rt/types.hpp"
#include "{{AUTOMATON_HEADER}}"
{{MODEL_INCLUDES}}
namespace {{NAMESPACE}} {

/// Discrete commands (gripper, fixture): the call reports its termination this
/// long after its start (the drive is assumed settled; no feedback is read).
inline constexpr double kDiscreteSettleSeconds = {{DISCRETE_SETTLE_SECONDS}};
/// A manipulator task without post-conditions ends when its final error and its
/// velocity are below its target_reached monitor's tolerance, or this one.
inline constexpr double kDefaultTargetTolerance = 1.0e-3;
/// Damping of the least-squares inverse of the task-space Newton law.
inline constexpr double kTaskSpaceDamping = 1.0e-2;
/// Visceral hold of the arms (PD + gravity bias), per joint.
inline constexpr double kHoldStiffness = 200.0;
inline constexpr double kHoldDamping = 20.0;

{{ROBOTS}}
/// An exec without generated control: a sensor procedure, an observer's
/// handler, or a task without control section. It runs one tick: start() calls
/// the user hook (set_hook) if any; the first step reads `sensor` channel 0 and,
/// if it is configured, publishes `condition` as a fresh sample (value > 0.5),
/// then reports its termination. Real sensor procedures and handlers are user
/// code: give a hook, or bind an own Activity instead.
class OneTickActivity final : public rtgen_rt::Activity {
 public:
  using Hook = void (*)(rtgen_rt::ActivityContext& context);
  OneTickActivity(rtgen_rt::SensorId sensor, rtgen_rt::ConditionIndex condition) noexcept
      : sensor_(sensor), condition_(condition) {}
  void set_hook(Hook hook) noexcept { hook_ = hook; }
  void start(rtgen_rt::ActivityContext& context) override;
  rtgen_rt::StepResult step(std::uint16_t part, rtgen_rt::ActivityContext& context) override;
  void kill(rtgen_rt::ActivityContext& context) override;
  /// Starts since construction (for tests and diagnostics).
  std::uint32_t starts() const noexcept { return starts_; }

 private:
  rtgen_rt::SensorId sensor_;
  rtgen_rt::ConditionIndex condition_;
  Hook hook_ = nullptr;
  std::uint32_t starts_ = 0U;
};

/// The sensor procedure of an expensive condition read from a sensor (report
/// §3.3.1: its value must be computed, e.g. weighed): each step reads `sensor`
/// channel 0 and publishes `condition` as a fresh sample (value > 0.5), until
/// the waiting that started it has the value it waits for and kills it (a
/// WHEN(NOT c, ...) keeps it sampling while c holds). start() calls the user
/// hook (set_hook) if any.
class SamplingProcedureActivity final : public rtgen_rt::Activity {
 public:
  using Hook = void (*)(rtgen_rt::ActivityContext& context);
  SamplingProcedureActivity(rtgen_rt::SensorId sensor, rtgen_rt::ConditionIndex condition) noexcept
      : sensor_(sensor), condition_(condition) {}
  void set_hook(Hook hook) noexcept { hook_ = hook; }
  void start(rtgen_rt::ActivityContext& context) override;
  rtgen_rt::StepResult step(std::uint16_t part, rtgen_rt::ActivityContext& context) override;
  void kill(rtgen_rt::ActivityContext& context) override;
  /// Starts since construction (for tests and diagnostics).
  std::uint32_t starts() const noexcept { return starts_; }

 private:
  rtgen_rt::SensorId sensor_;
  rtgen_rt::ConditionIndex condition_;
  Hook hook_ = nullptr;
  std::uint32_t starts_ = 0U;
};

/// The force channels 0-2 of a force/torque sensor (N, base frame: the force the
/// environment exerts on the tool, as the HAL's calibration gives it, report
/// RE.SE.FI.RO). `force` keeps its value when the read fails, the sample has
/// fewer than 3 channels or a value is not finite; returns whether it was refreshed.
bool read_force(rtgen_rt::ActivityContext& context, rtgen_rt::SensorId sensor,
                rtgen_rt::control::Vec3& force) noexcept;

/// The sensor procedure of an expensive condition whose sensor is a force sensor
/// bound by a task (`force_sensor:`): contact detection. Each step reads the force
/// and publishes the fresh sample |f| > threshold (N); it reports its termination
/// after a true sample (the waiting has its value), or at once without condition.
/// start() calls the user hook (set_hook) if any.
class ForceContactActivity final : public rtgen_rt::Activity {
 public:
  using Hook = void (*)(rtgen_rt::ActivityContext& context);
  ForceContactActivity(rtgen_rt::SensorId sensor, rtgen_rt::ConditionIndex condition, double threshold) noexcept
      : sensor_(sensor), condition_(condition), threshold_(threshold) {}
  void set_hook(Hook hook) noexcept { hook_ = hook; }
  void start(rtgen_rt::ActivityContext& context) override;
  rtgen_rt::StepResult step(std::uint16_t part, rtgen_rt::ActivityContext& context) override;
  void kill(rtgen_rt::ActivityContext& context) override;
  /// Starts since construction (for tests and diagnostics).
  std::uint32_t starts() const noexcept { return starts_; }

 private:
  rtgen_rt::SensorId sensor_;
  rtgen_rt::ConditionIndex condition_;
  double threshold_;
  rtgen_rt::control::Vec3 force_{};
  Hook hook_ = nullptr;
  std::uint32_t starts_ = 0U;
};
{{CLASSES}}
}  // namespace {{NAMESPACE}}

#endif  // {{GUARD}}
