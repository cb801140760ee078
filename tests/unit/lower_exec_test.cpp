//===- lower_exec_test.cpp - The lowered program runs like the original ---===//
//
// lower_exec() turns every exec into pure Esterel over START_x / KILL_x / DONE_x.
// The reference interpreter runs the original and the lowered program on the same
// inputs (DONE_x given to the lowered one as its input signal) and every instant
// must agree: started(x) = START_x, killed(x) = KILL_x, the same output signals,
// the same termination, and the lowered program never fails where the original
// does not (a causality cycle of the lowering would). Corpora: 2,000 random traces
// of every plan of plans/, 300 random plans, 1,000 random kernel programs (nested
// traps, strong and weak aborts, suspends and loops around execs), and the exec
// rule's cases written out. The lowered program of every plan also compiles to an
// acyclic circuit. A negative control shows that the comparison catches the naive
// `emit START_x; await DONE_x`.
//
//===----------------------------------------------------------------------===//
#include "rtgen/compile/lower_exec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "random_kir.hpp"
#include "random_plans.hpp"
#include "random_traces.hpp"
#include "reference_app.hpp"
#include "rtgen/compile/kir_to_netlist.hpp"
#include "rtgen/ir/kir_interpreter.hpp"
#include "rtgen/ir/kir_printer.hpp"
#include "rtgen/ir/netlist.hpp"
#include "test_support.hpp"

