//===- netlist_printer.hpp - The circuit as text --------------*- C++ -*-===//
//
// One line per live gate in evaluation order (`w12 = AND w3 w9   ; signal GO_p`),
// then registers with their next-state wire and the outputs: what
// `rtgen build --keep netlist` writes.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_NETLIST_PRINTER_H_
#define RTGEN_IR_NETLIST_PRINTER_H_

#include <string>

#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/netlist.hpp"

namespace rtgen {

std::string print_netlist(const KirProgram& program, const Netlist& netlist);

}  // namespace rtgen

#endif  // RTGEN_IR_NETLIST_PRINTER_H_
