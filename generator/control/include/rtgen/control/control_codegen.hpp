//===- control_codegen.hpp - Control laws and glue as embedded C++ -*- C++ -*-===//
//
// `rtgen build --control` (docs/control-codegen.md): from the checked task spec,
// its robot models and the compiled program's exec instances, writes
//   <robot>_model.{hpp,cpp}       every robot of a manipulator resource
//   <app>_control.{hpp,cpp}       one rtgen_rt::Activity per robot-task with control
//   <app>_application.hpp         the activities of every exec and the machine set-up
// from templates/control*.tpl and application.hpp.tpl. Unsupported control kinds
// are reported as located errors (tag unsupported-control); same inputs, same bytes.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_CONTROL_CODEGEN_H_
#define RTGEN_CONTROL_CONTROL_CODEGEN_H_

#include <optional>
#include <string>
#include <vector>

#include "rtgen/emit/generated_file.hpp"
#include "rtgen/ir/kir.hpp"
#include "rtgen/spec/robot_model.hpp"
#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

struct ControlCodegenOptions {
  std::string app;         ///< application name (<app>_automaton, rtgen_app_<app>)
  std::string provenance;  ///< banner text after "from"
};

/// The generated files, or std::nullopt with errors reported to `diags`.
std::optional<std::vector<GeneratedFile>> control_to_cpp(const TaskModel& tasks, const std::vector<RobotModel>& robots,
                                                         const KirProgram& program, const SourceManager& sources,
                                                         DiagEngine& diags, const ControlCodegenOptions& options);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_CONTROL_CODEGEN_H_
