//===- kir_interpreter.cpp - Reference interpreter of the kernel IR ------===//
//
// See kir_interpreter.hpp for the design. Conventions used throughout:
//   - completion codes: 0 terminate, 1 pause, k >= 2 exit to the trap k-2 levels out;
//   - `depth`: the statement is resumed (it has an alive Pause/Exec inside, from an
//     earlier instant); otherwise it is entered (surface);
//   - `sure`: the statement is surely executed in this instant (every test on the
//     way to it was decided); only then may it make a signal present or return a
//     determined (`must`) code.
//
//===----------------------------------------------------------------------===//
#include "rtgen/ir/kir_interpreter.hpp"

#include <algorithm>
#include <bit>

namespace rtgen {
namespace {

using CodeSet = std::uint64_t;
constexpr int kUndetermined = -1;
constexpr int kMaxCode = 63;  // codes live in a 64-bit set

CodeSet code_bit(int code) { return CodeSet{1} << code; }
bool has_code(CodeSet codes, int code) { return ((codes >> code) & 1u) != 0; }

/// The codes a parallel can return given the codes its branches can return: the
/// maxima of one code of each. k = max(a, c) for some a in x, c in y iff k is in x
/// and y has a code <= k, or k is in y and x has a code <= k.
CodeSet combine_par(CodeSet x, CodeSet y) {
  if (x == 0 || y == 0) return 0;
  const auto at_or_above = [](CodeSet set) { return ~(code_bit(std::countr_zero(set)) - 1); };
  return (x & at_or_above(y)) | (y & at_or_above(x));
}

/// What a trap does with its body's code.
int trap_code(int code) {
  if (code == 0 || code == 2) return 0;
  if (code == 1) return 1;
  return code - 1;
}

std::uint8_t flag(const std::vector<std::uint8_t>& flags, std::size_t index) {
  return index < flags.size() && flags[index] != 0 ? 1 : 0;
}

}  // namespace

KirInterpreter::KirInterpreter(const KirProgram& program) : program_(program) { reset(); }

void KirInterpreter::reset() {
  nodes_.clear();
  malformed_.clear();
  if (program_.body) {
    std::vector<TrapId> traps;
    build(*program_.body, traps, 0);
  }
  entered_ = false;
  dead_ = false;
  active_.assign(nodes_.size(), 0);
  value_.assign(program_.conditions.size(), 0);
  error_.clear();
}

// Numbers the nodes in preorder, checks the shape of each, computes exit codes.
int KirInterpreter::build(const KirNode& node, std::vector<TrapId>& traps, std::size_t depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{&node, {}, 0, 0});
  const auto fail = [&](const std::string& why) {
    if (malformed_.empty()) malformed_ = "malformed kernel program: " + why;
  };
  if (depth > 100000) {
    fail("nested too deeply");
    nodes_[index].end = index + 1;
    return index;
  }

  std::size_t min_children = 0;
  std::size_t max_children = 0;
  bool uses_signal = false;
  switch (node.kind) {
    case KirKind::Nothing:
    case KirKind::Pause:
    case KirKind::Exit: break;
    case KirKind::Emit: uses_signal = true; break;
    case KirKind::Exec:
      if (node.exec >= program_.execs.size()) fail("exec id out of range");
      break;
    case KirKind::Present:
      uses_signal = true;
      min_children = max_children = 2;
      break;
    case KirKind::IfValue:
      if (node.condition >= program_.conditions.size()) fail("condition id out of range");
      min_children = max_children = 2;
      break;
    case KirKind::Suspend:
    case KirKind::Abort:
    case KirKind::Signal:
      uses_signal = true;
      min_children = max_children = 1;
      break;
    case KirKind::Trap:
    case KirKind::Loop: min_children = max_children = 1; break;
    case KirKind::Seq:
    case KirKind::Par:
      min_children = 1;
      max_children = static_cast<std::size_t>(-1);
      break;
  }
  if (uses_signal && node.signal >= program_.signals.size()) fail("signal id out of range");
  if (node.children.size() < min_children || node.children.size() > max_children) fail("wrong number of children");

