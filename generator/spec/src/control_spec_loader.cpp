//===- control_spec_loader.cpp - Reading a task's control section ---------===//
//
// The `control:` section of a robot-task (docs/spec-format.md, "Control
// section"): task function, trajectory generator, control law and monitors, after
// the classes of report App. C. Only the form is checked here; whether the law
// fits the resource and robot is checked by validate_task_model().
//
//===----------------------------------------------------------------------===//
#include <cmath>

#include "section_readers.hpp"
#include "spec_enums.hpp"
#include "rtgen/spec/task_spec_loader.hpp"

namespace rtgen {
namespace {

// Every key of a task function, whatever its kind (only_keys checks the kind's own).
const std::initializer_list<std::string_view> kTaskFunctionKeys = {
    "kind",      "goal",          "pose",      "alpha",       "cost",      "force",
    "velocity",  "normal_gain",   "direction", "normal_filter", "min_force", "normal_gate",
    "stiffness", "force_integral", "beta",     "orientation", "speed",     "action"};

class ControlSpecLoader {
public:
  ControlSpecLoader(YamlReader& reader, std::string task) : reader_(reader), task_(std::move(task)) {}

  std::optional<ControlSpec> run(const YAML::Node& node) {
    const std::string what = "the control of task '" + task_ + "'";
    if (!reader_.check_map(node, what, {"period", "force_sensor", "task_function", "trajectory", "law", "monitors"},
                           {"task_function"})) {
      return std::nullopt;
    }
    ControlSpec control;
    control.range = reader_.range_of(node);
    if (node["period"]) {
      std::int64_t period = 1;
      if (reader_.read_integer(node["period"], "the control period (base ticks)", 1, 1000000, period)) {
        control.period = static_cast<std::uint32_t>(period);
      }
    }
    if (node["force_sensor"] && reader_.read_name(node["force_sensor"], "the force sensor", control.force_sensor)) {
      control.force_sensor_range = reader_.range_of(node["force_sensor"]);
    }
    if (node["task_function"]) read_task_function(node["task_function"], control.task_function);
    if (control.task_function.kind == TaskFunctionKind::ContourFollowing && node["task_function"]) {
      if (!node["force_sensor"]) {
        reader_.error(node, what + " (contour_following) has no 'force_sensor' (required: the law reads the contact "
                      "force)", "missing-key");
      }
      if (node["trajectory"]) {
        reader_.error(node["trajectory"],
                      "'trajectory' does not apply to a contour_following task (eqs. 23-25 make x_d)", "unknown-key");
      }
    }
    if (node["trajectory"]) control.trajectory = read_trajectory(node["trajectory"]);
    if (node["law"]) control.law = read_law(node["law"], control.period);
    if (node["monitors"]) read_monitors(node["monitors"], control.monitors);
    return control;
  }

private:
  void read_number_key(const YAML::Node& map, const char* key, const std::string& what, double& out,
                       bool positive) {
    if (!map[key]) return;
    if (!reader_.read_number(map[key], what, out)) return;
    if (positive && !(out > 0.0)) reader_.error(map[key], what + " must be positive", "range");
  }

