//===- kir_to_netlist.cpp - Kernel IR becomes a synchronous circuit -------===//
//
// The constructive circuit translation of Esterel (Berry, "The Constructive
// Semantics of Pure Esterel", ch. 11) with one change that makes re-entered
// scopes ("schizophrenia") correct by construction (docs/compiler.md):
//
//   * The *root* circuit of a statement merges its surface (entered: GO) and its
//     depth (resumed: RES, with SUSP and KILL), as in Berry's translation. In the
//     root, a statement is never entered and resumed in the same instant.
//   * The only way to enter a statement in an instant where it is also resumed is a
//     loop restarting its body. So the surface of every loop body is compiled a
//     second time, as a *restart copy* driven by the body's termination: its own
//     wires, its own incarnations of local signals, its own kill wires. The copy
//     writes the same registers as the root (the state is shared).
//
// Size: the root is linear in the program; each statement's surface is copied once
// per enclosing loop, so the circuit is O(size × loop nesting depth).
//
// Completion codes follow Berry: K0 terminate, K1 pause, K(2+d) exit the trap d
// levels out. Par: K_k = (∨_b K_k(b)) ∧ ∧_b ¬K_>k(b) for k ≥ 1 (an active branch
// completes with one code), K_0 = (∨_b K_0(b)) ∧ ∧_b (K_0(b) ∨ dead_b).
//
//===----------------------------------------------------------------------===//
#include "rtgen/compile/kir_to_netlist.hpp"

#include <algorithm>
#include <map>

namespace rtgen {
namespace {

struct Completion {
  std::vector<Wire> k;  // k[code]; missing codes are 0

  Wire at(std::size_t code) const { return code < k.size() ? k[code] : 0; }
  void set(std::size_t code, Wire w) {
    if (k.size() <= code) k.resize(code + 1, 0);
    k[code] = w;
  }
};

struct Context {
  bool root = true;
  Wire go = 0;
  Wire res = 0;   // root only
  Wire susp = 0;  // root only
  Wire kill = 0;
};

class Compiler {
public:
  Compiler(const KirProgram& program, DiagEngine& diags)
      : program_(program), diags_(diags) {
    signal_env_.assign(program.signals.size(), 0);
  }

  std::optional<Netlist> run() {
    if (!program_.body) return std::nullopt;
    if (!check_loops(*program_.body)) return std::nullopt;
    Netlist& net = builder_.netlist();
    net.exec_start.assign(program_.execs.size(), 0);
    net.exec_kill.assign(program_.execs.size(), 0);
    exec_sets_.assign(program_.execs.size(), {});
    for (std::size_t s = 0; s < program_.signals.size(); ++s) {
      const KirSignal& signal = program_.signals[s];
      if (signal.kind == SignalKind::Input) signal_env_[s] = builder_.input(static_cast<SignalId>(s));
      if (signal.kind == SignalKind::Output) signal_env_[s] = builder_.placeholder("output " + signal.name, nullptr);
    }
    assign_registers(*program_.body);

    const std::uint32_t boot = builder_.add_register(RegisterKind::Boot, nullptr, true);
    const Wire booting = builder_.reg(boot);
    Context ctx;
    ctx.go = booting;
    ctx.res = builder_.not_(booting);
    ctx.susp = 0;
    ctx.kill = 0;
    const Completion done = compile(*program_.body, ctx);
    net.registers[boot].next = 0;
    net.terminated = builder_.or_(done.at(0), exits_of(done));

    for (std::size_t r = 0; r < register_sets_.size(); ++r) {
      if (net.registers[r].kind == RegisterKind::Boot) continue;
      net.registers[r].next = builder_.or_(register_sets_[r]);
    }
    net.signal_wire.assign(program_.signals.size(), 0);
    for (std::size_t s = 0; s < program_.signals.size(); ++s) {
      if (program_.signals[s].kind == SignalKind::Output) net.signal_wire[s] = signal_env_[s];
    }
    for (std::size_t x = 0; x < program_.execs.size(); ++x) net.exec_start[x] = builder_.or_(exec_sets_[x]);

    std::vector<Wire> cycle;
    if (!builder_.finish(&cycle)) {
      report_cycle(cycle);
      return std::nullopt;
    }
    return simplify_netlist(builder_.netlist());
  }

private:
  // --- registers and selection ----------------------------------------------

  void assign_registers(const KirNode& node) {
    if (node.kind == KirKind::Pause || node.kind == KirKind::Exec) {
      const std::uint32_t r = builder_.add_register(
          node.kind == KirKind::Pause ? RegisterKind::Pause : RegisterKind::Exec, &node, false);
      register_of_.emplace(&node, r);
      register_sets_.resize(r + 1);
    }
    for (const KirNodePtr& child : node.children) assign_registers(*child);
  }

