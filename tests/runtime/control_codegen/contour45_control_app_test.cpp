//===- contour45_control_app_test.cpp - Generated contour following, closed loop ===//
//
// `rtgen build plans/contour45/contour.tf --tasks plans/contour45/tasks.yaml
// --control` (made at build time, compiled with the embedded flags): the
// generated Application runs on an ExecutionMachine over the in-memory HAL; the
// arm R1 is the Orocos KDL PUMA 560 (kdl_puma_plant.hpp, RK4 at the 1 ms base
// period) whose flange presses on the plane z = kPlaneZ: a spring-damper normal
// force with smoothed Coulomb friction, inside every RK4 stage (J_L^T f), and
// the wrist force sensor R1_force (channels 0-2, base frame, +-0.2 N noise) in
// the HAL. Nothing of the plan is played by the test: the generated sensor
// procedure SENSOR_CONTACT_DETECTION reads the force sensor.
//
//   (a) SEQ(Approach, FollowContour, Retract): Approach (se3_tracking down to
//       z = 0.05) is killed when CONTACT_DETECTION (|f| > min_force) arrives;
//       FollowContour (contour_following, f_d = 10 N, v_d = 0.02 m/s along +y)
//       starts on its pre-condition CONTACT_DETECTION, holds the normal force and
//       slides along the plane until its WATCHDOG (10 s) aborts it (a weak error:
//       the plane is no closed contour, BACK_TO_INITIAL never holds); Retract
//       reaches R1Retracted and the application terminates. After 1 s of
//       FollowContour: |f_n - f_d| <= kForceBound, speed within kSpeedBound of
//       v_d, travel along +y; contact never lost; R1ForceHigh never raised.
//       The plane's stiffness is 1e4 N/m, and 3e3 and 3e4 N/m (the spec's
//       estimate is 5e3 N/m).
//   (b) force_threshold: during FollowContour, or during Approach, the sensor
//       reads a 60 N spike (a collision): the task's monitor raises R1ForceHigh
//       (max 50 N) and its type-3 observer aborts the application.
//   (c) the generated glue on its own, through an ActivityContext: a force
//       sample with a NaN or +-inf channel is not used (read_force keeps the
//       previous force; contact detection sees no contact), a NaN or +-inf
//       torque is sent as 0, and the law's ModelCache gives the configuration of
//       the q asked for, the one make_configuration gives, bit for bit.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>

#include "contour45_contour_application.hpp"
#include "kdl_puma_plant.hpp"
#include "activity_rig.hpp"
#include "rtgen_rt/memory_hal.hpp"

