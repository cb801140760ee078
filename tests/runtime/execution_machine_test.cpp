//===- execution_machine_test.cpp - The per-tick sequence on rt_fixture -----===//
//
// The generated automaton of fixtures/rt_fixture.tf in an ExecutionMachine:
//   FATAL-ERROR( SEQ( MoveA, MoveB, COND( PartSeen, Pick, NOTHING ), Work ) )
// MoveA, MoveB end on a post-condition (AtA, AtB); MoveB has a type-2 observer
// Blocked with handler Replan; PartSeen is expensive (procedure ScanPart); Pick
// and Work end on termination; Work has the error condition Fault.
//
//===----------------------------------------------------------------------===//
#include "rtgen_rt/execution_machine.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "apps.hpp"
#include "journal.hpp"
#include "scripted_activity.hpp"

namespace {

using rtgen_rt::CommandMode;
using rtgen_rt::ConfigError;
using rtgen_rt::EventPolicy;
using rtgen_rt::index_of;
using rtgen_rt::MachineMode;
using rtgen_rt::Tick;
using rtgen_rt_test::Call;
using rtgen_rt_test::Fixture;
using rtgen_rt_test::Journal;
using rtgen_rt_test::ScriptedActivity;
using rtgen_rt_test::TestHal;
using Exec = rtgen_rt_test::fixture::Exec;
using Condition = rtgen_rt_test::fixture::Condition;

constexpr rtgen_rt::ResourceId kSlide = 0;
constexpr rtgen_rt::ResourceId kGripper = 1;
constexpr rtgen_rt::Nanoseconds kPeriod = 1000000;

constexpr std::uint16_t c(Condition condition) { return index_of(condition); }
constexpr std::uint16_t x(Exec exec) { return index_of(exec); }

struct FixtureBench {
  using Machine = rtgen_rt::ExecutionMachine<Fixture, rtgen_rt::MachineCapacity<2, 8>>;

  explicit FixtureBench(EventPolicy policy = EventPolicy::kClockDriven) : machine(hal, config(policy)) {
    for (std::uint16_t i = 0; i < rtgen_rt_test::fixture::kExecCount; ++i) {
      activities[i] = ScriptedActivity(&journal, &hal, 100.0 + i);
      bound[i] = &activities[i];
    }
    activity(Exec::Replan).silent();
    activity(Exec::ScanPart).silent();
    hal.joints(kSlide).axis_count = 1;
    hal.joints(kSlide).position[0] = 0.5;
    hal.joints(kGripper).axis_count = 1;
    hal.joints(kGripper).position[0] = 0.01;
  }

  static rtgen_rt::MachineConfig config(EventPolicy policy) {
    rtgen_rt::MachineConfig config;
    config.base_period_ns = kPeriod;
    config.late_tolerance_ns = kPeriod / 10;
    config.policy = policy;
    return config;
  }

  ScriptedActivity& activity(Exec e) { return activities[x(e)]; }

  ConfigError configure() {
    rtgen_rt::ResourceConfig slide;
    slide.axis_count = 1;
    slide.hold.kp[0] = 200.0;
    slide.hold.kd[0] = 20.0;
    rtgen_rt::ResourceConfig gripper;
    gripper.axis_count = 1;
    gripper.hold.mode = rtgen_rt::HoldMode::kHalHold;
    const rtgen_rt::ResourceId resource[] = {kSlide, kSlide, rtgen_rt::kNone, kGripper, rtgen_rt::kNone, kSlide};
    ConfigError e = machine.configure_resource(kSlide, slide);
    if (e == ConfigError::kNone) e = machine.configure_resource(kGripper, gripper);
    for (std::uint16_t i = 0; i < rtgen_rt_test::fixture::kExecCount && e == ConfigError::kNone; ++i) {
      e = machine.bind_exec(i, *bound[i], resource[i]);
      if (e == ConfigError::kNone) e = machine.add_job({i, 0, 1, 0, 0});
    }
    return e;
  }
  bool start() { return configure() == ConfigError::kNone && machine.start() == ConfigError::kNone; }

  rtgen_rt::TickReport tick() {
    const rtgen_rt::TickReport report = machine.tick();
    hal.advance(kPeriod);
    return report;
  }
  void run_until_stopped(Tick max_ticks = 200) {
    for (Tick t = 0; t < max_ticks && !machine.stopped(); ++t) tick();
  }