  Wire selected(const KirNode& node) {
    const auto found = selected_.find(&node);
    if (found != selected_.end()) return found->second;
    std::vector<Wire> regs;
    const auto reg = register_of_.find(&node);
    if (reg != register_of_.end()) regs.push_back(builder_.reg(reg->second));
    for (const KirNodePtr& child : node.children) regs.push_back(selected(*child));
    const Wire w = builder_.or_(regs);
    selected_.emplace(&node, w);
    return w;
  }

  void set_register(std::uint32_t r, Wire w) { register_sets_[r].push_back(w); }

  // --- static checks --------------------------------------------------------

  bool check_loops(const KirNode& node) {
    bool ok = true;
    if (node.kind == KirKind::Loop && kir_may_terminate_instantly(*node.children[0])) {
      diags_.error("instantaneous-loop", node.origin,
                   "kernel loop whose body can terminate in the instant it starts" +
                       (node.note.empty() ? std::string() : " (" + node.note + ")"));
      ok = false;
    }
    for (const KirNodePtr& child : node.children) ok = check_loops(*child) && ok;
    return ok;
  }

  void report_cycle(const std::vector<Wire>& cycle) {
    const Netlist& net = builder_.netlist();
    const KirNode* where = nullptr;
    std::vector<std::string> signals;
    for (Wire w : cycle) {
      const Gate& gate = net.gates[w];
      if (gate.origin != nullptr && where == nullptr && gate.origin->origin.begin.valid()) where = gate.origin;
      if (!gate.label.empty() && std::find(signals.begin(), signals.end(), gate.label) == signals.end()) {
        signals.push_back(gate.label);
      }
    }
    std::string through;
    for (const std::string& s : signals) through += (through.empty() ? "" : ", ") + s;
    Diagnostic& diag = diags_.error("causality-cycle", where != nullptr ? where->origin : SourceRange{},
                                    "causality cycle: the program's reaction depends on itself" +
                                        (through.empty() ? std::string() : " through " + through));
    for (Wire w : cycle) {
      const Gate& gate = net.gates[w];
      if (gate.origin != nullptr && gate.origin != where && gate.origin->origin.begin.valid() && diag.notes.size() < 4) {
        diag.notes.push_back({gate.origin->origin, "part of the cycle: " + gate.origin->note});
      }
    }
  }

  // --- completions ----------------------------------------------------------

  Wire exits_of(const Completion& c) {
    std::vector<Wire> exits;
    for (std::size_t code = 2; code < c.k.size(); ++code) exits.push_back(c.k[code]);
    return builder_.or_(exits);
  }

  Completion merge(const Completion& a, const Completion& b) {
    Completion result;
    for (std::size_t code = 0; code < std::max(a.k.size(), b.k.size()); ++code) {
      result.set(code, builder_.or_(a.at(code), b.at(code)));
    }
    return result;
  }

  // --- statements -----------------------------------------------------------

  Completion compile(const KirNode& node, const Context& ctx) {
    builder_.set_origin(&node);
    switch (node.kind) {
      case KirKind::Nothing: return code0(ctx.go);
      case KirKind::Pause: return pause(node, ctx);
      case KirKind::Emit:
        builder_.add_to(signal_env_[node.signal], ctx.go);
        return code0(ctx.go);
      case KirKind::Present: return test(node, ctx, signal_env_[node.signal]);
      case KirKind::IfValue: {
        const Wire v = builder_.value(node.condition);
        return test(node, ctx, node.negated ? builder_.not_(v) : v);
      }
      case KirKind::Suspend: return suspend(node, ctx);
      case KirKind::Abort: return node.weak ? weak_abort(node, ctx) : strong_abort(node, ctx);
      case KirKind::Trap: return trap(node, ctx);
      case KirKind::Exit: {
        Completion c;
        c.set(2 + trap_depth(node.trap), ctx.go);
        return c;
      }
      case KirKind::Loop: return loop(node, ctx);
      case KirKind::Seq: return sequence(node, ctx);
      case KirKind::Par: return parallel(node, ctx);
      case KirKind::Signal: return local_signal(node, ctx);
      case KirKind::Exec: return exec(node, ctx);
    }
    return {};
  }

  static Completion code0(Wire w) {
    Completion c;
    c.set(0, w);
    return c;
  }

