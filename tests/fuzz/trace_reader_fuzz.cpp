//===- trace_reader_fuzz.cpp - libFuzzer target for trace files -----------===//
//
// Any byte string as the --inputs of `rtgen trace` for a fixed application (a
// plan with a sequence, a rule, an expensive condition and an observer). A
// rejected trace must say why; an accepted one must give inputs of the program's
// sizes, and the interpreter and the circuit must agree on it instant by instant.
//
//===----------------------------------------------------------------------===//
#include <cstdint>
#include <cstdlib>
#include <string>

#include "rtgen/check/plan_checker.hpp"
#include "rtgen/compile/kir_to_netlist.hpp"
#include "rtgen/compile/plan_to_kir.hpp"
#include "rtgen/frontend/plan_parser.hpp"
#include "rtgen/ir/kir_interpreter.hpp"
#include "rtgen/ir/trace_io.hpp"
#include "rtgen/spec/task_spec_loader.hpp"

namespace {

const char* const kPlan = "SEQ( T1 , WHEN( c , T2 ) , UNTIL( NOT e , T3 ) ) . END.";
const char* const kSpec =
    "rtgen: 1\n"
    "resources: { R: { kind: fixture }, S: { kind: fixture } }\n"
    "conditions: { c: { kind: cheap }, e: { kind: expensive, procedure: read_e }, o: { kind: cheap } }\n"
    "tasks:\n"
    "  T1: { resource: R }\n"
    "  T2: { resource: S, observers: [ { condition: o, type: 1, handler: H } ] }\n"
    "  T3: { resource: R }\n";

struct App {
  rtgen::KirProgram program;
  rtgen::Netlist netlist;
};

const App& fixed_app() {
  static const App app = [] {
    rtgen::SourceManager sources;
    rtgen::DiagEngine diags(sources);
    const rtgen::TaskModel model = *rtgen::load_task_spec(sources, sources.add_file("fuzz.yaml", kSpec), diags);
    rtgen::PlanFile plan = *rtgen::parse_plan(sources, sources.add_file("fuzz.tf", kPlan), diags);
    rtgen::check_plan(plan, model, diags);
    if (diags.has_errors()) std::abort();
    App made;
    made.program = rtgen::plan_to_kir(plan, model, "fuzz");
    made.netlist = *rtgen::kir_to_netlist(made.program, diags);
    return made;
  }();
  return app;
}

bool sized_for(const rtgen::KirProgram& program, const rtgen::InstantInput& in) {
  return in.signal_present.size() == program.signals.size() && in.value_present.size() == program.conditions.size() &&
         in.value.size() == program.conditions.size() && in.done.size() == program.execs.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const App& app = fixed_app();
  rtgen::SourceManager sources;
  rtgen::DiagEngine diags(sources);
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto trace = rtgen::read_trace(app.program, sources, sources.add_file("fuzz.trace", text), diags);
  if (!trace) {
    if (!diags.has_errors()) std::abort();  // a rejected trace must say why
    return 0;
  }
  rtgen::KirInterpreter interpreter(app.program);
  rtgen::NetlistSimulator circuit(app.program, app.netlist);
  for (const rtgen::TraceInstant& instant : *trace) {
    if (!sized_for(app.program, instant.input)) std::abort();
    const rtgen::InstantOutput expected = interpreter.react(instant.input);
    if (!(circuit.react(instant.input) == expected)) std::abort();
    if (expected.terminated) break;
  }
  return 0;
}
