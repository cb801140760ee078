//===- plan_to_kir.cpp - Plans become kernel Esterel ----------------------===//
//
// One function per construct of the plan language, each writing the kernel
// scheme of report §3.5 / §3.6.4 as corrected in docs/semantics.md. Conventions:
//   - `Scope::stop` is the termination request seen by rules and loops (a *level*:
//     sustained from the request on), or kNoId inside a fired reaction or a loop
//     body, which a termination request never interrupts;
//   - `Scope::error` is the ERROR signal an error condition emits (the nearest
//     WEAK/STRONG/FATAL-ERROR, or the application's absorbing default).
//
//===----------------------------------------------------------------------===//
#include "rtgen/compile/plan_to_kir.hpp"

#include <map>
#include <set>

#include "rtgen/check/expanded_plan.hpp"

namespace rtgen {
namespace {

using kir::seq;
using kir::par;

struct Scope {
  SignalId stop = kNoId;
  SignalId error = kNoId;
};

/// A condition as a plan or a spec writes it.
struct ConditionUse {
  std::string name;
  bool negated = false;
  bool is_true = false;
  SourceRange origin;
};

struct PrecedencePoint {
  SignalId question = kNoId;  // Q_P: a BLOCK starts: "can I pass?"
  SignalId release = kNoId;   // OK_P: UNBLOCK
  SignalId go = kNoId;        // GO_P: released now (answers every waiting BLOCK)
  SignalId latched = kNoId;   // GO_LATCHED_P: released earlier, answers a new question
  SignalId thanks = kNoId;    // THANX_P: a BLOCK has passed
};

class PlanToKir {
public:
  PlanToKir(const PlanFile& plan, const TaskModel& model, std::string name)
      : plan_(plan), model_(model), expanded_(plan) {
    program_.name = std::move(name);
    stop_input_ = program_.add_signal("STOP", SignalKind::Input);
    error_output_ = program_.add_signal("ERROR", SignalKind::Output);
  }

  /// `at` is the instance of `body` in the expanded plan (0: the whole body).
  KirProgram run(const PlanNode& body, std::int32_t at) {
    fatal_ = program_.add_trap("FATAL");
    const TrapId app = program_.add_trap("APPLICATION");
    const SignalId stop_request = program_.add_signal("STOP_REQUESTED", SignalKind::Local);
    const SignalId absorbed_error = program_.add_signal("ERROR", SignalKind::Local);
    declare_precedence_points();
    scope_precedence_points();

    Scope scope{stop_request, absorbed_error};
    std::vector<KirNodePtr> branches;
    branches.push_back(note(seq(await_immediate(stop_input_), sustain(stop_request)), body.range,
                            "the operator's STOP becomes a sustained termination request"));
    branches.push_back(seq(plan(body, scope, at), kir::exit(app)));

    KirNodePtr main = kir::par(std::move(branches));
    main = kir::signal(absorbed_error, std::move(main));
    main = kir::signal(stop_request, std::move(main));
    KirNodePtr stopped = seq(kir::trap(fatal_, std::move(main)),
                             seq(note(kir::emit(error_output_), body.range, "fatal error: the application is aborted"),
                                 kir::exit(app)));
    // Type-3 observers with a processing: the application is aborted, then the
    // processing runs, then ERROR. The first one declared is the outermost trap: it
    // wins when several fire in one instant, and over a FATAL-ERROR.
    for (auto it = shutdowns_.rbegin(); it != shutdowns_.rend(); ++it) {
      std::vector<KirNodePtr> after;
      after.push_back(kir::trap(it->trap, std::move(stopped)));
      after.push_back(std::move(it->handler));
      after.push_back(note(kir::emit(error_output_), it->origin, "type-3 observer: the application was stopped"));
      after.push_back(kir::exit(app));
      stopped = seq(std::move(after));
    }
    program_.body = note(kir::trap(app, std::move(stopped)), body.range, "application " + program_.name);
    name_exec_instances();
    return std::move(program_);
  }

private:
  // --- small kernel idioms -------------------------------------------------

  static KirNodePtr note(KirNodePtr node, const SourceRange& origin, std::string text) {
    node->origin = origin;
    node->note = std::move(text);
    return node;
  }

