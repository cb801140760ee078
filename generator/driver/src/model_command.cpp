//===- model_command.cpp - rtgen model ------------------------------------===//
//
//   rtgen model ROBOT.yaml -o DIR
//
// Writes DIR/<robot>_model.{hpp,cpp}: the robot's kinematics and dynamics as
// embedded C++ (rtgen/control/robot_model_codegen.hpp).
//
//===----------------------------------------------------------------------===//
#include "commands.hpp"
#include "output_files.hpp"
#include "rtgen/control/robot_model_codegen.hpp"
#include "rtgen/driver/driver.hpp"

namespace rtgen {

int run_model(const CommandLine& line, std::ostream& out, std::ostream& err) {
  if (!line.has("-o")) {
    err << "rtgen: error: 'model' needs -o DIR\n";
    return kExitUsage;
  }
  const std::string path = line.positional.front();
  SourceManager sources;
  DiagEngine diags(sources);
  const std::optional<FileId> file = sources.load_file(path);
  if (!file) {
    err << "rtgen: error: cannot read robot model '" << path << "'\n";
    return kExitInputErrors;
  }
  const std::optional<RobotModel> robot = load_robot_model(sources, *file, diags);
  diags.render(err);
  if (!robot) return kExitInputErrors;

  RobotModelCodegenOptions options;
  options.source_path = path;
  options.provenance = path + " (content hash " + content_hash({sources.text(*file)}) + ")";
  const std::vector<GeneratedFile> files = robot_model_to_cpp(*robot, options);
  const std::string dir = line.value("-o");
  if (!write_generated_files(dir, files, err)) return kExitInputErrors;
  out << "rtgen: " << robot->name << ": " << robot->dof() << " joints; wrote " << files.size() << " files to " << dir
      << "\n";
  return kExitOk;
}

}  // namespace rtgen
