//===- machine_core.hpp - The execution machine, automaton aside ----------===//
//
// Everything of the execution machine of report §4.1 that does not depend on
// the generated automaton's types: input processing, the event generator, the
// exec manager, the scheduler, the resources and output processing. The
// template ExecutionMachine (execution_machine.hpp) owns the storage, calls the
// reaction, and is what applications use; its per-tick sequence is
//
//   begin_tick()        clock (late-tick check), joint states, sensor bindings
//   collect_inputs()    STOP, VAL_c, DONE_x -> the current event; event generator
//   react()             the generated reaction (if the event generator says so)
//   apply_outputs()     KILL_x then START_x; ERROR / terminated stop everything
//   run_jobs()          the scheduled parts due in this tick
//   end_tick()          one command per resource (owner's or hold); long-tick check
//
// (docs/target-runtime.md has the details and the reasons.)
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_RT_MACHINE_CORE_HPP_
#define RTGEN_RT_MACHINE_CORE_HPP_

#include <cstdint>

#include "rtgen_rt/activity_context.hpp"
#include "rtgen_rt/condition_board.hpp"
#include "rtgen_rt/event_generator.hpp"
#include "rtgen_rt/exec_manager.hpp"
#include "rtgen_rt/overrun_monitor.hpp"
#include "rtgen_rt/resource_table.hpp"
#include "rtgen_rt/scheduler.hpp"
#include "rtgen_rt/sensor_conditions.hpp"
#include "rtgen_rt/types.hpp"

namespace rtgen_rt {

class Activity;
class Hal;

/// Timing and policy of one machine.
struct MachineConfig {
  Nanoseconds base_period_ns = 1000000U;  ///< the base tick (1 ms: 1 kHz)
  Nanoseconds late_tolerance_ns = 0U;     ///< a tick starting later than this after its nominal start is late
  EventPolicy policy = EventPolicy::kClockDriven;
};

/// Where the application is.
enum class MachineMode : std::uint8_t {
  kConfiguring,  ///< before start(): tick() does nothing
  kRunning,      ///< the plan runs
  kTerminated,   ///< the automaton emitted `terminated`: every resource holds
  kAborted,      ///< the automaton emitted ERROR (fatal error): every resource holds
};

/// What one tick did.
struct TickReport {
  Tick tick = 0U;       ///< the tick's index
  bool reacted = false; ///< the automaton reacted in it
  MachineMode mode = MachineMode::kConfiguring;  ///< the mode after it
};

/// The caller-owned tables a machine works on (see ExecutionMachine).
struct MachineStorage {
  ExecSlot* slots = nullptr;
  std::uint16_t slot_count = 0U;   ///< automaton execs + background slots
  std::uint16_t exec_count = 0U;   ///< the automaton's kExecCount
  ConditionCell* conditions = nullptr;
  std::uint16_t condition_count = 0U;
  ResourceSlot* resources = nullptr;
  std::uint16_t resource_count = 0U;
  JobEntry* jobs = nullptr;
  std::uint16_t job_capacity = 0U;
  SensorBindingEntry* bindings = nullptr;
  std::uint16_t binding_capacity = 0U;
};

/// The non-template part of ExecutionMachine: configuration, observation and
/// the steps of a tick.
class MachineCore {
 public:
  MachineCore(const MachineCore&) = delete;
  MachineCore& operator=(const MachineCore&) = delete;

  // --- configuration (before start(); each call checks its arguments) -------