  // await immediate S
  KirNodePtr await_immediate(SignalId s) {
    const TrapId done = program_.add_trap("AWAIT");
    return kir::trap(done, kir::loop(kir::present(s, kir::exit(done), kir::pause())));
  }

  // await S (from the next instant on)
  KirNodePtr await_next(SignalId s) {
    const TrapId done = program_.add_trap("AWAIT");
    return kir::trap(done, kir::loop(seq(kir::pause(), kir::present(s, kir::exit(done), kir::nothing()))));
  }

  // loop emit S; pause end
  static KirNodePtr sustain(SignalId s) { return kir::loop(seq(kir::emit(s), kir::pause())); }
  static KirNodePtr halt() { return kir::loop(kir::pause()); }

  // every immediate S do p end
  KirNodePtr every_immediate(SignalId s, KirNodePtr body) {
    return seq(await_immediate(s), kir::loop(kir::abort(s, seq(std::move(body), halt()), false, false)));
  }

  ConditionId condition_id(const std::string& name) {
    const ConditionId existing = program_.find_condition(name);
    if (existing != kNoId) return existing;
    KirCondition condition;
    condition.name = name;
    condition.presence = program_.add_signal("VAL_" + name, SignalKind::Input);
    program_.conditions.push_back(condition);
    return static_cast<ConditionId>(program_.conditions.size() - 1);
  }

  ExecId new_exec(const std::string& procedure, ExecRole role, const std::string& task, const SourceRange& origin) {
    KirExec exec;
    exec.procedure = procedure;
    exec.role = role;
    exec.task = task;
    exec.origin = origin;
    program_.execs.push_back(exec);
    return static_cast<ExecId>(program_.execs.size() - 1);
  }

  KirNodePtr exec_node(const std::string& procedure, ExecRole role, const std::string& task, const SourceRange& origin) {
    return note(kir::exec(new_exec(procedure, role, task, origin)), origin,
                (role == ExecRole::Control ? "control of " : role == ExecRole::Sensor ? "sensor procedure " : "handler ") +
                    (role == ExecRole::Control ? task : procedure));
  }

  bool expensive(const ConditionUse& use) const {
    if (use.is_true) return false;
    const ConditionSpec* spec = model_.find_condition(use.name);
    return spec != nullptr && spec->kind == ConditionKind::Expensive;
  }

  std::string describe(const ConditionUse& use) const {
    if (use.is_true) return "TRUE";
    return (use.negated ? "NOT " : "") + use.name;
  }

  // --- conditions (report §3.5.2) -------------------------------------------

  // <waiting(c)>: the value is tested at once and at each new value (a level); an
  // expensive condition starts its sensor procedure and takes the next value.
  KirNodePtr waiting(const ConditionUse& use) {
    if (use.is_true) return note(kir::nothing(), use.origin, "waiting for TRUE");
    const ConditionId c = condition_id(use.name);
    const TrapId done = program_.add_trap("END_WAIT");
    if (!expensive(use)) {
      return note(kir::trap(done, kir::loop(kir::if_value(c, use.negated, kir::exit(done), kir::pause()))), use.origin,
                  "waiting for " + describe(use));
    }
    const ConditionSpec& spec = *model_.find_condition(use.name);
    KirNodePtr values = kir::loop(seq(kir::pause(), kir::present(program_.conditions[c].presence,
                                                                 kir::if_value(c, use.negated, kir::exit(done), kir::nothing()),
                                                                 kir::nothing())));
    return note(kir::trap(done, par(exec_node(spec.procedure, ExecRole::Sensor, "", use.origin), std::move(values))),
                use.origin, "waiting for " + describe(use) + " (expensive)");
  }

  // <evaluation(c)> then / else
  KirNodePtr evaluation(const ConditionUse& use, KirNodePtr then_part, KirNodePtr else_part) {
    if (use.is_true) return then_part;
    const ConditionId c = condition_id(use.name);
    KirNodePtr test = note(kir::if_value(c, use.negated, std::move(then_part), std::move(else_part)), use.origin,
                           "evaluation of " + describe(use));
    if (!expensive(use)) return test;
    const ConditionSpec& spec = *model_.find_condition(use.name);
    const TrapId got = program_.add_trap("END_EVAL");
    KirNodePtr read = kir::trap(got, par(exec_node(spec.procedure, ExecRole::Sensor, "", use.origin),
                                         kir::loop(seq(kir::pause(), kir::present(program_.conditions[c].presence,
                                                                                 kir::exit(got), kir::nothing())))));
    return seq(note(std::move(read), use.origin, "reading " + use.name + " (expensive)"), std::move(test));
  }

