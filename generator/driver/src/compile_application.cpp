//===- compile_application.cpp - From checked inputs to a circuit ---------===//
#include "compile_application.hpp"

#include "rtgen/compile/kir_to_netlist.hpp"
#include "rtgen/compile/plan_to_kir.hpp"

namespace rtgen {

std::optional<CompiledApplication> compile_application(const Application& app, const std::string& name,
                                                       const SourceManager& sources, DiagEngine& diags) {
  CompiledApplication compiled;
  compiled.program = plan_to_kir(app.plan, app.tasks, name);
  std::optional<Netlist> netlist = kir_to_netlist(compiled.program, diags, &sources);
  if (!netlist) return std::nullopt;
  compiled.netlist = std::move(*netlist);
  for (KirProgram& unit : cascade_units(app.plan, app.tasks, name)) {
    std::optional<Netlist> unit_netlist = kir_to_netlist(unit, diags, &sources);
    if (!unit_netlist) return std::nullopt;
    std::string unit_name = unit.name;
    compiled.cascade.push_back({std::move(unit_name), std::move(unit), std::move(*unit_netlist)});
  }
  return compiled;
}

}  // namespace rtgen
