//===- dds_hal.hpp - The firmware's HAL on the SIL link -------------------===//
//
// rtgen_rt::Hal over the samples of the DDS link: read_joints / read_sensor
// serve the last CellState received, write_command fills the next Command.
// The generated application and target_runtime are the same as on the target;
// only this class differs. After link_lost() every read fails, as a dead
// field bus would: the runtime keeps its last values and counts the faults.
//
// The clock: in lock-step the simulated time of the state (every tick exactly
// one base period after the previous one); with the real-time clock the
// process's monotonic clock.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_DDS_HAL_HPP_
#define RTGEN_SIL_DDS_HAL_HPP_

#include <chrono>
#include <cstdint>

#include "rtgen_rt/hal.hpp"
#include "rtgen_sil.h"

namespace rtgen_sil {

enum class ClockKind : std::uint8_t { kLockStep, kRealTime };

class DdsHal final : public rtgen_rt::Hal {
 public:
  explicit DdsHal(ClockKind clock) : clock_(clock), epoch_(std::chrono::steady_clock::now()) {}

  /// A new state from the cell: the values of the coming tick.
  void receive(const rtgen_sil_CellState& state) {
    state_ = state;
    link_ok_ = true;
  }
  /// The cell is silent: reads fail from now on, until the next receive().
  void link_lost() { link_ok_ = false; }

  bool read_joints(rtgen_rt::ResourceId resource, rtgen_rt::JointState& out) override {
    if (!link_ok_ || resource >= state_.resource_count) {
      return false;
    }
    const rtgen_sil_JointSample& in = state_.joints[resource];
    out.axis_count = in.axis_count < rtgen_rt::kMaxAxes ? in.axis_count : rtgen_rt::kMaxAxes;
    for (std::uint8_t i = 0; i < out.axis_count; ++i) {
      out.position[i] = in.position[i];
      out.velocity[i] = in.velocity[i];
    }
    return true;
  }

  bool read_sensor(rtgen_rt::SensorId sensor, rtgen_rt::SensorSample& out) override {
    if (!link_ok_ || sensor >= state_.sensor_count) {
      return false;
    }
    const rtgen_sil_SensorReading& in = state_.sensors[sensor];
    out.channel_count = in.channel_count < rtgen_rt::kMaxSensorChannels ? in.channel_count : rtgen_rt::kMaxSensorChannels;
    for (std::uint8_t i = 0; i < out.channel_count; ++i) {
      out.value[i] = in.value[i];
    }
    return true;
  }

  bool write_command(rtgen_rt::ResourceId resource, const rtgen_rt::ActuatorCommand& command) override {
    if (resource >= rtgen_sil_kMaxResources) {
      return false;
    }
    rtgen_sil_ResourceCommand& out = pending_.commands[resource];
    out.valid = true;
    out.mode = static_cast<std::uint8_t>(command.mode);
    out.axis_count = command.axis_count;
    for (std::uint8_t i = 0; i < command.axis_count && i < rtgen_sil_kMaxAxes; ++i) {
      out.value[i] = command.value[i];
    }
    return true;
  }

  rtgen_rt::Nanoseconds now_ns() const override {
    if (clock_ == ClockKind::kLockStep) {
      return static_cast<rtgen_rt::Nanoseconds>(state_.sim_time_ns);
    }
    const auto elapsed = std::chrono::steady_clock::now() - epoch_;
    return static_cast<rtgen_rt::Nanoseconds>(std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count());
  }

  /// Moves the commands written in this tick into `out` (resource_count entries).
  void take_commands(rtgen_sil_Command& out, std::uint8_t resource_count) {
    out.resource_count = resource_count;
    for (std::uint8_t r = 0; r < resource_count && r < rtgen_sil_kMaxResources; ++r) {
      out.commands[r] = pending_.commands[r];
      pending_.commands[r].valid = false;
    }
  }

  const rtgen_sil_CellState& state() const { return state_; }

 private:
  ClockKind clock_;
  std::chrono::steady_clock::time_point epoch_;
  rtgen_sil_CellState state_{};
  rtgen_sil_Command pending_{};
  bool link_ok_ = false;
};

}  // namespace rtgen_sil

#endif  // RTGEN_SIL_DDS_HAL_HPP_
