//===- cpp_names_test.cpp - Plan and spec names in the generated C++ ------===//
//
// cpp_identifier() keeps ordinary names and mangles what C++ rejects or
// reserves; the check stage refuses two names that meet in one C++ name; exec
// instances get unique names; and a plan whose names are C++ keywords and macros
// compiles to C++ that builds under the embedded flags and runs like the
// interpreter.
//
//===----------------------------------------------------------------------===//
#include <cctype>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "reference_app.hpp"
#include "random_traces.hpp"
#include "rtgen/backend/compiled_cpp_engine.hpp"
#include "rtgen/backend/netlist_to_cpp.hpp"
#include "rtgen/compile/plan_to_kir.hpp"
#include "rtgen/emit/cpp_identifier.hpp"
#include "rtgen/ir/kir_interpreter.hpp"
#include "test_support.hpp"

namespace rtgen {
namespace {

bool is_plain_identifier(const std::string& id) {
  if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])))) return false;
  for (char c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return id.find("__") == std::string::npos;
}

TEST(CppIdentifier, OrdinaryNamesAreKept) {
  for (const std::string name : {"RAmoveToLH", "belt_A", "T1", "x", "LHEmpty", "grip2_done"}) {
    EXPECT_EQ(cpp_identifier(name), name);
  }
}

TEST(CppIdentifier, MangledAsDocumented) {
  EXPECT_EQ(cpp_identifier("belt-A"), "belt_A");
  EXPECT_EQ(cpp_identifier("cell43.par"), "cell43_par");
  EXPECT_EQ(cpp_identifier("9lives"), "n9lives");
  EXPECT_EQ(cpp_identifier("_Reserved"), "n_Reserved");
  EXPECT_EQ(cpp_identifier("a__b"), "a_n_b");
  EXPECT_EQ(cpp_identifier("a___b"), "a_n_n_b");
  EXPECT_EQ(cpp_identifier("a_"), "a_n");
  EXPECT_EQ(cpp_identifier("class"), "class_k");
  EXPECT_EQ(cpp_identifier("and"), "and_k");
  EXPECT_EQ(cpp_identifier("NULL"), "NULL_k");
  EXPECT_EQ(cpp_identifier("assert"), "assert_k");
  EXPECT_EQ(cpp_identifier(""), "n");
  EXPECT_TRUE(is_cpp_reserved_word("co_await"));
  EXPECT_FALSE(is_cpp_reserved_word("Class"));
}

TEST(CppIdentifier, EveryResultIsAPlainIdentifierThatIsNotReserved) {
  std::mt19937 rng(11);
  const std::string alphabet = "aZ_9-. _";
  for (int n = 0; n < 5000; ++n) {
    std::string name;
    const int length = static_cast<int>(rng() % 7);
    for (int i = 0; i < length; ++i) name += alphabet[rng() % alphabet.size()];
    const std::string id = cpp_identifier(name);
    EXPECT_TRUE(is_plain_identifier(id)) << "'" << name << "' -> '" << id << "'";
    EXPECT_FALSE(is_cpp_reserved_word(id)) << "'" << name << "' -> '" << id << "'";
    // Prefixes and suffixes the generator adds keep it unreserved.
    EXPECT_TRUE(is_plain_identifier("rtgen_app_" + id)) << id;
    EXPECT_TRUE(is_plain_identifier("hold_" + id + "_model")) << id;
  }
}

TEST(CppIdentifier, ClashesAreFoundBetweenDifferentNamesOnly) {
  EXPECT_FALSE(cpp_identifier_clash({"a", "b", "a"}));
  const auto clash = cpp_identifier_clash({"x", "class", "y", "class_k"});
  ASSERT_TRUE(clash);
  EXPECT_EQ(clash->first, 1u);
  EXPECT_EQ(clash->second, 3u);
  EXPECT_TRUE(cpp_identifier_clash({"belt-A", "belt_A"}));
}