  static ConditionUse use_of(const Condition& condition) {
    return {condition.name, condition.negated, condition.is_true, condition.range};
  }
  static ConditionUse use_of(const ConditionRef& ref) { return {ref.name, ref.negated, ref.is_true, ref.range}; }

  KirNodePtr all_of(const std::vector<ConditionRef>& refs) {
    std::vector<KirNodePtr> waits;
    for (const ConditionRef& ref : refs) waits.push_back(waiting(use_of(ref)));
    return waits.size() == 1 ? std::move(waits.front()) : par(std::move(waits));
  }

  // --- robot-tasks (report §2.2.6, §3.5.2, §3.6.4; docs/semantics.md) --------

  KirNodePtr robot_task(const TaskSpec& task, const PlanNode& ref, const Scope& scope) {
    const SourceRange& at = ref.range;
    const TrapId end = program_.add_trap("END_TASK");
    bool end_used = false;
    std::vector<KirNodePtr> branches;

    KirNodePtr control = exec_node(task.procedure, ExecRole::Control, task.name, at);
    if (task.post.empty()) {
      branches.push_back(seq(std::move(control), kir::exit(end)));
      end_used = true;
    } else {
      branches.push_back(std::move(control));
      branches.push_back(note(seq(kir::pause(), seq(all_of(task.post), kir::exit(end))), at,
                              "post-conditions of " + task.name));
      end_used = true;
    }
    std::vector<std::pair<const ObserverSpec*, TrapId>> killing;  // type 2, in spec order
    for (const ObserverSpec& observer : task.observers) {
      const ConditionUse use = use_of(observer.condition);
      if (observer.type == 1) {
        branches.push_back(note(seq(kir::pause(), kir::loop(seq(waiting(use), exec_node(observer.handler, ExecRole::Handler,
                                                                                      task.name, observer.range)))),
                                observer.range, "type-1 observer " + describe(use) + " of " + task.name));
        continue;
      }
      TrapId trap = fatal_;
      if (observer.type == 2) {
        trap = program_.add_trap("KILL_TASK");
        killing.emplace_back(&observer, trap);
      } else if (!observer.handler.empty()) {
        // Type 3 with a processing: the whole application is aborted at once, then
        // the processing runs at the top level (run()).
        trap = program_.add_trap("STOP_APPLICATION");
        shutdowns_.push_back({trap, exec_node(observer.handler, ExecRole::Handler, task.name, observer.range),
                              observer.range});
      }
      branches.push_back(note(seq(kir::pause(), seq(waiting(use), kir::exit(trap))), observer.range,
                              "type-" + std::to_string(observer.type) + " observer " + describe(use) + " of " + task.name));
    }
    for (const ConditionRef& error : task.errors) {
      branches.push_back(note(seq(kir::pause(), seq(waiting(use_of(error)), seq(kir::emit(scope.error), kir::exit(end)))),
                              error.range, "error condition " + error.name + " of " + task.name));
    }

    KirNodePtr body = branches.size() == 1 ? std::move(branches.front()) : par(std::move(branches));
    // Type-2 observers: innermost traps, first declared outermost (it wins).
    for (auto it = killing.rbegin(); it != killing.rend(); ++it) {
      std::vector<KirNodePtr> after;
      after.push_back(kir::trap(it->second, std::move(body)));
      if (!it->first->handler.empty()) {
        after.push_back(exec_node(it->first->handler, ExecRole::Handler, task.name, it->first->range));
      }
      after.push_back(kir::exit(end));
      body = seq(std::move(after));
    }
    // Type-3 observers exit FATAL or a STOP_APPLICATION trap of the top level: both
    // are outside END_TASK, so they win over the task's own end.
    if (end_used) body = kir::trap(end, std::move(body));
    body = note(std::move(body), at, "robot-task " + task.name);
    if (task.pre.empty()) return body;
    return seq(note(all_of(task.pre), at, "pre-conditions of " + task.name), std::move(body));
  }

  // --- plans (report §3.5.3, §3.6.4) ----------------------------------------