namespace {

namespace app = rtgen_app_contour45_contour;
namespace model = rtgen_robot_puma560;
using rtgen_rt_test::Vec6;

constexpr double kDt = 1.0e-3;
constexpr double kPlaneZ = 0.08;       // the plane z = kPlaneZ, the object below
constexpr double kDamping = 20.0;      // N s/m
constexpr double kFriction = 0.1;      // Coulomb coefficient
constexpr double kForceD = 10.0;       // the spec's f_d
constexpr double kVelocityD = 0.02;    // the spec's v_d
constexpr double kForceBound = 0.5;    // N: 5 % of f_d
constexpr double kSpeedBound = 0.05 * kVelocityD;
// Flange at (0.5, 0, 0.12), z6 pointing down (the spec's Approach attitude).
constexpr double kStart[6] = {0.3048, 1.2126, -3.4544, 0.0, -0.8998, -2.8368};

struct Flange {
  double p[3];
  double v[3];
  double jac[6][6];
};

/// The generated model's configuration at q.
model::Configuration configuration_of(const Vec6& q) {
  model::JointVector mq{};
  for (unsigned i = 0; i < 6; ++i) mq.v[i] = q.v[i];
  model::Configuration cfg{};
  model::make_configuration(mq, cfg);
  return cfg;
}

/// Position, linear velocity and Jacobian of the flange (the generated model).
Flange flange(const Vec6& q, const Vec6& qd) {
  const model::Configuration cfg = configuration_of(q);
  model::Frame frame{};
  model::end_effector_pose(cfg, frame);
  model::Jacobian jac{};
  model::jacobian(cfg, jac);
  Flange out{};
  for (unsigned i = 0; i < 6; ++i) {
    for (unsigned k = 0; k < 6; ++k) out.jac[i][k] = jac.m[i][k];
  }
  for (unsigned i = 0; i < 3; ++i) {
    out.p[i] = frame.p[i];
    out.v[i] = 0.0;
    for (unsigned k = 0; k < 6; ++k) out.v[i] += out.jac[i][k] * qd.v[k];
  }
  return out;
}

/// The plane z = kPlaneZ: spring-damper on the penetration, smoothed Coulomb
/// friction in the plane; the force it exerts on the flange (base frame).
struct Plane {
  double stiffness;  // N/m (the spec's estimate: 5000)
  void force(const Flange& fl, double (&f)[3]) const {
    f[0] = f[1] = f[2] = 0.0;
    const double pen = kPlaneZ - fl.p[2];
    if (pen <= 0.0) return;
    const double fn = std::fmax(0.0, stiffness * pen - kDamping * fl.v[2]);
    const double speed = std::hypot(fl.v[0], fl.v[1]);
    const double ft = speed > 1e-12 ? kFriction * fn * std::tanh(speed / 1e-3) / speed : 0.0;
    f[0] = -ft * fl.v[0];
    f[1] = -ft * fl.v[1];
    f[2] = fn;
  }
};

using Hal = rtgen_rt::MemoryHal<app::kResourceCount, 1U>;

/// The arm on the plane: RK4 with the contact force J_L^T f in every stage.
struct Cell {
  explicit Cell(double stiffness) : plane{stiffness} {
    for (unsigned i = 0; i < 6; ++i) q.v[i] = kStart[i];
  }

  /// Joint state and the force sensor (+-0.2 N noise) into the HAL; returns the
  /// flange and the true contact force.
  Flange sense(Hal& hal, double (&f)[3]) {
    const Flange fl = flange(q, qd);
    plane.force(fl, f);
    rtgen_rt::JointState& s = hal.joints(app::kResourceR1);
    s.axis_count = 6U;
    for (unsigned i = 0; i < 6; ++i) {
      s.position[i] = q.v[i];
      s.velocity[i] = qd.v[i];
    }
    for (std::uint8_t i = 0; i < 3; ++i) {
      seed = seed * 1664525U + 1013904223U;
      const double noise = 0.4 * (static_cast<double>(seed >> 8) / 16777216.0 - 0.5);
      hal.set_sensor(app::kSensorR1_force, i, f[i] + noise);
      hal.set_sensor(app::kSensorR1_force, static_cast<std::uint8_t>(3U + i), 0.0);  // torques: unused
    }
    return fl;
  }

  void step(const rtgen_rt::ActuatorCommand& cmd) {
    Vec6 tau{};
    if (cmd.mode == rtgen_rt::CommandMode::kTorque && cmd.axis_count == 6U) {
      for (unsigned i = 0; i < 6; ++i) tau.v[i] = cmd.value[i];
    }
    auto accel = [this](const Vec6& qs, const Vec6& qds, const Vec6& t) {
      const Flange fl = flange(qs, qds);
      double f[3];
      plane.force(fl, f);
      Vec6 total = t;
      for (unsigned c = 0; c < 6; ++c) {
        for (unsigned k = 0; k < 3; ++k) total.v[c] += fl.jac[k][c] * f[k];
      }
      return plant.acceleration(qs, qds, total);
    };
    rtgen_rt_test::rk4_step(q, qd, tau, kDt, accel);
  }