namespace rtgen {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kTracesPerPlan = 2000;

InstantInput lowered_input(const KirProgram& original, const LoweredProgram& lowered, const InstantInput& in) {
  InstantInput out = InstantInput::empty_for(lowered.program);
  for (std::size_t s = 0; s < original.signals.size(); ++s) out.signal_present[s] = in.signal_present[s];
  out.value_present = in.value_present;
  out.value = in.value;
  for (std::size_t x = 0; x < lowered.execs.size(); ++x) out.signal_present[lowered.execs[x].done] = in.done[x];
  return out;
}

// The lowered program's outputs in the original's terms.
InstantOutput as_original(const KirProgram& original, const LoweredProgram& lowered, const InstantOutput& out) {
  InstantOutput result = InstantOutput::empty_for(original);
  for (std::size_t s = 0; s < original.signals.size(); ++s) {
    if (original.signals[s].kind == SignalKind::Output) result.emitted[s] = out.emitted[s];
  }
  for (std::size_t x = 0; x < lowered.execs.size(); ++x) {
    result.started[x] = out.emitted[lowered.execs[x].start];
    result.killed[x] = out.emitted[lowered.execs[x].kill];
  }
  result.terminated = out.terminated;
  return result;
}

struct Comparison {
  std::size_t instants = 0;
  std::size_t starts = 0;
  std::size_t kills = 0;
  std::size_t skipped_traces = 0;  ///< the original is not constructive in some instant
  std::string first_difference;    ///< "" when the programs agree
  bool start_without_engine_start = false;  ///< the lowered one started a call the original did not
};

// Runs every trace on both programs until the first difference (or through
// every trace when `keep_going`).
Comparison compare(const KirProgram& original, const LoweredProgram& lowered,
                   const std::vector<std::vector<InstantInput>>& traces, bool keep_going = false) {
  Comparison result;
  KirInterpreter reference(original);
  KirInterpreter lowered_engine(lowered.program);
  for (std::size_t t = 0; t < traces.size() && (keep_going || result.first_difference.empty()); ++t) {
    reference.reset();
    lowered_engine.reset();
    for (std::size_t i = 0; i < traces[t].size(); ++i) {
      const InstantOutput expected = reference.react(traces[t][i]);
      if (!reference.error().empty()) {
        ++result.skipped_traces;
        break;
      }
      const InstantOutput got = as_original(original, lowered, lowered_engine.react(lowered_input(original, lowered, traces[t][i])));
      ++result.instants;
      for (std::size_t x = 0; x < original.execs.size(); ++x) {
        result.starts += expected.started[x];
        result.kills += expected.killed[x];
        if (got.started[x] && !expected.started[x]) result.start_without_engine_start = true;
      }
      if (!lowered_engine.error().empty() || !(got == expected)) {
        if (!result.first_difference.empty()) continue;
        std::ostringstream why;
        why << "trace " << t << " instant " << i << ": original [" << format_outputs(original, expected)
            << "] lowered [" << (lowered_engine.error().empty() ? format_outputs(original, got) : lowered_engine.error())
            << "]";
        result.first_difference = why.str();
        if (!keep_going) break;
      }
    }
  }
  return result;
}

std::vector<std::vector<InstantInput>> plan_traces(const KirProgram& program, std::uint32_t seed, std::size_t count) {
  std::mt19937 rng(seed);
  std::vector<std::vector<InstantInput>> traces;
  for (std::size_t t = 0; t < count; ++t) traces.push_back(testing::random_trace(program, rng));
  return traces;
}

std::string name_of(const std::string& path) {
  return fs::path(path).parent_path().filename().string() + "_" + fs::path(path).stem().string();
}

// --- the plans -------------------------------------------------------------------

class LowerExecPlans : public ::testing::TestWithParam<std::string> {};

TEST_P(LowerExecPlans, LoweredProgramIsTraceEquivalentOnTwoThousandTraces) {
  const std::string path = GetParam();
  const auto app = testing::compile_app(testing::read_text(path), testing::read_text(testing::spec_of(path)), name_of(path));
  ASSERT_TRUE(app->netlist) << app->errors;
  const LoweredProgram lowered = lower_exec(app->program);
  EXPECT_TRUE(lowered.program.execs.empty());
  const Comparison c = compare(app->program, lowered, plan_traces(app->program, 20261218, kTracesPerPlan));
  EXPECT_EQ(c.first_difference, "") << path;
  EXPECT_EQ(c.skipped_traces, 0u) << path;
  EXPECT_EQ(c.instants, kTracesPerPlan * testing::TraceShape{}.length) << path;
  EXPECT_GT(c.starts, kTracesPerPlan) << "the traces hardly start anything in " << path;
  std::cout << name_of(path) << ": " << c.instants << " instants equal, " << c.starts << " starts, " << c.kills
            << " kills\n";
}

// rtgen's own circuit compiler rejects every static cycle, even one no reaction
// sensitises (stricter than the constructive semantics, docs/compiler.md): the
// lowered programs pass it too, so a compiler that wants an acyclic circuit
// accepts them; and the circuit runs like the interpreter on them.
TEST_P(LowerExecPlans, LoweredProgramCompilesToAnAcyclicCircuit) {
  const std::string path = GetParam();
  const auto app = testing::compile_app(testing::read_text(path), testing::read_text(testing::spec_of(path)), name_of(path));
  ASSERT_TRUE(app->netlist) << app->errors;
  const LoweredProgram lowered = lower_exec(app->program);
  DiagEngine diags(app->sources);
  const std::optional<Netlist> netlist = kir_to_netlist(lowered.program, diags);
  std::ostringstream rendered;
  diags.render(rendered);
  ASSERT_TRUE(netlist) << rendered.str();
  KirInterpreter interpreter(lowered.program);
  NetlistSimulator circuit(lowered.program, *netlist);
  for (const auto& trace : plan_traces(app->program, 7, 200)) {
    interpreter.reset();
    circuit.reset();
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const InstantInput in = lowered_input(app->program, lowered, trace[i]);
      ASSERT_EQ(circuit.react(in), interpreter.react(in)) << path << " instant " << i;
    }
  }
}

std::string plan_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = name_of(info.param);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryPlan, LowerExecPlans, ::testing::ValuesIn(testing::all_plan_files()), plan_name);

TEST(LowerExecRandomPlans, LoweredProgramIsTraceEquivalent) {
  std::size_t instants = 0;
  for (std::uint32_t seed = 0; seed < 300; ++seed) {
    const testing::RandomPlan random = testing::random_plan(seed);
    const auto app = testing::compile_app(random.plan, random.spec, "random" + std::to_string(seed));
    ASSERT_TRUE(app->netlist) << random.plan << "\n" << app->errors;
    const Comparison c = compare(app->program, lower_exec(app->program), plan_traces(app->program, seed, 30));
    ASSERT_EQ(c.first_difference, "") << random.plan;
    EXPECT_EQ(c.skipped_traces, 0u) << random.plan;
    instants += c.instants;
  }
  EXPECT_EQ(instants, 300u * 30u * testing::TraceShape{}.length);
}

LoweredProgram naive_lowering(const KirProgram& program);

