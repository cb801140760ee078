//===- arm_dynamics_test.cpp - The ODE arm against the robot's dynamic model -===//
//
// Forward dynamics: from a state (q, qd) and torques tau, one dWorldStep gives
// qdd_ode = (qd_k+1 - qd_k) / h; the model gives qdd = M^-1 (tau - C qd - g - B qd)
// (B = G^2 B_motor, the viscous friction the cell applies; M includes G^2 Jm).
// Two references:
//   - Orocos KDL built from the link data as the cell gives it to ODE (after the
//     repairs of inertia_regularisation.hpp): the integrator's own accuracy;
//   - the generated model of plans/robots/puma560.yaml (the firmware's model):
//     adds the repair of link 3's inertia (cell43 uses `inertia: physical`); with
//     `inertia: as_published` the two coincide.
// The state a step starts from is one that ODE produced (a first step from the
// state set by set_joint_state, then the measured one): a state set by hand
// satisfies the hinge constraints exactly at velocity level, and ODE's first step
// from it lacks the velocity-product (centripetal) terms of the constraint
// acceleration, which ODE only gets from the constraint error the step before.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>

#include "cell_test_support.hpp"
#include "inertia_regularisation.hpp"
#include "kdl_reference.hpp"

namespace {

using namespace rtgen_sil_test;

struct Sample {
  Vec6 q, qd, tau;
};

std::vector<Sample> random_samples(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double max_torque[6] = {97.6, 186.4, 89.4, 24.2, 20.1, 21.3};
  const double speed[6] = {1.0, 0.8, 1.2, 2.5, 2.5, 2.5};
  std::vector<Sample> out;
  for (int n = 0; n < count; ++n) {
    Sample s;
    for (int i = 0; i < 6; ++i) {
      const double lo = lower_limits()[i] + 0.3, hi = upper_limits()[i] - 0.3;
      s.q[i] = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
      s.qd[i] = speed[i] * unit(rng);
    }
    s.tau = model_gravity(s.q);
    for (int i = 0; i < 6; ++i) s.tau[i] += 0.3 * max_torque[i] * unit(rng);
    out.push_back(s);
  }
  return out;
}

/// KDL on the link data the cell gives ODE.
class KdlReference {
 public:
  explicit KdlReference(rtgen_sil::InertiaPolicy policy) {
    rtgen::RobotModel robot = rtgen::testing::load_robot_file(source_path("plans/robots/puma560.yaml"));
    std::vector<std::string> notes;
    for (rtgen::JointSpec& joint : robot.joints) {
      const rtgen_sil::internal::BodyInertia body =
          rtgen_sil::internal::regularise_link(joint.link, policy, 0.1, joint.name, notes);
      joint.link.mass = body.mass;
      const Eigen::Matrix3d& I = body.inertia;
      joint.link.inertia = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
    }
    kdl_ = rtgen::testing::kdl_robot(robot);
    dyn_ = std::make_unique<KDL::ChainDynParam>(kdl_.chain, kdl_.gravity);
  }

  Vec6 qdd(const Vec6& q, const Vec6& qd, const Vec6& tau) const {
    KDL::JntArray jq(6), jqd(6), c(6), g(6);
    KDL::JntSpaceInertiaMatrix m(6);
    for (unsigned i = 0; i < 6; ++i) {
      jq(i) = q[i];
      jqd(i) = qd[i];
    }
    dyn_->JntToMass(jq, m);
    dyn_->JntToCoriolis(jq, jqd, c);
    dyn_->JntToGravity(jq, g);
    Mat6 M;
    Vec6 rhs;
    for (unsigned i = 0; i < 6; ++i) {
      for (unsigned j = 0; j < 6; ++j) M(i, j) = m(i, j);
      rhs[i] = tau[i] - c(i) - g(i);
    }
    rhs -= viscous_friction(qd);
    return M.ldlt().solve(rhs);
  }