  rtgen_rt_test::KdlPlant plant;
  Plane plane;
  Vec6 q{};
  Vec6 qd{};
  std::uint32_t seed = 987654321U;
};

/// The generated application on the machine, over the in-memory HAL.
struct Rig {
  Rig() : machine(hal, config()), application(std::make_unique<app::Application>()) {}
  static rtgen_rt::MachineConfig config() {
    rtgen_rt::MachineConfig c{};
    c.base_period_ns = 1000000U;
    return c;
  }
  Hal hal;
  app::Machine machine;
  std::unique_ptr<app::Application> application;  // large: off the test's stack
};

struct ContourRun {
  long approach_killed = -1, follow_started = -1, follow_killed = -1, retract_started = -1, terminated = -1;
  double max_force_error = 0.0, mean_force_error = 0.0, max_speed_error = 0.0, mean_speed = 0.0;
  double start_x = 0.0, start_y = 0.0, end_y = 0.0, max_drift_x = 0.0, min_penetration = 1e30;
  int samples = 0;
  std::uint32_t contact_procedures[2] = {0U, 0U};  // starts of SENSOR_CONTACT_DETECTION_1 / _2
  bool force_high_seen = false, aborted = false, torques_finite = true;
};

/// What FollowContour did, 1 s after its start (settled) until its end.
void measure(ContourRun& run, long k, const Flange& fl, const double (&f)[3]) {
  if (run.follow_started < 0 || run.follow_killed >= 0) return;
  run.min_penetration = std::fmin(run.min_penetration, kPlaneZ - fl.p[2]);
  if (k < run.follow_started + 1000) return;
  const double fe = f[2] - kForceD;
  run.max_force_error = std::fmax(run.max_force_error, std::fabs(fe));
  run.mean_force_error += fe;
  const double speed = std::hypot(fl.v[0], fl.v[1]);
  run.max_speed_error = std::fmax(run.max_speed_error, std::fabs(speed - kVelocityD));
  run.mean_speed += speed;
  run.max_drift_x = std::fmax(run.max_drift_x, std::fabs(fl.p[0] - run.start_x));
  ++run.samples;
}

/// Runs contour.tf until it terminates, aborts, or 20 s.
ContourRun run_plan(double stiffness) {
  Rig rig;
  ContourRun run;
  app::Application& a = *rig.application;
  if (app::configure_application(rig.machine, a) != rtgen_rt::ConfigError::kNone) return run;
  Cell cell(stiffness);
  const rtgen_rt::ConditionIndex force_high = rtgen_rt::index_of(app::Condition::R1ForceHigh);
  for (long k = 0; k < 20000 && run.terminated < 0 && !run.aborted; ++k) {
    double f[3];
    const Flange fl = cell.sense(rig.hal, f);
    rig.hal.set_time(static_cast<rtgen_rt::Nanoseconds>(k) * Rig::config().base_period_ns);
    if (k == 0 && rig.machine.start() != rtgen_rt::ConfigError::kNone) return run;
    const rtgen_rt::TickReport report = rig.machine.tick();
    run.aborted = report.mode == rtgen_rt::MachineMode::kAborted;
    if (report.mode == rtgen_rt::MachineMode::kTerminated) run.terminated = k;
    const rtgen_rt::ActuatorCommand& cmd = rig.hal.command(app::kResourceR1);
    for (unsigned i = 0; i < cmd.axis_count; ++i) {
      run.torques_finite = run.torques_finite && std::isfinite(cmd.value[i]);
    }
    run.force_high_seen = run.force_high_seen || rig.machine.conditions().value(force_high);
    if (run.approach_killed < 0 && a.Approach.kills() == 1U) run.approach_killed = k;
    if (run.follow_started < 0 && a.CONT_NEW_R1_contour.starts() == 1U) {
      run.follow_started = k;
      run.start_x = fl.p[0];
      run.start_y = fl.p[1];
    }
    if (run.follow_killed < 0 && a.CONT_NEW_R1_contour.kills() == 1U) {
      run.follow_killed = k;
      run.end_y = fl.p[1];
    }
    if (run.retract_started < 0 && a.Retract.starts() == 1U) run.retract_started = k;
    measure(run, k, fl, f);
    cell.step(cmd);
  }
  run.contact_procedures[0] = a.SENSOR_CONTACT_DETECTION_1.starts();
  run.contact_procedures[1] = a.SENSOR_CONTACT_DETECTION_2.starts();
  if (run.samples > 0) {
    run.mean_force_error /= run.samples;
    run.mean_speed /= run.samples;
  }
  std::printf("contour45, plane k = %.0f N/m: Approach killed %ld, FollowContour %ld..%ld, Retract started %ld, "
              "terminated %ld\n", stiffness, run.approach_killed, run.follow_started, run.follow_killed,
              run.retract_started, run.terminated);
  std::printf("  FollowContour after 1 s: |f_n - f_d| max %.3f N (mean %+.4f N), speed mean %.5f m/s "
              "(max |err| %.5f m/s), travelled %.4f m along +y (x drift %.2e m), min penetration %.2e m\n",
              run.max_force_error, run.mean_force_error, run.mean_speed, run.max_speed_error,
              run.end_y - run.start_y, run.max_drift_x, run.min_penetration);
  return run;
}

void expect_contour(const ContourRun& run) {
  EXPECT_TRUE(run.torques_finite);
  EXPECT_FALSE(run.aborted);
  // The automaton's sequence: Approach ends on contact, FollowContour starts on
  // its pre-condition at once, ends by its watchdog (10 s), then Retract.
  ASSERT_GT(run.approach_killed, 1000) << "Approach never made contact";
  EXPECT_EQ(run.contact_procedures[0], 1U);  // Approach's post-condition: one waiting
  EXPECT_EQ(run.contact_procedures[1], 1U);  // FollowContour's pre-condition: a fresh sample
  ASSERT_GE(run.follow_started, run.approach_killed);
  EXPECT_LE(run.follow_started, run.approach_killed + 5);
  ASSERT_GT(run.follow_killed, run.follow_started);
  EXPECT_NEAR(static_cast<double>(run.follow_killed - run.follow_started), 10000.0, 5.0);  // WATCHDOG: 10 s
  EXPECT_GE(run.retract_started, run.follow_killed);
  EXPECT_GT(run.terminated, run.retract_started + 1000) << "Retract never reached R1Retracted";
  // The hybrid force/position law.
  ASSERT_GT(run.samples, 8000);
  EXPECT_LE(run.max_force_error, kForceBound);
  EXPECT_LE(run.max_speed_error, kSpeedBound);
  EXPECT_NEAR(run.end_y - run.start_y, kVelocityD * 10.0, 0.01);
  EXPECT_LT(run.max_drift_x, 0.005);
  EXPECT_GT(run.min_penetration, 0.0);  // contact never lost
  EXPECT_FALSE(run.force_high_seen);
}

TEST(GeneratedControl, Contour45ApproachFollowRetract) { expect_contour(run_plan(1.0e4)); }

// The spec's stiffness estimate is 5000 N/m: a softer and a stiffer plane.
TEST(GeneratedControl, Contour45OtherPlaneStiffness) {
  expect_contour(run_plan(3.0e3));
  expect_contour(run_plan(3.0e4));
}

struct SpikeRun {
  long follow_started = -1, spike = -1, raised = -1, aborted = -1;
  std::uint32_t follow_starts = 0U;
};

/// Runs contour.tf with a 60 N reading of the force sensor at tick `at` (< 0:
/// 2 s after FollowContour started), until the application aborts or 12 s.
SpikeRun spike_run(long at) {
  Rig rig;
  SpikeRun run;
  app::Application& a = *rig.application;
  if (app::configure_application(rig.machine, a) != rtgen_rt::ConfigError::kNone) return run;
  Cell cell(1.0e4);
  const rtgen_rt::ConditionIndex force_high = rtgen_rt::index_of(app::Condition::R1ForceHigh);
  for (long k = 0; k < 12000 && run.aborted < 0; ++k) {
    double f[3];
    cell.sense(rig.hal, f);
    if (k == (at >= 0 ? at : run.follow_started + 2000) && (at >= 0 || run.follow_started >= 0)) {
      run.spike = k;
      rig.hal.set_sensor(app::kSensorR1_force, 2U, 60.0);  // above the monitors' max (50 N)
    }
    rig.hal.set_time(static_cast<rtgen_rt::Nanoseconds>(k) * Rig::config().base_period_ns);
    if (k == 0 && rig.machine.start() != rtgen_rt::ConfigError::kNone) return run;
    const rtgen_rt::TickReport report = rig.machine.tick();
    if (run.raised < 0 && rig.machine.conditions().value(force_high)) run.raised = k;
    if (report.mode == rtgen_rt::MachineMode::kAborted) run.aborted = k;
    if (run.follow_started < 0 && a.CONT_NEW_R1_contour.starts() == 1U) run.follow_started = k;
    cell.step(rig.hal.command(app::kResourceR1));
  }
  run.follow_starts = a.CONT_NEW_R1_contour.starts();
  std::printf("contour45 spike at %ld: FollowContour started %ld, R1ForceHigh raised %ld, aborted %ld\n", run.spike,
              run.follow_started, run.raised, run.aborted);
  return run;
}

// force_threshold of FollowContour (contour_following) and of Approach
// (se3_tracking with a force_sensor): R1ForceHigh, a type-3 observer of both.
TEST(GeneratedControl, Contour45ForceThresholdAbortsOnASpike) {
  const SpikeRun follow = spike_run(-1);
  ASSERT_GT(follow.follow_started, 0);
  ASSERT_GT(follow.spike, follow.follow_started);
  EXPECT_EQ(follow.raised, follow.spike);  // published by the law's step of the same tick
  ASSERT_GT(follow.aborted, 0) << "the type-3 observer did not abort the application";
  EXPECT_LE(follow.aborted, follow.spike + 2);

  const SpikeRun approach = spike_run(1000);  // Approach moving down, no contact yet
  EXPECT_EQ(approach.raised, 1000);
  ASSERT_GT(approach.aborted, 0);
  EXPECT_LE(approach.aborted, 1002);
  EXPECT_EQ(approach.follow_starts, 0U);
}

// ---- Non-finite values (templates/control.cpp.tpl read_force, control_robot.cpp.tpl
// write_torque): a sensor sample or a torque that is NaN or +-inf is not used.

// One activity's context over a MemoryHal, as the machine gives it, on arm R1.
struct ContextFixture {
  app::puma560_control::GravityHold hold;
  rtgen_rt_test::ActivityRig<app::kResourceCount, app::kConditionCount> rig{
      app::kResourceR1, app::puma560_control::resource_config(hold)};
  rtgen_rt::MemoryHal<app::kResourceCount, 4U>& hal = rig.hal;
  rtgen_rt::ExecSlot& slot = rig.slot;

