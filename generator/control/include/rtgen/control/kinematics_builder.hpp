//===- kinematics_builder.hpp - Symbolic forward kinematics and Jacobian -*- C++ -*-===//
//
// Forward kinematics (every link frame in the base frame, by chaining the DH
// transforms) and the geometric Jacobian, as Sym expressions.
//
// Jacobian: 6 x n, in the base frame, for the velocity of the origin of frame n
// (the end effector, no tool offset): rows vx vy vz wx wy wz. Column i is
// [z x (o_n - o); z] for a revolute joint and [z; 0] for a prismatic one, where z
// and o are the axis and origin of the frame joint i moves in (frame i-1 in
// standard DH, frame i in modified DH). This is KDL's ChainJntToJacSolver
// convention.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_KINEMATICS_BUILDER_H_
#define RTGEN_CONTROL_KINEMATICS_BUILDER_H_

#include <array>
#include <vector>

#include "rtgen/control/joint_geometry.hpp"

namespace rtgen {

/// A frame in the base frame: its rotation (columns are its axes) and origin (m).
struct SymFrame {
  Mat3 rotation;
  Vec3 origin;
};

/// frames[i] is frame i+1 in the base frame 0; frames.back() is the end effector.
std::vector<SymFrame> build_link_frames(ExprGraph& g, const SymbolicRobot& robot);

/// jacobian[row][joint], rows vx vy vz wx wy wz; `frames` from build_link_frames.
std::array<std::vector<Sym>, 6> build_jacobian(ExprGraph& g, const SymbolicRobot& robot,
                                               const std::vector<SymFrame>& frames);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_KINEMATICS_BUILDER_H_
