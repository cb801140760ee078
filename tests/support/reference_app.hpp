//===- reference_app.hpp - Plans of the reference traces as applications -*- C++ -*-===//
//
// The reference traces reduce every robot-task T to "start, then await
// termination": a task with no conditions and no observers. This helper parses
// such a plan, declares each of its tasks (each on its own resource) and each of
// its conditions (cheap), checks it and translates it to the kernel.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_TESTS_REFERENCE_APP_H_
#define RTGEN_TESTS_REFERENCE_APP_H_

#include <memory>
#include <optional>
#include <string>

#include "rtgen/frontend/plan_ast.hpp"
#include "rtgen/automaton/explicit_automaton.hpp"
#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/netlist.hpp"
#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen::testing {

struct CompiledApp {
  SourceManager sources;
  std::unique_ptr<DiagEngine> diags;
  std::optional<PlanFile> plan;
  TaskModel model;
  KirProgram program;
  std::optional<Netlist> netlist;
  std::string errors;  ///< rendered diagnostics when something failed
};

/// A spec declaring every robot-task and condition the plan names (trace convention).
std::string trivial_spec_for(const PlanFile& plan);

/// Parses, checks and compiles a plan with `spec_yaml`, or with trivial_spec_for() when empty.
std::unique_ptr<CompiledApp> compile_app(const std::string& plan_text, const std::string& spec_yaml = "",
                                         const std::string& name = "app");

/// explore_automaton() on a compiled test app; on failure the rendered error in
/// `*error` (when not null).
std::optional<ExplicitAutomaton> explore(const CompiledApp& app, const ExploreOptions& options = {},
                                         std::string* error = nullptr);

}  // namespace rtgen::testing

#endif  // RTGEN_TESTS_REFERENCE_APP_H_