// Random kernel programs put every preemption around execs, in any nesting.
TEST(LowerExecRandomKernel, LoweredProgramIsTraceEquivalent) {
  std::size_t instants = 0;
  std::size_t starts = 0;
  std::size_t kills = 0;
  std::size_t compared_programs = 0;
  std::size_t skipped = 0;
  std::size_t naive_caught = 0;
  for (std::uint32_t seed = 0; seed < 1000; ++seed) {
    const KirProgram program = testing::random_kir(seed);
    if (program.execs.empty()) continue;
    std::mt19937 rng(seed);
    std::vector<std::vector<InstantInput>> traces;
    for (int t = 0; t < 40; ++t) traces.push_back(testing::random_kir_trace(program, rng, 25));
    const Comparison c = compare(program, lower_exec(program), traces);
    ASSERT_EQ(c.first_difference, "") << "seed " << seed;
    if (c.instants > 0) ++compared_programs;
    instants += c.instants;
    starts += c.starts;
    kills += c.kills;
    skipped += c.skipped_traces;
    if (!compare(program, naive_lowering(program), traces).first_difference.empty()) ++naive_caught;
  }
  std::cout << compared_programs << " random kernel programs, " << instants << " instants equal, " << starts
            << " starts, " << kills << " kills, " << skipped << " traces cut at a non-constructive instant; the naive "
            << "lowering differs on " << naive_caught << " programs\n";
  EXPECT_GE(compared_programs, 700u);
  EXPECT_GE(instants, 300000u);
  EXPECT_GE(kills, 5000u);
  EXPECT_GE(starts, kills);
}

// --- the exec rule, case by case -------------------------------------------------

struct Hand {
  KirProgram program;
  SignalId input(const std::string& name) { return program.add_signal(name, SignalKind::Input); }
  TrapId trap() { return program.add_trap("T"); }
  KirNodePtr exec(const std::string& name) {
    program.execs.push_back({name, name, ExecRole::Control, "", {}});
    return kir::exec(static_cast<ExecId>(program.execs.size() - 1));
  }
};

// Each line: the inputs of an instant (signal names, DONE_<x>); the expected
// outputs as format_outputs() writes them.
std::vector<std::string> run_lowered(const KirProgram& original, const std::vector<std::string>& lines) {
  const LoweredProgram lowered = lower_exec(original);
  KirInterpreter engine(lowered.program);
  std::vector<std::string> outputs;
  for (const std::string& line : lines) {
    InstantInput in = InstantInput::empty_for(original);
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      if (word.rfind("DONE_", 0) == 0) {
        in.done[original.find_exec(word.substr(5))] = 1;
      } else {
        in.signal_present[original.find_interface_signal(word)] = 1;
      }
    }
    const InstantOutput out = engine.react(lowered_input(original, lowered, in));
    outputs.push_back(engine.error().empty() ? format_outputs(original, as_original(original, lowered, out)) : engine.error());
  }
  return outputs;
}

using Lines = std::vector<std::string>;

TEST(LowerExecRule, EnteredAndPreemptedInTheSameInstantIsNeitherStartedNorKilled) {
  Hand h;
  const TrapId t = h.trap();
  h.program.body = kir::trap(t, kir::par(h.exec("x"), kir::exit(t)));
  EXPECT_EQ(run_lowered(h.program, {""}), (Lines{"TERMINATED"}));
}

TEST(LowerExecRule, AWeakAbortFiringInTheFirstInstantPreventsTheStart) {
  Hand h;
  const SignalId s = h.input("S");
  h.program.body = kir::abort(s, h.exec("x"), true, true);
  EXPECT_EQ(run_lowered(h.program, {"S"}), (Lines{"TERMINATED"}));
  EXPECT_EQ(run_lowered(h.program, {"", "S"}), (Lines{"START_x", "KILL_x TERMINATED"}));
}

TEST(LowerExecRule, DoneCountsFromTheNextReactionOnly) {
  Hand h;
  h.program.body = h.exec("x");
  EXPECT_EQ(run_lowered(h.program, {"DONE_x", "", "DONE_x"}), (Lines{"START_x", "", "TERMINATED"}));
}

TEST(LowerExecRule, KilledAndStartedAgainInOneInstant) {
  Hand h;
  const SignalId s = h.input("S");
  h.program.body = kir::loop(kir::abort(s, h.exec("x"), false, false));
  EXPECT_EQ(run_lowered(h.program, {"", "S", "DONE_x"}), (Lines{"START_x", "KILL_x START_x", "START_x"}));
}

