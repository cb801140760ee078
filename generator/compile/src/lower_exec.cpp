//===- lower_exec.cpp - exec as pure Esterel over START/KILL/DONE ---------===//
//
// See lower_exec.hpp for the encoding and docs/esterel-export.md for why it keeps
// the exec rule. Vocabulary used below:
//   killers   the EXITED signals of the traps enclosing the statement, outermost
//             first (an exit of any of them kills what the statement runs);
//   chain     the strong aborts and suspends removed around the statement,
//             outermost first: their tests, which each control point (a pause, a
//             waiting exec) makes when it is resumed.
//
//===----------------------------------------------------------------------===//
#include "rtgen/compile/lower_exec.hpp"

#include <algorithm>
#include <utility>
#include <unordered_set>

namespace rtgen {
namespace {

struct Removed {
  bool suspend = false;           ///< suspend (else strong abort)
  SignalId signal = kNoId;        ///< the suspend or abort signal
  TrapId abort_trap = kNoId;      ///< strong abort: the trap that replaces it
  std::size_t outer_killers = 0;  ///< suspend: how many killers enclose the suspend itself
};

struct Context {
  std::vector<SignalId> killers;
  std::vector<Removed> chain;
  std::vector<TrapId> traps;  ///< the original traps enclosing the statement
  bool removing = false;      ///< inside a removed strong abort or suspend
};

KirNodePtr then_only(SignalId signal, KirNodePtr then_part) {
  return kir::present(signal, std::move(then_part), kir::nothing());
}

KirNodePtr sequence(std::vector<KirNodePtr> parts) {
  if (parts.empty()) return kir::nothing();
  if (parts.size() == 1) return std::move(parts.front());
  return kir::seq(std::move(parts));
}

bool has_suspend(const std::vector<Removed>& chain) {
  for (const Removed& removed : chain) {
    if (removed.suspend) return true;
  }
  return false;
}

class Lowerer {
public:
  explicit Lowerer(const KirProgram& program) : in_(program) {}

  LoweredProgram run() {
    LoweredProgram result;
    out_.name = in_.name;
    out_.signals = in_.signals;
    out_.conditions = in_.conditions;
    out_.traps = in_.traps;
    exited_.assign(in_.traps.size(), kNoId);
    for (const KirExec& exec : in_.execs) {
      LoweredExecSignals signals;
      signals.start = out_.add_signal("START_" + exec.instance, SignalKind::Output);
      signals.kill = out_.add_signal("KILL_" + exec.instance, SignalKind::Output);
      signals.done = out_.add_signal("DONE_" + exec.instance, SignalKind::Input);
      execs_.push_back(signals);
    }
    if (in_.body) {
      mark_execs(*in_.body);
      holds_.assign(in_.conditions.size(), kNoId);
      mark_values(*in_.body);
      Context ctx;
      std::vector<TrapId> traps;
      KirNodePtr body;
      if (has_stray_exit(*in_.body, traps)) {
        // An exit outside its trap ends the program: make that a trap too.
        root_trap_ = out_.add_trap("PROGRAM");
        root_exited_ = out_.add_signal("EXITED_PROGRAM", SignalKind::Local);
        ctx.killers.push_back(root_exited_);
        body = kir::signal(root_exited_, kir::trap(root_trap_, lower(*in_.body, ctx)));
      } else {
        body = lower(*in_.body, ctx);
      }
      out_.body = with_value_holders(std::move(body));
    }
    result.program = std::move(out_);
    result.execs = std::move(execs_);
    return result;
  }

private:
  // --- analysis of the original -----------------------------------------------

  bool mark_execs(const KirNode& node) {
    bool found = node.kind == KirKind::Exec;
    for (const KirNodePtr& child : node.children) found = mark_execs(*child) || found;
    if (found) with_exec_.insert(&node);
    return found;
  }
  bool contains_exec(const KirNode& node) const { return with_exec_.count(&node) != 0; }

  // Each condition an IfValue reads gets a local signal HOLDS_c, present while the
  // current value is true (with_value_holders).
  void mark_values(const KirNode& node) {
    if (node.kind == KirKind::IfValue && node.condition < holds_.size() && holds_[node.condition] == kNoId) {
      const KirCondition& c = in_.conditions[node.condition];
      if (c.presence < in_.signals.size() && in_.signals[c.presence].kind == SignalKind::Input) {
        holds_[node.condition] = out_.add_signal("HOLDS_" + c.name, SignalKind::Local);
      }
    }
    for (const KirNodePtr& child : node.children) mark_values(*child);
  }

