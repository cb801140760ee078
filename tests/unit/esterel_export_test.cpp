//===- esterel_export_test.cpp - The .strl modules parse and declare every name once -===//
//
// `rtgen build --strl [--lower-exec]` on every plan of plans/; each module is read
// by a parser of the Esterel v5 subset rtgen prints, which checks what an Esterel
// compiler checks about names: every declared name (interface signals, return
// signals, tasks, local signals, traps) is declared once in the module; every
// signal used (emit, present, ?S, abort/suspend ... when, return) is declared in
// scope, `?S` reads a valued signal, only outputs and locals are emitted; every
// exit names an enclosing trap, every exec a declared task and return signal. The
// lowered module has the interface of rtgen's engines: START_x, KILL_x outputs and
// a DONE_x input per exec instance, no task.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "reference_app.hpp"
#include "rtgen/compile/lower_exec.hpp"
#include "rtgen/driver/driver.hpp"
#include "rtgen/ir/kir_printer.hpp"
#include "test_support.hpp"

namespace rtgen {
namespace {

namespace fs = std::filesystem;

enum class Decl { Input, ValuedInput, Output, Return, Task, Local, Trap };

struct Module {
  std::map<std::string, Decl> interface;
  std::vector<std::string> duplicates;  ///< names declared more than once
  std::vector<std::string> errors;      ///< anything else the parser rejects
  std::size_t locals = 0;
  std::size_t traps = 0;
  std::size_t execs = 0;
};

// Recursive descent over the statements kir_printer writes.
class StrlParser {
public:
  explicit StrlParser(const std::string& text) { tokenize(text); }

  Module parse() {
    expect("module");
    next();  // the module name
    expect(":");
    declarations();
    statement();
    expect("end");
    expect("module");
    if (pos_ != tokens_.size()) error("text after 'end module'");
    return std::move(module_);
  }

private:
  void tokenize(const std::string& text) {
    std::size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '%') {  // a comment runs to the end of the line
        while (i < text.size() && text[i] != '\n') ++i;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
        std::size_t j = i;
        while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
        tokens_.push_back(text.substr(i, j - i));
        i = j;
      } else if (c == '|' && i + 1 < text.size() && text[i + 1] == '|') {
        tokens_.push_back("||");
        i += 2;
      } else {
        tokens_.push_back(std::string(1, c));
        ++i;
      }
    }
  }