  KirNodePtr plan(const PlanNode& node, const Scope& scope, std::int32_t at) {
    return with_precedence_points(at, construct(node, scope, at));
  }

  std::int32_t child(std::int32_t at, std::size_t i) const {
    return expanded_.at(at).children.at(i);
  }

  KirNodePtr construct(const PlanNode& node, const Scope& scope, std::int32_t at) {
    switch (node.kind) {
      case PlanKind::TaskRef: return task_ref(node, scope, at);
      case PlanKind::Nothing: return note(kir::nothing(), node.range, "NOTHING");
      case PlanKind::Seq:
      case PlanKind::Par:
      case PlanKind::Cascade: return list(node, scope, at);
      case PlanKind::Cond: {
        KirNodePtr then_part = plan(*node.children[0], scope, child(at, 0));
        KirNodePtr else_part = plan(*node.children[1], scope, child(at, 1));
        return note(evaluation(use_of(node.condition), std::move(then_part), std::move(else_part)), node.range, "COND");
      }
      case PlanKind::Loop: return loop(node, scope, at);
      case PlanKind::When: return when(node, scope, at);
      case PlanKind::Whenever: return whenever(node, scope, at);
      case PlanKind::AsLongAs: return as_long_as(node, scope, at);
      case PlanKind::Until: return until(node, scope, at);
      case PlanKind::Assoc: return assoc(node, scope, at);
      case PlanKind::UntilR: return until_r(node, scope, at);
      case PlanKind::Block: return block(node);
      case PlanKind::Unblock: return note(kir::emit(points_.at(node.name).release), node.range, "UNBLOCK(" + node.name + ")");
      case PlanKind::WeakError: return weak_error(node, scope, at);
      case PlanKind::StrongError: return strong_error(node, scope, at);
      case PlanKind::FatalError: return fatal_error(node, scope, at);
    }
    return kir::nothing();
  }

  KirNodePtr task_ref(const PlanNode& node, const Scope& scope, std::int32_t at) {
    if (node.ref == RefKind::Compound) {
      const Declaration* decl = plan_.find_plan(node.name);
      return note(plan(*decl->body, scope, child(at, 0)), node.range, "compound task " + node.name);
    }
    return robot_task(*model_.find_task(node.name), node, scope);
  }

  KirNodePtr list(const PlanNode& node, const Scope& scope, std::int32_t at) {
    std::vector<KirNodePtr> parts;
    for (std::size_t i = 0; i < node.children.size(); ++i) parts.push_back(plan(*node.children[i], scope, child(at, i)));
    if (parts.size() == 1) return std::move(parts.front());
    const bool sequential = node.kind == PlanKind::Seq;
    return note(sequential ? seq(std::move(parts)) : par(std::move(parts)), node.range, std::string(plan_keyword(node.kind)));
  }

  // LOOP(p): leaves only at the start of an iteration, when a termination is requested.
  KirNodePtr loop(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const Scope body_scope{kNoId, scope.error};
    KirNodePtr body = plan(*node.children[0], body_scope, child(at, 0));
    if (scope.stop == kNoId) return note(kir::loop(std::move(body)), node.range, "LOOP");
    const TrapId end = program_.add_trap("END_LOOP");
    return note(kir::trap(end, kir::loop(seq(kir::present(scope.stop, kir::exit(end), kir::nothing()), std::move(body)))),
                node.range, "LOOP");
  }

  // WHEN(c, p): a termination request ends the waiting (nothing fires); once fired,
  // the reaction is never interrupted.
  KirNodePtr when(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const Scope reaction_scope{kNoId, scope.error};
    KirNodePtr reaction = plan(*node.children[0], reaction_scope, child(at, 0));
    if (node.condition.is_true) return note(std::move(reaction), node.range, "WHEN(TRUE, ...)");
    KirNodePtr wait = waiting(use_of(node.condition));
    if (scope.stop == kNoId) return note(seq(std::move(wait), std::move(reaction)), node.range, "WHEN");
    return note(seq(kir::abort(scope.stop, std::move(wait), true, false),
                    kir::present(scope.stop, kir::nothing(), std::move(reaction))),
                node.range, "WHEN");
  }