  // The statement is resumed in this instant (root only).
  Wire active(const KirNode& node, const Context& ctx) {
    return ctx.root ? builder_.and_(ctx.res, selected(node)) : 0;
  }

  Completion pause(const KirNode& node, const Context& ctx) {
    const std::uint32_t r = register_of_.at(&node);
    set_register(r, builder_.and_(ctx.go, builder_.not_(ctx.kill)));
    Completion c;
    c.set(1, ctx.go);
    if (ctx.root) {
      const Wire here = builder_.reg(r);
      c.set(0, builder_.and_(here, ctx.res));
      set_register(r, builder_.and_({here, ctx.susp, builder_.not_(ctx.kill)}));
    }
    return c;
  }

  Completion exec(const KirNode& node, const Context& ctx) {
    const std::uint32_t r = register_of_.at(&node);
    const Wire start = builder_.and_(ctx.go, builder_.not_(ctx.kill));
    set_register(r, start);
    exec_sets_[node.exec].push_back(start);
    Completion c;
    c.set(1, ctx.go);
    if (ctx.root) {
      const Wire running = builder_.reg(r);
      const Wire resumed = builder_.and_(running, ctx.res);
      const Wire done = builder_.done(node.exec);
      const Wire finished = builder_.and_(resumed, done);
      const Wire waiting = builder_.and_(resumed, builder_.not_(done));
      const Wire keep = builder_.and_(builder_.or_(waiting, builder_.and_(running, ctx.susp)), builder_.not_(ctx.kill));
      set_register(r, keep);
      c.set(0, finished);
      c.set(1, builder_.or_(ctx.go, waiting));
      builder_.netlist().exec_kill[node.exec] =
          builder_.and_({running, builder_.not_(keep), builder_.not_(finished)});
    }
    return c;
  }

  Completion test(const KirNode& node, const Context& ctx, Wire condition) {
    Context then_ctx = ctx;
    Context else_ctx = ctx;
    then_ctx.go = builder_.and_(ctx.go, condition);
    else_ctx.go = builder_.and_(ctx.go, builder_.not_(condition));
    const Completion a = compile(*node.children[0], then_ctx);
    const Completion b = compile(*node.children[1], else_ctx);
    return merge(a, b);
  }

  Completion suspend(const KirNode& node, const Context& ctx) {
    Context body = ctx;
    Completion frozen;
    if (ctx.root) {
      const Wire s = signal_env_[node.signal];
      const Wire freeze = builder_.and_(active(node, ctx), s);
      body.res = builder_.and_(ctx.res, builder_.not_(s));
      body.susp = builder_.or_(ctx.susp, builder_.and_(ctx.res, s));
      frozen.set(1, freeze);
    }
    return merge(compile(*node.children[0], body), frozen);
  }

  Completion strong_abort(const KirNode& node, const Context& ctx) {
    const Wire s = signal_env_[node.signal];
    Context body = ctx;
    Completion aborted;
    std::vector<Wire> fired;
    if (node.immediate) {
      body.go = builder_.and_(ctx.go, builder_.not_(s));
      fired.push_back(builder_.and_(ctx.go, s));
    }
    if (ctx.root) {
      fired.push_back(builder_.and_(active(node, ctx), s));
      body.res = builder_.and_(ctx.res, builder_.not_(s));
    }
    aborted.set(0, builder_.or_(fired));
    return merge(compile(*node.children[0], body), aborted);
  }

  Completion weak_abort(const KirNode& node, const Context& ctx) {
    const Wire s = signal_env_[node.signal];
    std::vector<Wire> fire_parts;
    if (node.immediate) fire_parts.push_back(builder_.and_(ctx.go, s));
    if (ctx.root) fire_parts.push_back(builder_.and_(active(node, ctx), s));
    const Wire fire = builder_.or_(fire_parts);
    Context body = ctx;
    body.kill = builder_.or_(ctx.kill, fire);
    const Completion inner = compile(*node.children[0], body);
    Completion c = inner;
    c.set(0, builder_.or_(inner.at(0), builder_.and_(fire, inner.at(1))));
    c.set(1, builder_.and_(inner.at(1), builder_.not_(fire)));
    return c;
  }

  std::size_t trap_depth(TrapId trap) const {
    for (std::size_t d = 0; d < traps_.size(); ++d) {
      if (traps_[traps_.size() - 1 - d] == trap) return d;
    }
    return 0;  // unreachable for well-formed programs (checked by the translation)
  }