  if (node.kind == KirKind::Exit) {
    // Not inside its trap: it leaves every trap (the program terminates).
    int code = 2 + static_cast<int>(traps.size());
    for (std::size_t i = traps.size(); i-- > 0;) {
      if (traps[i] == node.trap) {
        code = 2 + static_cast<int>(traps.size() - 1 - i);
        break;
      }
    }
    if (code > kMaxCode) fail("more than 61 nested traps");
    nodes_[index].exit_code = std::min(code, kMaxCode);
  }

  if (node.kind == KirKind::Trap) traps.push_back(node.trap);
  for (const KirNodePtr& child : node.children) {
    if (!child) {
      fail("null child");
      continue;
    }
    const int child_index = build(*child, traps, depth + 1);
    nodes_[index].children.push_back(child_index);
  }
  if (node.kind == KirKind::Trap) traps.pop_back();
  nodes_[index].end = static_cast<int>(nodes_.size());
  return index;
}

InstantOutput KirInterpreter::react(const InstantInput& input) {
  const InstantOutput nothing_happened = InstantOutput::empty_for(program_);
  error_.clear();
  if (!malformed_.empty()) {
    error_ = malformed_;
    return nothing_happened;
  }
  if (dead_) return nothing_happened;
  if (nodes_.empty()) {  // no body: it is `Nothing`
    entered_ = true;
    dead_ = true;
    InstantOutput output = nothing_happened;
    output.terminated = true;
    return output;
  }

  // The instant's inputs.
  input_ = &input;
  const std::size_t signal_count = program_.signals.size();
  current_value_.assign(program_.conditions.size(), 0);
  for (std::size_t c = 0; c < program_.conditions.size(); ++c) {
    current_value_[c] = flag(input.value_present, c) ? flag(input.value, c) : value_[c];
  }
  active_before_.assign(nodes_.size() + 1, 0);
  for (std::size_t n = 0; n < nodes_.size(); ++n) active_before_[n + 1] = active_before_[n] + active_[n];

  // Every signal starts unknown, except the inputs.
  executions_.resize(nodes_.size());
  for (auto& executions : executions_) executions.clear();
  context_count_ = 0;
  status_.assign(signal_count, Status::Unknown);
  binding_.resize(signal_count);
  for (std::size_t s = 0; s < signal_count; ++s) {
    binding_[s] = static_cast<int>(s);
    if (program_.signals[s].kind == SignalKind::Input) {
      status_[s] = flag(input.signal_present, s) ? Status::Present : Status::Absent;
    }
  }

  // The fixpoint. Each pass that is not the last decides at least one status, and
  // there are finitely many cells, so this ends.
  Completion body;
  for (;;) {
    body = run_pass();
    if (!internal_error_.empty()) {
      error_ = "internal error of the reference interpreter: " + internal_error_;
      return nothing_happened;
    }
    if (instant_loop_ >= 0) {
      error_ = "instantaneous loop: the body of a loop terminated in the instant it was entered";
      const std::string& note = nodes_[static_cast<std::size_t>(instant_loop_)].kir->note;
      if (!note.empty()) error_ += " (" + note + ")";
      return nothing_happened;
    }
    if (undecided_.empty()) break;  // every status this pass used was decided
    if (!maybe_instant_loop_) {
      // What no reached emit can emit is absent. (When a loop body may terminate at
      // once, the pass did not explore what its restarts can emit: no absence then.)
      for (std::size_t cell = 0; cell < status_.size(); ++cell) {
        if (status_[cell] == Status::Unknown && !can_emit_[cell]) {
          status_[cell] = Status::Absent;
          progress_ = true;
        }
      }
    }
    if (!progress_) {
      if (maybe_instant_loop_) {
        error_ = "instantaneous loop: the body of a loop may terminate in the instant it is entered";
        return nothing_happened;
      }
      error_ = "non-constructive reaction (causality cycle): the status of ";
      for (std::size_t i = 0; i < undecided_.size(); ++i) {
        error_ += (i == 0 ? "" : ", ") + program_.signals[undecided_[i]].name;
      }
      error_ += " cannot be decided";
      return nothing_happened;
    }
  }
  if (body.must < 0) {
    error_ = "internal error of the reference interpreter: undetermined completion";
    return nothing_happened;
  }

  // The outputs, from the last pass.
  InstantOutput output = nothing_happened;
  for (std::size_t s = 0; s < signal_count; ++s) {
    if (program_.signals[s].kind == SignalKind::Output && status_[s] == Status::Present) output.emitted[s] = 1;
  }
  std::vector<std::uint8_t> next(nodes_.size(), 0);
  std::vector<std::uint8_t> kept(nodes_.size(), 0);  // alive at the end through an old start
  for (const auto& [n, entered] : next_active_) {
    next[static_cast<std::size_t>(n)] = 1;
    const KirNode& node = *nodes_[static_cast<std::size_t>(n)].kir;
    if (!entered) kept[static_cast<std::size_t>(n)] = 1;
    if (entered && node.kind == KirKind::Exec) output.started[node.exec] = 1;
  }
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    const KirNode& node = *nodes_[n].kir;
    if (node.kind == KirKind::Exec && active_[n] && !done_[node.exec] && !kept[n]) output.killed[node.exec] = 1;
  }

  // The new state.
  entered_ = true;
  value_ = current_value_;
  if (body.must == 1) {
    active_ = std::move(next);
  } else {
    dead_ = true;
    output.terminated = true;
    active_.assign(nodes_.size(), 0);
  }
  return output;
}

