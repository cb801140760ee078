//===- brake_state_test.cpp - brake_state: one record per change and step -===//
//
// The cell reports an arm's brakes as brake_state events (docs/sil-cell.md,
// "Events and parts"): only a state that differs from the previous step's, at
// most once per arm and step, nothing at load. Before, the cell wrote
// "engaged" at load and "released" at the first command of tick 0, a flip-flop
// the log tools had to hide; these tests fail if it comes back.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cell_test_support.hpp"

namespace {

using namespace rtgen_sil_test;

/// (tick, detail) of the brake_state events of `arm`.
std::vector<std::pair<std::uint64_t, std::string>> brake_states(const std::vector<rtgen_sil::CellEvent>& events,
                                                                const std::string& arm) {
  std::vector<std::pair<std::uint64_t, std::string>> out;
  for (const rtgen_sil::CellEvent& e : events) {
    if (e.kind == "brake_state" && e.where == arm) out.emplace_back(e.tick, e.detail);
  }
  return out;
}

using States = std::vector<std::pair<std::uint64_t, std::string>>;

void hold_both(rtgen_sil::CellModel& cell) {
  for (std::size_t arm : {kRobotA, kRobotB}) command_hold(cell, arm, joint_positions(cell, arm));
}

TEST(CellBrakeState, NothingAtLoadThoughTheArmsStartBraked) {
  auto cell = load_or_die(cell43_layout_path());
  EXPECT_TRUE(cell->brakes_engaged(kRobotA));
  EXPECT_TRUE(cell->brakes_engaged(kRobotB));
  const std::vector<rtgen_sil::CellEvent> events = cell->take_events();
  EXPECT_EQ(brake_states(events, "RobotA"), States{});
  EXPECT_EQ(brake_states(events, "RobotB"), States{});
  // Never commanded: still braked after steps, and still nothing to report.
  for (int k = 0; k < 5; ++k) cell->step();
  EXPECT_EQ(brake_states(cell->take_events(), "RobotA"), States{});
}

TEST(CellBrakeState, TheFirstCommandReleasesOncePerArm) {
  auto cell = load_or_die(cell43_layout_path());
  for (int k = 0; k < 20; ++k) {  // the firmware commands every tick, from tick 0
    hold_both(*cell);
    cell->step();
  }
  const std::vector<rtgen_sil::CellEvent> events = cell->take_events();
  EXPECT_EQ(brake_states(events, "RobotA"), (States{{0U, "released"}}));
  EXPECT_EQ(brake_states(events, "RobotB"), (States{{0U, "released"}}));
}

TEST(CellBrakeState, AFlipAndBackBetweenTwoStepsIsNoChange) {
  auto cell = load_or_die(cell43_layout_path());
  hold_both(*cell);
  cell->step();
  cell->take_events();
  // Braked and released again before the next step: that step runs released.
  cell->clear_command(kRobotA);
  command_hold(*cell, kRobotA, joint_positions(*cell, kRobotA));
  cell->engage_brakes();
  cell->release_brakes();
  cell->step();
  EXPECT_EQ(brake_states(cell->take_events(), "RobotA"), States{});
  // Released and braked again (RobotB, never commanded since): it runs braked.
  auto fresh = load_or_die(cell43_layout_path());
  command_hold(*fresh, kRobotB, joint_positions(*fresh, kRobotB));
  fresh->clear_command(kRobotB);
  fresh->step();
  EXPECT_EQ(brake_states(fresh->take_events(), "RobotB"), States{});
  EXPECT_TRUE(fresh->brakes_engaged(kRobotB));
}

TEST(CellBrakeState, EachChangeOnceAtTheTickOfItsCause) {
  auto cell = load_or_die(cell43_layout_path());
  hold_both(*cell);
  for (int k = 0; k < 10; ++k) cell->step();  // ticks 0..9 released, commands in force
  cell->clear_command(kRobotA);               // the lost link, at tick 10
  for (int k = 0; k < 10; ++k) cell->step();
  command_hold(*cell, kRobotA, joint_positions(*cell, kRobotA));  // back at tick 20
  cell->engage_brakes();                                          // latched at tick 20 too
  for (int k = 0; k < 10; ++k) cell->step();
  cell->release_brakes();  // tick 30: the command of tick 20 is still in force
  cell->step();
  const std::vector<rtgen_sil::CellEvent> events = cell->take_events();
  EXPECT_EQ(brake_states(events, "RobotA"), (States{{0U, "released"}, {10U, "engaged"}, {30U, "released"}}));
  EXPECT_EQ(brake_states(events, "RobotB"), (States{{0U, "released"}, {20U, "engaged"}, {30U, "released"}}));
}

}  // namespace
