//===- control_codegen.cpp - Control laws and glue as embedded C++ --------===//
#include "rtgen/control/control_codegen.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "rtgen/control/expr_emitter.hpp"
#include "rtgen/control/robot_model_codegen.hpp"
#include "rtgen/emit/cpp_identifier.hpp"
#include "rtgen/emit/templates.hpp"

namespace rtgen {
namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

std::string list(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + double_literal(values[i]);
  return out;
}

std::string u(std::size_t v) { return std::to_string(v) + "U"; }

class ControlCodegen {
public:
  ControlCodegen(const TaskModel& tasks, const std::vector<RobotModel>& robots, const KirProgram& program,
                 const SourceManager& sources, DiagEngine& diags, const ControlCodegenOptions& options)
      : tasks_(tasks), robots_(robots), program_(program), sources_(sources), diags_(diags), options_(options) {}

  std::optional<std::vector<GeneratedFile>> run() {
    ns_ = "rtgen_app_" + cpp_identifier(options_.app);
    banner_ = generated_banner(options_.provenance);
    for (const KirCondition& c : program_.conditions) in_automaton_.insert(c.name);
    if (!check()) return std::nullopt;
    collect_sensors();
    std::vector<GeneratedFile> files;
    // (a) robot models.
    for (const ResourceSpec& r : tasks_.resources) {
      if (r.kind != ResourceKind::Manipulator) continue;
      const RobotModel* robot = find_robot(r.robot);
      if (robot == nullptr || robots_used_.count(robot->name)) continue;
      robots_used_.insert(robot->name);
      robot_order_.push_back(robot);
      RobotModelCodegenOptions model_options;
      model_options.source_path = robot->file == kNoFile ? robot->name : sources_.path(robot->file);
      model_options.provenance = model_options.source_path;
      for (GeneratedFile& f : robot_model_to_cpp(*robot, model_options)) files.push_back(std::move(f));
    }
    // (b) control laws.
    std::string robots_hpp, robots_cpp, model_includes;
    for (const RobotModel* robot : robot_order_) {
      std::map<std::string, std::string> v = robot_values(*robot);
      robots_hpp += render_template(get_template("control_robot.hpp.tpl"), v) + "\n";
      robots_cpp += render_template(get_template("control_robot.cpp.tpl"), v) + "\n";
      model_includes += "#include \"" + cpp_identifier(robot->name) + "_model.hpp\"\n";
    }
    std::string classes_hpp, classes_cpp;
    for (const TaskSpec& task : tasks_.tasks) {
      if (!task.control || !has_exec_for(task)) continue;
      classes_hpp += render_template(get_template("control_task.hpp.tpl"), task_values(task));
      classes_cpp += render_template(get_template(cpp_template(task)), task_values(task));
    }
    const std::string base = cpp_identifier(options_.app);
    std::map<std::string, std::string> v;
    v["BANNER"] = banner_;
    v["APP"] = options_.app;
    v["NAMESPACE"] = ns_;
    v["GUARD"] = upper("RTGEN_GENERATED_" + base + "_CONTROL_HPP_");
    v["AUTOMATON_HEADER"] = base + "_automaton.hpp";
    v["MODEL_INCLUDES"] = model_includes;
    v["ROBOTS"] = robots_hpp;
    v["CLASSES"] = classes_hpp;
    v["HEADER"] = base + "_control.hpp";
    files.push_back({base + "_control.hpp", render_template(get_template("control.hpp.tpl"), v)});
    v["ROBOTS"] = robots_cpp;
    v["CLASSES"] = classes_cpp;
    files.push_back({base + "_control.cpp", render_template(get_template("control.cpp.tpl"), v)});
    // (c) glue.
    files.push_back({base + "_application.hpp", application(base)});
    return files;
  }

private:
  // ---- checks -------------------------------------------------------------
  bool unsupported(const SourceRange& range, const std::string& message) {
    diags_.error("unsupported-control", range, message);
    ok_ = false;
    return false;
  }

  bool check() {
    for (const TaskSpec& task : tasks_.tasks) {
      if (!task.control) continue;
      const ControlSpec& c = *task.control;
      const TaskFunctionKind kind = c.task_function.kind;
      const SourceRange where = c.task_function.range.begin.valid() ? c.task_function.range : c.range;
      if (!c.force_sensor.empty() && !manipulator(kind)) {
        unsupported(c.force_sensor_range, "a force_sensor is read by manipulator tasks only");
      }
      if (kind == TaskFunctionKind::ContourFollowing) check_contour(c);
      if (manipulator(kind)) {
        const RobotModel* robot = robot_of(task);
        if (robot == nullptr) {
          unsupported(where, "task '" + task.name + "': no robot model for its resource");
          continue;
        }
        if (kind != TaskFunctionKind::JointTracking && robot->dof() != 6) {
          unsupported(where, "control kind '" + std::string(task_function_kind_name(kind)) +
                                 "' is supported for 6-joint robots only yet");
        }
        if (kind == TaskFunctionKind::JointTracking && c.task_function.goal.empty()) {
          unsupported(where, "task '" + task.name + "': joint_tracking needs a goal");
        }
        if ((kind == TaskFunctionKind::Se3Tracking || kind == TaskFunctionKind::Redundant) && !c.task_function.pose) {
          unsupported(where, "task '" + task.name + "': " + std::string(task_function_kind_name(kind)) +
                                 " needs a pose");
        }
        if (kind != TaskFunctionKind::JointTracking && c.trajectory &&
            c.trajectory->kind == TrajectoryKind::ReferenceModel) {
          unsupported(c.trajectory->range, "trajectory 'reference_model' is supported for joint_tracking only yet");
        }
        for (const MonitorSpec& m : c.monitors) {
          if (m.kind == MonitorKind::Singularity && robot->dof() != 6) {
            unsupported(m.range, "monitor 'singularity' is supported for 6-joint robots only yet");
          }
        }
      } else {
        for (const MonitorSpec& m : c.monitors) {
          if (m.kind != MonitorKind::Watchdog) {
            unsupported(m.range, "monitor '" + std::string(monitor_kind_name(m.kind)) +
                                     "' is not supported yet on a " +
                                     std::string(task_function_kind_name(kind)) + " task");
          }
        }
      }
    }
    return ok_;
  }