  // WHENEVER(c, p): WHEN(c, p) in a loop; the next waiting starts in the instant the
  // reaction ends (a pause in parallel keeps an instantaneous reaction from firing
  // twice in one instant); a termination request is honoured between reactions.
  KirNodePtr whenever(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const Scope reaction_scope{kNoId, scope.error};
    KirNodePtr reaction = plan(*node.children[0], reaction_scope, child(at, 0));
    KirNodePtr wait = waiting(use_of(node.condition));
    if (scope.stop == kNoId) {
      return note(kir::loop(par(seq(std::move(wait), std::move(reaction)), kir::pause())), node.range, "WHENEVER");
    }
    const TrapId end = program_.add_trap("END_WHENEVER");
    KirNodePtr rule = seq(kir::abort(scope.stop, std::move(wait), true, false),
                          kir::present(scope.stop, kir::exit(end),
                                       seq(std::move(reaction), kir::present(scope.stop, kir::exit(end), kir::nothing()))));
    return note(kir::trap(end, kir::loop(par(std::move(rule), kir::pause()))), node.range, "WHENEVER");
  }

  KirNodePtr as_long_as(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const TrapId end = program_.add_trap("END_AS_LONG_AS");
    std::vector<KirNodePtr> branches;
    branches.push_back(seq(plan(*node.children[0], scope, child(at, 0)), kir::exit(end)));
    for (std::size_t i = 1; i < node.children.size(); ++i) {
      branches.push_back(plan(*node.children[i], scope, child(at, i)));
    }
    return note(kir::trap(end, par(std::move(branches))), node.range, "AS-LONG-AS");
  }

  KirNodePtr until(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const TrapId end = program_.add_trap("END_UNTIL");
    std::vector<KirNodePtr> branches;
    branches.push_back(seq(waiting(use_of(node.condition)), kir::exit(end)));
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      branches.push_back(plan(*node.children[i], scope, child(at, i)));
    }
    return note(kir::trap(end, par(std::move(branches))), node.range, "UNTIL");
  }

  // ASSOC / UNTIL-R: when `first` ends, a local termination request is sustained;
  // the construct ends when the rules have all ended after it.
  KirNodePtr associate(const PlanNode& node, KirNodePtr first, std::size_t first_rule, const Scope& scope,
                       std::int32_t at, const char* keyword) {
    const SignalId stop = program_.add_signal("STOP", SignalKind::Local);
    const TrapId end = program_.add_trap(std::string("END_") + keyword);
    const Scope rules_scope{stop, scope.error};
    std::vector<KirNodePtr> rules;
    for (std::size_t i = first_rule; i < node.children.size(); ++i) {
      rules.push_back(plan(*node.children[i], rules_scope, child(at, i)));
    }
    KirNodePtr all_rules = rules.size() == 1 ? std::move(rules.front()) : par(std::move(rules));
    KirNodePtr body = par(seq(std::move(first), sustain(stop)),
                          seq(std::move(all_rules), seq(await_immediate(stop), kir::exit(end))));
    return note(kir::signal(stop, kir::trap(end, std::move(body))), node.range, keyword);
  }

  KirNodePtr assoc(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const Scope plan_scope{kNoId, scope.error};
    return associate(node, plan(*node.children[0], plan_scope, child(at, 0)), 1, scope, at, "ASSOC");
  }

  KirNodePtr until_r(const PlanNode& node, const Scope& scope, std::int32_t at) {
    return associate(node, waiting(use_of(node.condition)), 0, scope, at, "UNTIL-R");
  }

  // --- precedence points (report §3.5.3, with `every immediate`) -------------

  void declare_precedence_points() {
    for (const Declaration& decl : plan_.declarations) {
      if (decl.kind != Declaration::Kind::Preced) continue;
      PrecedencePoint point;
      point.question = program_.add_signal("Q_" + decl.name, SignalKind::Local);
      point.release = program_.add_signal("OK_" + decl.name, SignalKind::Local);
      point.go = program_.add_signal("GO_" + decl.name, SignalKind::Local);
      point.latched = program_.add_signal("GO_LATCHED_" + decl.name, SignalKind::Local);
      point.thanks = program_.add_signal("THANX_" + decl.name, SignalKind::Local);
      points_.emplace(decl.name, point);
      point_origin_.emplace(decl.name, decl.name_range);
    }
  }

