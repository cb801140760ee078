//===- kir.cpp - Kernel IR ------------------------------------------------===//
#include "rtgen/ir/kir.hpp"

#include <algorithm>

#include "rtgen/ir/reaction.hpp"

namespace rtgen {

SignalId KirProgram::add_signal(std::string signal_name, SignalKind kind) {
  signals.push_back({std::move(signal_name), kind});
  return static_cast<SignalId>(signals.size() - 1);
}

TrapId KirProgram::add_trap(std::string trap_name) {
  traps.push_back({std::move(trap_name)});
  return static_cast<TrapId>(traps.size() - 1);
}

SignalId KirProgram::find_interface_signal(const std::string& signal_name) const {
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].kind != SignalKind::Local && signals[i].name == signal_name) return static_cast<SignalId>(i);
  }
  return kNoId;
}

ConditionId KirProgram::find_condition(const std::string& condition_name) const {
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    if (conditions[i].name == condition_name) return static_cast<ConditionId>(i);
  }
  return kNoId;
}

ExecId KirProgram::find_exec(const std::string& instance) const {
  for (std::size_t i = 0; i < execs.size(); ++i) {
    if (execs[i].instance == instance) return static_cast<ExecId>(i);
  }
  return kNoId;
}

std::vector<SignalId> KirProgram::input_signals() const {
  std::vector<SignalId> ids;
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].kind == SignalKind::Input) ids.push_back(static_cast<SignalId>(i));
  }
  return ids;
}

std::vector<SignalId> KirProgram::output_signals() const {
  std::vector<SignalId> ids;
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].kind == SignalKind::Output) ids.push_back(static_cast<SignalId>(i));
  }
  return ids;
}

namespace kir {
namespace {
KirNodePtr make(KirKind kind) {
  auto node = std::make_unique<KirNode>();
  node->kind = kind;
  return node;
}
KirNodePtr with_children(KirNodePtr node, std::vector<KirNodePtr> children) {
  node->children = std::move(children);
  return node;
}
std::vector<KirNodePtr> list(KirNodePtr a) {
  std::vector<KirNodePtr> v;
  v.push_back(std::move(a));
  return v;
}
std::vector<KirNodePtr> list(KirNodePtr a, KirNodePtr b) {
  std::vector<KirNodePtr> v;
  v.push_back(std::move(a));
  v.push_back(std::move(b));
  return v;
}
}  // namespace

KirNodePtr nothing() { return make(KirKind::Nothing); }
KirNodePtr pause() { return make(KirKind::Pause); }
KirNodePtr emit(SignalId signal) {
  KirNodePtr node = make(KirKind::Emit);
  node->signal = signal;
  return node;
}
KirNodePtr present(SignalId signal, KirNodePtr then_part, KirNodePtr else_part) {
  KirNodePtr node = with_children(make(KirKind::Present), list(std::move(then_part), std::move(else_part)));
  node->signal = signal;
  return node;
}
KirNodePtr if_value(ConditionId condition, bool negated, KirNodePtr then_part, KirNodePtr else_part) {
  KirNodePtr node = with_children(make(KirKind::IfValue), list(std::move(then_part), std::move(else_part)));
  node->condition = condition;
  node->negated = negated;
  return node;
}
KirNodePtr suspend(SignalId signal, KirNodePtr body) {
  KirNodePtr node = with_children(make(KirKind::Suspend), list(std::move(body)));
  node->signal = signal;
  return node;
}
KirNodePtr abort(SignalId signal, KirNodePtr body, bool immediate, bool weak) {
  KirNodePtr node = with_children(make(KirKind::Abort), list(std::move(body)));
  node->signal = signal;
  node->immediate = immediate;
  node->weak = weak;
  return node;
}
KirNodePtr trap(TrapId trap_id, KirNodePtr body) {
  KirNodePtr node = with_children(make(KirKind::Trap), list(std::move(body)));
  node->trap = trap_id;
  return node;
}
KirNodePtr exit(TrapId trap_id) {
  KirNodePtr node = make(KirKind::Exit);
  node->trap = trap_id;
  return node;
}
KirNodePtr loop(KirNodePtr body) { return with_children(make(KirKind::Loop), list(std::move(body))); }
KirNodePtr seq(std::vector<KirNodePtr> parts) { return with_children(make(KirKind::Seq), std::move(parts)); }
KirNodePtr par(std::vector<KirNodePtr> parts) { return with_children(make(KirKind::Par), std::move(parts)); }
KirNodePtr seq(KirNodePtr first, KirNodePtr second) { return seq(list(std::move(first), std::move(second))); }
KirNodePtr par(KirNodePtr first, KirNodePtr second) { return par(list(std::move(first), std::move(second))); }
KirNodePtr signal(SignalId signal_id, KirNodePtr body) {
  KirNodePtr node = with_children(make(KirKind::Signal), list(std::move(body)));
  node->signal = signal_id;
  return node;
}
KirNodePtr exec(ExecId exec_id) {
  KirNodePtr node = make(KirKind::Exec);
  node->exec = exec_id;
  return node;
}
}  // namespace kir

