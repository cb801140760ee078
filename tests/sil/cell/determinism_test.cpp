//===- determinism_test.cpp - Same commands, same run; the cost of a step --===//
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cell_test_support.hpp"

namespace {

using namespace rtgen_sil_test;

/// 3000 steps of the whole cell: both arms on the model's gravity plus a PD
/// around a slowly moving set-point, the belt carrying the parts, the gripper
/// opened once. `variant` perturbs the commands.
std::uint64_t scripted_run(rtgen_sil::CellModel& cell, double variant, std::vector<std::uint64_t>* checkpoints) {
  const Vec6 qa = joint_positions(cell, kRobotA), qb = joint_positions(cell, kRobotB);
  command_belt(cell, 0.1);
  for (int k = 0; k < 3000; ++k) {
    const double t = cell.time_s();
    for (std::size_t arm : {kRobotA, kRobotB}) {
      const Vec6 q = joint_positions(cell, arm), qd = joint_velocities(cell, arm);
      Vec6 target = arm == kRobotA ? qa : qb;
      for (int i = 0; i < 6; ++i) target[i] += 0.2 * std::sin(2.0 * t + 0.5 * i) + variant;
      command_torque(cell, arm, model_gravity(q) + 200.0 * (target - q) - 20.0 * qd);
    }
    if (k == 1500) command_gripper(cell, 1.0);
    cell.step();
    if (checkpoints != nullptr && k % 500 == 499) checkpoints->push_back(cell.state_digest());
  }
  return cell.state_digest();
}

TEST(CellDeterminism, TwoRunsWithTheSameCommandsAreBitIdentical) {
  auto a = load_or_die(cell43_layout_path());
  auto b = load_or_die(cell43_layout_path());
  EXPECT_EQ(a->state_digest(), b->state_digest());
  std::vector<std::uint64_t> da, db;
  const std::uint64_t end_a = scripted_run(*a, 0.0, &da);
  const std::uint64_t end_b = scripted_run(*b, 0.0, &db);
  EXPECT_EQ(end_a, end_b);
  EXPECT_EQ(da, db);
  EXPECT_EQ(a->take_events().size(), b->take_events().size());
  // And the digest does see a difference.
  auto c = load_or_die(cell43_layout_path());
  EXPECT_NE(scripted_run(*c, 1e-9, nullptr), end_a);
}

/// Best of 3 runs of `steps` steps (the machine may be busy), arms on gravity + PD.
double microseconds_per_step(rtgen_sil::CellModel& cell, int steps) {
  const Vec6 qa = joint_positions(cell, kRobotA), qb = joint_positions(cell, kRobotB);
  double best = 1e9;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      for (std::size_t arm : {kRobotA, kRobotB}) {
        const Vec6 q = joint_positions(cell, arm), qd = joint_velocities(cell, arm);
        command_torque(cell, arm, model_gravity(q) + 200.0 * ((arm == kRobotA ? qa : qb) - q) - 20.0 * qd);
      }
      cell.step();
    }
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::micro>(stop - start).count() / steps);
  }
  return best;
}

TEST(CellPerformance, MicrosecondsPerStep) {
  auto no_parts = load_or_die(write_variant("perf_no_parts.yaml", {{"count: 4", "count: 0"}}));
  const double arms = microseconds_per_step(*no_parts, 500);

  auto travelling = load_or_die(cell43_layout_path());
  command_belt(*travelling, 0.1);
  const double moving = microseconds_per_step(*travelling, 500);  // 1.5 s: no part has arrived

  // The cell between two belt runs: three parts resting on the stopped belt, one
  // on the LeftHand (put there by hand).
  auto resting = load_or_die(cell43_layout_path());
  command_belt(*resting, 0.1);
  step_until(*resting, 5.0, [&] { return resting->sensor_value(kBeltAEndCell) < 0.5; });
  command_belt(*resting, 0.0);
  Vec6 q = joint_positions(*resting, kRobotA);
  const Eigen::Vector3d part1 = Eigen::Map<const Eigen::Vector3d>(resting->parts()[0].position.data());
  solve_ik(base_pose(*resting, kRobotA).inverse() * part1, q);
  set_joints(*resting, kRobotA, q);  // takes part1
  resting->step();
  Vec6 over_lh = q;
  solve_ik(Eigen::Vector3d(0.40, 0.35, 0.15), over_lh);
  set_joints(*resting, kRobotA, over_lh);
  command_hold(*resting, kRobotA, over_lh);
  command_gripper(*resting, 1.0);
  for (int k = 0; k < 500; ++k) resting->step();
  EXPECT_EQ(resting->parts()[0].location, "LeftHand");
  const double nominal = microseconds_per_step(*resting, 500);

  auto queued = load_or_die(cell43_layout_path());
  command_belt(*queued, 0.3);
  for (int k = 0; k < 4000; ++k) queued->step();  // the parts queue against the end stop, belt running
  const double queue = microseconds_per_step(*queued, 200);
  std::printf("step(): %.1f us 2 arms alone; %.1f us + 4 parts travelling on the belt; %.1f us + 3 parts resting "
              "on the stopped belt and 1 on the LeftHand; %.1f us + 4 parts queued on the running belt\n",
              arms, moving, nominal, queue);
  EXPECT_LT(nominal, 1000.0);  // a regression guard only: the figures are in docs/sil-cell.md
}

}  // namespace