  void read_task_function(const YAML::Node& node, TaskFunctionSpec& out) {
    const std::string what = "the task function of task '" + task_ + "'";
    if (!reader_.check_map(node, what, kTaskFunctionKeys, {"kind"})) {
      return;
    }
    out.range = reader_.range_of(node);
    std::size_t kind = 0;
    if (!node["kind"] || !reader_.read_enum(node["kind"], "task function kind", spelling::task_function_kinds(), kind)) {
      return;
    }
    out.kind = static_cast<TaskFunctionKind>(kind);
    switch (out.kind) {
      case TaskFunctionKind::JointTracking:
        only_keys(node, what, {"goal"}, {"goal"});
        if (node["goal"] && reader_.read_numbers(node["goal"], "the joint goal", 0, out.goal)) {
          for (std::size_t i = 0; i < out.goal.size(); ++i) out.goal_ranges.push_back(reader_.range_of(node["goal"][i]));
        }
        break;
      case TaskFunctionKind::Se3Tracking:
        only_keys(node, what, {"pose"}, {"pose"});
        if (node["pose"]) out.pose = read_pose(node["pose"]);
        break;
      case TaskFunctionKind::Redundant:
        only_keys(node, what, {"pose", "alpha", "cost"}, {"pose"});
        if (node["pose"]) out.pose = read_pose(node["pose"]);
        read_number_key(node, "alpha", "the secondary-cost weight 'alpha'", out.alpha, false);
        if (node["cost"]) {
          std::size_t cost = 0;
          out.joint_limit_cost = reader_.read_enum(node["cost"], "secondary cost", {"joint_limits"}, cost);
        }
        break;
      case TaskFunctionKind::ContourFollowing:
        read_contour(node, what, out);
        break;
      case TaskFunctionKind::Conveyor:
        only_keys(node, what, {"speed"}, {"speed"});
        read_number_key(node, "speed", "the belt speed 'speed' (m/s)", out.speed, false);
        break;
      case TaskFunctionKind::Gripper:
        only_keys(node, what, {"action", "force"}, {"action"});
        read_action(node, {"open", "close"}, out.action);
        read_number_key(node, "force", "the grasp force 'force' (N)", out.force, true);
        break;
      case TaskFunctionKind::Fixture:
        only_keys(node, what, {"action"}, {"action"});
        read_action(node, {"lock", "unlock"}, out.action);
        break;
    }
  }

  // contour_following (report App. D, docs/control-codegen.md): f_d, v_d, the
  // travel direction, the force-loop and normal-estimator parameters, the attitude.
  void read_contour(const YAML::Node& node, const std::string& what, TaskFunctionSpec& out) {
    only_keys(node, what,
              {"force", "velocity", "direction", "normal_gain", "normal_filter", "min_force", "normal_gate",
               "stiffness", "force_integral", "beta", "orientation"},
              {"force", "velocity", "direction"});
    read_number_key(node, "force", "the contact force 'force' (N)", out.force, true);
    read_number_key(node, "velocity", "the tangential speed 'velocity' (m/s)", out.velocity, true);
    read_number_key(node, "normal_gain", "'normal_gain'", out.normal_gain, true);
    read_number_key(node, "normal_filter", "the normal filter time constant 'normal_filter' (s)", out.normal_filter,
                    true);
    read_number_key(node, "min_force", "the contact force threshold 'min_force' (N)", out.min_force, true);
    read_number_key(node, "normal_gate", "the normal gate ratio 'normal_gate'", out.normal_gate, true);
    read_number_key(node, "stiffness", "the contact stiffness estimate 'stiffness' (N/m)", out.stiffness, true);
    read_number_key(node, "force_integral", "the force integral gain 'force_integral' (1/s)", out.force_integral,
                    false);
    read_number_key(node, "beta", "'beta' (eq. 25)", out.beta, false);
    if (node["force_integral"] && out.force_integral < 0.0) {
      reader_.error(node["force_integral"], "'force_integral' must not be negative", "range");
    }
    if (node["beta"] && !(out.beta >= 0.0 && out.beta < 1.0)) {
      reader_.error(node["beta"], "'beta' must be in [0, 1)", "range");
    }
    if (node["normal_gate"] && !(out.normal_gate < 1.0)) {
      reader_.error(node["normal_gate"], "'normal_gate' must be below 1 (a ratio |<v, f>| / (|v| |f|))", "range");
    }
    if (node["direction"]) read_direction(node["direction"], out.direction);
    if (node["orientation"]) read_orientation(node["orientation"], out);
  }

  // direction: [x, y, z], base frame, not zero; stored normalised.
  void read_direction(const YAML::Node& node, double (&out)[3]) {
    std::vector<double> d;
    if (!reader_.read_numbers(node, "the travel direction 'direction' (x, y, z)", 3, d)) return;
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(n > 1e-9)) {
      reader_.error(node, "the travel direction 'direction' must not be zero", "range");
      return;
    }
    for (std::size_t i = 0; i < 3; ++i) out[i] = d[i] / n;
  }

  // orientation: hold (the attitude measured at start) | [ux, uy, uz, theta].
  void read_orientation(const YAML::Node& node, TaskFunctionSpec& out) {
    if (node.IsScalar()) {
      std::size_t index = 0;
      if (reader_.read_enum(node, "orientation", {"hold"}, index)) out.hold_orientation = true;
      return;
    }
    std::vector<double> r;
    if (!reader_.read_numbers(node, "the orientation (axis x, y, z, angle) or 'hold'", 4, r)) return;
    if (!unit_axis(node, r)) return;
    out.hold_orientation = false;
    for (std::size_t i = 0; i < 4; ++i) out.orientation[i] = r[i];
  }