  // contour_following: the ContourFollowing block runs with CONT.NEW only, and has no target.
  void check_contour(const ControlSpec& c) {
    if (c.law && c.law->kind != LawKind::Newton) {
      unsupported(c.law->range, "contour_following is generated with the CONT.NEW law (kind: newton) only");
    }
    for (const MonitorSpec& m : c.monitors) {
      if (m.kind == MonitorKind::TargetReached) {
        unsupported(m.range, "monitor 'target_reached' does not apply to a contour_following task (no target; "
                             "use back_to_initial)");
      }
    }
  }

  static bool manipulator(TaskFunctionKind k) {
    return k == TaskFunctionKind::JointTracking || k == TaskFunctionKind::Se3Tracking ||
           k == TaskFunctionKind::Redundant || k == TaskFunctionKind::ContourFollowing;
  }

  const RobotModel* find_robot(const std::string& name) const {
    for (const RobotModel& r : robots_) {
      if (r.name == name) return &r;
    }
    return nullptr;
  }

  const RobotModel* robot_of(const TaskSpec& task) const {
    const ResourceSpec* r = tasks_.find_resource(task.resource);
    return r ? find_robot(r->robot) : nullptr;
  }

  bool has_exec_for(const TaskSpec& task) const {
    for (const KirExec& x : program_.execs) {
      if (x.role == ExecRole::Control && x.task == task.name) return true;
    }
    return false;
  }

  // Sensor ids: the conditions' sensor: fields, then the tasks' force_sensor:
  // fields, first occurrence each.
  void collect_sensors() {
    auto add = [&](const std::string& name) {
      if (!name.empty() && std::find(sensors_.begin(), sensors_.end(), name) == sensors_.end()) {
        sensors_.push_back(name);
      }
    };
    for (const ConditionSpec& c : tasks_.conditions) add(c.sensor);
    for (const TaskSpec& t : tasks_.tasks) {
      if (t.control) add(t.control->force_sensor);
    }
  }

  std::size_t sensor_index(const std::string& name) const {
    return static_cast<std::size_t>(std::find(sensors_.begin(), sensors_.end(), name) - sensors_.begin());
  }

  // A sensor some task reads as its force sensor; its contact threshold (N): the
  // min_force of the first contour_following task reading it, else the default.
  bool force_sensor(const std::string& name, double& threshold) const {
    bool bound = false;
    threshold = TaskFunctionSpec{}.min_force;
    for (const TaskSpec& t : tasks_.tasks) {
      if (name.empty() || !t.control || t.control->force_sensor != name) continue;
      if (t.control->task_function.kind == TaskFunctionKind::ContourFollowing) {
        threshold = t.control->task_function.min_force;
        return true;
      }
      bound = true;
    }
    return bound;
  }

  std::string location(const SourceRange& range) const {
    if (!range.begin.valid()) return "?";
    return sources_.path(range.begin.file) + ":" + std::to_string(range.begin.line) + ":" +
           std::to_string(range.begin.column);
  }

  static std::string arm(const RobotModel& robot) { return cpp_identifier(robot.name) + "_control"; }
  static std::string class_name(const TaskSpec& task) { return cpp_identifier(task.name) + "Control"; }

  // ---- robots ---------------------------------------------------------------
  std::map<std::string, std::string> robot_values(const RobotModel& robot) const {
    std::map<std::string, std::string> v;
    v["ROBOT"] = robot.name;
    v["ROBOT_SOURCE"] = robot.file == kNoFile ? "" : sources_.path(robot.file);
    v["MODEL_NS"] = robot_model_namespace(robot);
    v["ARM"] = arm(robot);
    if (robot.dof() == 6) {
      v["DET_DECLARATION"] = "/// det J(q) of the generated model.\ndouble jacobian_determinant(const Vec& q) noexcept;\n";
      v["DET_DEFINITION"] =
          "\ndouble jacobian_determinant(const Vec& q) noexcept {\n"
          "  " + robot_model_namespace(robot) + "::Configuration cfg{};\n"
          "  " + robot_model_namespace(robot) + "::make_configuration(to_model(q), cfg);\n"
          "  " + robot_model_namespace(robot) + "::Jacobian jac{};\n"
          "  " + robot_model_namespace(robot) + "::jacobian(cfg, jac);\n"
          "  return " + robot_model_namespace(robot) + "::jacobian_determinant(jac);\n}\n";
    } else {
      v["DET_DECLARATION"] = "";
      v["DET_DEFINITION"] = "";
    }
    return v;
  }