TEST(CheckCppNames, TwoConditionsMeetingInOneCppNameAreAnError) {
  testing::Workspace ws;
  const std::string spec =
      "rtgen: 1\n"
      "resources:\n  R: { kind: fixture }\n"
      "conditions:\n  class: { kind: cheap }\n  class_k: { kind: cheap }\n"
      "tasks:\n  T: { resource: R }\n";
  EXPECT_FALSE(ws.check("SEQ(WHEN(class, T), WHEN(class_k, T)) . END.", spec));
  ASSERT_EQ(ws.count("cpp-name-clash"), 1u) << ws.rendered();
  EXPECT_EQ(ws.where("cpp-name-clash"), "6:3");
  EXPECT_NE(ws.rendered().find("conditions 'class_k' and 'class' both become the C++ name 'class_k'"),
            std::string::npos)
      << ws.rendered();
  EXPECT_NE(ws.rendered().find("tasks.yaml:5:3: note: 'class' is declared here"), std::string::npos) << ws.rendered();
}

TEST(CheckCppNames, KeywordNamesAloneAreFine) {
  testing::Workspace ws;
  const std::string spec =
      "rtgen: 1\n"
      "resources:\n  new: { kind: fixture }\n"
      "conditions:\n  class: { kind: cheap }\n"
      "tasks:\n  EOF: { resource: new }\n";
  EXPECT_TRUE(ws.check("WHEN(class, EOF) . END.", spec)) << ws.rendered();
  EXPECT_EQ(ws.count("cpp-name-clash"), 0u);
}

TEST(ExecInstances, NumberedNamesSkipNamesOfOtherProcedures) {
  testing::Workspace ws;
  const std::string spec =
      "rtgen: 1\n"
      "resources:\n  R: { kind: fixture }\n  S: { kind: fixture }\n"
      "tasks:\n  T: { resource: R }\n  T_1: { resource: S }\n";
  ASSERT_TRUE(ws.check("SEQ(T, T_1, T) . END.", spec)) << ws.rendered();
  const KirProgram program = plan_to_kir(*ws.plan, *ws.model, "app");
  std::set<std::string> names;
  for (const KirExec& exec : program.execs) {
    EXPECT_TRUE(names.insert(exec.instance).second) << "two exec instances named " << exec.instance;
  }
  EXPECT_EQ(names, (std::set<std::string>{"T_1", "T_2", "T_3"}));
}

// The names most likely to break generated code, all at once: the emitted
// automaton must compile under the embedded flags and run like the interpreter.
TEST(GeneratedCode, KeywordAndMacroNamesCompileAndRunLikeTheInterpreter) {
  const std::string spec =
      "rtgen: 1\n"
      "resources:\n  new: { kind: fixture }\n  int: { kind: fixture }\n"
      "conditions:\n  class: { kind: cheap }\n  stdin: { kind: cheap }\n  errno: { kind: expensive, procedure: assert }\n"
      "tasks:\n  delete: { resource: new }\n  EOF: { resource: int }\n  float: { resource: new }\n";
  auto app = testing::compile_app(
      "SEQ(WHEN(class, delete), PAR(WHENEVER(NOT stdin, EOF), UNTIL(errno, float, delete))) . END.", spec, "NULL");
  ASSERT_TRUE(app->netlist) << app->errors;
  CppEmitOptions options;
  options.app = "NULL";
  options.provenance = "cpp_names_test";
  const std::vector<GeneratedFile> files = netlist_to_cpp(app->program, *app->netlist, app->sources, options);
  CompiledCppEngine cpp(app->program, files, "NULL", std::string(RTGEN_TEST_TMP) + "/cpp_names");
  ASSERT_TRUE(cpp.ok()) << cpp.error();
  std::mt19937 rng(5);
  std::vector<std::vector<InstantInput>> traces;
  for (int t = 0; t < 200; ++t) traces.push_back(testing::random_trace(app->program, rng));
  const auto results = cpp.run(traces);
  ASSERT_TRUE(results) << cpp.error();
  KirInterpreter interpreter(app->program);
  for (std::size_t t = 0; t < traces.size(); ++t) {
    interpreter.reset();
    for (std::size_t i = 0; i < traces[t].size(); ++i) {
      ASSERT_TRUE(interpreter.react(traces[t][i]) == (*results)[t][i]) << "trace " << t << " instant " << i;
    }
  }
}

}  // namespace
}  // namespace rtgen
