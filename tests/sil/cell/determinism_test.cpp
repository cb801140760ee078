//===- determinism_test.cpp - Same commands, same run ---------------------===//
//
// (The cost of a step is measured in bench/sil_cell_step_bench.cpp.)
#include <gtest/gtest.h>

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

}  // namespace