  // ---- tasks ----------------------------------------------------------------
  static const char* cpp_template(const TaskSpec& task) {
    switch (task.control->task_function.kind) {
      case TaskFunctionKind::JointTracking: return "control_joint.cpp.tpl";
      case TaskFunctionKind::Se3Tracking: return "control_se3.cpp.tpl";
      case TaskFunctionKind::Redundant: return "control_redundant.cpp.tpl";
      case TaskFunctionKind::ContourFollowing: return "control_contour.cpp.tpl";
      case TaskFunctionKind::Conveyor: return "control_conveyor.cpp.tpl";
      default: return "control_discrete.cpp.tpl";
    }
  }

  std::string condition_expr(const std::string& name) const {
    return "rtgen_rt::index_of(Condition::" + cpp_identifier(name) + ")";
  }

  // The processing the task's observers attach to a condition (report §2.2.6).
  std::string processing_text(const TaskSpec& task, const std::string& condition) const {
    for (const ConditionRef& p : task.post) {
      if (p.name == condition) return "post-condition";
    }
    for (const ObserverSpec& o : task.observers) {
      if (o.condition.name == condition) return "observer type " + std::to_string(o.type);
    }
    for (const ConditionRef& e : task.errors) {
      if (e.name == condition) return "error condition";
    }
    return "not watched by this task";
  }

  std::string monitors_code(const TaskSpec& task, bool reset) const {
    std::string out;
    bool back_home = false;
    if (!reset) out += force_norm_code(task);
    for (const MonitorSpec& m : task.control->monitors) {
      const std::string where = location(m.range);
      if (!in_automaton_.count(m.raises)) {
        out += "  // " + where + ": " + std::string(monitor_kind_name(m.kind)) + " raises " + m.raises +
               ", which the plan never reads: not published.\n";
        continue;
      }
      if (reset) {
        out += "  context.publish(" + condition_expr(m.raises) + ", false);  // " + where + "\n";
        continue;
      }
      const std::string th = double_literal(m.threshold);
      std::string expr;
      switch (m.kind) {
        case MonitorKind::TargetReached: expr = "(goal_norm < " + th + ") && (speed_norm < " + th + ")"; break;
        case MonitorKind::Watchdog: expr = "t > " + th; break;
        case MonitorKind::TrackingError: expr = "tracking_norm > " + th; break;
        case MonitorKind::JointLimits: expr = arm(*robot_of(task)) + "::limit_distance(q) < " + th; break;
        case MonitorKind::Singularity:
          expr = "std::fabs(" + arm(*robot_of(task)) + "::jacobian_determinant(q)) < " + th;
          break;
        case MonitorKind::BackToInitial:
          back_home = true;
          expr = "left_home_ && (home_norm < " + th + ")";
          break;
        case MonitorKind::ForceThreshold:
          if (task.control->force_sensor.empty()) {
            expr = "false";
            out += "  // force_threshold: the task binds no force_sensor; never raised.\n";
          } else {
            expr = "force_norm > " + th;
          }
          break;
      }
      out += "  // " + where + ": " + std::string(monitor_kind_name(m.kind)) + " -> " + m.raises + " (" +
             processing_text(task, m.raises) + ")\n";
      out += "  context.publish(" + condition_expr(m.raises) + ", " + expr + ");\n";
    }
    if (reset) return out;
    // (contour_following updates left_home_ itself, with kTargetTolerance = the same radius.)
    if (back_home && task.control->task_function.kind != TaskFunctionKind::ContourFollowing) {
      for (const MonitorSpec& m : task.control->monitors) {
        if (m.kind == MonitorKind::BackToInitial) {
          out += "  left_home_ = left_home_ || (home_norm > " + double_literal(m.threshold) + ");\n";
          break;
        }
      }
    }
    if (manipulator(task.control->task_function.kind)) {
      out += "  static_cast<void>(tracking_norm);\n  static_cast<void>(goal_norm);\n"
             "  static_cast<void>(speed_norm);\n  static_cast<void>(home_norm);";
    } else {
      if (!out.empty() && out.back() == '\n') out.pop_back();
    }
    return out;
  }

  // |f| of the task's force sensor, for force_threshold (contour_following reads
  // the force for its law: force_norm is already there).
  std::string force_norm_code(const TaskSpec& task) const {
    bool needed = false;
    for (const MonitorSpec& m : task.control->monitors) {
      needed = needed || (m.kind == MonitorKind::ForceThreshold && in_automaton_.count(m.raises));
    }
    if (!needed || task.control->force_sensor.empty() ||
        task.control->task_function.kind == TaskFunctionKind::ContourFollowing) {
      return "";
    }
    return "  static_cast<void>(read_force(context, kForceSensor, force_));  // " + task.control->force_sensor + " " +
           location(task.control->force_sensor_range) + "\n"
           "  const double force_norm = rtgen_rt::control::norm(force_);\n";
  }

