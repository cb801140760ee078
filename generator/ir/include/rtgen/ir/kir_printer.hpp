//===- kir_printer.hpp - Kernel IR as Esterel v5 text ---------*- C++ -*-===//
//
// The kernel IR is printed in Esterel v5 syntax: `rtgen build --keep=kir` dumps
// it for reading, and `rtgen build --strl` writes it as a complete module
// (<app>.strl) that an Esterel v5 compiler accepts: every name declared once
// (interface, tasks, locals, traps), each condition as the valued input VAL_c.
// `exec x` is printed as an Esterel task call; `rtgen build --strl --lower-exec`
// prints the program lower_exec() made instead, which has no exec
// (compile/lower_exec.hpp, docs/esterel-export.md).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_KIR_PRINTER_H_
#define RTGEN_IR_KIR_PRINTER_H_

#include <string>

#include "rtgen/ir/kir.hpp"
#include "rtgen/support/source_manager.hpp"

namespace rtgen {

struct KirPrintOptions {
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
