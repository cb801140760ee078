//===- joint_geometry.cpp - One DH joint as symbolic geometry -------------===//
#include "rtgen/control/joint_geometry.hpp"

#include <cmath>

namespace rtgen {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kSnapTolerance = 1e-12;

// Rz(theta) Rx(alpha)
Mat3 standard_rotation(ExprGraph& g, Sym st, Sym ct, double sa, double ca) {
  return {Vec3{ct, -(ca * st), sa * st}, Vec3{st, ca * ct, -(sa * ct)}, vec3(g, 0.0, sa, ca)};
}

// Rx(alpha) Rz(theta)
Mat3 modified_rotation(ExprGraph& g, Sym st, Sym ct, double sa, double ca) {
  return {Vec3{ct, -st, g.constant(0.0)}, Vec3{ca * st, ca * ct, g.constant(-sa)}, Vec3{sa * st, sa * ct, g.constant(ca)}};
}

}  // namespace

std::string joint_tag(const RobotModel& robot, std::size_t index, const std::string& source_path) {
  const JointSpec& joint = robot.joints[index];
  std::string tag = "joint " + std::to_string(index + 1) + " '" + joint.name + "'";
  if (joint.range.begin.line != 0) tag += " (" + source_path + ":" + std::to_string(joint.range.begin.line) + ")";
  return tag;
}

std::pair<double, double> exact_sin_cos(double angle) {
  const double quarter_turns = std::nearbyint(angle / kHalfPi);
  if (std::fabs(angle - quarter_turns * kHalfPi) < kSnapTolerance) {
    static constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
    static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0};
    const auto k = static_cast<long long>(quarter_turns);
    const auto index = static_cast<std::size_t>(((k % 4) + 4) % 4);
    return {kSin[index], kCos[index]};
  }
  return {std::sin(angle), std::cos(angle)};
}

JointGeometry joint_geometry(ExprGraph& g, DhConvention convention, const JointSpec& joint, const JointSymbols& symbols) {
  const auto [sa, ca] = exact_sin_cos(joint.dh.alpha);
  const double a = joint.dh.a;
  const Sym st = symbols.sin_theta;
  const Sym ct = symbols.cos_theta;
  const Sym d = joint.type == JointType::Prismatic ? symbols.q + g.constant(joint.dh.offset + joint.dh.d)
                                                   : g.constant(joint.dh.d);
  JointGeometry out;
  out.type = joint.type;
  if (convention == DhConvention::Standard) {
    out.rotation = standard_rotation(g, st, ct, sa, ca);
    out.origin = {a * ct, a * st, d};
    out.axis = vec3(g, 0.0, sa, ca);  // z_{i-1} seen from frame i: R_i^T e_z
    out.axis_point_in_parent = zero3(g);
    out.origin_from_axis_point = {g.constant(a), sa * d, ca * d};
  } else {
    out.rotation = modified_rotation(g, st, ct, sa, ca);
    out.origin = {g.constant(a), -(sa * d), ca * d};
    out.axis = vec3(g, 0.0, 0.0, 1.0);
    out.axis_point_in_parent = vec3(g, a, 0.0, 0.0);
    out.origin_from_axis_point = {g.constant(0.0), g.constant(0.0), d};
  }
  return out;
}

SymbolicRobot symbolic_robot(ExprGraph& g, const RobotModel& robot, const std::vector<JointSymbols>& symbols,
                             const std::string& source_path) {
  SymbolicRobot out;
  out.model = &robot;
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    out.tags.push_back(joint_tag(robot, i, source_path));
    g.set_label(out.tags.back() + ": DH transform");
    out.joints.push_back(joint_geometry(g, robot.convention, robot.joints[i], symbols[i]));
  }
  return out;
}

}  // namespace rtgen