  Completion trap(const KirNode& node, const Context& ctx) {
    Context body = ctx;
    const Wire kill = builder_.placeholder("", &node);
    builder_.add_to(kill, ctx.kill);
    body.kill = kill;
    traps_.push_back(node.trap);
    const Completion inner = compile(*node.children[0], body);
    traps_.pop_back();
    builder_.set_origin(&node);
    builder_.add_to(kill, inner.at(2));
    Completion c;
    c.set(0, builder_.or_(inner.at(0), inner.at(2)));
    c.set(1, inner.at(1));
    for (std::size_t code = 3; code < inner.k.size(); ++code) c.set(code - 1, inner.k[code]);
    return c;
  }

  Completion loop(const KirNode& node, const Context& ctx) {
    const Completion first = compile(*node.children[0], ctx);
    Completion c;
    c.set(1, first.at(1));
    for (std::size_t code = 2; code < first.k.size(); ++code) c.set(code, first.k[code]);
    if (!ctx.root) return c;
    // The restart copy: the body entered again in the instant it terminates.
    Context restart;
    restart.root = false;
    restart.go = first.at(0);
    restart.kill = ctx.kill;
    const Completion again = compile(*node.children[0], restart);
    builder_.set_origin(&node);
    c.set(1, builder_.or_(c.at(1), again.at(1)));
    for (std::size_t code = 2; code < again.k.size(); ++code) c.set(code, builder_.or_(c.at(code), again.k[code]));
    return c;
  }

  Completion sequence(const KirNode& node, const Context& ctx) {
    Context part = ctx;
    Completion c;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      const Completion here = compile(*node.children[i], part);
      builder_.set_origin(&node);
      for (std::size_t code = 1; code < here.k.size(); ++code) c.set(code, builder_.or_(c.at(code), here.k[code]));
      part.go = here.at(0);
      if (i + 1 == node.children.size()) c.set(0, here.at(0));
    }
    return c;
  }

  Completion parallel(const KirNode& node, const Context& ctx) {
    std::vector<Completion> branches;
    std::vector<Wire> dead;
    for (const KirNodePtr& child : node.children) {
      branches.push_back(compile(*child, ctx));
      builder_.set_origin(&node);
      dead.push_back(ctx.root ? builder_.and_(builder_.not_(ctx.go), builder_.not_(selected(*child))) : 0);
    }
    // An active branch completes with exactly one code, so the par completes with
    // code k >= 1 when some branch does and none has a higher code, and with 0 when
    // every branch has terminated now or before. Unlike Berry's synchronizer, a code
    // then depends only on codes >= k of the branches (fewer false cycles).
    std::size_t codes = 0;
    for (const Completion& b : branches) codes = std::max(codes, b.k.size());
    Completion c;
    std::vector<Wire> higher(branches.size(), 0);  // branch b completes with a code > k
    for (std::size_t k = codes; k-- > 1;) {
      std::vector<Wire> any;
      std::vector<Wire> none_higher;
      for (std::size_t b = 0; b < branches.size(); ++b) {
        any.push_back(branches[b].at(k));
        none_higher.push_back(builder_.not_(higher[b]));
      }
      none_higher.push_back(builder_.or_(any));
      c.set(k, builder_.and_(none_higher));
      for (std::size_t b = 0; b < branches.size(); ++b) higher[b] = builder_.or_(higher[b], branches[b].at(k));
    }
    std::vector<Wire> all_done;
    std::vector<Wire> any_done;
    for (std::size_t b = 0; b < branches.size(); ++b) {
      all_done.push_back(builder_.or_(branches[b].at(0), dead[b]));
      any_done.push_back(branches[b].at(0));
    }
    all_done.push_back(builder_.or_(any_done));
    c.set(0, builder_.and_(all_done));
    return c;
  }

  Completion local_signal(const KirNode& node, const Context& ctx) {
    const Wire saved = signal_env_[node.signal];
    signal_env_[node.signal] = builder_.placeholder("signal " + program_.signals[node.signal].name, &node);
    const Completion c = compile(*node.children[0], ctx);
    signal_env_[node.signal] = saved;
    return c;
  }

  const KirProgram& program_;
  DiagEngine& diags_;
  NetlistBuilder builder_;
  std::map<const KirNode*, std::uint32_t> register_of_;
  std::map<const KirNode*, Wire> selected_;
  std::vector<std::vector<Wire>> register_sets_;
  std::vector<std::vector<Wire>> exec_sets_;
  std::vector<Wire> signal_env_;
  std::vector<TrapId> traps_;
};

}  // namespace

std::optional<Netlist> kir_to_netlist(const KirProgram& program, DiagEngine& diags) {
  return Compiler(program, diags).run();
}

}  // namespace rtgen
