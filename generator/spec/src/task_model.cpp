//===- task_model.cpp - Robot-tasks, conditions and resources -------------===//
#include "rtgen/spec/task_model.hpp"

#include "spec_enums.hpp"

namespace rtgen {
namespace spelling {

const std::vector<std::string_view>& resource_kinds() {
  static const std::vector<std::string_view> names = {"manipulator", "conveyor", "fixture",
                                                      "gripper", "sensor"};
  return names;
}
const std::vector<std::string_view>& condition_kinds() {
  static const std::vector<std::string_view> names = {"cheap", "expensive", "computed"};
  return names;
}
const std::vector<std::string_view>& task_function_kinds() {
  static const std::vector<std::string_view> names = {
      "joint_tracking", "se3_tracking", "redundant", "contour_following",
      "conveyor", "gripper", "fixture"};
  return names;
}
const std::vector<std::string_view>& trajectory_kinds() {
  static const std::vector<std::string_view> names = {"quintic", "reference_model"};
  return names;
}
const std::vector<std::string_view>& law_kinds() {
  static const std::vector<std::string_view> names = {"newton", "gradient"};
  return names;
}
const std::vector<std::string_view>& mass_models() {
  static const std::vector<std::string_view> names = {"full", "diagonal", "constant"};
  return names;
}
const std::vector<std::string_view>& nonlinear_models() {
  static const std::vector<std::string_view> names = {"full", "gravity", "none"};
  return names;
}
const std::vector<std::string_view>& monitor_kinds() {
  static const std::vector<std::string_view> names = {
      "target_reached", "watchdog", "tracking_error", "joint_limits",
      "singularity", "back_to_initial", "force_threshold"};
  return names;
}
const std::vector<std::string_view>& monitor_threshold_keys() {
  static const std::vector<std::string_view> names = {"tolerance", "max_time", "max", "margin",
                                                      "epsilon", "radius", "max"};
  return names;
}

}  // namespace spelling

namespace {

template <typename Entry>
const Entry* find_by_name(const std::vector<Entry>& entries, const std::string& name) {
  for (const Entry& entry : entries) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace

const ResourceSpec* TaskModel::find_resource(const std::string& name) const {
  return find_by_name(resources, name);
}
const ConditionSpec* TaskModel::find_condition(const std::string& name) const {
  return find_by_name(conditions, name);
}
const TaskSpec* TaskModel::find_task(const std::string& name) const {
  return find_by_name(tasks, name);
}

std::vector<std::string> TaskModel::task_names() const {
  std::vector<std::string> names;
  for (const TaskSpec& task : tasks) names.push_back(task.name);
  return names;
}

std::vector<std::string> TaskModel::condition_names() const {
  std::vector<std::string> names;
  for (const ConditionSpec& condition : conditions) names.push_back(condition.name);
  return names;
}

std::string_view resource_kind_name(ResourceKind kind) {
  return spelling::resource_kinds()[static_cast<std::size_t>(kind)];
}
std::string_view condition_kind_name(ConditionKind kind) {
  return spelling::condition_kinds()[static_cast<std::size_t>(kind)];
}
std::string_view task_function_kind_name(TaskFunctionKind kind) {
  return spelling::task_function_kinds()[static_cast<std::size_t>(kind)];
}
std::string_view monitor_kind_name(MonitorKind kind) {
  return spelling::monitor_kinds()[static_cast<std::size_t>(kind)];
}

}  // namespace rtgen
