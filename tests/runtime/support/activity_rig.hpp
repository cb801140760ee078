//===- activity_rig.hpp - One activity's context without a machine -------===//
//
// What the execution machine gives an activity in a tick, built by hand over a
// MemoryHal: the resource table (one configured resource, its measured joints),
// the condition board, the environment and the exec slot, so a generated
// activity or helper can be called directly through a real ActivityContext
// (the generated glue's tests, bench_control_law). No allocation.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_TESTS_RUNTIME_ACTIVITY_RIG_HPP_
#define RTGEN_TESTS_RUNTIME_ACTIVITY_RIG_HPP_

#include <cstdint>

#include "rtgen_rt/activity_context.hpp"
#include "rtgen_rt/condition_board.hpp"
#include "rtgen_rt/exec_slot.hpp"
#include "rtgen_rt/memory_hal.hpp"
#include "rtgen_rt/resource_table.hpp"

namespace rtgen_rt_test {

template <std::uint16_t kResources, std::uint16_t kConditions>
struct ActivityRig {
  /// `resource` configured with `config` (which must outlive the rig) and owned by the slot.
  ActivityRig(rtgen_rt::ResourceId resource, const rtgen_rt::ResourceConfig& config) noexcept {
    configured = resources.configure(resource, config) == rtgen_rt::ConfigError::kNone;
    environment.hal = &hal;
    environment.conditions = &conditions;
    environment.resources = &resources;
    environment.base_period_ns = 1000000U;
    slot.resource = resource;
  }
  ActivityRig(const ActivityRig&) = delete;
  ActivityRig& operator=(const ActivityRig&) = delete;

  /// The context of exec `exec` in the current tick (environment.tick).
  rtgen_rt::ActivityContext context(rtgen_rt::ExecIndex exec = 0U) noexcept {
    return rtgen_rt::ActivityContext(environment, slot, exec);
  }
  /// Makes the HAL's joint state of the slot's resource the measured one (input processing).
  void measure() noexcept { resources.refresh(hal); }

  rtgen_rt::MemoryHal<kResources, 4U> hal;
  rtgen_rt::ResourceSlot resource_slots[kResources];
  rtgen_rt::ResourceTable resources{resource_slots, kResources};
  rtgen_rt::ConditionCell cells[kConditions];
  rtgen_rt::ConditionBoard conditions{cells, kConditions};
  rtgen_rt::ActivityEnvironment environment{};
  rtgen_rt::ExecSlot slot{};
  bool configured = false;
};

}  // namespace rtgen_rt_test

#endif  // RTGEN_TESTS_RUNTIME_ACTIVITY_RIG_HPP_
