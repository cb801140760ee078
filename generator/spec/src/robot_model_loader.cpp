//===- robot_model_loader.cpp - Reading a robot model file ----------------===//
#include <cmath>
#include <set>

#include "rtgen/spec/robot_model.hpp"
#include "rtgen/yaml/yaml_reader.hpp"

namespace rtgen {
namespace {

constexpr std::size_t kMaxJoints = 16;

class RobotModelLoader {
public:
  RobotModelLoader(const SourceManager& sources, FileId file, DiagEngine& diags)
      : reader_(sources, file, diags), diags_(diags) {}

  std::optional<RobotModel> run() {
    const std::size_t errors_before = diags_.error_count();
    std::optional<YAML::Node> root = reader_.parse();
    if (!root) return std::nullopt;
    const YAML::Node& top = *root;
    if (!reader_.check_map(top, "the robot model", {"rtgen", "robot", "source", "dh_convention", "gravity", "joints"},
                           {"rtgen", "robot", "dh_convention", "joints"})) {
      return std::nullopt;
    }
    RobotModel robot;
    robot.file = reader_.file();
    std::int64_t version = 0;
    if (top["rtgen"]) reader_.read_integer(top["rtgen"], "the format version 'rtgen'", 1, 1, version);
    if (top["robot"] && reader_.read_name(top["robot"], "the robot", robot.name)) {
      robot.name_range = reader_.range_of(top["robot"]);
    }
    if (top["source"]) reader_.read_string(top["source"], "'source'", robot.source);
    std::size_t convention = 0;
    if (top["dh_convention"] &&
        reader_.read_enum(top["dh_convention"], "DH convention", {"standard", "modified"}, convention)) {
      robot.convention = static_cast<DhConvention>(convention);
    }
    if (top["gravity"]) read_vector3(top["gravity"], "the gravity vector", robot.gravity);
    if (top["joints"]) read_joints(top["joints"], robot);
    if (diags_.error_count() > errors_before) return std::nullopt;
    return robot;
  }

private:
  void read_vector3(const YAML::Node& node, const std::string& what, std::array<double, 3>& out) {
    std::vector<double> values;
    if (reader_.read_numbers(node, what, 3, values)) std::copy(values.begin(), values.end(), out.begin());
  }

  bool read_number_at(const YAML::Node& map, const char* key, const std::string& what, double& out) {
    return map[key] && reader_.read_number(map[key], what, out);
  }

  void require(bool condition, const YAML::Node& node, const std::string& message) {
    if (!condition) reader_.error(node, message, "range");
  }

  void read_joints(const YAML::Node& node, RobotModel& robot) {
    if (!reader_.check_sequence(node, "'joints'")) return;
    if (node.size() == 0 || node.size() > kMaxJoints) {
      reader_.error(node, "a robot has 1 to " + std::to_string(kMaxJoints) + " joints, found " +
                              std::to_string(node.size()), "range");
      return;
    }
    std::set<std::string> names;
    for (const YAML::Node& item : node) {
      JointSpec joint;
      if (read_joint(item, robot.joints.size() + 1, joint)) {
        if (!names.insert(joint.name).second) {
          reader_.error(item["name"], "duplicate joint name '" + joint.name + "'", "duplicate");
        }
        robot.joints.push_back(std::move(joint));
      }
    }
  }

  bool read_joint(const YAML::Node& node, std::size_t index, JointSpec& joint) {
    const std::string what = "joint " + std::to_string(index);
    if (!reader_.check_map(node, what, {"name", "type", "dh", "limits", "link", "actuator"},
                           {"name", "type", "dh", "limits", "link"})) {
      return false;
    }
    joint.range = reader_.range_of(node);
    bool ok = node["name"] && reader_.read_name(node["name"], "a joint", joint.name);
    std::size_t type = 0;
    if (node["type"] && reader_.read_enum(node["type"], "joint type", {"revolute", "prismatic"}, type)) {
      joint.type = static_cast<JointType>(type);
    }
    ok = node["dh"] && read_dh(node["dh"], what, joint.dh) && ok;
    ok = node["limits"] && read_limits(node["limits"], what, joint.limits) && ok;
    ok = node["link"] && read_link(node["link"], what, joint.link) && ok;
    if (node["actuator"]) {
      ActuatorSpec actuator;
      if (read_actuator(node["actuator"], what, actuator)) joint.actuator = actuator;
    }
    return ok;
  }

  bool read_dh(const YAML::Node& node, const std::string& joint, DhParameters& dh) {
    if (!reader_.check_map(node, "the DH parameters of " + joint, {"a", "alpha", "d", "offset"}, {"a", "alpha", "d"})) {
      return false;
    }
    bool ok = read_number_at(node, "a", "DH 'a'", dh.a);
    ok = read_number_at(node, "alpha", "DH 'alpha'", dh.alpha) && ok;
    ok = read_number_at(node, "d", "DH 'd'", dh.d) && ok;
    if (node["offset"]) ok = reader_.read_number(node["offset"], "DH 'offset'", dh.offset) && ok;
    return ok;
  }