// One pass over the program, with the statuses decided so far.
KirInterpreter::Completion KirInterpreter::run_pass() {
  can_emit_.assign(status_.size(), 0);
  undecided_seen_.assign(program_.signals.size(), 0);
  undecided_.clear();
  next_active_.clear();
  done_.assign(program_.execs.size(), 0);
  progress_ = false;
  maybe_instant_loop_ = false;
  instant_loop_ = -1;
  internal_error_.clear();
  return eval(0, entered_, true, 0);
}

KirInterpreter::Completion KirInterpreter::eval(int n, bool depth, bool sure, int context) {
  if (n < 0) return {code_bit(0), kUndetermined};  // no resumable child: internal error noted
  const std::size_t mark = next_active_.size();
  Completion completion = eval_node(n, depth, sure, context);
  if (!sure) completion.must = kUndetermined;
  // What stays alive matters only for a statement that pauses: one that
  // terminates or exits kills what it started or resumed.
  if (completion.must != 1) next_active_.resize(mark);
  return completion;
}

KirInterpreter::Completion KirInterpreter::eval_node(int n, bool depth, bool sure, int context) {
  const Node& info = nodes_[static_cast<std::size_t>(n)];
  const KirNode& node = *info.kir;
  const auto done = [sure](int code) { return Completion{code_bit(code), sure ? code : kUndetermined}; };
  const auto either = [](const Completion& a, const Completion& b) { return Completion{a.can | b.can, kUndetermined}; };

  switch (node.kind) {
    case KirKind::Nothing: return done(0);

    case KirKind::Emit:
      emit(node.signal, sure);
      return done(0);

    case KirKind::Exit: return done(info.exit_code);

    case KirKind::Pause:
      if (depth) return done(0);
      next_active_.emplace_back(n, true);
      return done(1);

    case KirKind::Exec:
      if (!depth) {
        next_active_.emplace_back(n, true);
        return done(1);
      }
      if (flag(input_->done, node.exec)) {
        done_[node.exec] = 1;
        return done(0);
      }
      next_active_.emplace_back(n, false);
      return done(1);

    case KirKind::Present: {
      if (depth) return eval(selected_child(n), true, sure, context);
      switch (test(node.signal)) {
        case Status::Present: return eval(info.children[0], false, sure, context);
        case Status::Absent: return eval(info.children[1], false, sure, context);
        case Status::Unknown: {
          const Completion then_part = eval(info.children[0], false, false, context);
          const Completion else_part = eval(info.children[1], false, false, context);
          return either(then_part, else_part);
        }
      }
      break;
    }

    case KirKind::IfValue: {
      if (depth) return eval(selected_child(n), true, sure, context);
      const bool holds = (current_value_[node.condition] != 0) != node.negated;
      return eval(info.children[holds ? 0 : 1], false, sure, context);
    }

    case KirKind::Suspend: {
      const int body = info.children[0];
      if (!depth) return eval(body, false, sure, context);  // non-immediate
      switch (test(node.signal)) {
        case Status::Absent: return eval(body, true, sure, context);
        case Status::Present:
          // Frozen: nothing in the body runs, everything alive in it stays alive.
          for (int m = n; m < info.end; ++m) {
            if (active_[static_cast<std::size_t>(m)]) next_active_.emplace_back(m, false);
          }
          return done(1);
        case Status::Unknown: return either(done(1), eval(body, true, false, context));
      }
      break;
    }

    case KirKind::Abort: {
      const int body = info.children[0];
      if (node.weak) return eval_weak_abort(n, depth, sure, context);
      if (!depth && !node.immediate) return eval(body, false, sure, context);
      switch (test(node.signal)) {
        case Status::Present: return done(0);  // the body does not run
        case Status::Absent: return eval(body, depth, sure, context);
        case Status::Unknown: return either(done(0), eval(body, depth, false, context));
      }
      break;
    }

    case KirKind::Trap: {
      const Completion body = eval(info.children[0], depth, sure, context);
      Completion result{0, body.must < 0 ? kUndetermined : trap_code(body.must)};
      for (int code = 0; code <= kMaxCode; ++code) {
        if (has_code(body.can, code)) result.can |= code_bit(trap_code(code));
      }
      return result;
    }

    case KirKind::Loop: return eval_loop(n, depth, sure, context);
    case KirKind::Seq: return eval_seq(n, depth, sure, context);
    case KirKind::Par: return eval_par(n, depth, sure, context);

    case KirKind::Signal: {
      // This execution's own S: resumed and entered executions (in different
      // contexts) get different cells.
      const SignalId signal = node.signal;
      const int saved = binding_[signal];
      binding_[signal] = incarnation(context, n);
      const Completion body = eval(info.children[0], depth, sure, context);
      binding_[signal] = saved;
      return body;
    }
  }
  internal_error_ = "unknown statement kind";
  return done(0);
}

