//===- netlist.cpp - Synchronous circuit: gates and registers -------------===//
#include "rtgen/ir/netlist.hpp"

#include <algorithm>

namespace rtgen {

NetlistBuilder::NetlistBuilder() {
  netlist_.gates.push_back({GateOp::Const0, 0, {}, nullptr, "0"});
  netlist_.gates.push_back({GateOp::Const1, 0, {}, nullptr, "1"});
  is_placeholder_ = {false, false};
}

Wire NetlistBuilder::add(GateOp op, std::uint32_t index, std::vector<Wire> ins) {
  auto key = std::make_tuple(op, index, ins);
  const auto found = shared_.find(key);
  if (found != shared_.end()) return found->second;
  const auto wire = static_cast<Wire>(netlist_.gates.size());
  netlist_.gates.push_back({op, index, std::move(ins), origin_, ""});
  is_placeholder_.push_back(false);
  shared_.emplace(std::move(key), wire);
  return wire;
}

bool NetlistBuilder::is_const(Wire w, bool value) const {
  if (is_placeholder_[w]) return false;
  return netlist_.gates[w].op == (value ? GateOp::Const1 : GateOp::Const0);
}

Wire NetlistBuilder::input(SignalId signal) { return add(GateOp::Input, signal, {}); }
Wire NetlistBuilder::value(ConditionId condition) { return add(GateOp::Value, condition, {}); }
Wire NetlistBuilder::done(ExecId exec) { return add(GateOp::Done, exec, {}); }
Wire NetlistBuilder::reg(std::uint32_t index) { return add(GateOp::Reg, index, {}); }

Wire NetlistBuilder::not_(Wire a) {
  if (is_const(a, false)) return one();
  if (is_const(a, true)) return zero();
  const Gate& gate = netlist_.gates[a];
  if (gate.op == GateOp::Not && !is_placeholder_[a]) return gate.ins[0];
  return add(GateOp::Not, 0, {a});
}

// Some input is the negation of another (inputs sorted).
bool NetlistBuilder::has_complementary_pair(const std::vector<Wire>& sorted) const {
  for (Wire w : sorted) {
    const Gate& gate = netlist_.gates[w];
    if (gate.op != GateOp::Not || is_placeholder_[w]) continue;
    if (std::binary_search(sorted.begin(), sorted.end(), gate.ins[0])) return true;
  }
  return false;
}

Wire NetlistBuilder::and_(const std::vector<Wire>& ins) {
  std::vector<Wire> kept;
  for (Wire w : ins) {
    if (is_const(w, false)) return zero();
    if (!is_const(w, true)) kept.push_back(w);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  if (kept.empty()) return one();
  if (kept.size() == 1) return kept.front();
  if (has_complementary_pair(kept)) return zero();
  return add(GateOp::And, 0, std::move(kept));
}

Wire NetlistBuilder::or_(const std::vector<Wire>& ins) {
  std::vector<Wire> kept;
  for (Wire w : ins) {
    if (is_const(w, true)) return one();
    if (!is_const(w, false)) kept.push_back(w);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  if (kept.empty()) return zero();
  if (kept.size() == 1) return kept.front();
  if (has_complementary_pair(kept)) return one();
  return add(GateOp::Or, 0, std::move(kept));
}

Wire NetlistBuilder::and_(Wire a, Wire b) { return and_(std::vector<Wire>{a, b}); }
Wire NetlistBuilder::or_(Wire a, Wire b) { return or_(std::vector<Wire>{a, b}); }

Wire NetlistBuilder::placeholder(std::string label, const KirNode* origin) {
  const auto wire = static_cast<Wire>(netlist_.gates.size());
  netlist_.gates.push_back({GateOp::Or, 0, {}, origin, std::move(label)});
  is_placeholder_.push_back(true);
  return wire;
}

void NetlistBuilder::add_to(Wire placeholder, Wire input) {
  if (is_const(input, false)) return;
  netlist_.gates[placeholder].ins.push_back(input);
}

std::uint32_t NetlistBuilder::add_register(RegisterKind kind, const KirNode* origin, bool initial) {
  netlist_.registers.push_back({kind, origin, 0, initial});
  return static_cast<std::uint32_t>(netlist_.registers.size() - 1);
}

bool NetlistBuilder::finish(std::vector<Wire>* cycle) {
  // Placeholders with no driver are constant 0, with one they forward it.
  for (Wire w = 0; w < netlist_.gates.size(); ++w) {
    if (!is_placeholder_[w]) continue;
    Gate& gate = netlist_.gates[w];
    std::sort(gate.ins.begin(), gate.ins.end());
    gate.ins.erase(std::unique(gate.ins.begin(), gate.ins.end()), gate.ins.end());
    if (gate.ins.empty()) gate.op = GateOp::Const0;
  }
  std::optional<std::vector<Wire>> order = netlist_.topological_order(cycle);
  if (!order) return false;
  netlist_.order = std::move(*order);
  return true;
}

std::optional<std::vector<Wire>> Netlist::topological_order(std::vector<Wire>* cycle) const {
  // Iterative depth-first post-order from the sinks (register inputs, outputs).
  std::vector<Wire> roots;
  for (const Register& r : registers) roots.push_back(r.next);
  for (Wire w : signal_wire) roots.push_back(w);
  for (Wire w : exec_start) roots.push_back(w);
  for (Wire w : exec_kill) roots.push_back(w);
  roots.push_back(terminated);
  enum : std::uint8_t { White, Grey, Black };
  std::vector<std::uint8_t> mark(gates.size(), White);
  std::vector<Wire> order;
  std::vector<std::pair<Wire, std::size_t>> stack;
  for (Wire root : roots) {
    if (mark[root] != White) continue;
    stack.emplace_back(root, 0);
    mark[root] = Grey;
    while (!stack.empty()) {
      auto& [wire, next] = stack.back();
      const Gate& gate = gates[wire];
      if (next == gate.ins.size()) {
        mark[wire] = Black;
        order.push_back(wire);
        stack.pop_back();
        continue;
      }
      const Wire in = gate.ins[next++];
      if (mark[in] == Grey) {
        if (cycle != nullptr) {
          cycle->clear();
          bool on_cycle = false;
          for (const auto& [w, unused] : stack) {
            on_cycle = on_cycle || w == in;
            if (on_cycle) cycle->push_back(w);
          }
        }
        return std::nullopt;
      }
      if (mark[in] == White) {
        mark[in] = Grey;
        stack.emplace_back(in, 0);
      }
    }
  }
  return order;
}

NetlistSimulator::NetlistSimulator(const KirProgram& program, const Netlist& netlist)
    : program_(program), netlist_(netlist) {
  reset();
}

void NetlistSimulator::reset() {
  registers_.assign(netlist_.registers.size(), 0);
  for (std::size_t r = 0; r < netlist_.registers.size(); ++r) registers_[r] = netlist_.registers[r].initial ? 1 : 0;
  values_.assign(program_.conditions.size(), 0);
  wires_.assign(netlist_.gates.size(), 0);
}

InstantOutput NetlistSimulator::react(const InstantInput& input) {
  for (std::size_t c = 0; c < values_.size(); ++c) {
    if (input.value_present[c]) values_[c] = input.value[c];
  }
  for (Wire w : netlist_.order) {
    const Gate& gate = netlist_.gates[w];
    std::uint8_t v = 0;
    switch (gate.op) {
      case GateOp::Const0: v = 0; break;
      case GateOp::Const1: v = 1; break;
      case GateOp::Input: v = input.signal_present[gate.index]; break;
      case GateOp::Value: v = values_[gate.index]; break;
      case GateOp::Done: v = input.done[gate.index]; break;
      case GateOp::Reg: v = registers_[gate.index]; break;
      case GateOp::And:
        v = 1;
        for (Wire in : gate.ins) v = static_cast<std::uint8_t>(v & wires_[in]);
        break;
      case GateOp::Or:
        for (Wire in : gate.ins) v = static_cast<std::uint8_t>(v | wires_[in]);
        break;
      case GateOp::Not: v = static_cast<std::uint8_t>(!wires_[gate.ins[0]]); break;
    }
    wires_[w] = v;
  }
  InstantOutput output = InstantOutput::empty_for(program_);
  for (std::size_t s = 0; s < program_.signals.size(); ++s) {
    if (program_.signals[s].kind == SignalKind::Output) output.emitted[s] = wires_[netlist_.signal_wire[s]];
  }
  for (std::size_t x = 0; x < program_.execs.size(); ++x) {
    output.started[x] = wires_[netlist_.exec_start[x]];
    output.killed[x] = wires_[netlist_.exec_kill[x]];
  }
  output.terminated = wires_[netlist_.terminated] != 0;
  for (std::size_t r = 0; r < registers_.size(); ++r) registers_[r] = wires_[netlist_.registers[r].next];
  return output;
}

}  // namespace rtgen