  static bool has_stray_exit(const KirNode& node, std::vector<TrapId>& traps) {
    if (node.kind == KirKind::Exit) return std::find(traps.begin(), traps.end(), node.trap) == traps.end();
    if (node.kind == KirKind::Trap) traps.push_back(node.trap);
    bool found = false;
    for (const KirNodePtr& child : node.children) found = has_stray_exit(*child, traps) || found;
    if (node.kind == KirKind::Trap) traps.pop_back();
    return found;
  }

  // --- statements ----------------------------------------------------------------

  KirNodePtr lower(const KirNode& node, Context& ctx) {
    switch (node.kind) {
      case KirKind::Exec: return lower_exec_node(node, ctx);
      case KirKind::Exit: return lower_exit(node, ctx);
      case KirKind::Pause: return annotate(control_point(ctx), node);
      case KirKind::Trap: return lower_trap(node, ctx);
      case KirKind::IfValue: return lower_if_value(node, ctx);
      case KirKind::Suspend:
        if (ctx.removing || contains_exec(node)) return lower_suspend(node, ctx);
        break;
      case KirKind::Abort:
        if (ctx.removing || contains_exec(node)) {
          return node.weak ? lower_weak_abort(node, ctx) : lower_strong_abort(node, ctx);
        }
        break;
      default: break;
    }
    return copy(node, ctx);
  }

  KirNodePtr copy(const KirNode& node, Context& ctx) {
    auto result = std::make_unique<KirNode>();
    result->kind = node.kind;
    result->signal = node.signal;
    result->trap = node.trap;
    result->exec = node.exec;
    result->condition = node.condition;
    result->negated = node.negated;
    result->immediate = node.immediate;
    result->weak = node.weak;
    result->origin = node.origin;
    result->note = node.note;
    for (const KirNodePtr& child : node.children) result->children.push_back(lower(*child, ctx));
    return result;
  }

  static KirNodePtr annotate(KirNodePtr lowered, const KirNode& original, const std::string& note = "") {
    if (!lowered->origin.begin.valid()) lowered->origin = original.origin;
    if (lowered->note.empty()) lowered->note = note.empty() ? original.note : note;
    return lowered;
  }

  KirNodePtr lower_exit(const KirNode& node, const Context& ctx) {
    const bool stray = std::find(ctx.traps.begin(), ctx.traps.end(), node.trap) == ctx.traps.end();
    const TrapId target = stray ? root_trap_ : node.trap;
    const SignalId exited = stray ? root_exited_ : exited_[node.trap];
    KirNodePtr exit = annotate(kir::exit(target), node);
    if (exited == kNoId) return exit;
    return kir::seq(kir::emit(exited), std::move(exit));
  }

  KirNodePtr lower_trap(const KirNode& node, Context& ctx) {
    ctx.traps.push_back(node.trap);
    if (!contains_exec(node)) {
      KirNodePtr result = copy(node, ctx);
      ctx.traps.pop_back();
      return result;
    }
    const SignalId exited = out_.add_signal("EXITED_" + in_.traps[node.trap].name, SignalKind::Local);
    exited_[node.trap] = exited;
    ctx.killers.push_back(exited);
    KirNodePtr body = lower(*node.children[0], ctx);
    ctx.killers.pop_back();
    ctx.traps.pop_back();
    return kir::signal(exited, annotate(kir::trap(node.trap, std::move(body)), node));
  }

  // `?VAL_c` is undefined in Esterel before the first VAL_c, false in rtgen: read
  // the value from HOLDS_c instead (with_value_holders), which says the same
  // (the current value: the one that arrives in this instant, else the last one).
  KirNodePtr lower_if_value(const KirNode& node, Context& ctx) {
    const SignalId holds = holds_.at(node.condition);
    if (holds == kNoId) return copy(node, ctx);
    KirNodePtr then_part = lower(*node.children[0], ctx);
    KirNodePtr else_part = lower(*node.children[1], ctx);
    if (node.negated) std::swap(then_part, else_part);
    return annotate(kir::present(holds, std::move(then_part), std::move(else_part)), node);
  }