  /// Declares resource `resource` (HAL numbering) and its hold law.
  ConfigError configure_resource(ResourceId resource, const ResourceConfig& config) noexcept;
  /// Runs `activity` for exec `exec` of the automaton; it drives `resource`
  /// (kNone: none, e.g. a handler or a sensor procedure). Every exec of the
  /// automaton must be bound before start().
  ConfigError bind_exec(ExecIndex exec, Activity& activity, ResourceId resource) noexcept;
  /// Adds an always-on activity (started at start(), stopped with the
  /// application); its slot, for add_job(), is written to `slot`.
  ConfigError add_background(Activity& activity, ResourceId resource, ExecIndex& slot) noexcept;
  /// Adds a row to the scheduler's table (the slot must be bound).
  ConfigError add_job(const JobSpec& job) noexcept;
  /// Computes a cheap condition from a sensor channel every tick.
  ConfigError bind_sensor(const SensorBinding& binding) noexcept;
  /// Publishes timing faults as condition `condition` (overrun_monitor.hpp).
  ConfigError set_overrun_condition(ConditionIndex condition) noexcept;

  // --- operation ---------------------------------------------------------------

  /// The operator's STOP: present at the next reaction.
  void request_stop() noexcept { stop_requested_ = true; }
  /// Stops the application at once, without the plan's STOP dialogue (a lost
  /// field bus, a hardware watchdog): every running exec is killed, every
  /// resource holds, the mode becomes kAborted. Nothing happens before start()
  /// or after the application stopped.
  void emergency_stop() noexcept;
  /// Clears the overrun flag (and the overrun condition).
  void acknowledge_overrun() noexcept { overruns_.acknowledge(); }

  // --- observation ---------------------------------------------------------------

  MachineMode mode() const noexcept { return mode_; }
  /// Whether the application has stopped (terminated or aborted).
  bool stopped() const noexcept { return (mode_ == MachineMode::kTerminated) || (mode_ == MachineMode::kAborted); }
  /// Ticks done since start().
  Tick ticks() const noexcept { return tick_; }
  /// Reactions of the automaton since start().
  std::uint64_t reactions() const noexcept { return reactions_; }
  const ExecManager& execs() const noexcept { return execs_; }
  const ResourceTable& resources() const noexcept { return resources_; }
  const Scheduler& scheduler() const noexcept { return scheduler_; }
  const OverrunMonitor& overruns() const noexcept { return overruns_; }
  const ConditionBoard& conditions() const noexcept { return conditions_; }
  const SensorConditions& sensors() const noexcept { return sensors_; }
  const MachineConfig& config() const noexcept { return config_; }

 protected:
  MachineCore(Hal& hal, const MachineConfig& config, const MachineStorage& storage) noexcept;
  ~MachineCore() = default;

  /// Checks the configuration, resets every table, starts the background
  /// activities; tick 0 is the next tick.
  ConfigError start_core() noexcept;
  /// Clock, late-tick check, joint states, sensor bindings.
  void begin_tick() noexcept;
  /// Fills the current event (`present`, `value`: condition_count entries;
  /// `done`: exec_count entries) and returns whether this tick reacts.
  bool collect_inputs(bool& stop, bool* present, bool* value, bool* done) noexcept;
  /// Serves one reaction's outputs (`kill`, `start`: exec_count entries).
  void apply_outputs(const bool* kill, const bool* start, bool error, bool terminated) noexcept;
  /// Runs the jobs due in this tick.
  void run_jobs() noexcept;
  /// Sends the commands, checks the tick's length, and moves to the next tick.
  TickReport end_tick(bool reacted) noexcept;

 private:
  void stop_application(MachineMode mode) noexcept;

  Hal& hal_;
  MachineConfig config_;
  std::uint16_t exec_count_;
  ConditionBoard conditions_;
  ResourceTable resources_;
  ExecManager execs_;
  Scheduler scheduler_;
  SensorConditions sensors_;
  OverrunMonitor overruns_;
  EventGenerator events_;
  ActivityEnvironment environment_{};
  MachineMode mode_ = MachineMode::kConfiguring;
  Tick tick_ = 0U;
  std::uint64_t reactions_ = 0U;
  Nanoseconds start_ns_ = 0U;
  Nanoseconds tick_begin_ns_ = 0U;
  bool stop_requested_ = false;
};

}  // namespace rtgen_rt

#endif  // RTGEN_RT_MACHINE_CORE_HPP_
