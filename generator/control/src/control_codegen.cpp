//===- control_codegen.cpp - Control laws and glue as embedded C++ --------===//
//
// The driver of `--control`: checks (control_checks.cpp), then (a) the model of
// every arm's robot, (b) <app>_control.{hpp,cpp}: one adapter per robot and one
// class per robot-task with control, made by its kind's TaskEmitter
// (task_emitter.hpp), (c) <app>_application.hpp (application_glue.cpp).
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/control_codegen.hpp"

#include <algorithm>
#include <set>

#include "application_glue.hpp"
#include "control_checks.hpp"
#include "control_context.hpp"
#include "rtgen/control/expr_emitter.hpp"
#include "rtgen/control/robot_model_codegen.hpp"
#include "rtgen/emit/cpp_identifier.hpp"
#include "rtgen/emit/templates.hpp"
#include "task_emitter.hpp"
#include "task_monitors.hpp"

namespace rtgen {
namespace {

// The robots of the manipulator resources, first occurrence each.
std::vector<const RobotModel*> arm_robots(const ControlContext& context) {
  std::vector<const RobotModel*> robots;
  std::set<std::string> seen;
  for (const ResourceSpec& r : context.tasks.resources) {
    if (r.kind != ResourceKind::Manipulator) continue;
    const RobotModel* robot = context.find_robot(r.robot);
    if (robot == nullptr || !seen.insert(robot->name).second) continue;
    robots.push_back(robot);
  }
  return robots;
}

std::vector<GeneratedFile> robot_model_files(const RobotModel& robot, const SourceManager& sources) {
  RobotModelCodegenOptions options;
  options.source_path = robot.file == kNoFile ? robot.name : sources.path(robot.file);
  options.provenance = options.source_path;
  return robot_model_to_cpp(robot, options);
}

// Placeholders of control_robot.{hpp,cpp}.tpl.
TemplateValues robot_values(const RobotModel& robot, const SourceManager& sources) {
  TemplateValues v;
  v["ROBOT"] = robot.name;
  v["ROBOT_SOURCE"] = robot.file == kNoFile ? "" : sources.path(robot.file);
  v["MODEL_NS"] = robot_model_namespace(robot);
  v["ARM"] = arm_namespace(robot);
  v["DET_DECLARATION"] = "";
  v["DET_DEFINITION"] = "";
  if (robot.dof() == 6) {
    v["DET_DECLARATION"] = render_lines("control_robot_parts.cpp.tpl", "det_declaration", v);
    v["DET_DEFINITION"] = "\n" + render_lines("control_robot_parts.cpp.tpl", "det_definition", v);
  }
  return v;
}

bool has_exec_for(const TaskSpec& task, const KirProgram& program) {
  for (const KirExec& x : program.execs) {
    if (x.role == ExecRole::Control && x.task == task.name) return true;
  }
  return false;
}

// Placeholders of control_task.hpp.tpl and of the kind's control_<kind>.cpp.tpl.
TemplateValues task_values(const TaskSpec& task, const TaskEmitter& emitter, const ControlContext& context) {
  TaskEmission e;
  e.values["CLASS"] = control_class_name(task);
  e.values["TASK"] = task.name;
  e.values["LOCATION"] = context.location(task.range);
  e.values["KIND"] = std::string(task_function_kind_name(task.control->task_function.kind));
  e.values["MONITOR_RESET"] = monitor_reset_code(task, context);
  e.values["MONITORS"] = monitor_step_code(task, context);
  e.members = period_member(*task.control);
  e.summary = std::string(task_function_kind_name(task.control->task_function.kind)) + " on " + task.resource;
  emitter.emit(task, context, e);
  e.values["SUMMARY"] = e.summary;
  e.values["MEMBERS"] = e.members;
  return e.values;
}

}  // namespace

std::optional<std::vector<GeneratedFile>> control_to_cpp(const TaskModel& tasks, const std::vector<RobotModel>& robots,
                                                         const KirProgram& program, const SourceManager& sources,
                                                         DiagEngine& diags, const ControlCodegenOptions& options) {
  const ControlContext context(tasks, robots, program, sources);
  if (!check_control(context, diags)) return std::nullopt;
  const std::vector<const RobotModel*> arms = arm_robots(context);
  std::vector<GeneratedFile> files;
  // (a) robot models.
  for (const RobotModel* robot : arms) {
    for (GeneratedFile& f : robot_model_files(*robot, sources)) files.push_back(std::move(f));
  }
  // (b) control laws.
  std::string robots_hpp, robots_cpp, model_includes;
  for (const RobotModel* robot : arms) {
    const TemplateValues v = robot_values(*robot, sources);
    robots_hpp += render_template(get_template("control_robot.hpp.tpl"), v) + "\n";
    robots_cpp += render_template(get_template("control_robot.cpp.tpl"), v) + "\n";
    model_includes += "#include \"" + cpp_identifier(robot->name) + "_model.hpp\"\n";
  }
  std::string classes_hpp, classes_cpp;
  for (const TaskSpec& task : tasks.tasks) {
    if (!task.control || !has_exec_for(task, program)) continue;
    const TaskEmitter emitter = task_emitter(task.control->task_function.kind);
    const TemplateValues v = task_values(task, emitter, context);
    classes_hpp += render_template(get_template("control_task.hpp.tpl"), v);
    classes_cpp += render_template(get_template(emitter.cpp_template), v);
  }
  const ApplicationNames names{options.app, cpp_identifier(options.app), "rtgen_app_" + cpp_identifier(options.app),
                               generated_banner(options.provenance)};
  TemplateValues v = file_values(names, "CONTROL");
  v["MODEL_INCLUDES"] = model_includes;
  v["DISCRETE_SETTLE_SECONDS"] = double_literal(kDiscreteSettleSeconds);
  v["ROBOTS"] = robots_hpp;
  v["CLASSES"] = classes_hpp;
  v["HEADER"] = names.base + "_control.hpp";
  files.push_back({names.base + "_control.hpp", render_template(get_template("control.hpp.tpl"), v)});
  v["ROBOTS"] = robots_cpp;
  v["CLASSES"] = classes_cpp;
  files.push_back({names.base + "_control.cpp", render_template(get_template("control.cpp.tpl"), v)});
  // (c) glue.
  files.push_back({names.base + "_application.hpp", application_header(context, arms, names)});
  return files;
}

}  // namespace rtgen
