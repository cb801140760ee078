//===- control_codegen_contour_test.cpp - contour_following spec and code ---===//
//
// The contour_following task function (report App. D, docs/control-codegen.md):
// its spec keys are strict (missing, zero or unknown keys are errors at their
// file:line:col), and `rtgen build --control` generates it for both plans of
// plans/contour45 (ContourFollowing block, force sensor, contact procedure).
// The closed loop is tests/runtime/control_codegen/contour45_control_app_test.cpp.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rtgen/driver/driver.hpp"
#include "test_support.hpp"

namespace rtgen {
namespace {

namespace fs = std::filesystem;

// Line numbers below refer to this text (line 1: "rtgen: 1").
const char* const kContourSpec =
    "rtgen: 1\n"                                                        // 1
    "resources:\n"                                                      // 2
    "  R1: { kind: manipulator, robot: puma560 }\n"                     // 3
    "conditions:\n"                                                     // 4
    "  Back: { kind: computed }\n"                                      // 5
    "tasks:\n"                                                          // 6
    "  Follow:\n"                                                       // 7
    "    resource: R1\n"                                                // 8
    "    post: [ Back ]\n"                                              // 9
    "    control:\n"                                                    // 10
    "      force_sensor: R1_force\n"                                    // 11
    "      task_function:\n"                                            // 12
    "        kind: contour_following\n"                                 // 13
    "        force: 10.0\n"                                             // 14
    "        velocity: 0.02\n"                                          // 15
    "        direction: [0, 2, 0]\n"                                    // 16
    "        normal_filter: 0.05\n"                                     // 17
    "        orientation: [1, 0, 0, 3.141592653589793]\n"               // 18
    "      law: { kind: newton, G: [100, 100, 100, 100, 100, 100] }\n"  // 19
    "      monitors:\n"                                                 // 20
    "        - { kind: back_to_initial, radius: 0.01, raises: Back }\n";  // 21

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// `rtgen check` of kContourSpec edited: its stderr. One folder per test (CTest
/// runs the tests of this file in parallel processes).
std::string check_errors(const std::string& spec_text, int& status) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path dir = fs::path(RTGEN_TEST_TMP) / ("control_codegen_contour_" + test);
  fs::create_directories(dir);
  std::ofstream(dir / "follow.tf") << "Follow .\n\nEND.\n";
  std::ofstream(dir / "tasks.yaml") << spec_text;
  const testing::CliRun run = testing::run_cli({"check", (dir / "follow.tf").string(), "--tasks",
                                                (dir / "tasks.yaml").string(), "--robots",
                                                testing::source_dir() + "/plans/robots/puma560.yaml"});
  status = run.status;
  return run.err;
}

void expect_error(const std::string& spec_text, const std::string& located) {
  int status = 0;
  const std::string err = check_errors(spec_text, status);
  EXPECT_EQ(status, kExitInputErrors) << err;
  EXPECT_NE(err.find(located), std::string::npos) << "expected: " << located << "\ngot:\n" << err;
}

TEST(ControlCodegenContour, TheSpecIsClean) {
  int status = 1;
  const std::string err = check_errors(kContourSpec, status);
  EXPECT_EQ(status, kExitOk) << err;
}

TEST(ControlCodegenContour, MissingDirectionIsLocated) {
  expect_error(replaced(kContourSpec, "        direction: [0, 2, 0]\n", ""),
               "tasks.yaml:13:9: error: the task function of task 'Follow' (contour_following) has no 'direction' "
               "(required) [missing-key]");
}

TEST(ControlCodegenContour, ZeroDirectionIsLocated) {
  expect_error(replaced(kContourSpec, "direction: [0, 2, 0]", "direction: [0, 0, 0]"),
               "tasks.yaml:16:20: error: the travel direction 'direction' must not be zero [range]");
}

TEST(ControlCodegenContour, UnknownKeyIsLocated) {
  expect_error(replaced(kContourSpec, "        normal_filter: 0.05\n", "        normal_filtre: 0.05\n"),
               "tasks.yaml:17:9: error: unknown key 'normal_filtre' in the task function of task 'Follow'");
  // A key of another kind.
  expect_error(replaced(kContourSpec, "        normal_filter: 0.05\n", "        goal: [0, 0, 0, 0, 0, 0]\n"),
               "tasks.yaml:17:9: error: 'goal' does not apply to a contour_following task function [unknown-key]");
}

TEST(ControlCodegenContour, OtherContourErrorsAreLocated) {
  expect_error(replaced(kContourSpec, "      force_sensor: R1_force\n", ""),
               "tasks.yaml:11:7: error: the control of task 'Follow' (contour_following) has no 'force_sensor'");
  expect_error(replaced(kContourSpec, "orientation: [1, 0, 0, 3.141592653589793]", "orientation: [1, 1, 0, 1.0]"),
               "tasks.yaml:18:22: error: the rotation axis must be a unit vector [range]");
  expect_error(replaced(kContourSpec, "orientation: [1, 0, 0, 3.141592653589793]", "orientation: keep"),
               "tasks.yaml:18:22: error:");
  expect_error(replaced(kContourSpec, "normal_filter: 0.05", "normal_filter: 0"),
               "tasks.yaml:17:24: error: the normal filter time constant 'normal_filter' (s) must be positive [range]");
  expect_error(replaced(kContourSpec, "      law:", "      trajectory: { kind: quintic, duration: 1.0 }\n      law:"),
               "tasks.yaml:19:19: error: 'trajectory' does not apply to a contour_following task");
}

// Build errors of --control (the spec is valid, the generator cannot use it).
TEST(ControlCodegenContour, UnsupportedChoicesAreLocated) {
  const fs::path dir = fs::path(RTGEN_TEST_TMP) / "control_codegen_contour_build";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "follow.tf") << "Follow .\n\nEND.\n";
  std::ofstream(dir / "tasks.yaml")
      << replaced(replaced(kContourSpec, "kind: newton,", "kind: gradient,"), "- { kind: back_to_initial, radius",
                  "- { kind: target_reached, tolerance");
  const testing::CliRun run = testing::run_cli({"build", (dir / "follow.tf").string(), "--tasks",
                                                (dir / "tasks.yaml").string(), "--robots",
                                                testing::source_dir() + "/plans/robots/puma560.yaml", "--control",
                                                "-o", (dir / "out").string()});
  EXPECT_EQ(run.status, kExitInputErrors);
  EXPECT_NE(run.err.find("tasks.yaml:19:12: error: contour_following is generated with the CONT.NEW law (kind: "
                         "newton) only [unsupported-control]"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("tasks.yaml:21:11: error: monitor 'target_reached' does not apply to a contour_following "
                         "task"),
            std::string::npos)
      << run.err;
}

std::string plan(const std::string& name) { return testing::source_dir() + "/plans/" + name; }

TEST(ControlCodegenContour, BothContour45PlansBuildWithControl) {
  for (const char* variant : {"contour", "contour_fatal"}) {
    const fs::path dir = fs::path(RTGEN_TEST_TMP) / (std::string("control_codegen_contour45_") + variant);
    fs::remove_all(dir);
    const testing::CliRun run =
        testing::run_cli({"build", plan(std::string("contour45/") + variant + ".tf"), "--tasks",
                          plan("contour45/tasks.yaml"), "--control", "-o", dir.string()});
    ASSERT_EQ(run.status, kExitOk) << run.err;
    const std::string base = dir.string() + "/contour45_" + variant;
    const std::string hpp = testing::read_text(base + "_control.hpp");
    const std::string cpp = testing::read_text(base + "_control.cpp");
    const std::string glue = testing::read_text(base + "_application.hpp");
    // The law: the ContourFollowing block with the spec's constants folded.
    EXPECT_NE(hpp.find("rtgen_rt::control::ContourFollowing<puma560_control::kDof> law_;"), std::string::npos);
    EXPECT_NE(hpp.find("static constexpr double kForce = 10.0;"), std::string::npos);
    EXPECT_NE(hpp.find("static constexpr double kForceCompliance = 2e-04;"), std::string::npos);
    EXPECT_NE(hpp.find("static constexpr rtgen_rt::SensorId kForceSensor = 0U;  // force_sensor R1_force "),
              std::string::npos);
    EXPECT_NE(cpp.find("c.travel_direction = rtgen_rt::control::Vec3{{0.0, 1.0, 0.0}};"), std::string::npos);
    EXPECT_NE(cpp.find("law_.step(dynamics_, q, q_dot, pose, jac, force_, tau)"), std::string::npos);
    // force_threshold reads the force sensor, in the contour law and in Approach (se3_tracking).
    EXPECT_NE(cpp.find("context.publish(rtgen_rt::index_of(Condition::R1ForceHigh), force_norm > 50.0);"),
              std::string::npos);
    EXPECT_NE(cpp.find("static_cast<void>(read_force(context, kForceSensor, force_));  // R1_force"),
              std::string::npos);
    EXPECT_EQ(cpp.find("never raised"), std::string::npos);
    // The contact procedure reads the force sensor (threshold: min_force).
    EXPECT_NE(glue.find("ForceContactActivity SENSOR_CONTACT_DETECTION_1{kSensorR1_force, "
                        "rtgen_rt::index_of(Condition::CONTACT_DETECTION), 1.0};"),
              std::string::npos);
    EXPECT_EQ(hpp.find("new "), std::string::npos);
  }
}

}  // namespace
}  // namespace rtgen
