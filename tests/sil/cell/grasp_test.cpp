//===- grasp_test.cpp - One part through the cell, driven like the firmware --===//
//
// Both arms are moved by computed torque on the generated model along straight
// wrist lines (tool down) to the poses of tasks.yaml, as the generated laws do;
// the cell decides grasps, releases and storage, and its sensors must show each
// step of the §4.2.3 cycle: BeltAFree, RAholding, LHempty, RBholding.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "cell_test_support.hpp"

namespace {

using namespace rtgen_sil_test;

bool has_event(const std::vector<rtgen_sil::CellEvent>& events, const std::string& kind, const std::string& part,
               const std::string& where) {
  for (const rtgen_sil::CellEvent& e : events) {
    if (e.kind == kind && e.part == part && e.where == where) return true;
  }
  return false;
}

class CellGraspCycle : public ::testing::Test {
 protected:
  void SetUp() override {
    cell_ = load_or_die(cell43_layout_path());
    hold_b_ = joint_positions(*cell_, kRobotB);
  }
  /// Drives `arm` along a wrist line to `p` (its base frame), the other arm held;
  /// with `until_sensor`, stops as soon as that sensor reads 1 (a grasp task ends
  /// on its post-condition, the gripper's proximity sensor), else checks it got there.
  void line(std::size_t arm, const Eigen::Vector3d& p, double duration, int until_sensor = -1) {
    const std::size_t other = arm == kRobotA ? kRobotB : kRobotA;
    command_hold(*cell_, other, joint_positions(*cell_, other));
    std::function<bool()> stop = [] { return false; };
    if (until_sensor >= 0) stop = [&] { return cell_->sensor_value(static_cast<std::size_t>(until_sensor)) > 0.5; };
    ASSERT_TRUE(drive_line(*cell_, arm, p, duration, 0.3, stop)) << "no IK on the way to " << p.transpose();
    command_hold(*cell_, arm, joint_positions(*cell_, arm));
    if (until_sensor >= 0) return;
    const Eigen::Vector3d wrist = model_frame(joint_positions(*cell_, arm), 6).translation();
    EXPECT_LT((wrist - p).norm(), 2e-3) << "arm " << arm << " did not get to " << p.transpose();
  }
  void collect() {
    for (rtgen_sil::CellEvent& e : cell_->take_events()) events_.push_back(std::move(e));
  }

