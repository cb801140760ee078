//===- build_command.cpp - rtgen build ------------------------------------===//
#include <cstdlib>
#include <filesystem>

#include "rtgen/backend/automaton_to_cpp.hpp"
#include "rtgen/backend/netlist_to_cpp.hpp"
#include "rtgen/compile/lower_exec.hpp"
#include "rtgen/control/control_codegen.hpp"
#include "rtgen/driver/commands.hpp"
#include "rtgen/driver/compile_application.hpp"
#include "rtgen/driver/driver.hpp"
#include "rtgen/driver/explore_option.hpp"
#include "rtgen/driver/output_files.hpp"
#include "rtgen/ir/kir_printer.hpp"
#include "rtgen/ir/netlist_printer.hpp"

namespace rtgen {
namespace {

namespace fs = std::filesystem;

// With --automaton: APP.dot, APP.aut, and APP.svg when --svg (through Graphviz).
bool add_automaton_files(const CommandLine& line, const CompiledApplication& compiled, const std::string& name,
                         std::vector<GeneratedFile>& files, std::string& summary, std::size_t& transitions,
                         std::ostream& err) {
  const std::optional<ExploreOptions> options = explore_options_from(line, err);
  if (!options) return false;
  const std::optional<ExplicitAutomaton> automaton = explore_application(compiled, *options, err);
  if (!automaton) return false;
  const ExplicitAutomaton minimal = minimize_automaton(*automaton);
  transitions = automaton->transitions.size();
  files.push_back({name + ".dot", to_dot(compiled.program, *automaton)});
  files.push_back({name + ".aut", to_aut(compiled.program, *automaton)});
  summary = "; automaton " + std::to_string(automaton->states.size()) + " states, " +
            std::to_string(automaton->transitions.size()) + " transitions (" +
            std::to_string(minimal.states.size()) + " states after minimisation)";
  return true;
}

// Graphviz's layout takes minutes beyond a few thousand edges.
constexpr std::size_t kMaxSvgTransitions = 1500;

// --backend table: the minimised explicit automaton as table-driven C++.
std::optional<std::vector<GeneratedFile>> table_automaton(const CommandLine& line, const CompiledApplication& compiled,
                                                          const CppEmitOptions& options, std::ostream& err) {
  const std::optional<ExploreOptions> explore = explore_options_from(line, err);
  if (!explore) return std::nullopt;
  const std::optional<ExplicitAutomaton> automaton = explore_application(compiled, *explore, err);
  if (!automaton) return std::nullopt;
  std::string why;
  std::optional<std::vector<GeneratedFile>> files =
      automaton_to_cpp(compiled.program, minimize_automaton(*automaton), options, &why);
  if (!files) err << "rtgen: error: --backend table: " << why << "\n";
  return files;
}

bool render_svg(const fs::path& dot, std::size_t transitions, std::ostream& err) {
  if (transitions > kMaxSvgTransitions) {
    err << "rtgen: warning: no SVG: the automaton has " << transitions << " transitions, more than the "
        << kMaxSvgTransitions << " Graphviz lays out in reasonable time (the .dot is written)\n";
    return true;
  }
  fs::path svg = dot;
  svg.replace_extension(".svg");
  const std::string command = "dot -Tsvg '" + dot.string() + "' -o '" + svg.string() + "'";
  if (std::system(command.c_str()) == 0) return true;
  err << "rtgen: error: '" << command << "' failed (is graphviz installed?)\n";
  return false;
}

}  // namespace

int run_build(const CommandLine& line, std::ostream& out, std::ostream& err) {
  if (!line.has("-o")) {
    err << "rtgen: error: 'build' needs -o DIR\n";
    return kExitUsage;
  }
  SourceManager sources;
  DiagEngine diags(sources);
  const std::optional<Application> app = load_application(line.paths, sources, diags);
  if (!app) {
    diags.render(err);
    return kExitInputErrors;
  }
  const std::string name = application_name(line);
  std::optional<CompiledApplication> compiled = compile_application(*app, name, sources, diags);
  diags.render(err);
  if (!compiled) return kExitInputErrors;

  const fs::path dir = line.value("-o");
  std::vector<std::string_view> inputs;
  for (FileId f = 0; f < sources.file_count(); ++f) inputs.push_back(sources.text(f));
  CppEmitOptions options;
  options.app = name;
  options.provenance = line.paths.plan + " and " + line.paths.tasks + " (inputs hash " +
                       content_hash(inputs) + ")";
  const std::string backend = line.value("--backend", "circuit");
  if (backend != "circuit" && backend != "table") {
    err << "rtgen: error: unknown backend '" << backend << "' (circuit, table)\n";
    return kExitUsage;
  }
  std::optional<std::vector<GeneratedFile>> automaton_files =
      backend == "table" ? table_automaton(line, *compiled, options, err)
                         : netlist_to_cpp(compiled->program, compiled->netlist, sources, options);
  if (!automaton_files) return kExitInputErrors;
  std::vector<GeneratedFile> files = std::move(*automaton_files);
  for (const CompiledUnit& unit : compiled->cascade) {
    CppEmitOptions unit_options = options;
    unit_options.app = unit.name;
    for (GeneratedFile& file : netlist_to_cpp(unit.program, unit.netlist, sources, unit_options)) {
      files.push_back(std::move(file));
    }
  }
  const std::string keep = line.value("--keep");
  KirPrintOptions print_options;
  print_options.sources = &sources;
  if (keep.find("kir") != std::string::npos) {
    files.push_back({name + ".kir.strl", print_kir_module(compiled->program, print_options)});
  }
  if (keep.find("netlist") != std::string::npos) {
    files.push_back({name + ".netlist", print_netlist(compiled->program, compiled->netlist)});
  }
  if (line.has("--strl")) {
    print_options.source_comments = true;
    const std::string strl = line.has("--lower-exec") ? print_kir_module(lower_exec(compiled->program).program, print_options)
                                                      : print_kir_module(compiled->program, print_options);
    files.push_back({name + ".strl", strl});
  }
  std::string automaton_summary;
  std::size_t transitions = 0;
  if (line.has("--automaton") &&
      !add_automaton_files(line, *compiled, name, files, automaton_summary, transitions, err)) {
    return kExitInputErrors;
  }
  if (line.has("--control")) {
    ControlCodegenOptions control_options;
    control_options.app = name;
    control_options.provenance = options.provenance;
    DiagEngine control_diags(sources);  // a fresh engine: the earlier diagnostics are rendered already
    std::optional<std::vector<GeneratedFile>> control =
        control_to_cpp(*app, compiled->program, sources, control_diags, control_options);
    control_diags.render(err);
    if (!control) return kExitInputErrors;
    for (GeneratedFile& file : *control) files.push_back(std::move(file));
  }
  if (!write_generated_files(dir.string(), files, err)) return kExitInputErrors;
  if (line.has("--automaton") && line.has("--svg") && !render_svg(dir / (name + ".dot"), transitions, err)) return kExitInputErrors;
  out << "rtgen: " << name << ": " << compiled->program.execs.size() << " exec instances, "
      << compiled->netlist.registers.size() << " registers, " << compiled->netlist.live_gate_count()
      << " gates" << automaton_summary
      << (compiled->cascade.empty() ? "" : "; " + std::to_string(compiled->cascade.size()) + " cascade units") << "; wrote " << files.size() << " files to " << dir.string() << "\n";
  return kExitOk;
}

}  // namespace rtgen
