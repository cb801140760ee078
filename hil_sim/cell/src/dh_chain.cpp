//===- dh_chain.cpp - Link frames of a DH chain ---------------------------===//
#include "dh_chain.hpp"

namespace rtgen_sil::internal {
namespace {

Eigen::Isometry3d rot_z(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d rot_x(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
}
Eigen::Isometry3d move(double x, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, 0.0, z);
  return t;
}

}  // namespace

ChainFrames chain_frames(const rtgen::RobotModel& robot, const Eigen::Isometry3d& base, const double* q) {
  ChainFrames out;
  const std::size_t n = robot.dof();
  out.frame.reserve(n + 1);
  out.axis.reserve(n);
  out.anchor.reserve(n);
  out.frame.push_back(base);
  for (std::size_t i = 0; i < n; ++i) {
    const rtgen::DhParameters& dh = robot.joints[i].dh;
    const double theta = q[i] + dh.offset;
    const Eigen::Isometry3d& previous = out.frame.back();
    if (robot.convention == rtgen::DhConvention::Standard) {
      out.axis.push_back(previous.linear().col(2));
      out.anchor.push_back(previous.translation());
      out.frame.push_back(previous * rot_z(theta) * move(0.0, dh.d) * move(dh.a, 0.0) * rot_x(dh.alpha));
    } else {
      const Eigen::Isometry3d joint = previous * rot_x(dh.alpha) * move(dh.a, 0.0);
      out.axis.push_back(joint.linear().col(2));
      out.anchor.push_back(joint.translation());
      out.frame.push_back(joint * rot_z(theta) * move(0.0, dh.d));
    }
  }
  return out;
}

}  // namespace rtgen_sil::internal
