//===- belt_test.cpp - The conveyor and its photocell ---------------------===//
#include <gtest/gtest.h>

#include <cstdio>

#include "cell_test_support.hpp"

namespace {

using namespace rtgen_sil_test;

// cell43: part1's centre 0.25 m before the discharge end, 0.04 m long, the beam
// 0.002 m before the end: its leading face reaches the beam after 0.228 m.
constexpr double kDistanceToBeam = 0.25 - 0.02 - 0.002;

TEST(CellBelt, CarriesTheFirstPartToThePhotocellAtItsSpeed) {
  auto cell = load_or_die(cell43_layout_path());
  cell->take_events();
  for (double speed : {0.1}) {
    command_belt(*cell, speed);
    const double t = step_until(*cell, 5.0, [&] { return cell->sensor_value(kBeltAEndCell) < 0.5; });
    std::printf("belt at %.2f m/s: BeltA_end_cell -> 0 after %.3f s (distance / speed = %.3f s)\n", speed, t,
                kDistanceToBeam / speed);
    ASSERT_GT(t, 0.0);
    EXPECT_NEAR(t, kDistanceToBeam / speed, 0.03);  // the part needs ~15 ms to reach the belt's speed
  }
  bool arrived = false;
  for (const rtgen_sil::CellEvent& e : cell->take_events()) {
    if (e.kind == "part_arrived") {
      EXPECT_EQ(e.part, "part1");
      EXPECT_EQ(e.where, "BeltA");
      EXPECT_EQ(e.detail, "BeltA_end_cell");
      EXPECT_EQ(e.tick, cell->tick());
      arrived = true;
    }
  }
  EXPECT_TRUE(arrived);
  EXPECT_EQ(cell->sensor_raw(kBeltAEndCell), 0.0);
  rtgen_rt::JointState belt;
  cell->read_joints(kBeltA, belt);
  EXPECT_DOUBLE_EQ(belt.velocity[0], 0.1);
  EXPECT_NEAR(belt.position[0], 0.1 * cell->time_s(), 1e-9);

  // Stopped: the part stays where it is (the firmware's BeltAcontrol ends here).
  command_belt(*cell, 0.0);
  for (int k = 0; k < 20; ++k) cell->step();  // the part stops on the belt's friction
  const auto before = cell->parts()[0].position;
  for (int k = 0; k < 1000; ++k) cell->step();
  const auto after = cell->parts()[0].position;
  EXPECT_NEAR(after[0], before[0], 1e-4);
  EXPECT_NEAR(after[1], before[1], 1e-4);
  EXPECT_EQ(cell->sensor_value(kBeltAEndCell), 0.0);
  EXPECT_EQ(cell->parts()[0].location, "BeltA");
  // Where RobotA's grasp goal is (tasks.yaml RAgripOnBeltA: [0.45, -0.35, 0.02] in
  // RobotA's base frame): within its grasp tolerance.
  const Eigen::Vector3d goal = base_pose(*cell, kRobotA) * Eigen::Vector3d(0.45, -0.35, 0.02);
  const Eigen::Vector3d part(after[0], after[1], after[2]);
  std::printf("part1 stopped %.1f mm from RobotA's grasp goal\n", 1e3 * (part - goal).norm());
  EXPECT_LT((part - goal).norm(), 0.003);
  cell->read_joints(kBeltA, belt);
  EXPECT_EQ(belt.velocity[0], 0.0);
}

TEST(CellBelt, TheEndStopKeepsPartsOnTheBeltAndTheyQueue) {
  auto cell = load_or_die(cell43_layout_path());
  command_belt(*cell, 0.2);
  for (int k = 0; k < 6000; ++k) cell->step();  // 6 s at 0.2 m/s: every part has reached the queue
  const std::vector<rtgen_sil::PartStatus> parts = cell->parts();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(parts[i].location, "BeltA") << parts[i].id;
    EXPECT_NEAR(parts[i].position[1], -0.35, 0.01) << parts[i].id;
    // Queued against the end stop at x = 0.47, 0.04 m each.
    EXPECT_NEAR(parts[i].position[0], 0.45 - 0.04 * static_cast<double>(i), 0.004) << parts[i].id;
  }
  EXPECT_EQ(cell->sensor_value(kBeltAEndCell), 0.0);
}

TEST(CellBelt, SpeedIsScaledAndBoundedAndHoldStops) {
  auto cell = load_or_die(cell43_layout_path());
  rtgen_rt::JointState belt;
  command_belt(*cell, 3.0);
  cell->read_joints(kBeltA, belt);
  EXPECT_DOUBLE_EQ(belt.velocity[0], 0.5);  // max_speed
  command_belt(*cell, -0.1);
  cell->read_joints(kBeltA, belt);
  EXPECT_DOUBLE_EQ(belt.velocity[0], -0.1);
  rtgen_rt::ActuatorCommand hold;
  hold.mode = rtgen_rt::CommandMode::kHold;
  hold.axis_count = 1;
  cell->set_command(kBeltA, hold);
  cell->read_joints(kBeltA, belt);
  EXPECT_EQ(belt.velocity[0], 0.0);
  command_belt(*cell, 0.1);
  cell->clear_command(kBeltA);  // the link is lost: the belt stops
  cell->read_joints(kBeltA, belt);
  EXPECT_EQ(belt.velocity[0], 0.0);
  rtgen_rt::ActuatorCommand torque;
  torque.mode = rtgen_rt::CommandMode::kTorque;
  torque.axis_count = 1;
  EXPECT_THROW(cell->set_command(kBeltA, torque), std::invalid_argument);
  EXPECT_THROW(cell->set_command(9, torque), std::out_of_range);
}

}  // namespace
