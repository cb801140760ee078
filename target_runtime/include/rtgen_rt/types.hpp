//===- types.hpp - Basic types and compile-time limits of target_runtime -===//
//
// Part of rtgen's target runtime: the library the generated code links on the
// controller. Embedded rules (docs/design-rules.md): C++17, no heap, no exceptions, no RTTI,
// fixed-width integers, every loop bounded.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_RT_TYPES_HPP_
#define RTGEN_RT_TYPES_HPP_

#include <cstdint>

namespace rtgen_rt {

/// Index of a base tick since ExecutionMachine::start() (tick 0 is the first).
using Tick = std::uint64_t;
/// A monotonic time or a duration, in nanoseconds (Hal::now_ns()).
using Nanoseconds = std::uint64_t;
/// An activity slot: exec instance x of the automaton (0 <= x < kExecCount), or a
/// background slot after them (ExecutionMachine::add_background()).
using ExecIndex = std::uint16_t;
/// A condition of the automaton (its `Condition` enum, as an integer).
using ConditionIndex = std::uint16_t;
/// A resource (arm, conveyor, gripper ...): the HAL's numbering.
using ResourceId = std::uint16_t;
/// A sensor: the HAL's numbering.
using SensorId = std::uint16_t;

/// "No exec", "no resource", "no condition": the value every index type reserves.
inline constexpr std::uint16_t kNone = 0xFFFFU;

#ifndef RTGEN_RT_MAX_AXES
/// Axes of the largest resource (joints of an arm, 1 for a belt or a gripper).
#define RTGEN_RT_MAX_AXES 8
#endif
#ifndef RTGEN_RT_MAX_SENSOR_CHANNELS
/// Channels of the largest sensor (6 for a force-torque sensor).
#define RTGEN_RT_MAX_SENSOR_CHANNELS 6
#endif
inline constexpr std::uint8_t kMaxAxes = RTGEN_RT_MAX_AXES;
inline constexpr std::uint8_t kMaxSensorChannels = RTGEN_RT_MAX_SENSOR_CHANNELS;
static_assert(kMaxAxes >= 1U, "RTGEN_RT_MAX_AXES must be at least 1");
static_assert(kMaxSensorChannels >= 1U, "RTGEN_RT_MAX_SENSOR_CHANNELS must be at least 1");

/// The integer value of a generated enumerator (`Exec::RAmoveToLH`,
/// `Condition::RAatLH`): the index the runtime's tables use.
template <typename Enum>
constexpr std::uint16_t index_of(Enum value) noexcept {
  return static_cast<std::uint16_t>(value);
}

/// The size of an array that holds `n` entries; generated arrays have at least
/// one element, so do the runtime's.
constexpr std::uint16_t array_size(std::uint16_t n) noexcept { return n == 0U ? std::uint16_t{1U} : n; }

/// Result of a configuration call. Configuration happens once, before start();
/// every call checks its arguments and reports the first problem.
enum class ConfigError : std::uint8_t {
  kNone,            ///< accepted
  kAlreadyStarted,  ///< configuration after ExecutionMachine::start()
  kBadIndex,        ///< exec, resource, condition or slot out of range
  kFull,            ///< a fixed-capacity table is full
  kBadPeriod,       ///< period 0, or phase not below the period
  kNotConfigured,   ///< a resource used before configure_resource()
  kAlreadyBound,    ///< an exec slot bound twice
  kUnbound,         ///< start(): an exec of the automaton has no activity
  kBadValue,        ///< an axis count, gain or channel out of range
};

}  // namespace rtgen_rt

#endif  // RTGEN_RT_TYPES_HPP_
