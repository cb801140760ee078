// {{BANNER}}
//
// Glue of application '{{APP}}' (docs/control-codegen.md): the activities of
// every exec instance and configure_application(), which sets up an
// ExecutionMachine for it: every resource (HAL id = position in the spec's
// resources:), every cheap sensor binding (sensor id = position of the sensor
// name among the conditions' sensor: fields, then the tasks' force_sensor:
// fields; value > 0.5 is true), every exec
// bound to its own activity object (instances of one procedure share a class,
// not an object) and its scheduler rows.
#ifndef {{GUARD}}
#define {{GUARD}}

#include <cstdint>

#include "rtgen_rt/automaton.hpp"
#include "rtgen_rt/execution_machine.hpp"
#include "rtgen_rt/sensor_conditions.hpp"
#include "rtgen_rt/types.hpp"
#include "{{AUTOMATON_HEADER}}"
#include "{{CONTROL_HEADER}}"

namespace {{NAMESPACE}} {

using Automaton = rtgen_rt::GeneratedAutomaton<Inputs, Outputs, State, kExecCount, kConditionCount, &reset, &react>;

/// Resources (HAL ids).
{{RESOURCE_IDS}}
inline constexpr std::uint16_t kResourceCount = {{RESOURCE_COUNT}};
/// Sensors (HAL ids).
{{SENSOR_IDS}}
inline constexpr std::uint16_t kJobCount = {{JOB_COUNT}};
inline constexpr std::uint16_t kSensorBindingCount = {{BINDING_COUNT}};

using Capacity = rtgen_rt::MachineCapacity<kResourceCount, kJobCount, 0U, kSensorBindingCount>;
using Machine = rtgen_rt::ExecutionMachine<Automaton, Capacity>;

/// Computed conditions and the monitors that raise them.
inline constexpr rtgen_rt::ConditionIndex kComputedConditions[{{COMPUTED_ARRAY}}] = {
{{COMPUTED}}
};
inline constexpr std::uint16_t kComputedConditionCount = {{COMPUTED_COUNT}};

/// Every activity of the application, one object per exec instance; owned by
/// the caller (static storage on the target).
struct Application {
{{MEMBERS}}
};

/// Configures `machine` for the application (before machine.start()); returns
/// the first error.
inline rtgen_rt::ConfigError configure_application(Machine& machine, Application& app) noexcept {
  rtgen_rt::ConfigError error = rtgen_rt::ConfigError::kNone;
{{CONFIGURE}}
  return error;
}

}  // namespace {{NAMESPACE}}

#endif  // {{GUARD}}
