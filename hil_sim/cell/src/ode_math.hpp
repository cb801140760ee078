//===- ode_math.hpp - Eigen <-> ODE conversions, box geoms ----------*- C++ -*-===//
#ifndef RTGEN_SIL_CELL_SRC_ODE_MATH_HPP_
#define RTGEN_SIL_CELL_SRC_ODE_MATH_HPP_

#include <ode/ode.h>

#include <Eigen/Geometry>

namespace rtgen_sil::internal {

/// ODE's dMatrix3 is 3 rows of 4 (the 4th unused), row-major.
inline void to_ode(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = R(i, j);
    out[4 * i + 3] = 0.0;
  }
}

inline Eigen::Matrix3d from_ode_rotation(const dReal* R) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = R[4 * i + j];
  }
  return out;
}

inline Eigen::Vector3d from_ode_vector(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

/// A body's pose (its origin is its centre of mass).
inline Eigen::Isometry3d body_pose(dBodyID body) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = from_ode_rotation(dBodyGetRotation(body));
  pose.translation() = from_ode_vector(dBodyGetPosition(body));
  return pose;
}

inline void set_body_pose(dBodyID body, const Eigen::Isometry3d& pose) {
  dMatrix3 R;
  to_ode(pose.linear(), R);
  dBodySetRotation(body, R);
  const Eigen::Vector3d& p = pose.translation();
  dBodySetPosition(body, p.x(), p.y(), p.z());
}

/// A box geom in `space`: centre, edge lengths, turned by `yaw` about the world z.
inline dGeomID make_box(dSpaceID space, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw) {
  dGeomID geom = dCreateBox(space, size.x(), size.y(), size.z());
  dGeomSetPosition(geom, centre.x(), centre.y(), centre.z());
  dMatrix3 R;
  to_ode(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(), R);
  dGeomSetRotation(geom, R);
  return geom;
}

/// A rotation whose z axis is `direction` (unit).
inline Eigen::Matrix3d frame_with_z(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = direction.normalized();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace rtgen_sil::internal

#endif  // RTGEN_SIL_CELL_SRC_ODE_MATH_HPP_
