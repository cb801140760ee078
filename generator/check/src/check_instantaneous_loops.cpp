//===- check_instantaneous_loops.cpp - LOOP bodies must take time ---------===//
//
// LOOP(p) restarts p as soon as it ends (report §3.5.3). If p can end in the
// instant it starts, the loop could iterate without bound inside one instant: the
// Esterel translation is rejected, and rtgen rejects the plan with a pointer to
// the loop. What may end at once is defined in docs/semantics.md
// ("Instantaneous plans"); in short: robot-tasks and expensive conditions take
// at least one instant, NOTHING/BLOCK/UNBLOCK and cheap waits may not, LOOP and
// WHENEVER end only on a STOP request (which ends a loop at the start of an
// iteration, so it is not counted here).
//
//===----------------------------------------------------------------------===//
#include <map>
#include <set>

#include "rtgen/check/plan_checks.hpp"
#include "rtgen/frontend/plan_printer.hpp"

namespace rtgen {
namespace {

class Instantaneity {
public:
  Instantaneity(const PlanFile& plan, const TaskModel& model) : plan_(plan), model_(model) {}

  bool of(const PlanNode& node) {
    switch (node.kind) {
      case PlanKind::Nothing:
      case PlanKind::Block:
      case PlanKind::Unblock: return true;
      case PlanKind::TaskRef: return node.ref == RefKind::Compound && of_compound(node.name);
      case PlanKind::Seq:
      case PlanKind::Par:
      case PlanKind::Cascade: {
        for (const PlanNodePtr& child : node.children) {
          if (!of(*child)) return false;
        }
        return true;
      }
      case PlanKind::Cond: {
        if (!cheap(node.condition)) return false;
        if (node.condition.is_true) return of(*node.children[0]);
        return of(*node.children[0]) || of(*node.children[1]);
      }
      case PlanKind::Loop:
      case PlanKind::Whenever: return false;
      case PlanKind::When: return cheap(node.condition) && of(*node.children[0]);
      case PlanKind::Until:
      case PlanKind::UntilR: return cheap(node.condition);
      case PlanKind::AsLongAs:
      case PlanKind::Assoc:
      case PlanKind::WeakError:
      case PlanKind::StrongError:
      case PlanKind::FatalError: return of(*node.children[0]);
    }
    return false;
  }

private:
  // A cheap condition is read in the instant; an expensive one starts a sensor
  // procedure and awaits its value, which takes at least one instant.
  bool cheap(const Condition& condition) const {
    if (condition.is_true) return true;
    const ConditionSpec* spec = model_.find_condition(condition.name);
    return spec == nullptr || spec->kind != ConditionKind::Expensive;
  }

  bool of_compound(const std::string& name) {
    const auto found = memo_.find(name);
    if (found != memo_.end()) return found->second;
    const Declaration* decl = plan_.find_plan(name);
    const bool result = decl != nullptr && decl->body && of(*decl->body);
    memo_.emplace(name, result);
    return result;
  }

  const PlanFile& plan_;
  const TaskModel& model_;
  std::map<std::string, bool> memo_;
};

class LoopChecker {
public:
  LoopChecker(const PlanFile& plan, const TaskModel& model, DiagEngine& diags)
      : instantaneity_(plan, model), diags_(diags) {}

  bool ok() const { return ok_; }

  void visit(const PlanNode& node) {
    if (node.kind == PlanKind::Loop && instantaneity_.of(*node.children[0])) report(node);
    for (const PlanNodePtr& child : node.children) visit(*child);
  }

private:
  void report(const PlanNode& loop) {
    ok_ = false;
    const PlanNode& body = *loop.children[0];
    Diagnostic& diag = diags_.error("instantaneous-loop", loop.range,
                                    "instantaneous loop: the body of this LOOP can terminate in the instant it "
                                    "starts, so the loop could restart forever within one instant");
    diag.notes.push_back({body.range, "this body can end at once: " + print_plan(body).substr(0, 60)});
    const bool is_rule = body.kind == PlanKind::When;
    diag.notes.push_back({loop.range, is_rule ? "hint: to react each time the condition holds, write WHENEVER(c, p) "
                                                "instead of LOOP(WHEN(c, p))"
                                              : "hint: make every iteration take time, e.g. with a robot-task or a "
                                                "wait on an expensive condition"});
  }

  Instantaneity instantaneity_;
  DiagEngine& diags_;
  bool ok_ = true;
};

}  // namespace

bool may_be_instantaneous(const PlanNode& node, const PlanFile& plan, const TaskModel& model) {
  return Instantaneity(plan, model).of(node);
}

bool check_instantaneous_loops(const PlanFile& plan, const TaskModel& model, DiagEngine& diags) {
  LoopChecker checker(plan, model, diags);
  for (const Declaration& decl : plan.declarations) {
    if (decl.body) checker.visit(*decl.body);
  }
  if (plan.body) checker.visit(*plan.body);
  return checker.ok();
}

}  // namespace rtgen