 private:
  rtgen::testing::KdlRobot kdl_;
  std::unique_ptr<KDL::ChainDynParam> dyn_;
};

Vec6 model_qdd(const Vec6& q, const Vec6& qd, const Vec6& tau) {
  return model_mass(q).ldlt().solve(tau - model_coriolis(q, qd) - model_gravity(q) - viscous_friction(qd));
}

struct Agreement {
  double worst_abs = 0.0;  ///< rad/s^2
  double worst_rel = 0.0;  ///< |error|_inf / |qdd|_inf
};

/// Runs every sample on RobotA; `warm`: measure the second step.
template <typename Reference>
Agreement measure(rtgen_sil::CellModel& cell, const std::vector<Sample>& samples, bool warm, Reference&& reference) {
  Agreement out;
  const double h = cell.step_s();
  for (const Sample& s : samples) {
    set_joints(cell, kRobotA, s.q, s.qd);
    command_torque(cell, kRobotA, s.tau);
    if (warm) cell.step();
    const Vec6 q = joint_positions(cell, kRobotA);
    const Vec6 qd = joint_velocities(cell, kRobotA);
    cell.step();
    const Vec6 qdd_ode = (joint_velocities(cell, kRobotA) - qd) / h;
    const Vec6 qdd_ref = reference(q, qd, s.tau);
    const double err = (qdd_ode - qdd_ref).cwiseAbs().maxCoeff();
    out.worst_abs = std::max(out.worst_abs, err);
    out.worst_rel = std::max(out.worst_rel, err / std::max(1.0, qdd_ref.cwiseAbs().maxCoeff()));
  }
  return out;
}

void report(const char* what, const Agreement& a) {
  std::printf("%-62s max |dqdd| %.3e rad/s^2, relative %.2e\n", what, a.worst_abs, a.worst_rel);
}

TEST(CellArmDynamics, OneStepMatchesTheModelsForwardDynamics) {
  const std::vector<Sample> samples = random_samples(100, 2024);
  const KdlReference kdl_physical(rtgen_sil::InertiaPolicy::kPhysical);
  const KdlReference kdl_published(rtgen_sil::InertiaPolicy::kAsPublished);
  auto kdl_p = [&](const Vec6& q, const Vec6& qd, const Vec6& tau) { return kdl_physical.qdd(q, qd, tau); };

  // cell43 as is: h = 1 ms, erp 0.02, inertia: physical.
  auto cell = load_or_die(cell43_layout_path());
  const Agreement cell_kdl = measure(*cell, samples, true, kdl_p);
  const Agreement cell_model = measure(*cell, samples, true, model_qdd);
  const Agreement cold = measure(*cell, samples, false, kdl_p);
  report("cell43 (h 1 ms, erp 0.02, physical) vs KDL on the same data", cell_kdl);
  report("cell43 vs the generated model (published data)", cell_model);
  report("cell43 vs KDL, first step from a state set by hand", cold);
  // The integrator alone: first order in h once the joint error correction is off.
  auto erp0 = load_or_die(write_variant("erp0.yaml", {{"erp: 0.02", "erp: 0.0"}}));
  auto erp0_fine = load_or_die(write_variant("erp0_fine.yaml", {{"erp: 0.02", "erp: 0.0"}, {"step: 0.001", "step: 0.0001"}}));
  auto erp_default = load_or_die(write_variant("erp_ode.yaml", {{"erp: 0.02", "erp: 0.2"}}));
  const Agreement a_erp0 = measure(*erp0, samples, true, kdl_p);
  const Agreement a_erp0_fine = measure(*erp0_fine, samples, true, kdl_p);
  const Agreement a_erp_default = measure(*erp_default, samples, true, kdl_p);
  report("h 1 ms, erp 0 vs KDL", a_erp0);
  report("h 0.1 ms, erp 0 vs KDL", a_erp0_fine);
  report("h 1 ms, erp 0.2 (ODE's default) vs KDL", a_erp_default);
  // With the published link data (only made positive definite), against the
  // generated model directly.
  auto published = load_or_die(write_variant("as_published.yaml", {{"inertia: physical", "inertia: as_published"}}));
  const Agreement pub_model = measure(*published, samples, true, model_qdd);
  report("h 1 ms, erp 0.02, as published vs the generated model", pub_model);
  // The link-3 repair itself, model to model.
  Agreement repair;
  for (const Sample& s : samples) {
    const Vec6 a = model_qdd(s.q, s.qd, s.tau), b = kdl_physical.qdd(s.q, s.qd, s.tau);
    repair.worst_abs = std::max(repair.worst_abs, (a - b).cwiseAbs().maxCoeff());
    repair.worst_rel = std::max(repair.worst_rel, (a - b).cwiseAbs().maxCoeff() / std::max(1.0, a.cwiseAbs().maxCoeff()));
  }
  report("published model vs repaired data (no ODE)", repair);
  Agreement kdl_vs_model;
  for (const Sample& s : samples) {
    const Vec6 a = model_qdd(s.q, s.qd, s.tau), b = kdl_published.qdd(s.q, s.qd, s.tau);
    kdl_vs_model.worst_abs = std::max(kdl_vs_model.worst_abs, (a - b).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(kdl_vs_model.worst_abs, 1e-9);  // the two references agree on the published data

  EXPECT_LT(cell_kdl.worst_rel, 1.5e-3);
  EXPECT_LT(cell_model.worst_rel, 2e-3);
  EXPECT_LT(pub_model.worst_rel, 1.5e-3);
  EXPECT_LT(a_erp0.worst_rel, 1e-3);
  EXPECT_LT(a_erp0_fine.worst_rel, 1e-4);  // first order: ten times smaller for a ten times smaller step
  EXPECT_GT(a_erp_default.worst_rel, 3.0 * cell_kdl.worst_rel);
  EXPECT_GT(cold.worst_rel, 10.0 * cell_kdl.worst_rel);
}

TEST(CellArmDynamics, GravityTorquesAndPdHoldTheArmStill) {
  auto cell = load_or_die(cell43_layout_path());
  const Vec6 q0 = joint_positions(*cell, kRobotA);
  const Vec6 qb = joint_positions(*cell, kRobotB);
  double pd_drift = 0.0, bare_drift = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 2 s: the model's gravity + PD (kp 100, kd 10)
    const Vec6 q = joint_positions(*cell, kRobotA), qd = joint_velocities(*cell, kRobotA);
    command_torque(*cell, kRobotA, model_gravity(q) + 100.0 * (q0 - q) - 10.0 * qd);
    const Vec6 p = joint_positions(*cell, kRobotB);
    command_torque(*cell, kRobotB, model_gravity(p));  // bare gravity compensation
    cell->step();
    pd_drift = std::max(pd_drift, (joint_positions(*cell, kRobotA) - q0).cwiseAbs().maxCoeff());
    bare_drift = std::max(bare_drift, (joint_positions(*cell, kRobotB) - qb).cwiseAbs().maxCoeff());
  }
  std::printf("2 s of hold: gravity + PD drift %.2e rad; gravity alone %.2e rad\n", pd_drift, bare_drift);
  EXPECT_LT(pd_drift, 1e-6);
  EXPECT_LT(bare_drift, 1e-4);
}

TEST(CellArmDynamics, TorquesAreClampedToTheActuatorLimits) {
  auto a = load_or_die(cell43_layout_path());
  auto b = load_or_die(cell43_layout_path());
  const Vec6 q = joint_positions(*a, kRobotA);
  Vec6 limit, huge;
  limit << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3;
  huge = 10.0 * limit;
  command_torque(*a, kRobotA, limit);
  command_torque(*b, kRobotA, huge);
  for (int k = 0; k < 5; ++k) {
    a->step();
    b->step();
  }
  EXPECT_EQ(joint_positions(*a, kRobotA), joint_positions(*b, kRobotA));
  EXPECT_NE(joint_positions(*a, kRobotA), q);
}

}  // namespace
