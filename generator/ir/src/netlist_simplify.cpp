//===- netlist_simplify.cpp - Folding the circuit once it is complete -----===//
//
// The builder folds constants as gates are made, but a placeholder (a signal, a
// trap's kill wire) is only known when its last driver is added: a signal never
// emitted is 0, a kill wire of one driver forwards it, yet their readers were
// built before. Rebuilding the live gates in evaluation order through a fresh
// builder folds what that knowledge allows and shares what became equal.
//
//===----------------------------------------------------------------------===//
#include "rtgen/ir/netlist.hpp"

namespace rtgen {
namespace {

class Simplifier {
public:
  explicit Simplifier(const Netlist& old) : old_(old), map_(old.gates.size(), 0) {}

  Netlist run() {
    for (Wire w : old_.order) map_[w] = rebuild(w);
    Netlist& net = builder_.netlist();
    for (const Register& reg : old_.registers) net.registers.push_back({reg.kind, reg.origin, map_[reg.next], reg.initial});
    for (Wire w : old_.signal_wire) net.signal_wire.push_back(map_[w]);
    for (Wire w : old_.exec_start) net.exec_start.push_back(map_[w]);
    for (Wire w : old_.exec_kill) net.exec_kill.push_back(map_[w]);
    net.terminated = map_[old_.terminated];
    // Acyclic already: the new gates only read gates made before them.
    builder_.finish(nullptr);
    return std::move(net);
  }

private:
  Wire rebuild(Wire w) {
    const Gate& gate = old_.gates[w];
    builder_.set_origin(gate.origin);
    std::vector<Wire> ins;
    for (Wire in : gate.ins) ins.push_back(map_[in]);
    Wire made = 0;
    switch (gate.op) {
      case GateOp::Const0: made = builder_.zero(); break;
      case GateOp::Const1: made = builder_.one(); break;
      case GateOp::Input: made = builder_.input(gate.index); break;
      case GateOp::Value: made = builder_.value(gate.index); break;
      case GateOp::Done: made = builder_.done(gate.index); break;
      case GateOp::Reg: made = builder_.reg(gate.index); break;
      case GateOp::And: made = builder_.and_(ins); break;
      case GateOp::Or: made = builder_.or_(ins); break;
      case GateOp::Not: made = builder_.not_(ins[0]); break;
    }
    Gate& result = builder_.netlist().gates[made];
    if (result.label.empty() && !gate.label.empty() && made > 1) result.label = gate.label;
    return made;
  }

  const Netlist& old_;
  NetlistBuilder builder_;
  std::vector<Wire> map_;
};

}  // namespace

Netlist simplify_netlist(const Netlist& netlist) { return Simplifier(netlist).run(); }

}  // namespace rtgen
