//===- robot_model.hpp - Kinematic and dynamic model of an arm -*- C++ -*-===//
//
// A serial arm described by Denavit-Hartenberg parameters (standard or modified),
// joint limits, link inertial parameters and actuator data
// (docs/spec-format.md, "Robot model"). Units are SI; angles in radians.
// Actuator inertia and friction are on the motor side (as in Corke's Robotics
// Toolbox); `max_torque` is at the joint.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SPEC_ROBOT_MODEL_H_
#define RTGEN_SPEC_ROBOT_MODEL_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rtgen/support/diagnostics.hpp"
#include "rtgen/support/source_manager.hpp"

namespace rtgen {

enum class DhConvention { Standard, Modified };
enum class JointType { Revolute, Prismatic };

struct DhParameters {
  double a = 0.0;      ///< link length (m)
  double alpha = 0.0;  ///< link twist (rad)
  double d = 0.0;      ///< link offset (m)
  double offset = 0.0; ///< joint variable offset (rad or m)
};

struct JointLimits {
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;  ///< rad/s or m/s
  double effort = 0.0;    ///< N·m or N
};

struct LinkInertia {
  double mass = 0.0;                              ///< kg
  std::array<double, 3> com{};                    ///< centre of mass in the link frame (m)
  std::array<double, 6> inertia{};                ///< Ixx Iyy Izz Ixy Ixz Iyz about the COM (kg·m²)
};

struct ActuatorSpec {
  double gear_ratio = 1.0;
  double motor_inertia = 0.0;     ///< kg·m², motor side
  double max_torque = 0.0;        ///< N·m, joint side
  double viscous_friction = 0.0;  ///< N·m·s/rad, motor side
  double coulomb_friction = 0.0;  ///< N·m, motor side
};

struct JointSpec {
  std::string name;
  SourceRange range;
  JointType type = JointType::Revolute;
  DhParameters dh;
  JointLimits limits;
  LinkInertia link;
  std::optional<ActuatorSpec> actuator;
};

struct RobotModel {
  std::string name;
  SourceRange name_range;
  FileId file = kNoFile;
  std::string source;
  DhConvention convention = DhConvention::Standard;
  std::array<double, 3> gravity{0.0, 0.0, -9.81};
  std::vector<JointSpec> joints;

  std::size_t dof() const { return joints.size(); }
};

/// Reads a robot model file; std::nullopt with diagnostics on any error.
std::optional<RobotModel> load_robot_model(const SourceManager& sources, FileId file, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_SPEC_ROBOT_MODEL_H_
