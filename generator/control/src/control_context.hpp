//===- control_context.hpp - What every control emitter reads -*- C++ -*-===//
//
// The inputs of `rtgen build --control` and the names derived from them that the
// task emitters, the monitors and the application glue all use: source
// locations, robots of resources, HAL sensor ids, the conditions the automaton
// reads. Built once per run by control_codegen.cpp; read-only afterwards.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_CONTROL_CONTEXT_H_
#define RTGEN_CONTROL_CONTROL_CONTEXT_H_

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "rtgen/ir/kir.hpp"
#include "rtgen/spec/robot_model.hpp"
#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/source_manager.hpp"

namespace rtgen {

/// Placeholder values of one template.
using TemplateValues = std::map<std::string, std::string>;

struct ControlContext {
  ControlContext(const TaskModel& tasks, const std::vector<RobotModel>& robots, const KirProgram& program,
                 const SourceManager& sources);

  const TaskModel& tasks;
  const std::vector<RobotModel>& robots;
  const KirProgram& program;
  const SourceManager& sources;
  std::set<std::string> in_automaton;  ///< the conditions the automaton reads
  std::vector<std::string> sensors;    ///< HAL sensor ids: conditions' sensor:, then tasks' force_sensor:

  /// "file:line:col" of a spec range, "?" when unknown.
  std::string location(const SourceRange& range) const;
  const RobotModel* find_robot(const std::string& name) const;
  const RobotModel* robot_of(const TaskSpec& task) const;
  std::size_t sensor_index(const std::string& name) const;
  /// Whether some task reads `name` as its force sensor; `threshold` (N): the
  /// min_force of the first contour_following task reading it, else the default.
  bool force_sensor(const std::string& name, double& threshold) const;
  /// The automaton's index of condition `name`, as emitted C++.
  static std::string condition_expr(const std::string& name);
};

/// The names of the application's generated files.
struct ApplicationNames {
  std::string app;         ///< application name
  std::string base;        ///< its C++ file-name base
  std::string name_space;  ///< rtgen_app_<app>
  std::string banner;
};

/// BANNER, APP, NAMESPACE, GUARD (of <base>_<part>.hpp) and AUTOMATON_HEADER:
/// the placeholders every file of the application starts with.
TemplateValues file_values(const ApplicationNames& names, const std::string& part);

/// The task kinds that drive an arm in torque.
bool manipulator(TaskFunctionKind kind);
/// The adapter namespace of a robot in <app>_control (`<robot>_control`).
std::string arm_namespace(const RobotModel& robot);
/// The activity class of a robot-task (`<task>Control`).
std::string control_class_name(const TaskSpec& task);

/// Comma-separated shortest literals of `values`.
std::string literal_list(const std::vector<double>& values);
/// `s` in upper case (include guards).
std::string upper_case(std::string s);
/// An unsigned literal, "3U".
std::string unsigned_literal(std::size_t value);
/// The rotation matrix of a pose's axis-angle, as a braced C++ initializer.
std::string rotation_initializer(const Pose& pose);
/// Section `section` of templates/<file> rendered with `values`. A parts
/// template holds several fragments, each after a line `//--- <section>`; a
/// fragment is the lines up to the next such line, without its final newline.
/// Aborts when there is no such section (a generator bug, like get_template).
std::string render_section(const char* file, const char* section, const TemplateValues& values = {});
/// render_section and a newline: the fragment as lines of a larger text.
std::string render_lines(const char* file, const char* section, const TemplateValues& values = {});

}  // namespace rtgen

#endif  // RTGEN_CONTROL_CONTROL_CONTEXT_H_