  const std::string& peek() const {
    static const std::string end_of_text;
    return pos_ < tokens_.size() ? tokens_[pos_] : end_of_text;
  }
  std::string next() { return pos_ < tokens_.size() ? tokens_[pos_++] : std::string(); }
  void expect(const std::string& token) {
    if (next() != token) error("expected '" + token + "'");
  }
  void error(const std::string& what) {
    module_.errors.push_back(what + " at token " + std::to_string(pos_) + " ('" + peek() + "')");
    pos_ = tokens_.size();
  }
  static bool is_identifier(const std::string& token) {
    return !token.empty() && (std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_');
  }
  std::string identifier() {
    std::string name = next();
    if (!is_identifier(name)) error("expected a name");
    return name;
  }

  void declare(const std::string& name, Decl kind) {
    if (!declared_.insert(name).second) module_.duplicates.push_back(name);
    if (kind == Decl::Local) ++module_.locals;
    if (kind == Decl::Trap) ++module_.traps;
    if (kind != Decl::Local && kind != Decl::Trap) module_.interface.emplace(name, kind);
  }

  void declarations() {
    for (;;) {
      const std::string keyword = peek();
      if (keyword == "input" || keyword == "output" || keyword == "return") {
        next();
        const std::string name = identifier();
        Decl kind = keyword == "input" ? Decl::Input : keyword == "output" ? Decl::Output : Decl::Return;
        if (peek() == ":") {
          next();
          if (next() != "boolean") error("expected the type boolean");
          if (kind != Decl::Input) error("only inputs are valued here");
          kind = Decl::ValuedInput;
        }
        declare(name, kind);
        expect(";");
      } else if (keyword == "task") {
        next();
        declare(identifier(), Decl::Task);
        for (const char* token : {"(", ")", "(", ")", ";"}) expect(token);
      } else {
        return;
      }
    }
  }

  // A signal in scope: a local of an enclosing `signal`, else an interface one.
  std::optional<Decl> lookup(const std::string& name) const {
    for (const std::string& local : locals_) {
      if (local == name) return Decl::Local;
    }
    const auto found = module_.interface.find(name);
    if (found == module_.interface.end() || found->second == Decl::Task) return std::nullopt;
    return found->second;
  }
  void use(const std::string& name, const char* how) {
    if (!lookup(name)) module_.errors.push_back(std::string(how) + " " + name + ": not declared in scope");
  }

  void statement() {
    const std::string keyword = next();
    if (keyword == "nothing" || keyword == "pause") return;
    if (keyword == "emit") {
      const std::string name = identifier();
      const std::optional<Decl> kind = lookup(name);
      if (!kind || (*kind != Decl::Output && *kind != Decl::Local)) module_.errors.push_back("emit " + name + ": not an output or local");
      return;
    }
    if (keyword == "exit") {
      const std::string name = identifier();
      if (std::find(traps_.begin(), traps_.end(), name) == traps_.end()) module_.errors.push_back("exit " + name + ": no enclosing trap");
      return;
    }
    if (keyword == "exec") return exec();
    if (keyword == "present") return present();
    if (keyword == "if") return if_value();
    if (keyword == "suspend") return preemption("suspend", false);
    if (keyword == "abort") return preemption("abort", true);
    if (keyword == "weak") {
      expect("abort");
      return preemption("abort", true);
    }
    if (keyword == "trap") return scope(traps_, Decl::Trap, "trap");
    if (keyword == "signal") return scope(locals_, Decl::Local, "signal");
    if (keyword == "loop") {
      statement();
      expect("end");
      expect("loop");
      return;
    }
    if (keyword == "[") return list();
    --pos_;
    error("expected a statement");
  }

  void exec() {
    ++module_.execs;
    const std::string task = identifier();
    const auto found = module_.interface.find(task);
    if (found == module_.interface.end() || found->second != Decl::Task) module_.errors.push_back("exec " + task + ": no such task");
    for (const char* token : {"(", ")", "(", ")", "return"}) expect(token);
    const std::string done = identifier();
    const std::optional<Decl> kind = lookup(done);
    if (!kind || *kind != Decl::Return) module_.errors.push_back("exec " + task + ": " + done + " is not a return signal");
  }

  void present() {
    use(identifier(), "present");
    expect("then");
    statement();
    expect("else");
    statement();
    expect("end");
    expect("present");
  }

  void if_value() {
    if (peek() == "not") next();
    expect("?");
    const std::string name = identifier();
    const std::optional<Decl> kind = lookup(name);
    if (!kind || *kind != Decl::ValuedInput) module_.errors.push_back("?" + name + ": not a valued signal");
    expect("then");
    statement();
    expect("else");
    statement();
    expect("end");
    expect("if");
  }

  void preemption(const char* how, bool may_be_immediate) {
    statement();
    expect("when");
    if (may_be_immediate && peek() == "immediate") next();
    use(identifier(), how);
  }

  void scope(std::vector<std::string>& names, Decl kind, const char* keyword) {
    const std::string name = identifier();
    declare(name, kind);
    expect("in");
    names.push_back(name);
    statement();
    names.pop_back();
    expect("end");
    expect(keyword);
  }

  void list() {
    statement();
    const std::string separator = peek();
    if (separator != ";" && separator != "||" && separator != "]") return error("expected ';', '||' or ']'");
    while (peek() == separator && separator != "]") {
      next();
      statement();
    }
    expect("]");
  }

  std::vector<std::string> tokens_;
  std::size_t pos_ = 0;
  Module module_;
  std::set<std::string> declared_;
  std::vector<std::string> locals_;
  std::vector<std::string> traps_;
};

Module parse_strl(const std::string& text) { return StrlParser(text).parse(); }

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(RTGEN_TEST_TMP) / ("esterel_export_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string name_of(const std::string& path) {
  return fs::path(path).parent_path().filename().string() + "_" + fs::path(path).stem().string();
}

// `rtgen build PLAN --strl [--lower-exec]`; the module text.
std::string build_strl(const std::string& path, bool lowered) {
  const std::string dir = scratch(name_of(path) + (lowered ? "_lowered" : ""));
  std::vector<std::string> args = {"build", path, "--tasks", testing::spec_of(path), "-o", dir, "--name", "app", "--strl"};
  if (lowered) args.push_back("--lower-exec");
  const testing::CliRun run = testing::run_cli(args);
  EXPECT_EQ(run.status, kExitOk) << run.err;
  return testing::read_text((fs::path(dir) / "app.strl").string());
}

void expect_sound(const Module& module, const std::string& what) {
  EXPECT_EQ(join(module.duplicates), "") << what << ": declared more than once";
  EXPECT_EQ(join(module.errors), "") << what;
  EXPECT_GT(module.traps, 0u) << what;
}

class EsterelExport : public ::testing::TestWithParam<std::string> {};

TEST_P(EsterelExport, EveryNameIsDeclaredOnceAndEveryUseIsDeclared) {
  const std::string path = GetParam();
  const auto app = testing::compile_app(testing::read_text(path), testing::read_text(testing::spec_of(path)), "app");
  ASSERT_TRUE(app->netlist) << app->errors;
  const KirProgram& program = app->program;

  const Module with_tasks = parse_strl(build_strl(path, false));
  expect_sound(with_tasks, path);
  EXPECT_EQ(with_tasks.execs, program.execs.size()) << path;
  for (const KirCondition& c : program.conditions) {
    const auto found = with_tasks.interface.find(esterel_identifier("VAL_" + c.name));
    ASSERT_NE(found, with_tasks.interface.end()) << path << ": " << c.name;
    EXPECT_EQ(found->second, Decl::ValuedInput) << path << ": VAL_" << c.name;
  }
  for (const KirExec& x : program.execs) {
    EXPECT_EQ(with_tasks.interface.count(esterel_identifier(x.instance)), 1u) << path << ": task " << x.instance;
  }

  const Module lowered = parse_strl(build_strl(path, true));
  expect_sound(lowered, path + " --lower-exec");
  EXPECT_EQ(lowered.execs, 0u) << path;
  std::size_t tasks = 0;
  for (const auto& [name, kind] : lowered.interface) tasks += kind == Decl::Task || kind == Decl::Return ? 1 : 0;
  EXPECT_EQ(tasks, 0u) << path;
  for (const KirExec& x : program.execs) {
    const std::string instance = esterel_identifier(x.instance);
    EXPECT_EQ(lowered.interface.count("START_" + instance) ? lowered.interface.at("START_" + instance) : Decl::Local, Decl::Output);
    EXPECT_EQ(lowered.interface.count("KILL_" + instance) ? lowered.interface.at("KILL_" + instance) : Decl::Local, Decl::Output);
    EXPECT_EQ(lowered.interface.count("DONE_" + instance) ? lowered.interface.at("DONE_" + instance) : Decl::Local, Decl::Input);
  }
  // The same interface otherwise: the plan's inputs, outputs and valued conditions.
  for (const auto& [name, kind] : with_tasks.interface) {
    if (kind == Decl::Task || kind == Decl::Return) continue;
    ASSERT_EQ(lowered.interface.count(name), 1u) << path << ": " << name;
    EXPECT_EQ(lowered.interface.at(name), kind) << path << ": " << name;
  }
  EXPECT_EQ(lowered.interface.size(), with_tasks.interface.size() + program.execs.size()) << path;
}

std::string plan_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = name_of(info.param);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryPlan, EsterelExport, ::testing::ValuesIn(testing::all_plan_files()), plan_name);