  // signal HOLDS_c in trap BODY in [ <holder of c> || ... || body ; exit BODY ] end end
  // where the holder of c is
  //   loop
  //     trap BECAME_TRUE in loop present VAL_c then if ?VAL_c then exit BECAME_TRUE end end ; pause end end ;
  //     trap BECAME_FALSE in loop emit HOLDS_c ; pause ; present VAL_c then if not ?VAL_c then exit BECAME_FALSE end end end end
  //   end
  // (?VAL_c is read only when VAL_c is present).
  KirNodePtr with_value_holders(KirNodePtr body) {
    std::vector<KirNodePtr> branches;
    std::vector<SignalId> declared;
    for (std::size_t c = 0; c < holds_.size(); ++c) {
      if (holds_[c] == kNoId) continue;
      branches.push_back(value_holder(static_cast<ConditionId>(c)));
      declared.push_back(holds_[c]);
    }
    if (branches.empty()) return body;
    const TrapId ended = out_.add_trap("BODY");
    branches.push_back(kir::seq(std::move(body), kir::exit(ended)));
    KirNodePtr result = kir::trap(ended, kir::par(std::move(branches)));
    for (std::size_t d = declared.size(); d-- > 0;) result = kir::signal(declared[d], std::move(result));
    return result;
  }

  KirNodePtr value_holder(ConditionId c) {
    const SignalId arrives = in_.conditions[c].presence;
    const TrapId became_true = out_.add_trap("BECAME_TRUE");
    const TrapId became_false = out_.add_trap("BECAME_FALSE");
    KirNodePtr wait_true = kir::trap(
        became_true, kir::loop(kir::seq(then_only(arrives, kir::if_value(c, false, kir::exit(became_true), kir::nothing())),
                                        kir::pause())));
    std::vector<KirNodePtr> hold;
    hold.push_back(kir::emit(holds_[c]));
    hold.push_back(kir::pause());
    hold.push_back(then_only(arrives, kir::if_value(c, true, kir::exit(became_false), kir::nothing())));
    KirNodePtr hold_true = kir::trap(became_false, kir::loop(kir::seq(std::move(hold))));
    KirNodePtr holder = kir::loop(kir::seq(std::move(wait_true), std::move(hold_true)));
    holder->note = "value of " + in_.conditions[c].name + " (false until the first VAL_" + in_.conditions[c].name + ")";
    return holder;
  }

  // The suspend disappears: its test moves to the control points of its body.
  KirNodePtr lower_suspend(const KirNode& node, Context& ctx) {
    Removed removed;
    removed.suspend = true;
    removed.signal = node.signal;
    removed.outer_killers = ctx.killers.size();
    KirNodePtr body = in_removed(removed, *node.children[0], ctx);
    return annotate(std::move(body), node, "suspend (tested at each control point)");
  }

  // `abort P when S` becomes `trap A in P' end`, every control point of P' exiting
  // A when it is resumed with S present.
  KirNodePtr lower_strong_abort(const KirNode& node, Context& ctx) {
    Removed removed;
    removed.signal = node.signal;
    removed.abort_trap = out_.add_trap("ABORT");
    KirNodePtr body = annotate(kir::trap(removed.abort_trap, in_removed(removed, *node.children[0], ctx)), node);
    if (!node.immediate) return body;
    return kir::present(node.signal, kir::nothing(), std::move(body));
  }

  KirNodePtr in_removed(const Removed& removed, const KirNode& body, Context& ctx) {
    const bool was_removing = ctx.removing;
    ctx.removing = true;
    ctx.chain.push_back(removed);
    KirNodePtr result = lower(body, ctx);
    ctx.chain.pop_back();
    ctx.removing = was_removing;
    return result;
  }

  // `weak abort P when S` becomes a trap exited by a watcher, so that its firing
  // is an exit like the others.
  KirNodePtr lower_weak_abort(const KirNode& node, Context& ctx) {
    const TrapId trap = out_.add_trap("WEAK_ABORT");
    const SignalId exited = contains_exec(node) ? out_.add_signal("EXITED_WEAK_ABORT", SignalKind::Local) : kNoId;
    if (exited != kNoId) ctx.killers.push_back(exited);
    KirNodePtr body = lower(*node.children[0], ctx);
    if (exited != kNoId) ctx.killers.pop_back();
    std::vector<KirNodePtr> fire_parts;
    if (exited != kNoId) fire_parts.push_back(kir::emit(exited));
    fire_parts.push_back(kir::exit(trap));
    KirNodePtr fire = then_only(node.signal, sequence(std::move(fire_parts)));
    KirNodePtr watcher = node.immediate ? kir::loop(kir::seq(std::move(fire), control_point(ctx)))
                                        : kir::loop(kir::seq(control_point(ctx), std::move(fire)));
    KirNodePtr result = annotate(
        kir::trap(trap, kir::par(kir::seq(std::move(body), kir::exit(trap)), std::move(watcher))), node);
    return exited == kNoId ? std::move(result) : kir::signal(exited, std::move(result));
  }