  ContextFixture() { EXPECT_TRUE(rig.configured); }
  rtgen_rt::ActivityContext context() { return rig.context(); }
  void force(double fx, double fy, double fz) {
    hal.set_sensor(app::kSensorR1_force, 0U, fx);
    hal.set_sensor(app::kSensorR1_force, 1U, fy);
    hal.set_sensor(app::kSensorR1_force, 2U, fz);
  }
};

TEST(GeneratedControl, NonFiniteForceSamplesAreRejected) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ContextFixture f;
  rtgen_rt::ActivityContext context = f.context();
  rtgen_rt::control::Vec3 force{{1.0, 2.0, 3.0}};
  for (const double bad : {inf, -inf, nan}) {
    for (std::uint8_t channel = 0U; channel < 3U; ++channel) {
      f.force(10.0, 10.0, 10.0);
      f.hal.set_sensor(app::kSensorR1_force, channel, bad);
      EXPECT_FALSE(app::read_force(context, app::kSensorR1_force, force)) << bad << " on channel " << int(channel);
      EXPECT_EQ(force.v[0], 1.0);  // the previous force is kept
      EXPECT_EQ(force.v[1], 2.0);
      EXPECT_EQ(force.v[2], 3.0);
    }
  }
  f.force(10.0, -20.0, 30.0);
  EXPECT_TRUE(app::read_force(context, app::kSensorR1_force, force));
  EXPECT_EQ(force.v[1], -20.0);
  // Contact detection on an infinite sample: no contact (the force is held at 0).
  app::ForceContactActivity contact{app::kSensorR1_force, 0U, 1.0};
  contact.start(context);
  f.force(inf, 0.0, 0.0);
  EXPECT_EQ(contact.step(0U, context), rtgen_rt::StepResult::kRunning);
  f.force(5.0, 0.0, 0.0);
  EXPECT_EQ(contact.step(0U, context), rtgen_rt::StepResult::kDone);
}

