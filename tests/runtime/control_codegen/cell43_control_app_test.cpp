//===- cell43_control_app_test.cpp - Generated cell43 control laws, closed loop ===//
//
// `rtgen build plans/cell43/par.tf --tasks plans/cell43/tasks.yaml --control`
// (made at build time, compiled with the embedded flags): the generated
// Application is configured on an ExecutionMachine over the in-memory HAL, and
// both arms are simulated by the Orocos KDL PUMA 560 (kdl_puma_plant.hpp, RK4 at
// the 1 ms base period) driven by the commanded torques. The test plays the cell:
// the belt-end cell reports a part (BeltAFree false), LeftHand is empty
// (LHempty), RobotA's proximity sensor sees the part once the grasp approach has
// brought the wrist within 5 mm of its goal, and stops seeing it once the gripper
// has been commanded open. Checked: the laws start and are killed as the
// automaton says (RAgripOnBeltA -> RAmoveToLH -> RAputOnLH -> RAmoveToBeltA, the
// monitors' target_reached raising the post-conditions RAatLH and RAatBeltA),
// every torque command is finite; then RAgripOnBeltA starts again, no part comes
// and its watchdog stops the application 5 s later (type-3 observer).
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cell43_par_application.hpp"
#include "kdl_puma_plant.hpp"
#include "rtgen_rt/memory_hal.hpp"

