//===- application_glue.cpp - <app>_application.hpp -----------------------===//
//
// One function per part of the glue: ids (resource_ids, sensor_ids), resource
// set-up (configure_resources), sensor bindings of cheap conditions
// (bind_sensors), the activity and scheduler rows of every exec (bind_execs) and
// the computed conditions (computed_conditions). The parts append to the
// CONFIGURE and MEMBERS placeholders in the order configure_application runs them.
//
//===----------------------------------------------------------------------===//
#include "application_glue.hpp"

#include <algorithm>
#include <cstdint>

#include "rtgen/control/expr_emitter.hpp"
#include "rtgen/emit/cpp_identifier.hpp"
#include "rtgen/emit/templates.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "application_parts.hpp.tpl";

std::string sensor_id(const std::string& name) { return "kSensor" + cpp_identifier(name); }

std::string without_final_newline(std::string s) {
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// kResource<name>: the position in resources:.
std::string resource_ids(const ControlContext& context) {
  std::string ids;
  for (std::size_t r = 0; r < context.tasks.resources.size(); ++r) {
    const ResourceSpec& res = context.tasks.resources[r];
    ids += render_lines(kParts, "resource_id",
                        {{"NAME", cpp_identifier(res.name)},
                         {"ID", unsigned_literal(r)},
                         {"WHERE", context.location(res.range)},
                         {"KIND", std::string(resource_kind_name(res.kind))}});
  }
  return ids;
}

// kSensor<name>: first occurrence among the conditions' sensor: fields, then the
// tasks' force_sensor: fields.
std::string sensor_ids(const ControlContext& context) {
  std::string ids;
  for (std::size_t s = 0; s < context.sensors.size(); ++s) {
    double threshold = 0.0;
    const bool force = context.force_sensor(context.sensors[s], threshold);
    ids += render_lines(kParts, force ? "force_sensor_id" : "sensor_id",
                        {{"NAME", cpp_identifier(context.sensors[s])}, {"ID", unsigned_literal(s)}});
  }
  return ids.empty() ? "// (none)\n" : ids;
}

// Arms hold by PD + gravity bias (one GravityHold member per robot), other
// resources by the drive.
void configure_resources(const ControlContext& context, const std::vector<const RobotModel*>& robots,
                         std::string& configure, std::string& members) {
  configure += render_lines(kParts, "resources_comment");
  for (const ResourceSpec& res : context.tasks.resources) {
    const RobotModel* robot = res.kind == ResourceKind::Manipulator ? context.find_robot(res.robot) : nullptr;
    const std::string config =
        robot ? render_section(kParts, "arm_config",
                               {{"ARM", arm_namespace(*robot)}, {"ROBOT", cpp_identifier(res.robot)}})
              : render_section(kParts, "drive_config");
    configure += render_lines(kParts, "configure_resource", {{"NAME", cpp_identifier(res.name)}, {"CONFIG", config}});
  }
  for (const RobotModel* robot : robots) {
    members +=
        render_lines(kParts, "hold_member", {{"ARM", arm_namespace(*robot)}, {"ROBOT", cpp_identifier(robot->name)}});
  }
}

// Cheap conditions with a sensor: that the plan reads; returns their count.
std::size_t bind_sensors(const ControlContext& context, std::string& configure) {
  std::size_t bindings = 0;
  for (const ConditionSpec& c : context.tasks.conditions) {
    if (c.kind != ConditionKind::Cheap || c.sensor.empty() || !context.in_automaton.count(c.name)) continue;
    ++bindings;
    configure += render_lines(kParts, "bind_sensor",
                              {{"WHERE", context.location(c.range)},
                               {"CONDITION", ControlContext::condition_expr(c.name)},
                               {"SENSOR", sensor_id(c.sensor)}});
  }
  return bindings;
}

std::string job(const std::string& exec, const std::string& part, std::size_t period) {
  return render_section(kParts, "job", {{"EXEC", exec}, {"PART", part}, {"PERIOD", unsigned_literal(period)}});
}

// The activity of a control exec (its task's class) and its scheduler rows: a
// manipulator law has a model part (row 0, every model_period) and a torque part.
void control_activity(const TaskSpec& task, const KirExec& x, const std::string& exec, const ControlContext& context,
                      std::string& members, std::vector<std::string>& rows) {
  const ControlSpec& c = *task.control;
  members += render_lines(kParts, "control_member",
                          {{"CLASS", control_class_name(task)},
                           {"MEMBER", cpp_identifier(x.instance)},
                           {"WHERE", context.location(x.origin)},
                           {"TASK", task.name},
                           {"TASK_LOCATION", context.location(task.range)}});
  const bool arm = manipulator(c.task_function.kind);
  if (arm) rows.push_back(job(exec, "0U", c.law ? std::max(c.law->model_period, 1u) : 1u));
  rows.push_back(job(exec, arm ? "1U" : "0U", c.period));
}

// Sensor procedures, handlers and tasks without control: a ForceContactActivity
// (the procedure of a force sensor), a SamplingProcedureActivity (a sensor read
// for a condition) or a OneTickActivity (user code); one row every tick.
void other_activity(const KirExec& x, const std::string& exec, const ControlContext& context, std::string& members,
                    std::vector<std::string>& rows) {
  std::string sensor = "rtgen_rt::kNone", condition = "rtgen_rt::kNone", what;
  double threshold = 0.0;
  bool contact = false;
  if (x.role == ExecRole::Sensor) {
    what = "sensor procedure";
    for (const ConditionSpec& c : context.tasks.conditions) {
      if (c.kind == ConditionKind::Expensive && c.procedure == x.procedure) {
        if (!c.sensor.empty()) sensor = sensor_id(c.sensor);
        if (context.in_automaton.count(c.name)) condition = ControlContext::condition_expr(c.name);
        contact = context.force_sensor(c.sensor, threshold);
        break;
      }
    }
  } else {
    what = x.role == ExecRole::Handler ? "handler" : "task without control section";
  }
  const char* section = "one_tick_member";
  if (contact) {
    section = "contact_member";
  } else if (x.role == ExecRole::Sensor && sensor != "rtgen_rt::kNone" && condition != "rtgen_rt::kNone") {
    section = "sampling_member";
  }
  members += render_lines(kParts, section,
                          {{"MEMBER", cpp_identifier(x.instance)},
                           {"SENSOR", sensor},
                           {"CONDITION", condition},
                           {"THRESHOLD", double_literal(threshold)},
                           {"WHERE", context.location(x.origin)},
                           {"WHAT", what},
                           {"PROCEDURE", x.procedure}});
  rows.push_back(job(exec, "0U", 1));
}

// Every exec instance of the automaton: its activity, bind_exec and its rows;
// returns the number of rows.
std::size_t bind_execs(const ControlContext& context, std::string& configure, std::string& members) {
  std::size_t jobs = 0;
  for (const KirExec& x : context.program.execs) {
    const std::string member = cpp_identifier(x.instance);
    const std::string exec = "rtgen_rt::index_of(Exec::" + member + ")";
    const TaskSpec* task = x.role == ExecRole::Control ? context.tasks.find_task(x.task) : nullptr;
    std::vector<std::string> rows;
    if (task && task->control) {
      control_activity(*task, x, exec, context, members, rows);
    } else {
      other_activity(x, exec, context, members, rows);
    }
    configure +=
        render_lines(kParts, "exec_comment", {{"INSTANCE", x.instance}, {"WHERE", context.location(x.origin)}});
    configure += render_lines(kParts, "bind_exec",
                              {{"EXEC", exec},
                               {"MEMBER", member},
                               {"RESOURCE", task ? "kResource" + cpp_identifier(task->resource) : "rtgen_rt::kNone"}});
    for (const std::string& row : rows) configure += render_lines(kParts, "add_job", {{"JOB", row}});
    jobs += rows.size();
  }
  return jobs;
}

// kComputedConditions: the computed conditions the plan reads, with the monitors
// raising them.
void computed_conditions(const ControlContext& context, TemplateValues& v) {
  std::string computed;
  std::size_t count = 0;
  for (const ConditionSpec& c : context.tasks.conditions) {
    if (c.kind != ConditionKind::Computed || !context.in_automaton.count(c.name)) continue;
    std::string raisers;
    for (const TaskSpec& t : context.tasks.tasks) {
      if (!t.control) continue;
      for (const MonitorSpec& m : t.control->monitors) {
        if (m.raises == c.name) raisers += " " + t.name + "." + std::string(monitor_kind_name(m.kind));
      }
    }
    computed +=
        render_lines(kParts, "computed", {{"CONDITION", ControlContext::condition_expr(c.name)}, {"RAISERS", raisers}});
    ++count;
  }
  v["COMPUTED"] = computed.empty() ? "    rtgen_rt::kNone," : without_final_newline(computed);
  v["COMPUTED_ARRAY"] = std::to_string(std::max<std::size_t>(count, 1));
  v["COMPUTED_COUNT"] = unsigned_literal(count);
}

}  // namespace

std::string application_header(const ControlContext& context, const std::vector<const RobotModel*>& robots,
                               const ApplicationNames& names) {
  TemplateValues v = file_values(names, "APPLICATION");
  v["CONTROL_HEADER"] = names.base + "_control.hpp";
  v["RESOURCE_IDS"] = resource_ids(context);
  v["RESOURCE_COUNT"] = unsigned_literal(std::max<std::size_t>(context.tasks.resources.size(), 1));
  v["SENSOR_IDS"] = sensor_ids(context);
  std::string configure, members;
  configure_resources(context, robots, configure, members);
  const std::size_t bindings = bind_sensors(context, configure);
  const std::size_t jobs = bind_execs(context, configure, members);
  v["CONFIGURE"] = without_final_newline(configure);
  v["MEMBERS"] = members.empty() ? "  bool unused = false;" : without_final_newline(members);
  v["JOB_COUNT"] = unsigned_literal(std::max<std::size_t>(jobs, 1));
  v["BINDING_COUNT"] = unsigned_literal(bindings);
  computed_conditions(context, v);
  return render_template(get_template("application.hpp.tpl"), v);
}

}  // namespace rtgen