  bool read_limits(const YAML::Node& node, const std::string& joint, JointLimits& limits) {
    if (!reader_.check_map(node, "the limits of " + joint, {"lower", "upper", "velocity", "effort"},
                           {"lower", "upper", "velocity", "effort"})) {
      return false;
    }
    bool ok = read_number_at(node, "lower", "'lower'", limits.lower);
    ok = read_number_at(node, "upper", "'upper'", limits.upper) && ok;
    ok = read_number_at(node, "velocity", "'velocity'", limits.velocity) && ok;
    ok = read_number_at(node, "effort", "'effort'", limits.effort) && ok;
    if (!ok) return false;
    require(limits.lower < limits.upper, node["upper"], "the upper limit of " + joint + " must exceed its lower limit");
    require(limits.velocity > 0.0, node["velocity"], "the velocity limit of " + joint + " must be positive");
    require(limits.effort > 0.0, node["effort"], "the effort limit of " + joint + " must be positive");
    return limits.lower < limits.upper && limits.velocity > 0.0 && limits.effort > 0.0;
  }

  bool read_link(const YAML::Node& node, const std::string& joint, LinkInertia& link) {
    if (!reader_.check_map(node, "the link of " + joint, {"mass", "com", "inertia"}, {"mass", "com", "inertia"})) {
      return false;
    }
    bool ok = read_number_at(node, "mass", "the link mass", link.mass);
    std::vector<double> values;
    if (node["com"] && reader_.read_numbers(node["com"], "the centre of mass 'com'", 3, values)) {
      std::copy(values.begin(), values.end(), link.com.begin());
    } else {
      ok = false;
    }
    if (node["inertia"] && reader_.read_numbers(node["inertia"], "the inertia [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]", 6, values)) {
      std::copy(values.begin(), values.end(), link.inertia.begin());
    } else {
      ok = false;
    }
    if (!ok) return false;
    require(link.mass >= 0.0, node["mass"], "the link mass of " + joint + " must not be negative");
    if (!positive_semidefinite(link.inertia)) {
      reader_.error(node["inertia"], "the inertia of " + joint + " is not positive semi-definite", "range");
      return false;
    }
    return link.mass >= 0.0;
  }

  // Sylvester's criterion on the principal minors of the symmetric 3x3 tensor.
  static bool positive_semidefinite(const std::array<double, 6>& i) {
    const double xx = i[0], yy = i[1], zz = i[2], xy = i[3], xz = i[4], yz = i[5];
    const double tolerance = -1e-12;
    const double minors2[3] = {xx * yy - xy * xy, xx * zz - xz * xz, yy * zz - yz * yz};
    const double det = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
    return xx >= tolerance && yy >= tolerance && zz >= tolerance && minors2[0] >= tolerance &&
           minors2[1] >= tolerance && minors2[2] >= tolerance && det >= tolerance;
  }

  bool read_actuator(const YAML::Node& node, const std::string& joint, ActuatorSpec& actuator) {
    if (!reader_.check_map(node, "the actuator of " + joint,
                           {"gear_ratio", "motor_inertia", "max_torque", "viscous_friction", "coulomb_friction"},
                           {"max_torque"})) {
      return false;
    }
    bool ok = read_number_at(node, "max_torque", "'max_torque'", actuator.max_torque);
    if (node["gear_ratio"]) ok = reader_.read_number(node["gear_ratio"], "'gear_ratio'", actuator.gear_ratio) && ok;
    if (node["motor_inertia"]) ok = reader_.read_number(node["motor_inertia"], "'motor_inertia'", actuator.motor_inertia) && ok;
    if (node["viscous_friction"]) ok = reader_.read_number(node["viscous_friction"], "'viscous_friction'", actuator.viscous_friction) && ok;
    if (node["coulomb_friction"]) ok = reader_.read_number(node["coulomb_friction"], "'coulomb_friction'", actuator.coulomb_friction) && ok;
    if (!ok) return false;
    require(actuator.max_torque > 0.0, node["max_torque"], "'max_torque' of " + joint + " must be positive");
    if (node["gear_ratio"]) require(actuator.gear_ratio != 0.0, node["gear_ratio"], "'gear_ratio' must not be zero");
    if (node["motor_inertia"]) require(actuator.motor_inertia >= 0.0, node["motor_inertia"], "'motor_inertia' must not be negative");
    if (node["viscous_friction"]) require(actuator.viscous_friction >= 0.0, node["viscous_friction"], "'viscous_friction' must not be negative");
    if (node["coulomb_friction"]) require(actuator.coulomb_friction >= 0.0, node["coulomb_friction"], "'coulomb_friction' must not be negative");
    return true;
  }

  YamlReader reader_;
  DiagEngine& diags_;
};

}  // namespace

std::optional<RobotModel> load_robot_model(const SourceManager& sources, FileId file, DiagEngine& diags) {
  try {
    return RobotModelLoader(sources, file, diags).run();
  } catch (const std::exception& e) {
    diags.error("yaml-syntax", {sources.loc_at(file, 0), {}}, std::string("cannot read YAML: ") + e.what());
    return std::nullopt;
  }
}

}  // namespace rtgen