TEST(LowerExecRule, AStrongAbortIgnoresDoneAWeakAbortDoesNot) {
  Hand strong;
  const SignalId s = strong.input("S");
  strong.program.body = kir::abort(s, strong.exec("x"), false, false);
  EXPECT_EQ(run_lowered(strong.program, {"", "S DONE_x"}), (Lines{"START_x", "KILL_x TERMINATED"}));
  Hand weak;
  const SignalId w = weak.input("S");
  weak.program.body = kir::abort(w, weak.exec("x"), false, true);
  EXPECT_EQ(run_lowered(weak.program, {"", "S DONE_x"}), (Lines{"START_x", "TERMINATED"}));
}

TEST(LowerExecRule, ASuspendedCallIgnoresDoneAndIsKilledByAnOuterPreemption) {
  Hand h;
  const SignalId r = h.input("R");
  const SignalId s = h.input("S");
  h.program.body = kir::abort(s, kir::suspend(r, h.exec("x")), false, false);
  EXPECT_EQ(run_lowered(h.program, {"", "R DONE_x", "R S"}), (Lines{"START_x", "", "KILL_x TERMINATED"}));
  Hand t;
  const SignalId r2 = t.input("R");
  const SignalId e = t.input("E");
  const TrapId trap = t.trap();
  t.program.body = kir::trap(trap, kir::par(kir::suspend(r2, t.exec("x")),
                                            kir::loop(kir::seq(kir::pause(), kir::present(e, kir::exit(trap), kir::nothing())))));
  EXPECT_EQ(run_lowered(t.program, {"", "R DONE_x", "R E"}), (Lines{"START_x", "", "KILL_x TERMINATED"}));
}

TEST(LowerExecRule, AnAbortInsideAFrozenSuspendDoesNotFire) {
  Hand h;
  const SignalId r = h.input("R");
  const SignalId s = h.input("S");
  h.program.body = kir::suspend(r, kir::abort(s, h.exec("x"), false, false));
  EXPECT_EQ(run_lowered(h.program, {"", "R S", "S"}), (Lines{"START_x", "", "KILL_x TERMINATED"}));
}

TEST(LowerExecRule, DoneAndATrapExitInTheSameInstantIsATermination) {
  Hand h;
  const SignalId e = h.input("E");
  const TrapId t = h.trap();
  h.program.body = kir::trap(t, kir::par(kir::seq(h.exec("x"), kir::pause()),
                                         kir::loop(kir::seq(kir::pause(), kir::present(e, kir::exit(t), kir::nothing())))));
  EXPECT_EQ(run_lowered(h.program, {"", "E DONE_x"}), (Lines{"START_x", "TERMINATED"}));
  EXPECT_EQ(run_lowered(h.program, {"", "E"}), (Lines{"START_x", "KILL_x TERMINATED"}));
}

// A condition reads false until its first value, then the last value received,
// including the one that arrives in the instant; the lowered program does not
// read ?VAL_c before VAL_c arrived (undefined in Esterel).
TEST(LowerExecRule, AConditionIsFalseUntilItsFirstValue) {
  Hand h;
  const SignalId arrives = h.input("VAL_c");
  h.program.conditions.push_back({"c", arrives});
  const SignalId yes = h.program.add_signal("YES", SignalKind::Output);
  const SignalId no = h.program.add_signal("NO", SignalKind::Output);
  h.program.body = kir::loop(kir::seq(kir::if_value(0, false, kir::emit(yes), kir::emit(no)), kir::pause()));
  const LoweredProgram lowered = lower_exec(h.program);
  KirInterpreter original(h.program);
  KirInterpreter engine(lowered.program);
  const std::vector<int> values = {-1, 1, -1, 0, -1, 1, 1, 0};  // -1: no value in that instant
  std::string outputs;
  for (const int v : values) {
    InstantInput in = InstantInput::empty_for(h.program);
    if (v >= 0) in.set_value(h.program, 0, v == 1);
    const InstantOutput expected = original.react(in);
    const InstantOutput got = as_original(h.program, lowered, engine.react(lowered_input(h.program, lowered, in)));
    EXPECT_EQ(got, expected);
    outputs += format_outputs(h.program, got) + ";";
  }
  EXPECT_EQ(outputs, "NO;YES;YES;NO;NO;YES;YES;NO;");
  // ?VAL_c only in the holder's two tests, each under `present VAL_c`.
  const std::string text = print_kir(lowered.program, *lowered.program.body);
  std::size_t reads = 0;
  for (std::size_t at = text.find("?VAL_c"); at != std::string::npos; at = text.find("?VAL_c", at + 1)) ++reads;
  EXPECT_EQ(reads, 2u) << text;
  EXPECT_NE(text.find("present HOLDS_c_"), std::string::npos) << text;
}