namespace {

namespace app = rtgen_app_cell43_par;
namespace model = rtgen_robot_puma560;
using rtgen_rt_test::Vec6;

// A configuration with the wrist near RAgripOnBeltA's goal, tool pointing down.
constexpr double kStart[6] = {2.147, 2.013, 0.342, 0.0, 0.804, 0.0};

double distance_to(const Vec6& q, const double (&p)[3]) {
  model::JointVector mq{};
  for (unsigned i = 0; i < 6; ++i) mq.v[i] = q.v[i];
  model::Configuration cfg{};
  model::make_configuration(mq, cfg);
  model::Frame frame{};
  model::end_effector_pose(cfg, frame);
  return std::hypot(frame.p[0] - p[0], frame.p[1] - p[1], frame.p[2] - p[2]);
}

struct Arm {
  rtgen_rt_test::KdlPlant plant;
  Vec6 q{};
  Vec6 qd{};
  void write(rtgen_rt::JointState& s) const {
    s.axis_count = 6U;
    for (unsigned i = 0; i < 6; ++i) {
      s.position[i] = q.v[i];
      s.velocity[i] = qd.v[i];
    }
  }
};

TEST(GeneratedControl, Cell43ArmsRunTheirTasksInOrder) {
  rtgen_rt::MemoryHal<app::kResourceCount, 4U> hal;
  rtgen_rt::MachineConfig config{};
  config.base_period_ns = 1000000U;
  app::Machine machine(hal, config);
  static app::Application application;  // large: static storage, as on the target
  ASSERT_EQ(app::configure_application(machine, application), rtgen_rt::ConfigError::kNone);
  ASSERT_EQ(machine.start(), rtgen_rt::ConfigError::kNone);

  static Arm arms[2];
  for (Arm& arm : arms) {
    for (unsigned i = 0; i < 6; ++i) arm.q.v[i] = kStart[i];
  }
  hal.set_sensor(app::kSensorBeltA_end_cell, 0U, 0.0);  // a part at the end of BeltA
  hal.set_sensor(app::kSensorWeight_sensor, 0U, 1.0);   // LeftHand empty
  hal.set_sensor(app::kSensorRA_prox, 0U, 0.0);
  hal.set_sensor(app::kSensorRB_prox, 0U, 0.0);

  const double grasp_goal[3] = {0.45, -0.35, 0.02};
  const rtgen_rt::ResourceId arm_ids[2] = {app::kResourceRobotA, app::kResourceRobotB};
  long grasp_seen = -1, gripper_opened = -1, move_lh_killed = -1, put_started = -1, move_belt_killed = -1;
  const double dt = 1.0e-3;
  long aborted_at = -1;
  for (long k = 0; k < 20000; ++k) {
    for (unsigned a = 0; a < 2; ++a) arms[a].write(hal.joints(arm_ids[a]));
    hal.set_time(static_cast<rtgen_rt::Nanoseconds>(k) * config.base_period_ns);
    const rtgen_rt::TickReport report = machine.tick();
    if (report.mode != rtgen_rt::MachineMode::kRunning) {
      aborted_at = k;
      break;
    }
    for (unsigned a = 0; a < 2; ++a) {
      const rtgen_rt::ActuatorCommand& cmd = hal.command(arm_ids[a]);
      Vec6 tau{};
      if (cmd.mode == rtgen_rt::CommandMode::kTorque && cmd.axis_count == 6U) {
        for (unsigned i = 0; i < 6; ++i) {
          ASSERT_TRUE(std::isfinite(cmd.value[i])) << "tick " << k << " arm " << a;
          tau.v[i] = cmd.value[i];
        }
      }
      arms[a].plant.step(arms[a].q, arms[a].qd, tau, dt);
    }
    // The cell: RobotA's proximity sensor.
    if (grasp_seen < 0 && application.RAgripOnBeltA.starts() == 1U &&
        distance_to(arms[0].q, grasp_goal) < 0.005) {
      grasp_seen = k;
      hal.set_sensor(app::kSensorRA_prox, 0U, 1.0);
    }
    if (put_started < 0 && application.RAputOnLH.starts() == 1U) put_started = k;
    if (gripper_opened < 0 && put_started >= 0 && hal.command(app::kResourceRAgripper).value[0] > 0.5 &&
        k > put_started + 100) {
      gripper_opened = k;
      hal.set_sensor(app::kSensorRA_prox, 0U, 0.0);
    }
    if (move_lh_killed < 0 && application.RAmoveToLH.kills() == 1U) move_lh_killed = k;
    if (move_belt_killed < 0 && application.RAmoveToBeltA.kills() == 1U) move_belt_killed = k;
  }
  std::printf("grasp seen %ld, RAmoveToLH killed %ld, RAputOnLH started %ld, gripper opened %ld, "
              "RAmoveToBeltA killed %ld\n", grasp_seen, move_lh_killed, put_started, gripper_opened,
              move_belt_killed);
  // RAgripOnBeltA started in the boot instant, ran until its post-condition
  // (and again once the cycle is over: WHENEVER(NOT BeltAFree, ...) repeats).
  ASSERT_GE(grasp_seen, 1000) << "the grasp approach never reached its goal";
  EXPECT_GE(application.RAgripOnBeltA.kills(), 1U);
  // RAmoveToLH: started after the grasp, killed when its monitor raised RAatLH.
  EXPECT_GE(application.RAmoveToLH.starts(), 1U);
  ASSERT_GT(move_lh_killed, grasp_seen + 2500) << "RAmoveToLH did not reach its post-condition";
  // RAputOnLH: the gripper opens; its post NOT RAholding ends it.
  EXPECT_GE(put_started, move_lh_killed);  // the same instant: another resource
  EXPECT_GT(gripper_opened, put_started);
  // RAmoveToBeltA reaches RAatBeltA.
  EXPECT_GE(application.RAmoveToBeltA.starts(), 1U);
  EXPECT_GT(move_belt_killed, gripper_opened + 2500);
  // RobotB and the belt never ran (LeftHand stayed empty, BeltA never free).
  EXPECT_EQ(application.RBmoveToLH.starts(), 0U);
  EXPECT_EQ(application.BeltAcontrol.starts(), 0U);
  // The handler stub never ran.
  EXPECT_EQ(application.RBinsertionBackoff.starts(), 0U);
  // The cycle starts again with RAgripOnBeltA, but no part comes: its watchdog
  // (5 s) raises RAgripTimeout, and that type-3 observer stops the application.
  EXPECT_EQ(application.RAgripOnBeltA.starts(), 2U);
  ASSERT_GT(aborted_at, 0) << "the grip watchdog never stopped the application";
  EXPECT_NEAR(static_cast<double>(aborted_at - move_belt_killed), 5000.0, 3.0);
  EXPECT_EQ(machine.mode(), rtgen_rt::MachineMode::kAborted);
  EXPECT_TRUE(machine.automaton_state().value[rtgen_rt::index_of(app::Condition::RAgripTimeout)]);
}

}  // namespace
