//===- resolve_names.cpp - What every name of a plan means ----------------===//
//
// Declarations must be unique (a compound task may not take a robot-task's name:
// a reference to it would be ambiguous). A name in plan position is a compound
// task if a PLAN declares it, else a robot-task of the spec. Conditions must be
// declared in the spec, precedence points by PRECED.
//
//===----------------------------------------------------------------------===//
#include <map>

#include "rtgen/check/plan_checks.hpp"

namespace rtgen {
namespace {

class NameResolver {
public:
  NameResolver(PlanFile& plan, const TaskModel& model, DiagEngine& diags)
      : plan_(plan), model_(model), diags_(diags) {}

  bool run() {
    const std::size_t errors_before = diags_.error_count();
    check_declarations();
    for (Declaration& decl : plan_.declarations) {
      if (decl.body) resolve(*decl.body);
    }
    if (plan_.body) resolve(*plan_.body);
    return diags_.error_count() == errors_before;
  }

private:
  void check_declarations() {
    std::map<std::string, const Declaration*> seen;
    for (const Declaration& decl : plan_.declarations) {
      const char* kind = decl.kind == Declaration::Kind::Plan ? "compound task" : "precedence point";
      auto [it, inserted] = seen.emplace(decl.name, &decl);
      if (!inserted) {
        Diagnostic& diag = diags_.error("duplicate-declaration", decl.name_range,
                                        std::string("duplicate declaration of ") + kind + " '" + decl.name + "'");
        diag.notes.push_back({it->second->name_range, "'" + decl.name + "' was first declared here"});
        continue;
      }
      if (decl.kind == Declaration::Kind::Plan && model_.find_task(decl.name) != nullptr) {
        Diagnostic& diag = diags_.error("duplicate-declaration", decl.name_range,
                                        "compound task '" + decl.name + "' has the name of a robot-task of the spec");
        diag.notes.push_back({model_.find_task(decl.name)->range, "robot-task '" + decl.name + "' is declared here"});
      }
    }
  }

  std::vector<std::string> plan_position_names() const {
    std::vector<std::string> names = model_.task_names();
    for (const Declaration& decl : plan_.declarations) {
      if (decl.kind == Declaration::Kind::Plan) names.push_back(decl.name);
    }
    return names;
  }

  void resolve_ref(PlanNode& node) {
    const Declaration* decl = plan_.find_plan(node.name);
    if (decl != nullptr) {
      node.ref = RefKind::Compound;
      return;
    }
    if (model_.find_task(node.name) != nullptr) {
      node.ref = RefKind::RobotTask;
      return;
    }
    Diagnostic& diag = diags_.error("undefined-name", node.name_range,
                                    "unknown task '" + node.name + "': neither a robot-task of the spec nor a PLAN");
    if (plan_.find_preced(node.name) != nullptr) {
      diag.notes.push_back({node.name_range, "'" + node.name + "' is a precedence point: use BLOCK(" + node.name +
                                                 ") or UNBLOCK(" + node.name + ")"});
    } else if (model_.find_condition(node.name) != nullptr) {
      diag.notes.push_back({node.name_range, "'" + node.name + "' is a condition: wait for it with WHEN(" +
                                                 node.name + ", NOTHING)"});
    } else if (const std::string suggestion = closest_name(node.name, plan_position_names()); !suggestion.empty()) {
      diag.notes.push_back({node.name_range, "did you mean '" + suggestion + "'?"});
    }
  }

  void require_robot_task(const PlanNode& node, const PlanNode& construct) {
    if (node.ref != RefKind::Compound) return;
    diags_.error("not-a-robot-task", node.name_range,
                 std::string(plan_keyword(construct.kind)) + " associates robot-tasks; '" + node.name +
                     "' is a compound task (wrap it: AS-LONG-AS takes a plan first, or use ASSOC/PAR)");
  }

  void resolve_condition(const Condition& condition) {
    if (condition.is_true || model_.find_condition(condition.name) != nullptr) return;
    Diagnostic& diag = diags_.error("undefined-name", condition.name_range,
                                    "unknown condition '" + condition.name + "'");
    if (model_.find_task(condition.name) != nullptr || plan_.find_plan(condition.name) != nullptr) {
      diag.notes.push_back({condition.name_range, "'" + condition.name + "' is a task, not a condition"});
    } else if (const std::string suggestion = closest_name(condition.name, model_.condition_names());
               !suggestion.empty()) {
      diag.notes.push_back({condition.name_range, "did you mean '" + suggestion + "'?"});
    }
  }

  void resolve_precedence(const PlanNode& node) {
    if (plan_.find_preced(node.name) != nullptr) return;
    Diagnostic& diag = diags_.error("undefined-name", node.name_range,
                                    "unknown precedence point '" + node.name + "' (declare it: PRECED " + node.name + ".)");
    std::vector<std::string> points;
    for (const Declaration& decl : plan_.declarations) {
      if (decl.kind == Declaration::Kind::Preced) points.push_back(decl.name);
    }
    if (const std::string suggestion = closest_name(node.name, points); !suggestion.empty()) {
      diag.notes.push_back({node.name_range, "did you mean '" + suggestion + "'?"});
    }
  }

  void resolve(PlanNode& node) {
    if (node.has_condition()) resolve_condition(node.condition);
    switch (node.kind) {
      case PlanKind::TaskRef: resolve_ref(node); return;
      case PlanKind::Block:
      case PlanKind::Unblock: resolve_precedence(node); return;
      default: break;
    }
    for (PlanNodePtr& child : node.children) resolve(*child);
    if (node.kind == PlanKind::AsLongAs || node.kind == PlanKind::Until) {
      const std::size_t first_task = node.kind == PlanKind::AsLongAs ? 1 : 0;
      for (std::size_t i = first_task; i < node.children.size(); ++i) require_robot_task(*node.children[i], node);
    }
    if (node.kind == PlanKind::Cascade) {
      for (const PlanNodePtr& child : node.children) {
        if (child->kind == PlanKind::TaskRef && child->ref != RefKind::RobotTask) continue;
        const std::string found = child->kind == PlanKind::TaskRef ? "robot-task '" + child->name + "'"
                                                                   : std::string(plan_keyword(child->kind));
        diags_.error("cascade", child->range,
                     "CASCADE holds only compound tasks declared with PLAN; found " + found);
      }
    }
  }

  PlanFile& plan_;
  const TaskModel& model_;
  DiagEngine& diags_;
};

}  // namespace

bool resolve_names(PlanFile& plan, const TaskModel& model, DiagEngine& diags) {
  return NameResolver(plan, model, diags).run();
}

}  // namespace rtgen
