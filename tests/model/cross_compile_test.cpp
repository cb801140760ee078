//===- cross_compile_test.cpp - Generated models on a Cortex-M7 -----------===//
//
// Compiles every generated model for a Cortex-M7 with a double-precision FPU
// under the embedded flags (docs/design-rules.md) (warnings are errors), and reports the
// object's .text size from arm-none-eabi-size. Skipped when the cross compiler
// is not installed. (The host build of the same sources, with the same flags, is
// the rtgen_model_<robot> libraries.)
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

constexpr const char* kCrossFlags =
    "-std=c++17 -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16 -O2 -fno-exceptions -fno-rtti "
    "-Wall -Wextra -Wpedantic -Wconversion -Werror";

bool have(const std::string& tool) { return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0; }

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The "text" column of Berkeley-format `size` output (second line, first field).
long text_size(const std::string& size_output) {
  std::istringstream lines(size_output);
  std::string header;
  std::string line;
  if (!std::getline(lines, header) || !std::getline(lines, line)) return -1;
  std::istringstream fields(line);
  long text = -1;
  fields >> text;
  return text;
}

class CrossCompile : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCompile, GeneratedModelCompilesForCortexM7WithoutWarnings) {
  if (!have("arm-none-eabi-g++") || !have("arm-none-eabi-size")) GTEST_SKIP() << "arm-none-eabi-g++ is not installed";
  const std::string robot = GetParam();
  const fs::path source = fs::path(RTGEN_MODEL_DIR) / robot / (robot + "_model.cpp");
  ASSERT_TRUE(fs::exists(source)) << source;
  const fs::path work = fs::path(RTGEN_TEST_TMP) / ("cortex_m7_" + robot);
  fs::create_directories(work);
  const fs::path object = work / (robot + "_model.o");
  const fs::path log = work / "compile.log";
  const std::string compile = "arm-none-eabi-g++ " + std::string(kCrossFlags) + " -c '" + source.string() + "' -o '" +
                              object.string() + "' > '" + log.string() + "' 2>&1";
  ASSERT_EQ(std::system(compile.c_str()), 0) << compile << "\n" << read_file(log);
  const fs::path sizes = work / "size.txt";
  ASSERT_EQ(std::system(("arm-none-eabi-size '" + object.string() + "' > '" + sizes.string() + "'").c_str()), 0);
  const long text = text_size(read_file(sizes));
  ASSERT_GT(text, 0) << read_file(sizes);
  RecordProperty("cortex_m7_text_bytes", static_cast<int>(text));
  std::cout << "[ size     ] " << robot << "_model.o (Cortex-M7, -O2): .text = " << text << " bytes\n";
}

INSTANTIATE_TEST_SUITE_P(Robots, CrossCompile, ::testing::Values("puma560", "test_arm_standard", "test_arm_modified"));

}  // namespace