  double target_tolerance(const TaskSpec& task) const { return monitor_threshold(task, MonitorKind::TargetReached); }

  double monitor_threshold(const TaskSpec& task, MonitorKind kind) const {
    for (const MonitorSpec& m : task.control->monitors) {
      if (m.kind == kind) return m.threshold;
    }
    return -1.0;
  }

  // The class comment: what the task moves along, and how it ends.
  static std::string motion_text(const TaskFunctionSpec& tf, const TrajectorySpec& traj) {
    if (tf.kind == TaskFunctionKind::ContourFollowing) {
      return "f_d " + double_literal(tf.force) + " N, v_d " + double_literal(tf.velocity) + " m/s along [" +
             list({tf.direction[0], tf.direction[1], tf.direction[2]}) + "]";
    }
    if (traj.kind == TrajectoryKind::Quintic) return "quintic " + double_literal(traj.duration) + " s";
    return "reference model";
  }

  static std::string ending_text(const TaskFunctionSpec& tf, bool has_post) {
    if (has_post) return "ends by its post-conditions.";
    if (tf.kind == TaskFunctionKind::ContourFollowing) {
      return "reports its termination when back at its initial contact point.";
    }
    return "reports its termination when its target is reached.";
  }

  // contour_following (control_contour.cpp.tpl): the constants of
  // ContourFollowingConfig folded from the spec, the held attitude, the law state.
  std::string contour_members(const TaskSpec& task, const std::string& a, std::map<std::string, std::string>& v) const {
    const TaskFunctionSpec& tf = task.control->task_function;
    const std::string where = "  // " + location(tf.range) + "\n";
    auto constant = [](const std::string& name, double value, const std::string& what) {
      return "  static constexpr double " + name + " = " + double_literal(value) + ";  // " + what + "\n";
    };
    std::string m = where;
    m += constant("kForce", tf.force, "f_d: desired normal force (N)");
    m += constant("kVelocity", tf.velocity, "v_d: contouring speed (m/s)");
    m += constant("kForceCompliance", tf.normal_gain / tf.stiffness,
                  "normal_gain " + double_literal(tf.normal_gain) + " / stiffness " + double_literal(tf.stiffness) +
                      " N/m (m/N)");
    m += constant("kForceIntegral", tf.force_integral, "force_integral (1/s)");
    m += constant("kIntegralLimit", 2.0 * tf.force, "|I| clamp: 2 f_d x 1 s (N s)");
    m += constant("kBeta", tf.beta, "beta of eq. 25");
    m += constant("kNormalFilter", tf.normal_filter, "normal_filter: time constant of N_c (s)");
    m += constant("kMinForce", tf.min_force, "min_force: no contact below (N)");
    m += constant("kMinSpeed", 1.0e-3, "f_T = 0 below this tool speed (m/s, eq. 18)");
    m += constant("kNormalGate", tf.normal_gate, "normal_gate: N_c held while |<v, f>| > gate |v| |f|");
    m += "  static rtgen_rt::control::ContourFollowingConfig config(double period_s) noexcept;\n";
    v["DIRECTION"] = "{" + list({tf.direction[0], tf.direction[1], tf.direction[2]}) + "}";
    v["TF_LOCATION"] = location(tf.range);
    v["LAW_LOCATION"] = location(task.control->law ? task.control->law->range : task.control->range);
    if (tf.hold_orientation) {
      v["HELD_ORIENTATION"] = "start_pose_.r";
      v["HELD_TEXT"] = "orientation: hold (the attitude measured at start)";
      v["HELD_DEFINITION"] = "";
    } else {
      Pose held;
      for (int i = 0; i < 4; ++i) held.rotation[i] = tf.orientation[i];
      const std::vector<double> axis_angle(tf.orientation, tf.orientation + 4);
      m += "  static rtgen_rt::control::Rotation held_orientation() noexcept;\n";
      v["HELD_ORIENTATION"] = "held_orientation()";
      v["HELD_TEXT"] = "orientation: the spec's (" + location(tf.range) + ")";
      v["HELD_DEFINITION"] = "\nrtgen_rt::control::Rotation " + class_name(task) + "::held_orientation() noexcept {\n" +
                             "  // orientation [" + list(axis_angle) + "] " + location(tf.range) + "\n" +
                             "  return rtgen_rt::control::Rotation{" + pose_rotation(held) + "};\n}\n";
    }
    m += "  rtgen_rt::control::ContourFollowing<" + a + "::kDof> law_;\n";
    m += "  " + a + "::Dynamics dynamics_;\n  rtgen_rt::control::Pose start_pose_{};\n";
    return m;
  }

  static std::string mass_name(MassModel m) {
    return m == MassModel::Full ? "kFull" : (m == MassModel::Diagonal ? "kDiagonal" : "kConstant");
  }
  static std::string nonlinear_name(NonlinearModel m) {
    return m == NonlinearModel::Full ? "kFull" : (m == NonlinearModel::Gravity ? "kGravity" : "kNone");
  }

  std::vector<double> gains(const std::vector<double>& g, std::size_t n) const {
    return g.empty() ? std::vector<double>(n, 1.0) : g;
  }