  // BLOCK(P): ask; pass at once if P is released now or was released before,
  // else wait for the next release. A waiting BLOCK listens to GO only, so a BLOCK
  // re-entered in the instant another one passes creates no causality cycle.
  KirNodePtr block(const PlanNode& node) {
    const PrecedencePoint& point = points_.at(node.name);
    KirNodePtr pass = kir::present(point.go, kir::nothing(),
                                   kir::present(point.latched, kir::nothing(), await_next(point.go)));
    return note(seq(kir::emit(point.question), seq(std::move(pass), kir::emit(point.thanks))), node.range,
                "BLOCK(" + node.name + ")");
  }

  // The dialogue of a precedence point: at each UNBLOCK, release the BLOCKs
  // waiting now; if none passes, stay released until the next BLOCK asks.
  KirNodePtr dialogue(const std::string& name, const PrecedencePoint& point) {
    KirNodePtr latched = seq(kir::pause(), seq(await_immediate(point.question), seq(kir::emit(point.latched), kir::pause())));
    KirNodePtr round = seq(await_immediate(point.release),
                           seq(kir::emit(point.go), kir::present(point.thanks, kir::pause(), std::move(latched))));
    return note(kir::loop(std::move(round)), point_origin_.at(name), "dialogue of precedence point " + name);
  }

  // A precedence point lives at the smallest construct that holds all its uses
  // (its dialogue runs in parallel there): in a loop or rule body, each
  // iteration gets its own point, as each iteration is a new run of that plan.
  void scope_precedence_points() {
    std::map<std::string, std::int32_t> scope;
    for (std::size_t i = 0; i < expanded_.instances().size(); ++i) {
      const PlanNode& node = *expanded_.instances()[i].node;
      if (node.kind != PlanKind::Block && node.kind != PlanKind::Unblock) continue;
      const auto index = static_cast<std::int32_t>(i);
      auto [it, inserted] = scope.emplace(node.name, index);
      if (!inserted) it->second = expanded_.common_ancestor(it->second, index);
    }
    for (const auto& [name, at] : scope) scoped_at_[at].push_back(name);
  }

  KirNodePtr with_precedence_points(std::int32_t at, KirNodePtr translated) {
    const auto found = scoped_at_.find(at);
    if (found == scoped_at_.end()) return translated;
    for (const std::string& name : found->second) {
      const PrecedencePoint& point = points_.at(name);
      const TrapId end = program_.add_trap("END_PRECED");
      KirNodePtr body = kir::trap(end, par(seq(std::move(translated), kir::exit(end)), dialogue(name, point)));
      for (SignalId s : {point.thanks, point.latched, point.go, point.release, point.question}) {
        body = kir::signal(s, std::move(body));
      }
      translated = note(std::move(body), point_origin_.at(name), "precedence point " + name);
    }
    return translated;
  }

  // --- errors (report §3.6.4) ------------------------------------------------

  KirNodePtr weak_error(const PlanNode& node, const Scope& scope, std::int32_t at) {
    const SignalId error = program_.add_signal("ERROR", SignalKind::Local);
    return note(kir::signal(error, plan(*node.children[0], {scope.stop, error}, child(at, 0))), node.range, "WEAK-ERROR");
  }

  // trap OK / TE: an error in the plan aborts it; TE is the outer trap so an error
  // wins over a normal end in the same instant.
  KirNodePtr guarded(const PlanNode& node, const Scope& scope, std::int32_t at, SignalId& error, TrapId& caught) {
    error = program_.add_signal("ERROR", SignalKind::Local);
    caught = program_.add_trap("T_ERROR");
    const TrapId ok = program_.add_trap("OK");
    KirNodePtr body = par(seq(plan(*node.children[0], {scope.stop, error}, child(at, 0)), kir::exit(ok)),
                          seq(await_immediate(error), kir::exit(caught)));
    return kir::trap(caught, kir::trap(ok, kir::signal(error, std::move(body))));
  }

  KirNodePtr strong_error(const PlanNode& node, const Scope& scope, std::int32_t at) {
    SignalId error = kNoId;
    TrapId caught = kNoId;
    KirNodePtr guard = guarded(node, scope, at, error, caught);
    // guard = trap TE (trap OK (...)): a normal end leaves through HANDLED.
    const TrapId handled = program_.add_trap("HANDLED");
    guard->children[0] = seq(std::move(guard->children[0]), kir::exit(handled));
    std::vector<KirNodePtr> processing;
    for (std::size_t i = 1; i < node.children.size(); ++i) {
      processing.push_back(plan(*node.children[i], scope, child(at, i)));
    }
    KirNodePtr handler = processing.empty()        ? kir::nothing()
                         : processing.size() == 1 ? std::move(processing.front())
                                                  : seq(std::move(processing));
    return note(kir::trap(handled, seq(std::move(guard), std::move(handler))), node.range, "STRONG-ERROR");
  }