// An exit outside its trap leaves every trap: the program ends (kir_interpreter).
TEST(LowerExecRule, AnExitOutsideItsTrapEndsTheProgramAndKills) {
  Hand h;
  const TrapId nowhere = h.trap();
  h.program.body = kir::par(h.exec("x"), kir::seq(kir::pause(), kir::exit(nowhere)));
  EXPECT_EQ(run_lowered(h.program, {"", ""}), (Lines{"START_x", "KILL_x TERMINATED"}));
  Hand at_once;
  const TrapId t = at_once.trap();
  at_once.program.body = kir::par(at_once.exec("x"), kir::exit(t));
  EXPECT_EQ(run_lowered(at_once.program, {""}), (Lines{"TERMINATED"}));
  KirInterpreter original(h.program);
  EXPECT_EQ(format_outputs(h.program, original.react(InstantInput::empty_for(h.program))), "START_x");
  EXPECT_EQ(format_outputs(h.program, original.react(InstantInput::empty_for(h.program))), "KILL_x TERMINATED");
}

// --- negative control ------------------------------------------------------------

// The lowering `--lower-exec` printed before: `emit START_x; await DONE_x`, no KILL.
LoweredProgram naive_lowering(const KirProgram& program) {
  LoweredProgram result;
  result.program.name = program.name;
  result.program.signals = program.signals;
  result.program.conditions = program.conditions;
  result.program.traps = program.traps;
  for (const KirExec& x : program.execs) {
    LoweredExecSignals signals;
    signals.start = result.program.add_signal("START_" + x.instance, SignalKind::Output);
    signals.kill = result.program.add_signal("KILL_" + x.instance, SignalKind::Output);
    signals.done = result.program.add_signal("DONE_" + x.instance, SignalKind::Input);
    result.execs.push_back(signals);
  }
  std::function<KirNodePtr(const KirNode&)> copy = [&](const KirNode& node) -> KirNodePtr {
    if (node.kind == KirKind::Exec) {
      const LoweredExecSignals& x = result.execs[node.exec];
      return kir::seq(kir::emit(x.start), kir::abort(x.done, kir::loop(kir::pause()), false, false));
    }
    auto out = std::make_unique<KirNode>(KirNode{node.kind, {}, node.signal, node.trap, node.exec, node.condition,
                                                 node.negated, node.immediate, node.weak, node.origin, node.note});
    for (const KirNodePtr& child : node.children) out->children.push_back(copy(*child));
    return out;
  };
  if (program.body) result.program.body = copy(*program.body);
  return result;
}

// On every plan whose traces kill a call the missing KILL_x shows; on some, the
// naive lowering starts a call that the engines do not start (entered and
// preempted in one instant), the defect the issue names.
TEST(LowerExecNegativeControl, TheNaiveLoweringIsCaughtOnThePlans) {
  std::size_t killing_plans = 0;
  std::size_t spurious_starts = 0;
  for (const std::string& path : testing::all_plan_files()) {
    const auto app = testing::compile_app(testing::read_text(path), testing::read_text(testing::spec_of(path)), name_of(path));
    ASSERT_TRUE(app->netlist) << app->errors;
    const auto traces = plan_traces(app->program, 20261218, 300);
    const Comparison c = compare(app->program, naive_lowering(app->program), traces, true);
    if (c.kills > 0) {
      ++killing_plans;
      EXPECT_NE(c.first_difference, "") << path;
    }
    if (c.start_without_engine_start) {
      ++spurious_starts;
      std::cout << name_of(path) << ": the naive lowering starts a call the engines do not start\n";
    }
  }
  EXPECT_GE(killing_plans, 10u);
  EXPECT_GT(spurious_starts, 0u) << "no plan enters and preempts a call in one instant";
}

}  // namespace
}  // namespace rtgen