std::size_t kir_size(const KirNode& node) {
  std::size_t size = 1;
  for (const KirNodePtr& child : node.children) size += kir_size(*child);
  return size;
}

namespace {

// What a statement may do in the instant it is entered: terminate, and/or exit
// some traps. Pauses and execs stop the instant; loops never terminate.
struct InstantCompletions {
  bool terminates = false;
  std::vector<TrapId> exits;

  void merge(const InstantCompletions& other) {
    terminates = terminates || other.terminates;
    exits.insert(exits.end(), other.exits.begin(), other.exits.end());
  }
  bool exits_to(TrapId trap) const { return std::find(exits.begin(), exits.end(), trap) != exits.end(); }
};

InstantCompletions instant_completions(const KirNode& node) {
  InstantCompletions result;
  switch (node.kind) {
    case KirKind::Nothing:
    case KirKind::Emit: result.terminates = true; return result;
    case KirKind::Pause:
    case KirKind::Exec: return result;
    case KirKind::Exit: result.exits.push_back(node.trap); return result;
    case KirKind::Present:
    case KirKind::IfValue:
      result = instant_completions(*node.children[0]);
      result.merge(instant_completions(*node.children[1]));
      return result;
    case KirKind::Suspend:
    case KirKind::Signal: return instant_completions(*node.children[0]);
    case KirKind::Abort:
      result = instant_completions(*node.children[0]);
      if (node.immediate) result.terminates = true;  // aborted in its first instant
      return result;
    case KirKind::Trap:
      result = instant_completions(*node.children[0]);
      if (result.exits_to(node.trap)) result.terminates = true;
      result.exits.erase(std::remove(result.exits.begin(), result.exits.end(), node.trap), result.exits.end());
      return result;
    case KirKind::Loop:
      result = instant_completions(*node.children[0]);
      result.terminates = false;
      return result;
    case KirKind::Seq: {
      for (const KirNodePtr& part : node.children) {
        const InstantCompletions part_completions = instant_completions(*part);
        result.exits.insert(result.exits.end(), part_completions.exits.begin(), part_completions.exits.end());
        if (!part_completions.terminates) return result;
      }
      result.terminates = true;
      return result;
    }
    case KirKind::Par: {
      result.terminates = true;
      for (const KirNodePtr& part : node.children) {
        const InstantCompletions part_completions = instant_completions(*part);
        result.exits.insert(result.exits.end(), part_completions.exits.begin(), part_completions.exits.end());
        result.terminates = result.terminates && part_completions.terminates;
      }
      return result;
    }
  }
  return result;
}

}  // namespace

bool kir_may_terminate_instantly(const KirNode& node) { return instant_completions(node).terminates; }

InstantInput InstantInput::empty_for(const KirProgram& program) {
  InstantInput input;
  input.signal_present.assign(program.signals.size(), 0);
  input.value_present.assign(program.conditions.size(), 0);
  input.value.assign(program.conditions.size(), 0);
  input.done.assign(program.execs.size(), 0);
  return input;
}

void InstantInput::set_value(const KirProgram& program, ConditionId c, bool new_value) {
  value_present[c] = 1;
  value[c] = new_value ? 1 : 0;
  signal_present[program.conditions[c].presence] = 1;
}

InstantOutput InstantOutput::empty_for(const KirProgram& program) {
  InstantOutput output;
  output.emitted.assign(program.signals.size(), 0);
  output.started.assign(program.execs.size(), 0);
  output.killed.assign(program.execs.size(), 0);
  return output;
}

std::string format_outputs(const KirProgram& program, const InstantOutput& output) {
  std::vector<std::string> words;
  for (std::size_t x = 0; x < program.execs.size(); ++x) {
    if (output.started[x]) words.push_back("START_" + program.execs[x].instance);
    if (output.killed[x]) words.push_back("KILL_" + program.execs[x].instance);
  }
  for (std::size_t s = 0; s < program.signals.size(); ++s) {
    if (program.signals[s].kind == SignalKind::Output && output.emitted[s]) words.push_back(program.signals[s].name);
  }
  std::sort(words.begin(), words.end());
  if (output.terminated) words.push_back("TERMINATED");
  std::string line;
  for (const std::string& word : words) line += (line.empty() ? "" : " ") + word;
  return line;
}

}  // namespace rtgen