  std::string pose_rotation(const Pose& pose) const {
    double ux = pose.rotation[0], uy = pose.rotation[1], uz = pose.rotation[2];
    const double n = std::sqrt(ux * ux + uy * uy + uz * uz);
    if (n > 0.0) { ux /= n; uy /= n; uz /= n; }
    const double th = pose.rotation[3], c = std::cos(th), s = std::sin(th), t = 1.0 - c;
    const double r[3][3] = {{t * ux * ux + c, t * ux * uy - s * uz, t * ux * uz + s * uy},
                            {t * ux * uy + s * uz, t * uy * uy + c, t * uy * uz - s * ux},
                            {t * ux * uz - s * uy, t * uy * uz + s * ux, t * uz * uz + c}};
    std::string out = "{";
    for (int i = 0; i < 3; ++i) {
      out += std::string(i ? ", " : "") + "{" + list({r[i][0], r[i][1], r[i][2]}) + "}";
    }
    return out + "}";
  }

  std::map<std::string, std::string> task_values(const TaskSpec& task) const {
    const ControlSpec& c = *task.control;
    const TaskFunctionSpec& tf = c.task_function;
    std::map<std::string, std::string> v;
    const std::string cls = class_name(task);
    v["CLASS"] = cls;
    v["TASK"] = task.name;
    v["LOCATION"] = location(task.range);
    v["KIND"] = std::string(task_function_kind_name(tf.kind));
    v["MONITOR_RESET"] = monitors_code(task, true);
    v["MONITORS"] = monitors_code(task, false);
    const bool has_post = !task.post.empty();
    std::string members;
    std::string summary = std::string(task_function_kind_name(tf.kind)) + " on " + task.resource;
    const std::string period = "  static constexpr std::uint32_t kPeriod = " + u(c.period) + ";  // base ticks\n";
    if (manipulator(tf.kind)) {
      const RobotModel& robot = *robot_of(task);
      const std::string a = arm(robot);
      v["ARM"] = a;
      const LawSpec law = c.law ? *c.law : LawSpec{};
      const TrajectorySpec traj = c.trajectory ? *c.trajectory : TrajectorySpec{};
      v["MASS"] = mass_name(law.mass_model);
      v["NONLINEAR"] = nonlinear_name(law.nonlinear_model);
      v["MODEL_TEXT"] = "mass_model " + v["MASS"] + ", nonlinear_model " + v["NONLINEAR"] + ", every " +
                        std::to_string(law.model_period) + " ticks";
      const bool newton = law.kind == LawKind::Newton;
      const std::size_t rows = tf.kind == TaskFunctionKind::JointTracking ? robot.dof() : 6;
      const std::vector<double> g = gains(law.G, rows), d = gains(law.D, rows);
      const bool contour = tf.kind == TaskFunctionKind::ContourFollowing;
      const double tol = contour ? monitor_threshold(task, MonitorKind::BackToInitial) : target_tolerance(task);
      summary += " (" + robot.name + "), " + motion_text(tf, traj) + ", " + (newton ? "CONT.NEW" : "CONT.GRA") + "; " +
                 ending_text(tf, has_post);
      members += period;
      if (!contour) members += "  static constexpr double kDuration = " + double_literal(traj.duration) + ";  // s\n";
      members += "  static constexpr double kTargetTolerance = " +
                 (tol > 0.0 ? double_literal(tol) : std::string("kDefaultTargetTolerance")) + ";\n";
      const std::string vec = "rtgen_rt::control::JointVec<" + std::to_string(rows) + "U>";
      if (newton) {
        members += "  // law " + location(law.range) + ": NewtonGains::from_report(k, mu, G, D)\n";
        members += "  static constexpr rtgen_rt::control::NewtonGains<" + std::to_string(rows) +
                   "U> kGains = rtgen_rt::control::NewtonGains<" + std::to_string(rows) + "U>::from_report(" +
                   double_literal(law.k) + ", " + double_literal(law.mu) + ", " + vec + "{{" + list(g) + "}}, " +
                   vec + "{{" + list(d) + "}});\n";
      } else {
        members += "  // law " + location(law.range) + ": CONT.GRA, Gamma = -G e - D e' + g(q)\n";
        members += "  static constexpr rtgen_rt::control::GradientGains<" + std::to_string(rows) + "U> kGains{" +
                   vec + "{{" + list(g) + "}}, " + vec + "{{" + list(d) + "}}};\n";
      }
      v["DONE"] = has_post ? "  static_cast<void>(reached);  // the post-conditions end the task"
                           : "  if (reached) {\n    return rtgen_rt::StepResult::kDone;  // no post-condition\n  }";
      std::string pose_text;
      if (tf.pose) {
        const Pose& p = *tf.pose;
        v["GOAL_P"] = "{" + list({p.position[0], p.position[1], p.position[2]}) + "}";
        v["GOAL_R"] = pose_rotation(p);
        pose_text = "position [" + list({p.position[0], p.position[1], p.position[2]}) + "], rotation [" +
                    list({p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3]}) + "] " + location(tf.range);
      }
      v["POSE_TEXT"] = pose_text;
      if (tf.kind == TaskFunctionKind::Se3Tracking) {
        members += "  static rtgen_rt::control::Pose goal_pose() noexcept;\n";
        members += "  rtgen_rt::control::QuinticPoseTrajectory trajectory_{};\n";
        if (newton) {
          members += "  rtgen_rt::control::TaskSpaceNewton<" + a + "::kDof> law_;\n";
          v["LAW_INIT"] = "law_(rtgen_rt::control::TaskSpaceNewtonConfig{kGains, kTaskSpaceDamping, 0.0,\n"
                          "                                                 rtgen_rt::control::JdotModel::kBackwardDifference}),\n      ";
          v["LAW_START"] =
              "  const double period_s = static_cast<double>(context.base_period_ns()) * 1.0e-9 * static_cast<double>(kPeriod);\n"
              "  law_ = rtgen_rt::control::TaskSpaceNewton<" + a + "::kDof>(rtgen_rt::control::TaskSpaceNewtonConfig{\n"
              "      kGains, kTaskSpaceDamping, period_s, rtgen_rt::control::JdotModel::kBackwardDifference});\n"
              "  law_.reset();";
        } else {
          v["LAW_INIT"] = "";
          v["LAW_START"] = "  // CONT.GRA: no law state.";
        }
        members += "  " + a + "::Dynamics dynamics_;\n  rtgen_rt::control::Pose start_pose_{};\n";
        v["LAW_STEP"] = newton ? "  static_cast<void>(law_.step(dynamics_, q, q_dot, jac, error, tau));"
                               : "  " + a + "::Gravity{}(q, tau);\n"
                                 "  for (std::uint32_t c = 0U; c < " + a + "::kDof; ++c) {\n"
                                 "    double sum = 0.0;\n"
                                 "    for (std::uint32_t i = 0U; i < 6U; ++i) {\n"
                                 "      sum += error.jacobian.m[i][c] * (kGains.g.v[i] * error.e.v[i] + kGains.d.v[i] * error.e_dot.v[i]);\n"
                                 "    }\n"
                                 "    tau.v[c] -= sum;  // CONT.GRA in task space: -J_e^T (G e + D e')\n"
                                 "  }";
      } else if (tf.kind == TaskFunctionKind::Redundant) {
        members += "  static constexpr double kAlpha = " + double_literal(tf.alpha) + ";  // secondary cost weight\n";
        members += "  static rtgen_rt::control::Vec3 goal_position() noexcept;\n";
        members += "  rtgen_rt::control::QuinticPoseTrajectory trajectory_{};\n";
        members += "  " + a + "::Dynamics dynamics_;\n  rtgen_rt::control::Vec3 start_position_{};\n";
        v["GRADIENT"] = tf.joint_limit_cost
                            ? "rtgen_rt::control::joint_limit_cost_gradient(q, " + a + "::lower_limits(), " + a +
                                  "::upper_limits())"
                            : a + "::Vec{}";
        v["LAW_STEP"] = newton ? "  rtgen_rt::control::newton_control(dynamics_, q, q_dot, desired, error, kGains, tau);"
                               : "  " + a + "::Gravity gravity{};\n"
                                 "  rtgen_rt::control::gradient_control(gravity, q, error, kGains, tau);";
      } else if (contour) {
        members += contour_members(task, a, v);
      } else {
        v["GOAL_Q"] = "{" + list(tf.goal) + "}";
        members += "  static " + a + "::Vec goal() noexcept;  // " + location(tf.range) + "\n";
        const bool quintic = traj.kind == TrajectoryKind::Quintic;
        if (quintic) {
          members += "  rtgen_rt::control::QuinticTrajectory<" + a + "::kDof> trajectory_{};\n";
          v["TRAJECTORY_INIT"] = "";
          v["TRAJECTORY_START"] = "  trajectory_.configure(q, goal(), kDuration);";
          v["TRAJECTORY_SAMPLE"] = "  trajectory_.sample(t, reference);";
        } else {
          members += "  rtgen_rt::control::SecondOrderReference<" + a + "::kDof> trajectory_;\n";
          v["TRAJECTORY_INIT"] = "trajectory_(" + double_literal(traj.omega) + ", " + double_literal(traj.zeta) + "),\n      ";
          v["TRAJECTORY_START"] = "  trajectory_.reset(q);";
          v["TRAJECTORY_SAMPLE"] =
              "  static_cast<void>(t);\n"
              "  const double dt = static_cast<double>(context.base_period_ns()) * 1.0e-9 * static_cast<double>(kPeriod);\n"
              "  reference = trajectory_.step(goal(), dt);";
        }
        members += "  " + a + "::Dynamics dynamics_;\n  " + a + "::Vec start_q_{};\n";
        v["LAW_STEP"] = newton ? "  rtgen_rt::control::newton_control(dynamics_, q, q_dot, reference, error, kGains, tau);"
                               : "  " + a + "::Gravity gravity{};\n"
                                 "  rtgen_rt::control::gradient_control(gravity, q, error, kGains, tau);";
      }
      members += "  bool left_home_ = false;\n";
      if (!c.force_sensor.empty()) {
        members += "  static constexpr rtgen_rt::SensorId kForceSensor = " + u(sensor_index(c.force_sensor)) +
                   ";  // force_sensor " + c.force_sensor + " " + location(c.force_sensor_range) + "\n";
        members += "  rtgen_rt::control::Vec3 force_{};  // N, base frame; held when a read fails\n";
      }
    } else if (tf.kind == TaskFunctionKind::Conveyor) {
      summary += ", velocity " + double_literal(tf.speed) + " m/s; ends by its post-conditions.";
      members += period + "  static constexpr double kSpeed = " + double_literal(tf.speed) + ";  // m/s, " +
                 location(tf.range) + "\n";
      members += "  static void write(rtgen_rt::ActivityContext& context) noexcept;\n";
    } else {
      const bool one = tf.action == "open" || tf.action == "unlock";
      v["ACTION"] = tf.action;
      summary += ", " + tf.action + "; ends kDiscreteSettleSeconds after its start.";
      members += period + "  static constexpr double kSetpoint = " + std::string(one ? "1.0" : "0.0") + ";  // " +
                 tf.action + ", " + location(tf.range) + "\n";
      members += "  static void write(rtgen_rt::ActivityContext& context) noexcept;\n";
    }
    v["SUMMARY"] = summary;
    v["MEMBERS"] = members;
    return v;
  }

