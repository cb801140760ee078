//===- rnea_builder.hpp - Symbolic recursive Newton-Euler ---------*- C++ -*-===//
//
// The recursive Newton-Euler algorithm (Luh, Walker & Paul 1980) on Sym
// expressions: joint torques tau = M(q) qdd + C(q, qd) qd + g(q) for the given
// joint velocities, accelerations and gravity. Velocities and accelerations are
// propagated base to tip in each link's own frame, forces tip to base; the
// robot's inertial constants are folded in. Passing constants specialises it:
//
//   gravity torque          qd = 0, qdd = 0
//   Coriolis/centrifugal    qdd = 0, gravity = 0          -> C(q, qd) qd
//   column j of M(q)        qd = 0, qdd = e_j, gravity = 0
//
// Link inertia: mass m, centre of mass c and inertia tensor about c, all in the
// link frame i. Motor inertia: the actuator's gear_ratio^2 * motor_inertia adds
// to joint i alone (the rotor's own gyroscopic coupling is neglected, as in
// Corke's toolbox and KDL's Joint inertia). Friction is not part of it.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_RNEA_BUILDER_H_
#define RTGEN_CONTROL_RNEA_BUILDER_H_

#include <string>
#include <vector>

#include "rtgen/control/joint_geometry.hpp"

namespace rtgen {

struct RneaRequest {
  std::vector<Sym> qd;          ///< joint velocities, one per joint (rad/s or m/s)
  std::vector<Sym> qdd;         ///< joint accelerations, one per joint
  Vec3 gravity;                 ///< gravity acceleration in the base frame (m/s^2); zeros for none
  bool motor_inertia = true;    ///< add gear_ratio^2 * motor_inertia * qdd_i to tau_i
  std::string context;          ///< prefix of the traceability labels, e.g. "column 2: "
};

/// One torque (or force, for a prismatic joint) per joint.
std::vector<Sym> build_rnea(ExprGraph& g, const SymbolicRobot& robot, const RneaRequest& request);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_RNEA_BUILDER_H_
