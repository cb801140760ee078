//===- layout_geometry_test.cpp - cell43.yaml agrees with tasks.yaml -------===//
//
// The task poses of plans/cell43/tasks.yaml are in each arm's base frame; the
// layout places the arms and the cell's objects. Read both (the spec with the
// generator's loader) and check that every pose lands where the layout says the
// part will be: on the belt's end, over and on the LeftHand, at the place.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cstdio>

#include "cell_test_support.hpp"
#include "rtgen/spec/task_spec_loader.hpp"

namespace {

using namespace rtgen_sil_test;

class Cell43Geometry : public ::testing::Test {
 protected:
  void SetUp() override {
    cell_ = load_or_die(cell43_layout_path());
    const std::string path = source_path("plans/cell43/tasks.yaml");
    rtgen::DiagEngine diags(sources_);
    const rtgen::FileId file = *sources_.load_file(path);
    tasks_ = *rtgen::load_task_spec(sources_, file, diags);
    ASSERT_FALSE(diags.has_errors());
  }
  /// A task's goal position (wrist centre) in the world.
  Eigen::Vector3d goal(const std::string& task, std::size_t arm) const {
    const rtgen::TaskSpec* spec = tasks_.find_task(task);
    EXPECT_NE(spec, nullptr) << task;
    const double* p = spec->control->task_function.pose->position;
    return base_pose(*cell_, arm) * Eigen::Vector3d(p[0], p[1], p[2]);
  }
  rtgen::SourceManager sources_;
  rtgen::TaskModel tasks_;
  std::unique_ptr<rtgen_sil::CellModel> cell_;
};

TEST_F(Cell43Geometry, TaskPosesMeetTheCell) {
  const rtgen_sil::CellLayout& L = cell_->layout();
  const double half = 0.5 * L.parts[0].size[2];
  const rtgen_sil::ConveyorLayout& belt = L.conveyors[0];
  const Eigen::Vector3d belt_end(belt.to[0], belt.to[1], belt.top);
  const Eigen::Vector3d dir = (belt_end - Eigen::Vector3d(belt.from[0], belt.from[1], belt.top)).normalized();
  // A part resting against the end stop.
  const Eigen::Vector3d at_end = belt_end - 0.5 * L.parts[0].size[0] * dir + half * Eigen::Vector3d::UnitZ();
  EXPECT_LT((goal("RAgripOnBeltA", kRobotA) - at_end).norm(), 1e-9);
  // RAmoveToBeltA: straight above it.
  const Eigen::Vector3d above = goal("RAmoveToBeltA", kRobotA) - at_end;
  EXPECT_NEAR(above.head<2>().norm(), 0.0, 1e-9);
  EXPECT_GT(above.z(), 0.05);
  // A part resting on the LeftHand is where RobotB grips, below where RobotA lets go.
  const rtgen_sil::FixtureLayout& lh = L.fixtures[0];
  ASSERT_EQ(lh.name, "LeftHand");
  const Eigen::Vector3d on_lh(lh.position[0], lh.position[1], lh.position[2] + half);
  EXPECT_LT((goal("RBgripOnLH", kRobotB) - on_lh).norm(), 1e-9);
  const Eigen::Vector3d drop = goal("RAmoveToLH", kRobotA) - on_lh;
  EXPECT_NEAR(drop.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(drop.z(), 0.03, 1e-9);
  const Eigen::Vector3d over_lh = goal("RBmoveToLH", kRobotB) - on_lh;
  EXPECT_NEAR(over_lh.head<2>().norm(), 0.0, 1e-9);
  EXPECT_GT(over_lh.z(), 0.05);
  // The place takes the part from RobotB at its insertion goal.
  const rtgen_sil::PlaceLayout& place = L.places[0];
  const Eigen::Vector3d insert = goal("RBinsertInPlace", kRobotB);
  EXPECT_LT((insert - Eigen::Vector3d(place.position[0], place.position[1], place.position[2])).norm(), 1e-9);
  // The approach to it is outside the place's tolerance (the part is stored on
  // the way down, not before).
  EXPECT_GT((goal("RBmoveToInsertPlace", kRobotB) - insert).norm(), place.tolerance + L.arms[kRobotB].grasp_tolerance);
}

TEST_F(Cell43Geometry, InitialConfigurationsAreTheLastGoalsOfEachArmsCycle) {
  const Eigen::Vector3d a = base_pose(*cell_, kRobotA) * model_frame(joint_positions(*cell_, kRobotA), 6).translation();
  const Eigen::Vector3d b = base_pose(*cell_, kRobotB) * model_frame(joint_positions(*cell_, kRobotB), 6).translation();
  EXPECT_LT((a - goal("RAmoveToBeltA", kRobotA)).norm(), 1e-5);
  EXPECT_LT((b - goal("RBmoveToInsertPlace", kRobotB)).norm(), 1e-5);
  // Tool pointing down (the spec's rotation [1, 0, 0, pi]).
  for (std::size_t arm : {kRobotA, kRobotB}) {
    const Eigen::Matrix3d R = model_frame(joint_positions(*cell_, arm), 6).linear();
    EXPECT_LT((R - Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal())).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST_F(Cell43Geometry, EveryMotionOfTheCycleStaysInsideTheJointLimits) {
  // Along each straight wrist line of the cycle, on the branch the arm starts on,
  // the joints stay within their limits. RobotB's lines between the LeftHand and
  // the insertion place pass 0.35 m from its axis and fold its elbow to within
  // 0.06 rad of joint 3's stop: that is tasks.yaml's geometry (in RobotB's own
  // frame), no base placement changes it.
  struct Leg {
    std::size_t arm;
    const char* from;
    const char* to;
  };
  const Leg legs[] = {{kRobotA, "RAmoveToBeltA", "RAgripOnBeltA"}, {kRobotA, "RAgripOnBeltA", "RAmoveToLH"},
                      {kRobotA, "RAmoveToLH", "RAmoveToBeltA"},    {kRobotB, "RBmoveToInsertPlace", "RBmoveToLH"},
                      {kRobotB, "RBmoveToLH", "RBgripOnLH"},       {kRobotB, "RBgripOnLH", "RBmoveToInsertPlace"},
                      {kRobotB, "RBmoveToInsertPlace", "RBinsertInPlace"}};
  Vec6 q[2] = {joint_positions(*cell_, kRobotA), joint_positions(*cell_, kRobotB)};
  for (const Leg& leg : legs) {
    const Eigen::Isometry3d inv = base_pose(*cell_, leg.arm).inverse();
    const Eigen::Vector3d p0 = inv * goal(leg.from, leg.arm), p1 = inv * goal(leg.to, leg.arm);
    double margin = 1e9;
    int joint = 0;
    for (int s = 0; s <= 100; ++s) {
      ASSERT_TRUE(solve_ik(p0 + (p1 - p0) * (s / 100.0), q[leg.arm])) << leg.from << " -> " << leg.to;
      for (int i = 0; i < 6; ++i) {
        const double m = std::min(q[leg.arm][i] - lower_limits()[i], upper_limits()[i] - q[leg.arm][i]);
        if (m < margin) {
          margin = m;
          joint = i + 1;
        }
      }
    }
    std::printf("%s -> %s: closest to a limit: joint %d, %.2f rad away\n", leg.from, leg.to, joint, margin);
    EXPECT_GT(margin, 0.05) << leg.from << " -> " << leg.to;
  }
}

}  // namespace
