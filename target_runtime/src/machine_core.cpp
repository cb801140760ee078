//===- machine_core.cpp - The execution machine, automaton aside ----------===//
#include "rtgen_rt/machine_core.hpp"

#include "rtgen_rt/hal.hpp"

namespace rtgen_rt {

MachineCore::MachineCore(Hal& hal, const MachineConfig& config, const MachineStorage& storage) noexcept
    : hal_(hal),
      config_(config),
      exec_count_(storage.exec_count),
      conditions_(storage.conditions, storage.condition_count),
      resources_(storage.resources, storage.resource_count),
      execs_(storage.slots, storage.slot_count, storage.exec_count, resources_),
      scheduler_(storage.jobs, storage.job_capacity),
      sensors_(storage.bindings, storage.binding_capacity),
      overruns_(conditions_),
      events_(config.policy) {
  environment_.hal = &hal_;
  environment_.conditions = &conditions_;
  environment_.resources = &resources_;
  environment_.base_period_ns = config_.base_period_ns;
}

ConfigError MachineCore::configure_resource(ResourceId resource, const ResourceConfig& config) noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  return resources_.configure(resource, config);
}

ConfigError MachineCore::bind_exec(ExecIndex exec, Activity& activity, ResourceId resource) noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  if (exec >= exec_count_) {
    return ConfigError::kBadIndex;
  }
  return execs_.bind(exec, activity, resource);
}

ConfigError MachineCore::add_background(Activity& activity, ResourceId resource, ExecIndex& slot) noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  return execs_.bind_background(activity, resource, slot);
}

ConfigError MachineCore::add_job(const JobSpec& job) noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  if (job.slot >= execs_.count()) {
    return ConfigError::kBadIndex;
  }
  if (execs_.slot(job.slot).status == ExecStatus::kUnbound) {
    return ConfigError::kUnbound;
  }
  return scheduler_.add(job);
}

ConfigError MachineCore::bind_sensor(const SensorBinding& binding) noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  if (binding.condition >= conditions_.count()) {
    return ConfigError::kBadIndex;
  }
  return sensors_.add(binding);
}

ConfigError MachineCore::set_overrun_condition(ConditionIndex condition) noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  if ((condition != kNone) && (condition >= conditions_.count())) {
    return ConfigError::kBadIndex;
  }
  overruns_.set_condition(condition);
  return ConfigError::kNone;
}

ConfigError MachineCore::start_core() noexcept {
  if (mode_ != MachineMode::kConfiguring) {
    return ConfigError::kAlreadyStarted;
  }
  if (config_.base_period_ns == 0U) {
    return ConfigError::kBadPeriod;
  }
  if (execs_.first_unbound() != kNone) {
    return ConfigError::kUnbound;
  }
  conditions_.reset();
  resources_.reset();
  execs_.reset();
  scheduler_.reset();
  sensors_.reset();
  overruns_.reset();
  events_.reset();
  tick_ = 0U;
  reactions_ = 0U;
  environment_.tick = 0U;
  mode_ = MachineMode::kRunning;
  start_ns_ = hal_.now_ns();
  execs_.start_background(environment_);
  return ConfigError::kNone;
}

void MachineCore::begin_tick() noexcept {
  if (mode_ == MachineMode::kConfiguring) {
    return;
  }
  tick_begin_ns_ = hal_.now_ns();
  environment_.tick = tick_;
  if (mode_ == MachineMode::kRunning) {
    const Nanoseconds nominal = start_ns_ + (tick_ * config_.base_period_ns);
    if (tick_begin_ns_ > (nominal + config_.late_tolerance_ns)) {
      overruns_.late_tick(tick_, tick_begin_ns_ - nominal);
    }
  }
  resources_.refresh(hal_);
  if (mode_ == MachineMode::kRunning) {
    sensors_.sample(hal_, conditions_);
  }
}

bool MachineCore::collect_inputs(bool& stop, bool* present, bool* value, bool* done) noexcept {
  stop = stop_requested_;
  stop_requested_ = false;
  const bool values = conditions_.collect(present, value);
  const bool terminations = execs_.collect_done(done);
  return events_.decide(stop || values || terminations);
}

void MachineCore::apply_outputs(const bool* kill, const bool* start, bool error, bool terminated) noexcept {
  ++reactions_;
  if (error || terminated) {
    execs_.apply_kills(kill, environment_);
    stop_application(error ? MachineMode::kAborted : MachineMode::kTerminated);
    return;
  }
  execs_.apply(kill, start, environment_);
}

void MachineCore::run_jobs() noexcept {
  if (mode_ == MachineMode::kRunning) {
    scheduler_.run(execs_, environment_, overruns_);
  }
}

TickReport MachineCore::end_tick(bool reacted) noexcept {
  TickReport report{};
  report.tick = tick_;
  report.reacted = reacted;
  report.mode = mode_;
  if (mode_ == MachineMode::kConfiguring) {
    return report;
  }
  resources_.output(hal_, execs_.slots(), execs_.count());
  const Nanoseconds end = hal_.now_ns();
  const Nanoseconds took = end >= tick_begin_ns_ ? end - tick_begin_ns_ : Nanoseconds{0U};
  if ((mode_ == MachineMode::kRunning) && (took > config_.base_period_ns)) {
    overruns_.long_tick(tick_, took);
  }
  ++tick_;
  return report;
}

void MachineCore::emergency_stop() noexcept {
  if (mode_ == MachineMode::kRunning) {
    stop_application(MachineMode::kAborted);
  }
}

void MachineCore::stop_application(MachineMode mode) noexcept {
  execs_.kill_all(environment_);  // each kill releases its resource: every resource holds
  mode_ = mode;
}

}  // namespace rtgen_rt
