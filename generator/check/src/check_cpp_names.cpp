//===- check_cpp_names.cpp - Names that meet in one C++ name --------------===//
//
// Spec names become C++ identifiers in the generated code (Condition and Exec
// enumerators, control classes, resource constants). cpp_identifier() mangles
// what C++ rejects or reserves, so two different names can become one C++ name
// ("class" and "class_"); the generated code would not compile. This check
// reports such a pair where the second name is written.
//
//===----------------------------------------------------------------------===//
#include <string>
#include <vector>

#include "rtgen/check/plan_checks.hpp"
#include "rtgen/emit/cpp_identifier.hpp"

namespace rtgen {
namespace {

struct NamedAt {
  std::string name;
  SourceRange range;
};

bool check_kind(const std::vector<NamedAt>& entries, const char* kind, DiagEngine& diags) {
  std::vector<std::string> names;
  names.reserve(entries.size());
  for (const NamedAt& entry : entries) names.push_back(entry.name);
  const auto clash = cpp_identifier_clash(names);
  if (!clash) return true;
  const NamedAt& first = entries[clash->first];
  const NamedAt& second = entries[clash->second];
  diags.error("cpp-name-clash", second.range,
              std::string(kind) + " '" + second.name + "' and '" + first.name + "' both become the C++ name '" +
                  cpp_identifier(second.name) + "' in the generated code; rename one")
      .notes.push_back({first.range, "'" + first.name + "' is declared here"});
  return false;
}

}  // namespace

bool check_cpp_names(const TaskModel& model, DiagEngine& diags) {
  std::vector<NamedAt> conditions, procedures, tasks, resources;
  for (const ConditionSpec& c : model.conditions) {
    conditions.push_back({c.name, c.range});
    if (!c.procedure.empty()) procedures.push_back({c.procedure, c.range});
  }
  for (const TaskSpec& t : model.tasks) {
    tasks.push_back({t.name, t.range});
    procedures.push_back({t.procedure.empty() ? t.name : t.procedure, t.range});
    for (const ObserverSpec& o : t.observers) {
      if (!o.handler.empty()) procedures.push_back({o.handler, o.range});
    }
  }
  for (const ResourceSpec& r : model.resources) resources.push_back({r.name, r.range});
  bool ok = check_kind(conditions, "conditions", diags);
  ok = check_kind(procedures, "procedures", diags) && ok;
  ok = check_kind(tasks, "robot-tasks", diags) && ok;
  ok = check_kind(resources, "resources", diags) && ok;
  return ok;
}

}  // namespace rtgen