  // ---- glue -----------------------------------------------------------------
  std::string application(const std::string& base) const {
    std::map<std::string, std::string> v;
    v["BANNER"] = banner_;
    v["APP"] = options_.app;
    v["NAMESPACE"] = ns_;
    v["GUARD"] = upper("RTGEN_GENERATED_" + base + "_APPLICATION_HPP_");
    v["AUTOMATON_HEADER"] = base + "_automaton.hpp";
    v["CONTROL_HEADER"] = base + "_control.hpp";
    std::string ids, configure, members;
    for (std::size_t r = 0; r < tasks_.resources.size(); ++r) {
      const ResourceSpec& res = tasks_.resources[r];
      ids += "inline constexpr rtgen_rt::ResourceId kResource" + cpp_identifier(res.name) + " = " + u(r) +
             ";  // " + location(res.range) + " (" + std::string(resource_kind_name(res.kind)) + ")\n";
    }
    v["RESOURCE_IDS"] = ids;
    v["RESOURCE_COUNT"] = u(std::max<std::size_t>(tasks_.resources.size(), 1));
    // Sensors: first occurrence among the conditions' sensor: fields, then the tasks' force_sensor: fields.
    std::string sensor_ids;
    for (std::size_t s = 0; s < sensors_.size(); ++s) {
      double threshold = 0.0;
      const bool force = force_sensor(sensors_[s], threshold);
      sensor_ids += "inline constexpr rtgen_rt::SensorId kSensor" + cpp_identifier(sensors_[s]) + " = " + u(s) + ";" +
                    (force ? "  // force/torque: channels 0-2 force (N, base frame), 3-5 torque (N m)" : "") + "\n";
    }
    v["SENSOR_IDS"] = sensor_ids.empty() ? "// (none)\n" : sensor_ids;
    auto sensor_id = [&](const std::string& name) {
      return "kSensor" + cpp_identifier(name);
    };
    // Resources.
    configure += "  // Resources: arms hold by PD + gravity bias, other resources by the drive (kHalHold).\n";
    for (const ResourceSpec& res : tasks_.resources) {
      std::string cfg;
      if (res.kind == ResourceKind::Manipulator && find_robot(res.robot)) {
        cfg = arm(*find_robot(res.robot)) + "::resource_config(app.hold_" + cpp_identifier(res.robot) + ")";
      } else {
        cfg = "rtgen_rt::ResourceConfig{1U, rtgen_rt::HoldConfig{rtgen_rt::HoldMode::kHalHold, {}, {}, {}, nullptr}}";
      }
      configure += "  if (error == rtgen_rt::ConfigError::kNone) {\n    error = machine.configure_resource(kResource" +
                   cpp_identifier(res.name) + ", " + cfg + ");\n  }\n";
    }
    for (const RobotModel* robot : robot_order_) {
      members += "  " + arm(*robot) + "::GravityHold hold_" + cpp_identifier(robot->name) + "{};\n";
    }
    // Sensor bindings of cheap conditions.
    std::size_t bindings = 0;
    for (const ConditionSpec& c : tasks_.conditions) {
      if (c.kind != ConditionKind::Cheap || c.sensor.empty() || !in_automaton_.count(c.name)) continue;
      ++bindings;
      configure += "  if (error == rtgen_rt::ConfigError::kNone) {  // " + location(c.range) + "\n" +
                   "    error = machine.bind_sensor(rtgen_rt::SensorBinding{" + condition_expr(c.name) + ", " +
                   sensor_id(c.sensor) + ", 0U, rtgen_rt::Compare::kAbove, 0.5, 0.0});\n  }\n";
    }
    // Execs.
    std::size_t jobs = 0;
    for (const KirExec& x : program_.execs) {
      const std::string member = cpp_identifier(x.instance);
      const std::string exec = "rtgen_rt::index_of(Exec::" + member + ")";
      const TaskSpec* task = x.role == ExecRole::Control ? tasks_.find_task(x.task) : nullptr;
      std::string resource = "rtgen_rt::kNone";
      if (task) resource = "kResource" + cpp_identifier(task->resource);
      const std::string where = location(x.origin);
      std::vector<std::string> rows;
      if (task && task->control) {
        const ControlSpec& c = *task->control;
        members += "  " + class_name(*task) + " " + member + "{};  // " + where + ", task " + task->name + " " +
                   location(task->range) + "\n";
        if (manipulator(c.task_function.kind)) {
          const std::uint32_t mp = c.law ? std::max(c.law->model_period, 1u) : 1u;
          rows.push_back("rtgen_rt::JobSpec{" + exec + ", 0U, " + u(mp) + ", 0U, 0U}");  // model
        }
        rows.push_back("rtgen_rt::JobSpec{" + exec + ", " + (manipulator(c.task_function.kind) ? "1U" : "0U") +
                       ", " + u(c.period) + ", 0U, 0U}");
      } else {
        std::string sensor = "rtgen_rt::kNone", condition = "rtgen_rt::kNone", what;
        double threshold = 0.0;
        bool contact = false;  // a force sensor's procedure: contact detection
        if (x.role == ExecRole::Sensor) {
          what = "sensor procedure";
          for (const ConditionSpec& c : tasks_.conditions) {
            if (c.kind == ConditionKind::Expensive && c.procedure == x.procedure) {
              if (!c.sensor.empty()) sensor = sensor_id(c.sensor);
              if (in_automaton_.count(c.name)) condition = condition_expr(c.name);
              contact = force_sensor(c.sensor, threshold);
              break;
            }
          }
        } else {
          what = x.role == ExecRole::Handler ? "handler" : "task without control section";
        }
        if (contact) {
          members += "  ForceContactActivity " + member + "{" + sensor + ", " + condition + ", " +
                     double_literal(threshold) + "};  // " + where + ", " + what + " " + x.procedure +
                     ": contact when |f| > " + double_literal(threshold) + " N\n";
        } else if (x.role == ExecRole::Sensor && sensor != "rtgen_rt::kNone" && condition != "rtgen_rt::kNone") {
          members += "  SamplingProcedureActivity " + member + "{" + sensor + ", " + condition + "};  // " + where +
                     ", " + what + " " + x.procedure + ": samples its sensor every tick until the waiting has its value\n";
        } else {
          members += "  OneTickActivity " + member + "{" + sensor + ", " + condition + "};  // " + where + ", " +
                     what + " " + x.procedure + " (user code: set_hook)\n";
        }
        rows.push_back("rtgen_rt::JobSpec{" + exec + ", 0U, 1U, 0U, 0U}");
      }
      configure += "  // " + x.instance + " (" + where + ")\n";
      configure += "  if (error == rtgen_rt::ConfigError::kNone) {\n    error = machine.bind_exec(" + exec + ", app." +
                   member + ", " + resource + ");\n  }\n";
      for (const std::string& row : rows) {
        ++jobs;
        configure += "  if (error == rtgen_rt::ConfigError::kNone) {\n    error = machine.add_job(" + row + ");\n  }\n";
      }
    }
    if (!configure.empty() && configure.back() == '\n') configure.pop_back();
    v["CONFIGURE"] = configure;
    if (!members.empty() && members.back() == '\n') members.pop_back();
    v["MEMBERS"] = members.empty() ? "  bool unused = false;" : members;
    v["JOB_COUNT"] = u(std::max<std::size_t>(jobs, 1));
    v["BINDING_COUNT"] = u(bindings);
    // Computed conditions.
    std::string computed;
    std::size_t count = 0;
    for (const ConditionSpec& c : tasks_.conditions) {
      if (c.kind != ConditionKind::Computed || !in_automaton_.count(c.name)) continue;
      std::string raisers;
      for (const TaskSpec& t : tasks_.tasks) {
        if (!t.control) continue;
        for (const MonitorSpec& m : t.control->monitors) {
          if (m.raises == c.name) raisers += " " + t.name + "." + std::string(monitor_kind_name(m.kind));
        }
      }
      computed += "    " + condition_expr(c.name) + ",  //" + raisers + "\n";
      ++count;
    }
    if (!computed.empty()) computed.pop_back();
    v["COMPUTED"] = computed.empty() ? "    rtgen_rt::kNone," : computed;
    v["COMPUTED_ARRAY"] = std::to_string(std::max<std::size_t>(count, 1));
    v["COMPUTED_COUNT"] = u(count);
    return render_template(get_template("application.hpp.tpl"), v);
  }

  const TaskModel& tasks_;
  const std::vector<RobotModel>& robots_;
  const KirProgram& program_;
  const SourceManager& sources_;
  DiagEngine& diags_;
  const ControlCodegenOptions& options_;
  std::string ns_, banner_;
  std::set<std::string> in_automaton_;
  std::set<std::string> robots_used_;
  std::vector<std::string> sensors_;  ///< HAL sensor ids (collect_sensors)
  std::vector<const RobotModel*> robot_order_;
  bool ok_ = true;
};

}  // namespace

std::optional<std::vector<GeneratedFile>> control_to_cpp(const TaskModel& tasks, const std::vector<RobotModel>& robots,
                                                         const KirProgram& program, const SourceManager& sources,
                                                         DiagEngine& diags, const ControlCodegenOptions& options) {
  return ControlCodegen(tasks, robots, program, sources, diags, options).run();
}

}  // namespace rtgen
