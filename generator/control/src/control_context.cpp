//===- control_context.cpp - What every control emitter reads -------------===//
#include "control_context.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "rtgen/control/expr_emitter.hpp"
#include "rtgen/emit/cpp_identifier.hpp"
#include "rtgen/emit/templates.hpp"

namespace rtgen {

ControlContext::ControlContext(const TaskModel& tasks_in, const std::vector<RobotModel>& robots_in,
                               const KirProgram& program_in, const SourceManager& sources_in)
    : tasks(tasks_in), robots(robots_in), program(program_in), sources(sources_in) {
  for (const KirCondition& c : program.conditions) in_automaton.insert(c.name);
  // Sensor ids: the conditions' sensor: fields, then the tasks' force_sensor:
  // fields, first occurrence each.
  auto add = [&](const std::string& name) {
    if (!name.empty() && std::find(sensors.begin(), sensors.end(), name) == sensors.end()) sensors.push_back(name);
  };
  for (const ConditionSpec& c : tasks.conditions) add(c.sensor);
  for (const TaskSpec& t : tasks.tasks) {
    if (t.control) add(t.control->force_sensor);
  }
}

std::string ControlContext::location(const SourceRange& range) const {
  if (!range.begin.valid()) return "?";
  return sources.path(range.begin.file) + ":" + std::to_string(range.begin.line) + ":" +
         std::to_string(range.begin.column);
}

const RobotModel* ControlContext::find_robot(const std::string& name) const {
  for (const RobotModel& r : robots) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

const RobotModel* ControlContext::robot_of(const TaskSpec& task) const {
  const ResourceSpec* r = tasks.find_resource(task.resource);
  return r ? find_robot(r->robot) : nullptr;
}

std::size_t ControlContext::sensor_index(const std::string& name) const {
  return static_cast<std::size_t>(std::find(sensors.begin(), sensors.end(), name) - sensors.begin());
}

bool ControlContext::force_sensor(const std::string& name, double& threshold) const {
  bool bound = false;
  threshold = TaskFunctionSpec{}.min_force;
  for (const TaskSpec& t : tasks.tasks) {
    if (name.empty() || !t.control || t.control->force_sensor != name) continue;
    if (t.control->task_function.kind == TaskFunctionKind::ContourFollowing) {
      threshold = t.control->task_function.min_force;
      return true;
    }
    bound = true;
  }
  return bound;
}

std::string ControlContext::condition_expr(const std::string& name) {
  return "rtgen_rt::index_of(Condition::" + cpp_identifier(name) + ")";
}

TemplateValues file_values(const ApplicationNames& names, const std::string& part) {
  return {{"BANNER", names.banner},
          {"APP", names.app},
          {"NAMESPACE", names.name_space},
          {"GUARD", upper_case("RTGEN_GENERATED_" + names.base + "_" + part + "_HPP_")},
          {"AUTOMATON_HEADER", names.base + "_automaton.hpp"}};
}

bool manipulator(TaskFunctionKind k) {
  return k == TaskFunctionKind::JointTracking || k == TaskFunctionKind::Se3Tracking ||
         k == TaskFunctionKind::Redundant || k == TaskFunctionKind::ContourFollowing;
}

std::string arm_namespace(const RobotModel& robot) { return cpp_identifier(robot.name) + "_control"; }

std::string control_class_name(const TaskSpec& task) { return cpp_identifier(task.name) + "Control"; }

std::string literal_list(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + double_literal(values[i]);
  return out;
}

std::string upper_case(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

std::string unsigned_literal(std::size_t v) { return std::to_string(v) + "U"; }

std::string rotation_initializer(const Pose& pose) {
  double ux = pose.rotation[0], uy = pose.rotation[1], uz = pose.rotation[2];
  const double n = std::sqrt(ux * ux + uy * uy + uz * uz);
  if (n > 0.0) {
    ux /= n;
    uy /= n;
    uz /= n;
  }
  const double th = pose.rotation[3], c = std::cos(th), s = std::sin(th), t = 1.0 - c;
  const double r[3][3] = {{t * ux * ux + c, t * ux * uy - s * uz, t * ux * uz + s * uy},
                          {t * ux * uy + s * uz, t * uy * uy + c, t * uy * uz - s * ux},
                          {t * ux * uz - s * uy, t * uy * uz + s * ux, t * uz * uz + c}};
  std::string out = "{";
  for (int i = 0; i < 3; ++i) out += std::string(i ? ", " : "") + "{" + literal_list({r[i][0], r[i][1], r[i][2]}) + "}";
  return out + "}";
}

std::string render_section(const char* file, const char* section, const TemplateValues& values) {
  const std::string_view text = get_template(file);
  const std::string marker = "//--- " + std::string(section) + "\n";
  const std::size_t at = text.substr(0, marker.size()) == marker ? 0 : text.find("\n" + marker);
  if (at == std::string_view::npos) {
    std::fprintf(stderr, "rtgen: internal error: no section '%s' in template '%s'\n", section, file);
    std::abort();
  }
  const std::size_t begin = (at == 0 ? 0 : at + 1) + marker.size();
  // The newline before the next marker (the marker line's own one for an empty section).
  std::size_t end = text.find("\n//--- ", begin - 1);
  if (end == std::string_view::npos) {
    end = text.size();
    if (end > begin && text[end - 1] == '\n') --end;
  }
  if (end < begin) end = begin;
  return render_template(text.substr(begin, end - begin), values);
}

std::string render_lines(const char* file, const char* section, const TemplateValues& values) {
  return render_section(file, section, values) + "\n";
}

}  // namespace rtgen
