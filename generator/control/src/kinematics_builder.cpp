//===- kinematics_builder.cpp - Symbolic forward kinematics and Jacobian --===//
#include "rtgen/control/kinematics_builder.hpp"

namespace rtgen {

std::vector<SymFrame> build_link_frames(ExprGraph& g, const SymbolicRobot& robot) {
  std::vector<SymFrame> frames;
  SymFrame previous{identity3(g), zero3(g)};
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    g.set_label(robot.tags[i] + ": forward kinematics");
    const JointGeometry& joint = robot.joints[i];
    SymFrame frame;
    frame.rotation = previous.rotation * joint.rotation;
    frame.origin = previous.origin + previous.rotation * joint.origin;
    frames.push_back(frame);
    previous = frame;
  }
  return frames;
}

std::array<std::vector<Sym>, 6> build_jacobian(ExprGraph& g, const SymbolicRobot& robot,
                                               const std::vector<SymFrame>& frames) {
  std::array<std::vector<Sym>, 6> jacobian;
  const Vec3 tip = frames.back().origin;
  const bool standard = robot.model->convention == DhConvention::Standard;
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    g.set_label(robot.tags[i] + ": Jacobian column");
    // The frame joint i moves in.
    const SymFrame base{identity3(g), zero3(g)};
    const SymFrame& moving = standard ? (i == 0 ? base : frames[i - 1]) : frames[i];
    const Vec3 z = column(moving.rotation, 2);
    const bool revolute = robot.joints[i].type == JointType::Revolute;
    const Vec3 linear = revolute ? cross(z, tip - moving.origin) : z;
    const Vec3 angular = revolute ? z : zero3(g);
    for (std::size_t r = 0; r < 3; ++r) {
      jacobian[r].push_back(linear[r]);
      jacobian[r + 3].push_back(angular[r]);
    }
  }
  return jacobian;
}

}  // namespace rtgen
