//===- faults_test.cpp - Fault injection and the brakes -------------------===//
#include <gtest/gtest.h>

#include <cstdio>

#include "cell_test_support.hpp"

namespace {

using namespace rtgen_sil_test;

std::size_t count(const std::vector<rtgen_sil::CellEvent>& events, const std::string& kind,
                  const std::string& where = "") {
  std::size_t n = 0;
  for (const rtgen_sil::CellEvent& e : events) n += e.kind == kind && (where.empty() || e.where == where);
  return n;
}

TEST(CellFaults, AStuckPhotocellHidesTheArrivingPart) {
  auto cell = load_or_die(cell43_layout_path());
  cell->take_events();
  cell->stick_sensor("BeltA_end_cell", 1.0);
  command_belt(*cell, 0.1);
  for (int k = 0; k < 3000; ++k) cell->step();  // part1 cuts the beam at 2.25 s
  EXPECT_EQ(cell->sensor_value(kBeltAEndCell), 1.0);
  EXPECT_EQ(cell->sensor_raw(kBeltAEndCell), 0.0);
  const std::vector<rtgen_sil::CellEvent> events = cell->take_events();
  EXPECT_EQ(count(events, "fault_injected"), 1U);
  EXPECT_EQ(count(events, "part_arrived"), 1U);  // the cell still logs what really happened
  cell->unstick_sensor("BeltA_end_cell");
  EXPECT_EQ(cell->sensor_value(kBeltAEndCell), 0.0);
  EXPECT_THROW(cell->stick_sensor("no_such_sensor", 0.0), std::invalid_argument);
}

TEST(CellFaults, ARemovedPartNeverArrives) {
  auto cell = load_or_die(cell43_layout_path());
  cell->remove_part("part1");
  EXPECT_EQ(cell->parts()[0].location, "removed");
  command_belt(*cell, 0.1);
  const double t = step_until(*cell, 6.0, [&] { return cell->sensor_value(kBeltAEndCell) < 0.5; });
  // part2 arrives instead: 0.18 m further back.
  EXPECT_NEAR(t, (0.25 + 0.18 - 0.02 - 0.002) / 0.1, 0.03);
  for (const rtgen_sil::CellEvent& e : cell->take_events()) {
    if (e.kind == "part_arrived") {
      EXPECT_EQ(e.part, "part2");
    }
  }
  EXPECT_EQ(cell->parts()[0].location, "removed");
  EXPECT_THROW(cell->remove_part("part9"), std::invalid_argument);
}

TEST(CellFaults, AnObstacleOnTheBeltStopsTheParts) {
  auto cell = load_or_die(cell43_layout_path());
  const double top = cell->layout().conveyors[0].top;
  rtgen_sil::WorldBox box;
  box.name = "carton";
  box.center = {0.35, -0.35, top + 0.025};
  box.size = {0.02, 0.2, 0.05};
  cell->add_obstacle(box);
  command_belt(*cell, 0.1);
  for (int k = 0; k < 5000; ++k) cell->step();
  EXPECT_EQ(cell->sensor_value(kBeltAEndCell), 1.0);  // nothing reaches the beam
  const rtgen_sil::PartStatus part1 = cell->parts()[0];
  EXPECT_NEAR(part1.position[0], 0.35 - 0.01 - 0.02, 0.003);
  EXPECT_EQ(part1.location, "BeltA");
  bool logged = false;
  for (const rtgen_sil::CellEvent& e : cell->take_events()) logged = logged || (e.kind == "fault_injected" && e.where == "carton");
  EXPECT_TRUE(logged);
}

TEST(CellFaults, AnObstacleStopsTheArm) {
  auto cell = load_or_die(cell43_layout_path());
  const Eigen::Isometry3d base = base_pose(*cell, kRobotA);
  const Eigen::Vector3d below = base * Eigen::Vector3d(0.45, -0.35, 0.03);
  cell->add_obstacle(std::array<double, 6>{below.x(), below.y(), below.z(), 0.08, 0.08, 0.04});  // top at 0.05
  cell->take_events();
  command_hold(*cell, kRobotB, joint_positions(*cell, kRobotB));
  drive_line(*cell, kRobotA, Eigen::Vector3d(0.45, -0.35, 0.02), 1.5, 0.5);
  const double wrist_z = cell->tool_point(kRobotA)[2] - base.translation().z();
  std::printf("wrist stopped at %.4f m (goal 0.02, obstacle top 0.05, link radius 0.04); %zu contacts\n", wrist_z,
              cell->obstacle_contacts(kRobotA));
  EXPECT_GT(wrist_z, 0.05 + 0.04 - 0.005);
  EXPECT_GT(cell->obstacle_contacts(kRobotA), 0U);
  const std::vector<rtgen_sil::CellEvent> events = cell->take_events();
  EXPECT_EQ(count(events, "arm_contact", "RobotA"), 1U);
  EXPECT_EQ(count(events, "part_grasped"), 0U);
}

TEST(CellFaults, APushDeflectsAHeldArmWhichComesBack) {
  auto cell = load_or_die(cell43_layout_path());
  const Vec6 q0 = joint_positions(*cell, kRobotA);
  double peak = 0.0;
  for (int k = 0; k < 1500; ++k) {
    if (k == 100) cell->push_joint(kRobotA, 0, 30.0, 0.2);
    const Vec6 q = joint_positions(*cell, kRobotA), qd = joint_velocities(*cell, kRobotA);
    command_torque(*cell, kRobotA, model_gravity(q) + 200.0 * (q0 - q) - 40.0 * qd);
    cell->step();
    peak = std::max(peak, joint_positions(*cell, kRobotA)[0] - q0[0]);
  }
  std::printf("30 N m on the waist for 0.2 s: peak deflection %.3f rad\n", peak);
  EXPECT_GT(peak, 0.05);
  EXPECT_LT((joint_positions(*cell, kRobotA) - q0).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_EQ(count(cell->take_events(), "fault_injected", "RobotA"), 1U);
}

TEST(CellFaults, BrakesLockTheArmsAgainstTorqueCommands) {
  auto cell = load_or_die(cell43_layout_path());
  const Vec6 q0 = joint_positions(*cell, kRobotA);
  Vec6 tau = model_gravity(q0);
  tau[0] += 20.0;  // would turn the waist
  command_torque(*cell, kRobotA, tau);
  EXPECT_FALSE(cell->brakes_engaged(kRobotA));
  cell->engage_brakes();
  EXPECT_TRUE(cell->brakes_engaged(kRobotA));
  EXPECT_TRUE(cell->brakes_engaged(kRobotB));
  for (int k = 0; k < 500; ++k) cell->step();
  EXPECT_LT((joint_positions(*cell, kRobotA) - q0).cwiseAbs().maxCoeff(), 1e-4);
  std::vector<rtgen_sil::CellEvent> events = cell->take_events();
  // Commanded and latched before the first step: it never ran released.
  EXPECT_EQ(count(events, "brake_state", "RobotA"), 0U);
  cell->release_brakes();
  EXPECT_FALSE(cell->brakes_engaged(kRobotA));
  EXPECT_TRUE(cell->brakes_engaged(kRobotB));  // never commanded
  for (int k = 0; k < 200; ++k) cell->step();
  EXPECT_GT(joint_positions(*cell, kRobotA)[0] - q0[0], 0.01);
  events = cell->take_events();
  EXPECT_EQ(count(events, "brake_state", "RobotA"), 1U);  // released, at the step after release_brakes()
  EXPECT_EQ(count(events, "brake_state", "RobotB"), 0U);
}

TEST(CellFaults, ALostLinkBrakesTheArmAndStopsTheBelt) {
  auto cell = load_or_die(cell43_layout_path());
  // Never commanded: braked, still under gravity.
  const Vec6 q0 = joint_positions(*cell, kRobotA);
  for (int k = 0; k < 1000; ++k) cell->step();
  EXPECT_LT((joint_positions(*cell, kRobotA) - q0).cwiseAbs().maxCoeff(), 1e-4);
  // Commanded, then the link is lost.
  command_torque(*cell, kRobotA, model_gravity(joint_positions(*cell, kRobotA)));
  command_belt(*cell, 0.1);
  for (int k = 0; k < 100; ++k) cell->step();
  cell->take_events();
  cell->clear_command(kRobotA);
  cell->clear_command(kBeltA);
  const Vec6 q1 = joint_positions(*cell, kRobotA);
  for (int k = 0; k < 1000; ++k) cell->step();
  EXPECT_LT((joint_positions(*cell, kRobotA) - q1).cwiseAbs().maxCoeff(), 1e-4);
  rtgen_rt::JointState belt;
  cell->read_joints(kBeltA, belt);
  EXPECT_EQ(belt.velocity[0], 0.0);
  std::size_t engaged = 0;
  for (const rtgen_sil::CellEvent& e : cell->take_events()) {
    engaged += e.kind == "brake_state" && e.where == "RobotA" && e.detail == "engaged";
  }
  EXPECT_EQ(engaged, 1U);
}

TEST(CellFaults, MalformedCommandsAreRejected) {
  auto cell = load_or_die(cell43_layout_path());
  rtgen_rt::ActuatorCommand c;
  c.mode = rtgen_rt::CommandMode::kTorque;
  c.axis_count = 5;
  EXPECT_THROW(cell->set_command(kRobotA, c), std::invalid_argument);
  c.axis_count = 6;
  c.value[2] = std::nan("");
  EXPECT_THROW(cell->set_command(kRobotA, c), std::invalid_argument);
  c.mode = rtgen_rt::CommandMode::kVelocity;
  c.value[2] = 0.0;
  c.axis_count = 1;
  EXPECT_THROW(cell->set_command(kRAgripper, c), std::invalid_argument);
  EXPECT_THROW(cell->push_joint(kBeltA, 0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(cell->push_joint(kRobotA, 6, 1.0, 1.0), std::out_of_range);
}

}  // namespace