  std::unique_ptr<rtgen_sil::CellModel> cell_;
  Vec6 hold_b_;
  std::vector<rtgen_sil::CellEvent> events_;
};

TEST_F(CellGraspCycle, BeltGripperLeftHandInsertion) {
  // BeltAcontrol: the belt runs until the first part cuts the beam.
  command_belt(*cell_, 0.1);
  ASSERT_GT(step_until(*cell_, 5.0, [&] { return cell_->sensor_value(kBeltAEndCell) < 0.5; }), 0.0);
  command_belt(*cell_, 0.0);
  for (int k = 0; k < 100; ++k) cell_->step();

  // RAgripOnBeltA: down to [0.45, -0.35, 0.02]; the gripper closes on the part.
  EXPECT_EQ(cell_->sensor_value(kRAProx), 0.0);
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.02), 1.5, kRAProx);
  collect();
  EXPECT_EQ(cell_->sensor_value(kRAProx), 1.0);
  EXPECT_TRUE(has_event(events_, "part_grasped", "part1", "RobotA"));
  EXPECT_EQ(cell_->parts()[0].location, "RobotA");

  // Lift, RAmoveToLH: the beam is free again, the part comes along.
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.15), 1.0);
  EXPECT_EQ(cell_->sensor_value(kBeltAEndCell), 1.0);
  line(kRobotA, Eigen::Vector3d(0.40, 0.35, 0.15), 3.0);
  EXPECT_EQ(cell_->sensor_value(kRAProx), 1.0);
  EXPECT_EQ(cell_->sensor_value(kWeightSensor), 1.0);  // LHempty

  // RAputOnLH: the gripper opens, the part drops onto the LeftHand.
  command_gripper(*cell_, 1.0);
  const double t_flip = step_until(*cell_, 1.0, [&] { return cell_->sensor_value(kWeightSensor) < 0.5; });
  std::printf("LHempty -> 0 %.3f s after the gripper opened; weight %.3f N (part: %.3f N)\n", t_flip,
              cell_->sensor_raw(kWeightSensor), 0.04 * 9.81);
  ASSERT_GT(t_flip, 0.0);
  EXPECT_LT(t_flip, 0.2);
  EXPECT_EQ(cell_->sensor_value(kRAProx), 0.0);
  for (int k = 0; k < 300; ++k) cell_->step();
  EXPECT_NEAR(cell_->sensor_raw(kWeightSensor), 0.04 * 9.81, 0.01);
  collect();
  EXPECT_TRUE(has_event(events_, "part_released", "part1", "RobotA"));
  EXPECT_TRUE(has_event(events_, "part_on", "part1", "LeftHand"));
  EXPECT_EQ(cell_->parts()[0].location, "LeftHand");
  // The open gripper stays open; the part is not taken back.
  rtgen_rt::JointState gripper;
  cell_->read_joints(kRAgripper, gripper);
  EXPECT_EQ(gripper.position[0], 1.0);
  rtgen_rt::ActuatorCommand hold;
  hold.mode = rtgen_rt::CommandMode::kHold;
  hold.axis_count = 1;
  hold.value[0] = 1.0;
  cell_->set_command(kRAgripper, hold);  // what the firmware sends once RAputOnLH is over
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.10), 3.0);  // RAmoveToBeltA
  EXPECT_EQ(cell_->sensor_value(kRAProx), 0.0);

  // RobotB: RBmoveToLH, RBgripOnLH.
  line(kRobotB, Eigen::Vector3d(0.40, -0.35, 0.20), 3.0);
  line(kRobotB, Eigen::Vector3d(0.40, -0.35, 0.12), 1.5, kRBProx);
  EXPECT_EQ(cell_->sensor_value(kRBProx), 1.0);
  collect();
  EXPECT_TRUE(has_event(events_, "part_grasped", "part1", "RobotB"));
  // RBmoveToInsertPlace: off the LeftHand, which is empty again.
  line(kRobotB, Eigen::Vector3d(0.30, 0.40, 0.10), 3.0);
  EXPECT_EQ(cell_->sensor_value(kWeightSensor), 1.0);
  EXPECT_EQ(cell_->sensor_value(kRBProx), 1.0);
  // RBinsertInPlace: the place takes the part.
  line(kRobotB, Eigen::Vector3d(0.30, 0.40, 0.04), 2.0);
  collect();
  EXPECT_TRUE(has_event(events_, "part_stored", "part1", "InsertPlace"));
  EXPECT_EQ(cell_->sensor_value(kRBProx), 0.0);
  EXPECT_EQ(cell_->parts()[0].location, "stored");
  for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(cell_->parts()[i].location, "BeltA");
}

TEST_F(CellGraspCycle, AGripperCommandedOpenDoesNotClose) {
  command_belt(*cell_, 0.1);
  ASSERT_GT(step_until(*cell_, 5.0, [&] { return cell_->sensor_value(kBeltAEndCell) < 0.5; }), 0.0);
  command_belt(*cell_, 0.0);
  command_gripper(*cell_, 1.0);  // held open all the way down
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.02), 1.5);
  EXPECT_EQ(cell_->sensor_value(kRAProx), 0.0);
  command_gripper(*cell_, 0.0);  // closed: on the part in reach
  cell_->step();
  EXPECT_EQ(cell_->sensor_value(kRAProx), 1.0);
}

TEST_F(CellGraspCycle, TeleportedArmTakesThePartAndCarriesIt) {
  // set_joint_state moves a held part with the arm (a setup helper for benches).
  const Eigen::Vector3d part = Eigen::Map<const Eigen::Vector3d>(cell_->parts()[3].position.data());
  Vec6 q = joint_positions(*cell_, kRobotA);
  ASSERT_TRUE(solve_ik(base_pose(*cell_, kRobotA).inverse() * part, q));
  set_joints(*cell_, kRobotA, q);
  command_hold(*cell_, kRobotA, q);
  cell_->step();
  EXPECT_EQ(cell_->sensor_value(kRAProx), 1.0);
  cell_->step();
  EXPECT_EQ(cell_->parts()[3].location, "RobotA");
  auto offset = [&] {
    return (Eigen::Map<const Eigen::Vector3d>(cell_->tool_point(kRobotA).data()) -
            Eigen::Map<const Eigen::Vector3d>(cell_->parts()[3].position.data())).norm();
  };
  const double before = offset();
  EXPECT_LT(before, 1e-3);
  Vec6 up = q;
  ASSERT_TRUE(solve_ik(Eigen::Vector3d(0.2, -0.5, 0.3), up));
  set_joints(*cell_, kRobotA, up);
  EXPECT_NEAR(offset(), before, 1e-12);
  EXPECT_NEAR(cell_->parts()[3].position[2], base_pose(*cell_, kRobotA).translation().z() + 0.3, 1e-3);
}

}  // namespace
