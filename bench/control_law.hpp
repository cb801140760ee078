//===- control_law.hpp - One tick of a generated control law --*- C++ -*-===//
//
// The generated control law of a real application, as the execution machine
// runs it: `rtgen build plans/cell43/par.tf --tasks plans/cell43/tasks.yaml
// --control` (rtgen_rt_app_cell43_control of tests/runtime: made at build time by
// this tree's rtgen, compiled at -O2 with the embedded flags), activity
// RAmoveToLH (se3_tracking on the PUMA 560, CONT.NEW TaskSpaceNewton, M^
// constant, N^ = g(q), tracking_error and target_reached monitors). One tick is
// its model part (step 0: M^, N^) and its torque part (step 1: tool frame and
// Jacobian, the pose error, the law, the monitors, the clamped torque command),
// through a real rtgen_rt::ActivityContext (tests/runtime/support/activity_rig.hpp).
// Everything a tick computes from q goes through the generated robot glue
// (templates/control_robot.cpp.tpl), so the figure shows what that glue costs,
// sines and cosines included.
//
// The step is in its own translation unit (control_law.cpp), so callgrind can
// count one call: --toggle-collect='*generated_law_tick*'.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_BENCH_CONTROL_LAW_H_
#define RTGEN_BENCH_CONTROL_LAW_H_

#include "activity_rig.hpp"
#include "cell43_par_application.hpp"

namespace rtgen::bench {

namespace law_app = rtgen_app_cell43_par;

/// RAmoveToLH on RobotA, its context and the arm's measured joint state.
struct LawUnderTest {
  /// Starts the law at a configuration near its start pose, at rest.
  LawUnderTest() noexcept;
  /// Sets the measured joints of the arm (rad, rad/s) for the next ticks.
  void set_joints(const double (&q)[6], const double (&qd)[6]) noexcept;

  law_app::puma560_control::GravityHold hold;
  rtgen_rt_test::ActivityRig<law_app::kResourceCount, law_app::kConditionCount> rig{
      law_app::kResourceRobotA, law_app::puma560_control::resource_config(hold)};
  law_app::RAmoveToLHControl law;
};

/// One tick of the law at tick number `tick`: step(0) then step(1).
void generated_law_tick(LawUnderTest& law, unsigned long tick);

}  // namespace rtgen::bench

#endif  // RTGEN_BENCH_CONTROL_LAW_H_
