//===- compile_application.hpp - From checked inputs to a circuit -*- C++ -*-===//
//
// The back half shared by `build` and `trace`: plan → kernel IR → netlist, and
// for a CASCADE body, the same for each of its units.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_DRIVER_COMPILE_APPLICATION_H_
#define RTGEN_DRIVER_COMPILE_APPLICATION_H_

#include <optional>
#include <ostream>
#include <string>

#include "commands.hpp"
#include "load_inputs.hpp"
#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/netlist.hpp"

namespace rtgen {

/// One compound task of a CASCADE body compiled alone (report §4.3.2): its own
/// reaction function, composed with the others by the execution machine.
struct CompiledUnit {
  std::string name;  ///< <app>_<compound task>
  KirProgram program;
  Netlist netlist;
};

struct CompiledApplication {
  KirProgram program;
  Netlist netlist;
  std::vector<CompiledUnit> cascade;  ///< empty unless the plan's body is a CASCADE
};

std::optional<CompiledApplication> compile_application(const Application& app, const std::string& name,
                                                       const SourceManager& sources, DiagEngine& diags);

/// What `build` and `trace` start from: the inputs loaded, checked and compiled.
struct LoadedApplication {
  std::string name;  ///< --name, or <folder>_<variant>
  Application app;
  CompiledApplication compiled;
};

/// load_application() then compile_application() for the inputs of `line`, with
/// the diagnostics flushed to `err`; std::nullopt when either reported an error.
std::optional<LoadedApplication> load_and_compile(const CommandLine& line, SourceManager& sources, DiagEngine& diags,
                                                  std::ostream& err);

}  // namespace rtgen

#endif  // RTGEN_DRIVER_COMPILE_APPLICATION_H_
