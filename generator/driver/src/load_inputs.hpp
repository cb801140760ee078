//===- load_inputs.hpp - Reading a plan with its spec and robots -*- C++ -*-===//
//
// The front half shared by every command that works on an application: read and
// parse the plan, load the task spec, load the robot models it names (plus any
// given on the command line), validate the spec and check the plan.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_DRIVER_LOAD_INPUTS_H_
#define RTGEN_DRIVER_LOAD_INPUTS_H_

#include <optional>
#include <string>
#include <vector>

#include "rtgen/frontend/plan_ast.hpp"
#include "rtgen/spec/robot_model.hpp"
#include "rtgen/spec/task_model.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

struct InputPaths {
  std::string plan;
  std::string tasks;
  std::vector<std::string> robots;
};

struct Application {
  PlanFile plan;
  TaskModel tasks;
  std::vector<RobotModel> robots;
};

/// Loads and checks everything; std::nullopt when an error was reported.
std::optional<Application> load_application(const InputPaths& paths, SourceManager& sources, DiagEngine& diags);

/// Reads and parses a plan file alone.
std::optional<PlanFile> load_plan_file(const std::string& path, SourceManager& sources, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_DRIVER_LOAD_INPUTS_H_