// The parser is not blind: it rejects what the old printer wrote and names that clash.
TEST(EsterelExportParser, RejectsARedeclaredConditionAndUndeclaredUses) {
  const Module twice = parse_strl("module M :\ninput VAL_c;\ninput VAL_c : boolean;\noutput O;\n"
                                  "trap T_0 in present VAL_c then emit O else exit T_0 end present end trap\nend module\n");
  EXPECT_EQ(join(twice.duplicates), "VAL_c");
  EXPECT_EQ(join(twice.errors), "");
  const Module undeclared = parse_strl("module M :\ninput VAL_c;\noutput O;\n"
                                       "[ emit P ; if ?VAL_c then exit T else emit VAL_c end if ; "
                                       "signal S in nothing end signal ; emit S ]\nend module\n");
  EXPECT_EQ(join(undeclared.errors), "emit P: not an output or local, ?VAL_c: not a valued signal, exit T: no enclosing trap, "
                                     "emit VAL_c: not an output or local, emit S: not an output or local");
  const Module shadowing = parse_strl("module M :\noutput S_1;\nsignal S_1 in trap T in trap T in nothing end trap end trap end signal\nend module\n");
  EXPECT_EQ(join(shadowing.duplicates), "S_1, T");
}

// Names that would clash in the Esterel text are told apart by the printer.
TEST(EsterelExportNames, ClashingAndKeywordNamesAreRenamed) {
  KirProgram program;
  program.name = "clash";
  const SignalId output = program.add_signal("X_1", SignalKind::Output);
  const SignalId local = program.add_signal("X", SignalKind::Local);  // id 1: would print as X_1
  const SignalId keyword = program.add_signal("pause", SignalKind::Input);
  const TrapId trap = program.add_trap("X");  // id 0: X_0
  program.execs.push_back({"emit", "emit", ExecRole::Control, "", {}});
  std::vector<KirNodePtr> parts;
  parts.push_back(kir::emit(local));
  parts.push_back(kir::emit(output));
  parts.push_back(kir::present(keyword, kir::exit(trap), kir::nothing()));
  parts.push_back(kir::exec(0));
  program.body = kir::signal(local, kir::trap(trap, kir::seq(std::move(parts))));
  const std::string text = print_kir_module(program);
  const Module module = parse_strl(text);
  EXPECT_EQ(join(module.duplicates), "") << text;
  EXPECT_EQ(join(module.errors), "") << text;
  EXPECT_EQ(module.interface.count("pause_"), 1u) << text;
  EXPECT_EQ(module.interface.count("emit_"), 1u) << text;
  EXPECT_NE(text.find("signal X_1_ in"), std::string::npos) << text;
  const Module lowered = parse_strl(print_kir_module(lower_exec(program).program));
  EXPECT_EQ(join(lowered.duplicates), "");
  EXPECT_EQ(join(lowered.errors), "");
  EXPECT_EQ(lowered.interface.count("START_emit"), 1u);
}

}  // namespace
}  // namespace rtgen