TEST(GeneratedControl, NonFiniteTorquesAreSentAsZero) {
  const double inf = std::numeric_limits<double>::infinity();
  ContextFixture f;
  rtgen_rt::ActivityContext context = f.context();
  app::puma560_control::Vec tau{{inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1.5, -2.5, 1.0e9}};
  app::puma560_control::write_torque(context, tau);
  ASSERT_TRUE(f.slot.command_valid);
  EXPECT_EQ(f.slot.command.mode, rtgen_rt::CommandMode::kTorque);
  EXPECT_EQ(f.slot.command.value[0], 0.0);  // +inf: not the effort limit
  EXPECT_EQ(f.slot.command.value[1], 0.0);  // -inf
  EXPECT_EQ(f.slot.command.value[2], 0.0);  // NaN
  EXPECT_EQ(f.slot.command.value[3], 1.5);
  EXPECT_EQ(f.slot.command.value[4], -2.5);
  EXPECT_EQ(f.slot.command.value[5], model::kEffortLimit[5]);  // finite: clamped
}

// ModelCache (templates/control_robot.cpp.tpl): one configuration per q, made again
// when a helper asks for another q, and always the one make_configuration gives.
void expect_configuration_of(const model::Configuration& cfg, const app::puma560_control::Vec& q) {
  const model::Configuration expected = configuration_of(q);
  for (unsigned i = 0; i < 6; ++i) {
    EXPECT_EQ(cfg.q.v[i], expected.q.v[i]) << i;
    EXPECT_EQ(cfg.sin_theta[i], expected.sin_theta[i]) << i;
    EXPECT_EQ(cfg.cos_theta[i], expected.cos_theta[i]) << i;
  }
}

TEST(GeneratedControl, ModelCacheFollowsTheAskedConfiguration) {
  const app::puma560_control::Vec q1{{0.3, 1.2, -2.4, 0.1, -0.9, 0.5}};
  const app::puma560_control::Vec q2{{-0.7, 0.4, 0.8, -1.1, 0.6, -0.2}};
  app::puma560_control::ModelCache cache;
  const model::Configuration& first = cache.at(q1);
  expect_configuration_of(first, q1);
  EXPECT_EQ(&cache.at(q1), &first);  // the same storage, no copy
  expect_configuration_of(cache.at(q2), q2);
  expect_configuration_of(cache.at(q1), q1);
  // g(q) through the cache, for a q the cache does not hold yet.
  app::puma560_control::Vec g{};
  app::puma560_control::Gravity{cache}(q2, g);
  model::JointVector expected{};
  model::gravity_torque(configuration_of(q2), expected);
  for (unsigned i = 0; i < 6; ++i) EXPECT_EQ(g.v[i], expected.v[i]) << i;
  expect_configuration_of(cache.at(q2), q2);
}

}  // namespace