// Weak abort: the body runs; if it pauses while S is present (not in the instant
// the statement is entered unless immediate), the statement terminates instead.
// Terminating and exiting do not depend on S.
KirInterpreter::Completion KirInterpreter::eval_weak_abort(int n, bool depth, bool sure, int context) {
  const Node& info = nodes_[static_cast<std::size_t>(n)];
  const KirNode& node = *info.kir;
  const Completion body = eval(info.children[0], depth, sure, context);
  if ((!depth && !node.immediate) || !has_code(body.can, 1)) return body;
  const Status status = test(node.signal);
  Completion result{body.can & ~code_bit(1), kUndetermined};
  if (status != Status::Absent) result.can |= code_bit(0);
  if (status != Status::Present) result.can |= code_bit(1);
  if (body.must == 1 && status != Status::Unknown) result.must = status == Status::Present ? 0 : 1;
  return result;
}

KirInterpreter::Completion KirInterpreter::eval_loop(int n, bool depth, bool sure, int context) {
  const int body = nodes_[static_cast<std::size_t>(n)].children[0];
  if (!depth) {
    const Completion fresh = eval(body, false, sure, loop_context(context, n, 1));
    check_loop_body(n, fresh, sure);
    return {fresh.can & ~code_bit(0), fresh.must == 0 ? kUndetermined : fresh.must};
  }
  const Completion resumed = eval(body, true, sure, loop_context(context, n, 0));
  Completion result{resumed.can & ~code_bit(0), resumed.must};
  if (has_code(resumed.can, 0)) {
    // The body terminates (or may): it restarts in this instant, a new incarnation.
    const bool fresh_sure = sure && resumed.must == 0;
    const Completion fresh = eval(body, false, fresh_sure, loop_context(context, n, 1));
    check_loop_body(n, fresh, fresh_sure);
    result.can |= fresh.can & ~code_bit(0);
    result.must = resumed.must == 0 && fresh.must != 0 ? fresh.must : kUndetermined;
  }
  return result;
}

void KirInterpreter::check_loop_body(int loop_node, const Completion& body, bool sure) {
  if (!has_code(body.can, 0)) return;
  if (sure && body.must == 0) {
    if (instant_loop_ < 0) instant_loop_ = loop_node;
  } else {
    maybe_instant_loop_ = true;
  }
}