  KirNodePtr fatal_error(const PlanNode& node, const Scope& scope, std::int32_t at) {
    SignalId error = kNoId;
    TrapId caught = kNoId;
    KirNodePtr guard = guarded(node, scope, at, error, caught);
    const TrapId handled = program_.add_trap("HANDLED");
    guard->children[0] = seq(std::move(guard->children[0]), kir::exit(handled));
    return note(kir::trap(handled, seq(std::move(guard), kir::exit(fatal_))), node.range, "FATAL-ERROR");
  }

  // A procedure called once names its instance; one called from several places
  // numbers them _1, _2 ..., skipping a number whose name another procedure has.
  void name_exec_instances() {
    std::map<std::string, int> count;
    for (const KirExec& exec : program_.execs) ++count[exec.procedure];
    std::set<std::string> taken;
    for (const auto& [procedure, calls] : count) {
      if (calls == 1) taken.insert(procedure);
    }
    std::map<std::string, int> last_number;
    for (KirExec& exec : program_.execs) {
      if (count[exec.procedure] == 1) {
        exec.instance = exec.procedure;
        continue;
      }
      do {
        exec.instance = exec.procedure + "_" + std::to_string(++last_number[exec.procedure]);
      } while (!taken.insert(exec.instance).second);
    }
  }

  const PlanFile& plan_;
  const TaskModel& model_;
  KirProgram program_;
  SignalId stop_input_ = kNoId;
  SignalId error_output_ = kNoId;
  TrapId fatal_ = kNoId;
  /// Type-3 observers with a processing, in translation order (run() wraps them).
  struct Shutdown {
    TrapId trap = kNoId;
    KirNodePtr handler;
    SourceRange origin;
  };
  std::vector<Shutdown> shutdowns_;
  std::map<std::string, PrecedencePoint> points_;
  std::map<std::string, SourceRange> point_origin_;
  ExpandedPlan expanded_;
  std::map<std::int32_t, std::vector<std::string>> scoped_at_;
};

}  // namespace

KirProgram plan_to_kir(const PlanFile& plan, const TaskModel& model, const std::string& name) {
  return PlanToKir(plan, model, name).run(*plan.body, 0);
}

namespace {

// A unit numbers the instances of a procedure among its own calls; the whole
// application numbers them among all (WeighLeftHand in a unit may be
// WeighLeftHand_3 in the whole). The whole creates the units' execs in unit order,
// so the k-th exec of the units, in order, is the whole's k-th: give it that name,
// so one exec has one name in every generated file.
void name_execs_as_in_the_whole(const KirProgram& whole, std::vector<KirProgram>& units) {
  std::size_t total = 0;
  for (const KirProgram& unit : units) total += unit.execs.size();
  if (total != whole.execs.size()) return;
  std::size_t k = 0;
  for (const KirProgram& unit : units) {
    for (const KirExec& exec : unit.execs) {
      if (exec.procedure != whole.execs[k++].procedure) return;  // not the same order: keep local names
    }
  }
  k = 0;
  for (KirProgram& unit : units) {
    for (KirExec& exec : unit.execs) exec.instance = whole.execs[k++].instance;
  }
}

}  // namespace

std::vector<KirProgram> cascade_units(const PlanFile& plan, const TaskModel& model, const std::string& name) {
  std::vector<KirProgram> units;
  if (!plan.body || plan.body->kind != PlanKind::Cascade) return units;
  const ExpandedPlan expanded(plan);
  for (std::size_t i = 0; i < plan.body->children.size(); ++i) {
    const PlanNode& branch = *plan.body->children[i];
    units.push_back(PlanToKir(plan, model, name + "_" + branch.name).run(branch, expanded.at(0).children[i]));
  }
  name_execs_as_in_the_whole(plan_to_kir(plan, model, name), units);
  return units;
}

}  // namespace rtgen
