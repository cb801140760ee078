//===- check_start_reads.cpp - NOT c tested before c can have a value -----===//
//
// A condition reads false until its first value arrives (docs/semantics.md), so
// `NOT c` holds in the first instant when nothing can have given `c` a value by
// then: `WHEN(NOT c, p)` starts p at boot with no input at all. Two kinds of
// condition have no value in the first instant:
//   - a computed condition: a monitor of a running robot-task raises it, and no
//     task has run yet;
//   - a cheap condition with no `sensor:`: no sensor binding of the execution
//     machine publishes it every tick, so its first value is whatever event
//     comes later.
// (A cheap condition bound to a sensor is read in the boot instant; an
// expensive one waits for its procedure's next value.) This check warns where
// such a condition is tested negated in a waiting or an evaluation that can
// begin in the first instant: a plan construct, or the pre-, post-, observer or
// error conditions of a robot-task the plan can start then.
//
//===----------------------------------------------------------------------===//
#include <set>
#include <string>
#include <utility>

#include "rtgen/check/plan_checks.hpp"

namespace rtgen {
namespace {

class StartReads {
public:
  StartReads(const PlanFile& plan, const ExpandedPlan& expanded, const TaskModel& model, DiagEngine& diags)
      : plan_(plan), expanded_(expanded), model_(model), diags_(diags) {}

  void run() {
    if (!expanded_.instances().empty()) visit(0);
  }

private:
  // Instance `i` begins in the first instant.
  void visit(std::int32_t i) {
    const PlanInstance& instance = expanded_.at(i);
    const PlanNode& node = *instance.node;
    switch (node.kind) {
      case PlanKind::TaskRef:
        if (node.ref == RefKind::RobotTask) {
          robot_task(node);
        } else {
          for (std::int32_t child : instance.children) visit(child);
        }
        return;
      case PlanKind::Seq:
        for (std::int32_t child : instance.children) {
          visit(child);
          if (!may_be_instantaneous(*expanded_.at(child).node, plan_, model_)) return;
        }
        return;
      case PlanKind::Cond:
      case PlanKind::When:
      case PlanKind::Whenever:
      case PlanKind::Until:
      case PlanKind::UntilR:
        plan_condition(node);
        for (std::int32_t child : instance.children) visit(child);
        return;
      case PlanKind::StrongError:
        if (!instance.children.empty()) visit(instance.children.front());  // the processings come later
        return;
      case PlanKind::Par:
      case PlanKind::Cascade:
      case PlanKind::Assoc:
      case PlanKind::AsLongAs:
      case PlanKind::Loop:
      case PlanKind::WeakError:
      case PlanKind::FatalError:
        for (std::int32_t child : instance.children) visit(child);
        return;
      case PlanKind::Nothing:
      case PlanKind::Block:
      case PlanKind::Unblock:
        return;
    }
  }

  // Why `name` has no value in the first instant, or "" when it may have one.
  std::string no_first_value(const std::string& name) const {
    const ConditionSpec* condition = model_.find_condition(name);
    if (condition == nullptr) return "";
    if (condition->kind == ConditionKind::Computed) {
      return "a computed condition is raised by a monitor of a running robot-task, and none has run yet";
    }
    if (condition->kind == ConditionKind::Cheap && condition->sensor.empty()) {
      return "it is cheap with no 'sensor:', so nothing publishes it in the boot instant";
    }
    return "";
  }

  void plan_condition(const PlanNode& node) {
    const Condition& c = node.condition;
    if (!c.negated || c.is_true) return;
    const std::string why = no_first_value(c.name);
    if (why.empty() || !first_report(c.range)) return;
    diags_.warning("negated-at-start", c.range,
                   "'NOT " + c.name + "' is tested in the first instant, before '" + c.name +
                       "' can have a value (" + why + "); a condition reads false until its first value, so " +
                       std::string(plan_keyword(node.kind)) + " goes on at once");
  }

  void robot_task(const PlanNode& ref) {
    const TaskSpec* task = model_.find_task(ref.name);
    if (task == nullptr) return;
    for (const ConditionRef& c : task->pre) spec_condition(c, *task, "pre-condition", ref);
    for (const ConditionRef& c : task->post) spec_condition(c, *task, "post-condition", ref);
    for (const ObserverSpec& o : task->observers) spec_condition(o.condition, *task, "observer", ref);
    for (const ConditionRef& c : task->errors) spec_condition(c, *task, "error condition", ref);
  }

  void spec_condition(const ConditionRef& c, const TaskSpec& task, const char* role, const PlanNode& ref) {
    if (!c.negated || c.is_true) return;
    const std::string why = no_first_value(c.name);
    if (why.empty() || !first_report(c.range)) return;
    diags_.warning("negated-at-start", c.range,
                   "the " + std::string(role) + " 'NOT " + c.name + "' of robot-task '" + task.name +
                       "' is tested in the first instant, before '" + c.name + "' can have a value (" + why +
                       "); a condition reads false until its first value, so it holds at once")
        .notes.push_back({ref.name_range, "'" + task.name + "' can start in the first instant here"});
  }

  // False when this place was warned about already (a PLAN used twice).
  bool first_report(const SourceRange& range) {
    return reported_.insert({range.begin.file, range.begin.offset}).second;
  }

  const PlanFile& plan_;
  const ExpandedPlan& expanded_;
  const TaskModel& model_;
  DiagEngine& diags_;
  std::set<std::pair<FileId, std::uint32_t>> reported_;
};

}  // namespace

void check_start_reads(const PlanFile& plan, const ExpandedPlan& expanded, const TaskModel& model,
                       DiagEngine& diags) {
  StartReads(plan, expanded, model, diags).run();
}

}  // namespace rtgen
