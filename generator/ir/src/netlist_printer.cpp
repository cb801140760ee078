//===- netlist_printer.cpp - The circuit as text --------------------------===//
#include "rtgen/ir/netlist_printer.hpp"

namespace rtgen {
namespace {

const char* op_name(GateOp op) {
  switch (op) {
    case GateOp::Const0: return "0";
    case GateOp::Const1: return "1";
    case GateOp::Input: return "INPUT";
    case GateOp::Value: return "VALUE";
    case GateOp::Done: return "DONE";
    case GateOp::Reg: return "REG";
    case GateOp::And: return "AND";
    case GateOp::Or: return "OR";
    case GateOp::Not: return "NOT";
  }
  return "?";
}

}  // namespace

std::string print_netlist(const KirProgram& program, const Netlist& netlist) {
  std::string out = "netlist " + program.name + ": " + std::to_string(netlist.order.size()) + " gates, " +
                    std::to_string(netlist.registers.size()) + " registers\n";
  for (Wire w : netlist.order) {
    const Gate& gate = netlist.gates[w];
    out += "w" + std::to_string(w) + " = " + op_name(gate.op);
    switch (gate.op) {
      case GateOp::Input: out += " " + program.signals[gate.index].name; break;
      case GateOp::Value: out += " " + program.conditions[gate.index].name; break;
      case GateOp::Done: out += " " + program.execs[gate.index].instance; break;
      case GateOp::Reg: out += " r" + std::to_string(gate.index); break;
      default:
        for (Wire in : gate.ins) out += " w" + std::to_string(in);
    }
    if (!gate.label.empty()) out += "   ; " + gate.label;
    out += "\n";
  }
  for (std::size_t r = 0; r < netlist.registers.size(); ++r) {
    const Register& reg = netlist.registers[r];
    const char* kind = reg.kind == RegisterKind::Boot ? "boot" : reg.kind == RegisterKind::Pause ? "pause" : "exec";
    out += "r" + std::to_string(r) + " (" + kind + ") next = w" + std::to_string(reg.next) + "\n";
  }
  for (std::size_t x = 0; x < program.execs.size(); ++x) {
    out += "START_" + program.execs[x].instance + " = w" + std::to_string(netlist.exec_start[x]) + "\n";
    out += "KILL_" + program.execs[x].instance + " = w" + std::to_string(netlist.exec_kill[x]) + "\n";
  }
  for (std::size_t s = 0; s < program.signals.size(); ++s) {
    if (program.signals[s].kind == SignalKind::Output) {
      out += program.signals[s].name + " = w" + std::to_string(netlist.signal_wire[s]) + "\n";
    }
  }
  out += "TERMINATED = w" + std::to_string(netlist.terminated) + "\n";
  return out;
}

}  // namespace rtgen