  bool unit_axis(const YAML::Node& node, const std::vector<double>& rotation) {
    const double norm2 = rotation[0] * rotation[0] + rotation[1] * rotation[1] + rotation[2] * rotation[2];
    if (norm2 < 0.999 * 0.999 || norm2 > 1.001 * 1.001) {
      reader_.error(node, "the rotation axis must be a unit vector", "range");
      return false;
    }
    return true;
  }

  // Each task-function kind takes its own keys among those check_map allowed.
  void only_keys(const YAML::Node& node, const std::string& what, std::initializer_list<std::string_view> own,
                 std::initializer_list<std::string_view> required) {
    const std::string kind = node["kind"].Scalar();
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (key == "kind") continue;
      bool allowed = false;
      bool known = false;  // an unknown key is check_map's error already
      for (std::string_view name : own) allowed = allowed || name == key;
      for (std::string_view name : kTaskFunctionKeys) known = known || name == key;
      if (!allowed && known) {
        reader_.error(entry.first, "'" + key + "' does not apply to a " + kind + " task function", "unknown-key");
      }
    }
    for (std::string_view key : required) {
      if (!node[std::string(key)]) {
        reader_.error(node, what + " (" + kind + ") has no '" + std::string(key) + "' (required)", "missing-key");
      }
    }
  }

  void read_action(const YAML::Node& node, const std::vector<std::string_view>& choices, std::string& out) {
    std::size_t index = 0;
    if (node["action"] && reader_.read_enum(node["action"], "action", choices, index)) {
      out = std::string(choices[index]);
    }
  }

  std::optional<Pose> read_pose(const YAML::Node& node) {
    if (!reader_.check_map(node, "a pose", {"position", "rotation"}, {"position", "rotation"})) {
      return std::nullopt;
    }
    Pose pose;
    std::vector<double> position;
    std::vector<double> rotation;
    bool ok = node["position"] && reader_.read_numbers(node["position"], "the position (x, y, z in m)", 3, position);
    ok = node["rotation"] && reader_.read_numbers(node["rotation"], "the rotation (axis x, y, z, angle)", 4, rotation) && ok;
    if (!ok || !unit_axis(node["rotation"], rotation)) return std::nullopt;
    for (int i = 0; i < 3; ++i) pose.position[i] = position[static_cast<std::size_t>(i)];
    for (int i = 0; i < 4; ++i) pose.rotation[i] = rotation[static_cast<std::size_t>(i)];
    pose.position_range = reader_.range_of(node["position"]);
    return pose;
  }

  std::optional<TrajectorySpec> read_trajectory(const YAML::Node& node) {
    const std::string what = "the trajectory of task '" + task_ + "'";
    if (!reader_.check_map(node, what, {"kind", "duration", "omega", "zeta"}, {"kind"})) return std::nullopt;
    TrajectorySpec trajectory;
    trajectory.range = reader_.range_of(node);
    std::size_t kind = 0;
    if (!node["kind"] || !reader_.read_enum(node["kind"], "trajectory kind", spelling::trajectory_kinds(), kind)) {
      return std::nullopt;
    }
    trajectory.kind = static_cast<TrajectoryKind>(kind);
    if (trajectory.kind == TrajectoryKind::Quintic) {
      if (!node["duration"]) reader_.error(node, what + " (quintic) has no 'duration' (required)", "missing-key");
      read_number_key(node, "duration", "the trajectory duration (s)", trajectory.duration, true);
      if (node["omega"]) reader_.error(node["omega"], "'omega' applies to reference_model trajectories", "unknown-key");
      if (node["zeta"]) reader_.error(node["zeta"], "'zeta' applies to reference_model trajectories", "unknown-key");
    } else {
      read_number_key(node, "omega", "the natural frequency 'omega' (rad/s)", trajectory.omega, true);
      read_number_key(node, "zeta", "the damping ratio 'zeta'", trajectory.zeta, true);
      if (node["duration"]) reader_.error(node["duration"], "'duration' applies to quintic trajectories", "unknown-key");
    }
    return trajectory;
  }

