//===- kir_to_netlist.hpp - Kernel IR becomes a synchronous circuit -*- C++ -*-===//
//
//   std::optional<Netlist> net = kir_to_netlist(program, diags);
//
// Returns std::nullopt with a diagnostic pointing at the plan source when the
// program has an instantaneous loop or a causality cycle (a combinational cycle
// in the circuit: the program's reaction would depend on itself). The technique
// and its reasons are in docs/compiler.md.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_COMPILE_KIR_TO_NETLIST_H_
#define RTGEN_COMPILE_KIR_TO_NETLIST_H_

#include <optional>

#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/netlist.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

std::optional<Netlist> kir_to_netlist(const KirProgram& program, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_COMPILE_KIR_TO_NETLIST_H_
