//===- task_spec_loader.hpp - Reading tasks.yaml --------------*- C++ -*-===//
//
//   SourceManager sources;  DiagEngine diags(sources);
//   FileId id = *sources.load_file("plans/cell43/tasks.yaml");
//   std::optional<TaskModel> model = load_task_spec(sources, id, diags);
//
// Returns std::nullopt only when the file is not YAML or not a map at top level;
// otherwise returns what could be read, with every problem reported to `diags`
// (so one run lists all of a spec's errors). Cross-references between entries are
// checked by validate_task_model() (task_model_validation.hpp).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SPEC_TASK_SPEC_LOADER_H_
#define RTGEN_SPEC_TASK_SPEC_LOADER_H_

#include <optional>

#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

std::optional<TaskModel> load_task_spec(const SourceManager& sources, FileId file,
                                        DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_SPEC_TASK_SPEC_LOADER_H_
