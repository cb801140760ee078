//===- kir_printer.hpp - Kernel IR as Esterel v5 text ---------*- C++ -*-===//
//
// The kernel IR is printed in Esterel v5 syntax: `rtgen build --keep=kir` dumps
// it for reading, and `rtgen build --strl` writes it as a complete module
// (<app>.strl) that an Esterel v5 compiler accepts. With `lower_exec`, every
// `exec x` becomes `emit START_x; await DONE_x` for compilers without tasks (kills
// are then implicit: the await is simply preempted).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_KIR_PRINTER_H_
#define RTGEN_IR_KIR_PRINTER_H_

#include <string>

#include "rtgen/ir/kir.hpp"
#include "rtgen/support/source_manager.hpp"

namespace rtgen {

struct KirPrintOptions {
  bool lower_exec = false;     ///< exec → emit START_x; await DONE_x
  bool source_comments = true; ///< `% from plan.tf:12:5 ...` before translated constructs
  const SourceManager* sources = nullptr;  ///< for file names in source comments
};

/// The whole program as an Esterel v5 module.
std::string print_kir_module(const KirProgram& program, const KirPrintOptions& options = {});
/// One statement (for tests and debugging).
std::string print_kir(const KirProgram& program, const KirNode& node, const KirPrintOptions& options = {});

/// Esterel identifiers for the program's names ("-" and "." become "_").
std::string esterel_identifier(const std::string& name);

}  // namespace rtgen

#endif  // RTGEN_IR_KIR_PRINTER_H_