  // A pause, with the tests of the removed statements around it when resumed.
  KirNodePtr control_point(const Context& ctx) {
    if (ctx.chain.empty()) return kir::pause();
    const TrapId resumed = out_.add_trap("RESUMED");
    const TrapId suspended = has_suspend(ctx.chain) ? out_.add_trap("SUSPENDED") : kNoId;
    std::vector<KirNodePtr> tests;
    for (const Removed& removed : ctx.chain) {
      tests.push_back(then_only(removed.signal, kir::exit(removed.suspend ? suspended : removed.abort_trap)));
    }
    tests.push_back(kir::exit(resumed));
    KirNodePtr step = kir::seq(std::move(tests));
    if (suspended != kNoId) step = kir::trap(suspended, std::move(step));
    return kir::trap(resumed, kir::loop(kir::seq(kir::pause(), std::move(step))));
  }

  // --- exec ---------------------------------------------------------------------

  KirNodePtr lower_exec_node(const KirNode& node, const Context& ctx) {
    const LoweredExecSignals& x = execs_.at(node.exec);
    KirNodePtr started = start(x, ctx);  // in this order: the new traps' ids, hence the text, do not
    KirNodePtr waiting = wait(x, ctx);   // depend on the compiler's order of evaluation
    KirNodePtr lowered = kir::seq(std::move(started), std::move(waiting));
    return annotate(std::move(lowered), node, "call " + in_.execs.at(node.exec).instance + " as START/KILL/DONE");
  }

  // START_x unless an enclosing trap is exited in this instant (then the call is
  // preempted in the instant it is entered: never started, never killed).
  KirNodePtr start(const LoweredExecSignals& x, const Context& ctx) {
    if (ctx.killers.empty()) return kir::emit(x.start);
    const TrapId preempted = out_.add_trap("PREEMPTED");
    std::vector<KirNodePtr> tests;
    for (std::size_t k = ctx.killers.size(); k-- > 0;) tests.push_back(then_only(ctx.killers[k], kir::exit(preempted)));
    tests.push_back(kir::emit(x.start));
    return kir::trap(preempted, kir::seq(std::move(tests)));
  }

  // From the next instant on, each instant: the removed statements' tests, then
  // DONE_x, then the enclosing traps.
  KirNodePtr wait(const LoweredExecSignals& x, const Context& ctx) {
    const TrapId ended = out_.add_trap("ENDED");
    const TrapId suspended = has_suspend(ctx.chain) ? out_.add_trap("SUSPENDED") : kNoId;
    std::vector<KirNodePtr> step;
    for (const Removed& removed : ctx.chain) {
      std::vector<KirNodePtr> fired;
      if (removed.suspend) {
        if (KirNodePtr killed = kill_check(x, ctx.killers, removed.outer_killers)) fired.push_back(std::move(killed));
        fired.push_back(kir::exit(suspended));
      } else {
        fired.push_back(kir::emit(x.kill));
        fired.push_back(kir::exit(removed.abort_trap));
      }
      step.push_back(then_only(removed.signal, sequence(std::move(fired))));
    }
    step.push_back(then_only(x.done, kir::exit(ended)));
    if (KirNodePtr killed = kill_check(x, ctx.killers, ctx.killers.size())) step.push_back(std::move(killed));
    KirNodePtr body = sequence(std::move(step));
    if (suspended != kNoId) body = kir::trap(suspended, std::move(body));
    return kir::trap(ended, kir::loop(kir::seq(kir::pause(), std::move(body))));
  }

  // KILL_x when one of the `count` outermost killers is present (innermost first).
  KirNodePtr kill_check(const LoweredExecSignals& x, const std::vector<SignalId>& killers, std::size_t count) {
    if (count == 0) return nullptr;
    const TrapId killed = out_.add_trap("KILLED");
    std::vector<KirNodePtr> tests;
    for (std::size_t k = count; k-- > 0;) {
      tests.push_back(then_only(killers[k], kir::seq(kir::emit(x.kill), kir::exit(killed))));
    }
    return kir::trap(killed, sequence(std::move(tests)));
  }

  const KirProgram& in_;
  KirProgram out_;
  std::vector<LoweredExecSignals> execs_;
  std::vector<SignalId> exited_;  ///< by original TrapId: its EXITED signal, or kNoId
  std::unordered_set<const KirNode*> with_exec_;
  std::vector<SignalId> holds_;  ///< by ConditionId: its HOLDS signal, or kNoId
  TrapId root_trap_ = kNoId;
  SignalId root_exited_ = kNoId;
};

}  // namespace

LoweredProgram lower_exec(const KirProgram& program) { return Lowerer(program).run(); }

}  // namespace rtgen