  /// "tick:call:exec" for every start, kill and termination.
  std::vector<std::string> lifecycle() const {
    std::vector<std::string> out;
    for (const rtgen_rt_test::JournalEntry& e : journal) {
      if (e.call == Call::kStep) continue;
      const char* what = e.call == Call::kStart ? "start" : e.call == Call::kKill ? "kill" : "done";
      out.push_back(std::to_string(e.tick) + ":" + what + ":" + rtgen_rt_test::fixture::kExecNames[e.exec]);
    }
    return out;
  }

  Journal journal;
  TestHal hal;
  Machine machine;
  std::array<ScriptedActivity, rtgen_rt_test::fixture::kExecCount> activities;
  std::array<rtgen_rt::Activity*, rtgen_rt_test::fixture::kExecCount> bound{};  ///< what configure() binds
};

// The nominal script: every task succeeds.
void nominal(FixtureBench& b) {
  b.activity(Exec::MoveA).publish_after(3, c(Condition::AtA), true);
  b.activity(Exec::MoveB).publish_after(2, c(Condition::AtB), true);
  b.activity(Exec::ScanPart).sample_after(2, c(Condition::PartSeen), true);
  b.activity(Exec::Pick).finish_after(4);
  b.activity(Exec::Work).finish_after(3);
}

TEST(ExecutionMachine, ConfigurationIsCheckedAndStartNeedsEveryExecBound) {
  FixtureBench b;
  EXPECT_EQ(b.machine.start(), ConfigError::kUnbound);
  EXPECT_EQ(b.machine.mode(), MachineMode::kConfiguring);
  EXPECT_EQ(b.machine.bind_exec(6, b.activities[0], rtgen_rt::kNone), ConfigError::kBadIndex);
  EXPECT_EQ(b.machine.bind_exec(0, b.activities[0], kSlide), ConfigError::kNotConfigured);
  EXPECT_EQ(b.machine.add_job({0, 0, 1, 0, 0}), ConfigError::kUnbound);
  EXPECT_EQ(b.machine.add_job({9, 0, 1, 0, 0}), ConfigError::kBadIndex);
  rtgen_rt::ExecIndex slot = 0;
  EXPECT_EQ(b.machine.add_background(b.activities[0], rtgen_rt::kNone, slot), ConfigError::kFull);  // capacity 0
  EXPECT_EQ(b.machine.bind_sensor({5, 0, 0, rtgen_rt::Compare::kAbove, 0.0, 0.0}), ConfigError::kBadIndex);
  EXPECT_EQ(b.machine.set_overrun_condition(5), ConfigError::kBadIndex);
  b.tick();  // before start: nothing happens
  EXPECT_EQ(b.hal.writes(kSlide), 0U);
  EXPECT_EQ(b.machine.ticks(), 0U);
  ASSERT_EQ(b.configure(), ConfigError::kNone);
  ASSERT_EQ(b.machine.start(), ConfigError::kNone);
  EXPECT_EQ(b.machine.start(), ConfigError::kAlreadyStarted);
  EXPECT_EQ(b.machine.add_job({0, 0, 1, 0, 0}), ConfigError::kAlreadyStarted);
  EXPECT_EQ(b.machine.mode(), MachineMode::kRunning);
}

TEST(ExecutionMachine, ANominalRunEndsTerminatedWithDoneDeliveredAtTheNextReaction) {
  FixtureBench b;
  nominal(b);
  ASSERT_TRUE(b.start());
  b.run_until_stopped();
  EXPECT_EQ(b.machine.mode(), MachineMode::kTerminated);
  // A value published in tick t is VAL_c at the reaction of tick t+1; a step
  // returning kDone in tick t is DONE_x at the reaction of tick t+1.
  EXPECT_EQ(b.lifecycle(), (std::vector<std::string>{
                               "0:start:MoveA",   // AtA published at its 3rd step, tick 2
                               "3:kill:MoveA",    // kill before start: MoveB takes the slide
                               "3:start:MoveB",   // AtB at tick 4
                               "5:kill:MoveB",
                               "5:start:ScanPart",  // sample at tick 6
                               "7:kill:ScanPart",
                               "7:start:Pick",    // done at its 4th step: tick 10
                               "10:done:Pick",
                               "11:start:Work",   // DONE_Pick at tick 11
                               "13:done:Work",
                           }));
  EXPECT_EQ(b.machine.ticks(), 15U);  // tick 14: DONE_Work, terminated
  EXPECT_EQ(b.machine.reactions(), 15U);
  EXPECT_TRUE(b.machine.last_outputs().terminated);
  EXPECT_FALSE(b.machine.last_outputs().error);
}

TEST(ExecutionMachine, AfterTheEndNothingReactsAndEveryResourceHolds) {
  FixtureBench b;
  nominal(b);
  ASSERT_TRUE(b.start());
  b.run_until_stopped();
  ASSERT_TRUE(b.machine.stopped());
  const std::uint64_t reactions = b.machine.reactions();
  const std::uint32_t writes = b.hal.writes(kSlide);
  b.hal.joints(kSlide).position[0] = 0.45;  // pushed away after the end
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(b.tick().reacted);
  EXPECT_EQ(b.machine.reactions(), reactions);
  EXPECT_EQ(b.hal.writes(kSlide), writes + 10);  // the hold keeps being sent
  EXPECT_TRUE(b.machine.resources().holding(kSlide));
  EXPECT_TRUE(b.machine.resources().holding(kGripper));
  EXPECT_EQ(b.hal.command(kSlide).mode, CommandMode::kTorque);
  EXPECT_GT(b.hal.command(kSlide).value[0], 0.0);  // pulls back towards the held position
  EXPECT_EQ(b.hal.command(kGripper).mode, CommandMode::kHold);
  for (std::uint16_t i = 0; i < rtgen_rt_test::fixture::kExecCount; ++i) EXPECT_FALSE(b.machine.execs().running(i));
}

TEST(ExecutionMachine, ErrorAbortsTheApplicationKillsTheRunningExecAndHolds) {
  FixtureBench b;
  nominal(b);
  b.activity(Exec::Work) = ScriptedActivity(&b.journal, &b.hal, 105.0);
  b.activity(Exec::Work).publish_after(2, c(Condition::Fault), true);  // no termination
  ASSERT_TRUE(b.start());
  b.run_until_stopped();
  EXPECT_EQ(b.machine.mode(), MachineMode::kAborted);
  EXPECT_TRUE(b.machine.last_outputs().error);
  const std::vector<std::string> life = b.lifecycle();
  ASSERT_FALSE(life.empty());
  EXPECT_EQ(life.back(), "13:kill:Work");  // Fault published at tick 12: ERROR at tick 13
  EXPECT_TRUE(b.machine.resources().holding(kSlide));
  EXPECT_EQ(b.machine.resources().owner(kSlide), rtgen_rt::kNone);
  const std::uint32_t steps = b.activity(Exec::Work).steps();
  for (int i = 0; i < 5; ++i) b.tick();
  EXPECT_EQ(b.activity(Exec::Work).steps(), steps);  // no job runs after the stop
}

TEST(ExecutionMachine, ResourceHandOverAndVisceralHoldDuringAHandler) {
  FixtureBench b;
  nominal(b);
  b.activity(Exec::MoveB) = ScriptedActivity(&b.journal, &b.hal, 101.0);
  b.activity(Exec::MoveB).publish_after(2, c(Condition::Blocked), true);  // type-2 observer fires
  b.activity(Exec::Replan).silent().finish_after(3);
  ASSERT_TRUE(b.start());
  std::vector<double> slide_tag;        // value[0] of the slide's command, per tick
  std::vector<bool> slide_held;
  for (Tick t = 0; t < 16 && !b.machine.stopped(); ++t) {
    if (t == 6) b.hal.joints(kSlide).position[0] = 0.48;  // the slide sags while nobody drives it
    b.tick();
    slide_held.push_back(b.machine.resources().holding(kSlide));
    slide_tag.push_back(b.hal.command(kSlide).mode == CommandMode::kVelocity ? b.hal.command(kSlide).value[0] : -1.0);
  }
  EXPECT_EQ(b.lifecycle(), (std::vector<std::string>{"0:start:MoveA", "3:kill:MoveA", "3:start:MoveB",
                                                     "5:kill:MoveB", "5:start:Replan", "7:done:Replan",
                                                     "8:start:ScanPart", "10:kill:ScanPart", "10:start:Pick",
                                                     "13:done:Pick", "14:start:Work"}));
  // MoveA drives ticks 0-2, MoveB ticks 3-4 (no hold at the hand-over in tick 3),
  // nobody from tick 5 to 13: the slide holds; Work drives from tick 14.
  const std::vector<double> expected_tag = {100, 100, 100, 101, 101, -1, -1, -1, -1, -1, -1, -1, -1, -1, 105, 105};
  EXPECT_EQ(slide_tag, expected_tag);
  for (Tick t = 5; t < 14; ++t) EXPECT_TRUE(slide_held[t]) << t;
  // Held at the position measured in tick 5, not where it sagged to.
  EXPECT_DOUBLE_EQ(b.machine.resources().slot(kSlide).hold.target(0), 0.5);
  EXPECT_FALSE(b.machine.resources().holding(kSlide));
}

TEST(ExecutionMachine, HoldTorqueIsThePdOnTheHeldPosition) {
  FixtureBench b;
  b.activity(Exec::MoveA).publish_after(1, c(Condition::AtA), true);
  b.activity(Exec::MoveB) = ScriptedActivity(&b.journal, &b.hal, 101.0);
  b.activity(Exec::MoveB).publish_after(1, c(Condition::Blocked), true);
  ASSERT_TRUE(b.start());  // Replan never ends: the slide holds for good
  for (int i = 0; i < 4; ++i) b.tick();
  ASSERT_TRUE(b.machine.resources().holding(kSlide));
  b.hal.joints(kSlide).position[0] = 0.49;
  b.hal.joints(kSlide).velocity[0] = -0.2;
  b.tick();
  EXPECT_EQ(b.hal.command(kSlide).mode, CommandMode::kTorque);
  EXPECT_NEAR(b.hal.command(kSlide).value[0], 200.0 * 0.01 + 20.0 * 0.2, 1e-12);
}

TEST(ExecutionMachine, AnExpensiveConditionWaitsForAFreshSampleNotALevel) {
  for (const bool as_sample : {false, true}) {
    FixtureBench b;
    nominal(b);
    b.activity(Exec::MoveA).on_start(c(Condition::PartSeen), false);  // the value is already known: false
    b.activity(Exec::ScanPart) = ScriptedActivity(&b.journal, &b.hal, 104.0);
    if (as_sample) {
      b.activity(Exec::ScanPart).silent().sample_after(2, c(Condition::PartSeen), false);
    } else {
      b.activity(Exec::ScanPart).silent().publish_after(2, c(Condition::PartSeen), false);
    }
    ASSERT_TRUE(b.start());
    for (int i = 0; i < 40 && !b.machine.stopped(); ++i) b.tick();
    if (as_sample) {  // a new value (false): COND takes NOTHING, Work runs and ends
      EXPECT_EQ(b.machine.mode(), MachineMode::kTerminated);
      EXPECT_EQ(b.activity(Exec::Pick).starts(), 0U);
      EXPECT_EQ(b.activity(Exec::Work).starts(), 1U);
    } else {  // an unchanged level is no VAL_PartSeen: the sensor procedure is still awaited
      EXPECT_EQ(b.machine.mode(), MachineMode::kRunning);
      EXPECT_TRUE(b.machine.execs().running(x(Exec::ScanPart)));
      EXPECT_EQ(b.activity(Exec::Work).starts(), 0U);
    }
  }
}

TEST(ExecutionMachine, ClockDrivenReactsEveryTickEventDrivenOnlyOnEvents) {
  FixtureBench clock(EventPolicy::kClockDriven);
  FixtureBench event(EventPolicy::kEventDriven);
  nominal(clock);
  nominal(event);
  ASSERT_TRUE(clock.start());
  ASSERT_TRUE(event.start());
  std::vector<Tick> event_reactions;
  for (Tick t = 0; t < 30; ++t) {
    EXPECT_TRUE(clock.tick().reacted || clock.machine.stopped());
    if (event.tick().reacted) event_reactions.push_back(t);
  }
  EXPECT_EQ(clock.machine.mode(), MachineMode::kTerminated);
  EXPECT_EQ(event.machine.mode(), MachineMode::kTerminated);
  // Boot, then the ticks with a VAL_c or a DONE_x pending.
  EXPECT_EQ(event_reactions, (std::vector<Tick>{0, 3, 5, 7, 11, 14}));
  EXPECT_EQ(clock.machine.reactions(), 15U);
  EXPECT_EQ(event.machine.reactions(), 6U);
  EXPECT_EQ(event.lifecycle(), clock.lifecycle());  // same plan behaviour here
  EXPECT_EQ(event.activity(Exec::Pick).steps(), 4U);  // jobs ran in the ticks without reaction
}

TEST(ExecutionMachine, StopRequestIsAnInputEvent) {
  FixtureBench b(EventPolicy::kEventDriven);
  ASSERT_TRUE(b.start());  // MoveA never reaches AtA
  for (int i = 0; i < 5; ++i) b.tick();
  EXPECT_EQ(b.machine.reactions(), 1U);
  b.machine.request_stop();
  EXPECT_TRUE(b.tick().reacted);  // no loop in this plan: STOP changes nothing else
  EXPECT_FALSE(b.tick().reacted);
}

TEST(ExecutionMachine, EmergencyStopKillsEveryRunningExecAtOnce) {
  FixtureBench b(EventPolicy::kEventDriven);
  ASSERT_TRUE(b.start());  // MoveA runs and never reaches AtA
  for (int i = 0; i < 5; ++i) b.tick();
  const rtgen_rt::ExecSlot& move = b.machine.execs().slot(rtgen_rt::index_of(Exec::MoveA));
  ASSERT_EQ(move.status, rtgen_rt::ExecStatus::kRunning);
  b.machine.emergency_stop();  // no reaction needed: the machine stops between ticks
  EXPECT_EQ(b.machine.mode(), MachineMode::kAborted);
  EXPECT_EQ(move.status, rtgen_rt::ExecStatus::kIdle);
  EXPECT_EQ(move.kills, 1U);
  EXPECT_FALSE(b.tick().reacted);  // stopped: resources hold, the automaton no longer reacts
  b.machine.emergency_stop();      // a second call changes nothing
  EXPECT_EQ(move.kills, 1U);
}

TEST(ExecutionMachine, LateAndLongTicksAreOverrunsAndTheOverrunConditionReachesThePlan) {
  FixtureBench b;
  nominal(b);
  b.activity(Exec::Work) = ScriptedActivity(&b.journal, &b.hal, 105.0);  // Work never ends by itself
  ASSERT_EQ(b.configure(), ConfigError::kNone);
  ASSERT_EQ(b.machine.set_overrun_condition(c(Condition::Fault)), ConfigError::kNone);
  ASSERT_EQ(b.machine.start(), ConfigError::kNone);
  for (int i = 0; i < 13; ++i) b.tick();  // Work runs from tick 11
  EXPECT_EQ(b.machine.overruns().total(), 0U);
  b.hal.advance(kPeriod / 10 + 1);  // tick 13 starts late
  // The late start is detected before the inputs are collected: VAL_Fault (the
  // overrun condition) is in tick 13's own event, and Work's error aborts the plan.
  EXPECT_TRUE(b.tick().reacted);
  EXPECT_EQ(b.machine.overruns().late_ticks(), 1U);
  EXPECT_EQ(b.machine.overruns().last_kind(), rtgen_rt::OverrunKind::kLateTick);
  EXPECT_EQ(b.machine.overruns().last_tick(), 13U);
  EXPECT_EQ(b.machine.overruns().last_amount(), kPeriod / 10 + 1);
  EXPECT_TRUE(b.machine.overruns().flagged());
  EXPECT_EQ(b.machine.mode(), MachineMode::kAborted);
  EXPECT_TRUE(b.machine.last_outputs().error);
}

// A law that takes longer than the base period (the HAL clock moves during its step).
class SlowLaw final : public rtgen_rt::Activity {
 public:
  explicit SlowLaw(TestHal& hal) : hal_(hal) {}
  void start(rtgen_rt::ActivityContext&) override {}
  rtgen_rt::StepResult step(std::uint16_t, rtgen_rt::ActivityContext&) override {
    hal_.advance(kPeriod + 1);
    return rtgen_rt::StepResult::kRunning;
  }
  void kill(rtgen_rt::ActivityContext&) override {}

 private:
  TestHal& hal_;
};

TEST(ExecutionMachine, ATickLongerThanTheBasePeriodIsALongTick) {
  FixtureBench b;
  SlowLaw slow(b.hal);
  b.bound[x(Exec::MoveA)] = &slow;
  ASSERT_TRUE(b.start());
  b.machine.tick();  // no advance by the bench: only the law moves the clock
  EXPECT_EQ(b.machine.overruns().long_ticks(), 1U);
  EXPECT_EQ(b.machine.overruns().late_ticks(), 0U);
  EXPECT_EQ(b.machine.overruns().last_kind(), rtgen_rt::OverrunKind::kLongTick);
  EXPECT_TRUE(b.machine.overruns().flagged());
  b.machine.acknowledge_overrun();
  EXPECT_FALSE(b.machine.overruns().flagged());
  b.machine.tick();  // tick 1 starts at t0 + period + 1: late by 1 ns, within tolerance; long again
  EXPECT_EQ(b.machine.overruns().late_ticks(), 0U);
  EXPECT_EQ(b.machine.overruns().long_ticks(), 2U);
}

}  // namespace