  std::optional<LawSpec> read_law(const YAML::Node& node, std::uint32_t period) {
    const std::string what = "the control law of task '" + task_ + "'";
    if (!reader_.check_map(node, what,
                           {"kind", "k", "mu", "G", "D", "mass_model", "nonlinear_model", "model_period"},
                           {"kind"})) {
      return std::nullopt;
    }
    LawSpec law;
    law.range = reader_.range_of(node);
    law.model_period = period;
    std::size_t index = 0;
    if (!node["kind"] || !reader_.read_enum(node["kind"], "control law kind", spelling::law_kinds(), index)) {
      return std::nullopt;
    }
    law.kind = static_cast<LawKind>(index);
    read_number_key(node, "k", "the gain 'k'", law.k, true);
    read_number_key(node, "mu", "the gain 'mu'", law.mu, true);
    if (node["G"]) reader_.read_numbers(node["G"], "the gain matrix diagonal 'G'", 0, law.G);
    if (node["D"]) reader_.read_numbers(node["D"], "the gain matrix diagonal 'D'", 0, law.D);
    if (node["mass_model"] && reader_.read_enum(node["mass_model"], "mass model", spelling::mass_models(), index)) {
      law.mass_model = static_cast<MassModel>(index);
    }
    if (node["nonlinear_model"] &&
        reader_.read_enum(node["nonlinear_model"], "nonlinear model", spelling::nonlinear_models(), index)) {
      law.nonlinear_model = static_cast<NonlinearModel>(index);
    }
    if (node["model_period"]) {
      std::int64_t model_period = period;
      if (reader_.read_integer(node["model_period"], "the model period (base ticks)", 1, 1000000, model_period)) {
        if (model_period % period != 0) {
          reader_.error(node["model_period"], "the model period must be a multiple of the control period (" +
                                                  std::to_string(period) + ")", "range");
        }
        law.model_period = static_cast<std::uint32_t>(model_period);
      }
    }
    return law;
  }

  void read_monitors(const YAML::Node& node, std::vector<MonitorSpec>& out) {
    if (!reader_.check_sequence(node, "the monitors of task '" + task_ + "'")) return;
    const auto& keys = spelling::monitor_threshold_keys();
    for (const YAML::Node& item : node) {
      const std::string what = "a monitor of task '" + task_ + "'";
      if (!reader_.check_map(item, what, {"kind", "raises", "tolerance", "max_time", "max", "margin", "epsilon", "radius"},
                             {"kind", "raises"})) {
        continue;
      }
      MonitorSpec monitor;
      monitor.range = reader_.range_of(item);
      std::size_t kind = 0;
      if (!item["kind"] || !reader_.read_enum(item["kind"], "monitor kind", spelling::monitor_kinds(), kind)) continue;
      monitor.kind = static_cast<MonitorKind>(kind);
      const std::string threshold_key(keys[kind]);
      for (const auto& entry : item) {
        const std::string key = entry.first.Scalar();
        if (key != "kind" && key != "raises" && key != threshold_key) {
          reader_.error(entry.first, "'" + key + "' does not apply to a " + std::string(spelling::monitor_kinds()[kind]) +
                                         " monitor (its threshold is '" + threshold_key + "')", "unknown-key");
        }
      }
      if (!item[threshold_key]) {
        reader_.error(item, what + " (" + std::string(spelling::monitor_kinds()[kind]) + ") has no '" + threshold_key +
                                "' (required)", "missing-key");
        continue;
      }
      if (!reader_.read_number(item[threshold_key], "'" + threshold_key + "'", monitor.threshold)) continue;
      if (!(monitor.threshold > 0.0)) {
        reader_.error(item[threshold_key], "'" + threshold_key + "' must be positive", "range");
        continue;
      }
      if (!item["raises"] || !reader_.read_name(item["raises"], "the raised condition", monitor.raises)) continue;
      monitor.raises_range = reader_.range_of(item["raises"]);
      out.push_back(std::move(monitor));
    }
  }

  YamlReader& reader_;
  std::string task_;
};

}  // namespace

std::optional<ControlSpec> read_control_spec(YamlReader& reader, const YAML::Node& node,
                                             const std::string& task_name) {
  return ControlSpecLoader(reader, task_name).run(node);
}

}  // namespace rtgen