KirInterpreter::Completion KirInterpreter::eval_seq(int n, bool depth, bool sure, int context) {
  const std::vector<int>& parts = nodes_[static_cast<std::size_t>(n)].children;
  std::size_t i = 0;
  if (depth) {
    const int resumed = selected_child(n);
    i = static_cast<std::size_t>(std::find(parts.begin(), parts.end(), resumed) - parts.begin());
    if (i == parts.size()) return {code_bit(0), kUndetermined};  // internal error already noted
  }
  bool part_depth = depth;
  bool part_sure = sure;
  Completion result{0, kUndetermined};
  for (;; ++i) {
    const Completion part = eval(parts[i], part_depth, part_sure, context);
    part_depth = false;
    result.can |= part.can & ~code_bit(0);
    const bool last = i + 1 == parts.size();
    if (!has_code(part.can, 0) || last) {
      if (has_code(part.can, 0)) result.can |= code_bit(0);
      result.must = part_sure ? part.must : kUndetermined;
      return result;
    }
    part_sure = part_sure && part.must == 0;  // the next part is entered surely or maybe
  }
}

KirInterpreter::Completion KirInterpreter::eval_par(int n, bool depth, bool sure, int context) {
  Completion result{code_bit(0), 0};
  for (const int branch : nodes_[static_cast<std::size_t>(n)].children) {
    // Resumed: a branch that terminated in an earlier instant is dead, it does not count.
    if (depth && !selected(branch)) continue;
    const Completion completion = eval(branch, depth, sure, context);
    result.can = combine_par(result.can, completion.can);
    result.must = result.must < 0 || completion.must < 0 ? kUndetermined : std::max(result.must, completion.must);
  }
  return result;
}

bool KirInterpreter::selected(int n) const {
  const Node& info = nodes_[static_cast<std::size_t>(n)];
  return active_before_[static_cast<std::size_t>(info.end)] - active_before_[static_cast<std::size_t>(n)] > 0;
}

int KirInterpreter::selected_child(int n) {
  for (const int child : nodes_[static_cast<std::size_t>(n)].children) {
    if (selected(child)) return child;
  }
  internal_error_ = "a resumed statement has nothing alive inside";
  return -1;
}

KirInterpreter::Status KirInterpreter::test(SignalId signal) {
  const Status status = status_[static_cast<std::size_t>(binding_[signal])];
  if (status == Status::Unknown && !undecided_seen_[signal]) {
    undecided_seen_[signal] = 1;
    undecided_.push_back(signal);
  }
  return status;
}

void KirInterpreter::emit(SignalId signal, bool sure) {
  const int cell = binding_[signal];
  // Input signals come from the environment only.
  if (cell == static_cast<int>(signal) && program_.signals[signal].kind == SignalKind::Input) return;
  can_emit_[static_cast<std::size_t>(cell)] = 1;
  if (!sure) return;
  Status& status = status_[static_cast<std::size_t>(cell)];
  if (status == Status::Unknown) {
    status = Status::Present;
    progress_ = true;
  } else if (status == Status::Absent) {
    internal_error_ = "signal " + program_.signals[signal].name + " was found absent, then emitted";
  }
}

int KirInterpreter::loop_context(int parent, int loop_node, int fresh) {
  std::vector<std::array<int, 3>>& executions = executions_[static_cast<std::size_t>(loop_node)];
  for (const auto& [context, kind, id] : executions) {
    if (context == parent && kind == fresh) return id;
  }
  executions.push_back({parent, fresh, ++context_count_});
  return context_count_;
}

int KirInterpreter::incarnation(int context, int signal_node) {
  std::vector<std::array<int, 3>>& executions = executions_[static_cast<std::size_t>(signal_node)];
  for (const auto& [where, kind, cell] : executions) {
    if (where == context) return cell;
  }
  const int cell = static_cast<int>(status_.size());
  executions.push_back({context, 0, cell});
  status_.push_back(Status::Unknown);
  can_emit_.push_back(0);
  return cell;
}

}  // namespace rtgen
