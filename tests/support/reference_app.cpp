//===- reference_app.cpp - Plans of the reference traces as applications --===//
#include "reference_app.hpp"

#include <set>
#include <sstream>

#include "rtgen/check/plan_checker.hpp"
#include "rtgen/compile/kir_to_netlist.hpp"
#include "rtgen/compile/plan_to_kir.hpp"
#include "rtgen/frontend/plan_parser.hpp"
#include "rtgen/spec/task_spec_loader.hpp"

namespace rtgen::testing {
namespace {

void collect(const PlanFile& plan, const PlanNode& node, std::set<std::string>& tasks, std::set<std::string>& conditions) {
  if (node.has_condition() && !node.condition.is_true) conditions.insert(node.condition.name);
  if (node.kind == PlanKind::TaskRef && plan.find_plan(node.name) == nullptr) tasks.insert(node.name);
  for (const PlanNodePtr& child : node.children) collect(plan, *child, tasks, conditions);
}

}  // namespace

std::string trivial_spec_for(const PlanFile& plan) {
  std::set<std::string> tasks;
  std::set<std::string> conditions;
  for (const Declaration& decl : plan.declarations) {
    if (decl.body) collect(plan, *decl.body, tasks, conditions);
  }
  if (plan.body) collect(plan, *plan.body, tasks, conditions);
  std::string yaml = "rtgen: 1\nresources:\n";
  for (const std::string& task : tasks) yaml += "  R_" + task + ": { kind: fixture }\n";
  if (tasks.empty()) yaml += "  R_none: { kind: fixture }\n";
  if (!conditions.empty()) yaml += "conditions:\n";
  for (const std::string& condition : conditions) yaml += "  " + condition + ": { kind: cheap }\n";
  yaml += "tasks:\n";
  for (const std::string& task : tasks) yaml += "  " + task + ": { resource: R_" + task + " }\n";
  if (tasks.empty()) yaml += "  {}\n";
  return yaml;
}

std::unique_ptr<CompiledApp> compile_app(const std::string& plan_text, const std::string& spec_yaml,
                                         const std::string& name) {
  auto app = std::make_unique<CompiledApp>();
  app->diags = std::make_unique<DiagEngine>(app->sources);
  const auto render = [&] {
    std::ostringstream out;
    app->diags->render(out);
    app->errors = out.str();
  };
  app->plan = parse_plan(app->sources, app->sources.add_file(name + ".tf", plan_text), *app->diags);
  if (!app->plan) {
    render();
    return app;
  }
  const std::string yaml = spec_yaml.empty() ? trivial_spec_for(*app->plan) : spec_yaml;
  std::optional<TaskModel> model = load_task_spec(app->sources, app->sources.add_file(name + ".yaml", yaml), *app->diags);
  if (!model || !check_plan(*app->plan, *model, *app->diags)) {
    render();
    app->plan.reset();
    return app;
  }
  app->model = std::move(*model);
  app->program = plan_to_kir(*app->plan, app->model, name);
  app->netlist = kir_to_netlist(app->program, *app->diags);
  render();
  return app;
}

std::optional<ExplicitAutomaton> explore(const CompiledApp& app, const ExploreOptions& options, std::string* error) {
  DiagEngine diags(app.sources);
  std::optional<ExplicitAutomaton> automaton = explore_automaton(app.program, *app.netlist, options, diags);
  if (error != nullptr) {
    std::ostringstream rendered;
    diags.render(rendered);
    *error = rendered.str();
  }
  return automaton;
}

}  // namespace rtgen::testing
