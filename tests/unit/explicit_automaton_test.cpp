//===- explicit_automaton_test.cpp - The netlist as an explicit automaton -===//
//
// The automaton engine on the reference traces and against the circuit simulator
// on random traces; the precedence-point claim (a point costs no state); the
// exports; the caps.
//
//===----------------------------------------------------------------------===//
#include "rtgen/automaton/explicit_automaton.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>
#include <regex>
#include <sstream>

#include "reference_app.hpp"
#include "rtgen/ir/trace_io.hpp"
#include "test_support.hpp"

namespace rtgen {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// A line of outputs without its KILL_ words.
std::string without_kills(const std::string& line) {
  std::istringstream in(line);
  std::string out;
  for (std::string word; in >> word;) {
    if (word.rfind("KILL_", 0) == 0) continue;
    out += (out.empty() ? "" : " ") + word;
  }
  return out;
}

fs::path traces_root() { return fs::path(testing::source_dir()) / "tests/reference_traces"; }

std::vector<std::string> reference_plans() {
  std::vector<std::string> plans;
  for (const auto& dir : fs::directory_iterator(traces_root())) {
    if (dir.is_directory()) plans.push_back(dir.path().filename().string());
  }
  std::sort(plans.begin(), plans.end());
  return plans;
}

std::unique_ptr<testing::CompiledApp> compile_reference(const std::string& plan) {
  return testing::compile_app(testing::read_text((traces_root() / plan / (plan + ".tf")).string()), "", plan);
}

ExplicitAutomaton explore_or_fail(const testing::CompiledApp& app, const ExploreOptions& options = {}) {
  std::string error;
  std::optional<ExplicitAutomaton> automaton = testing::explore(app, options, &error);
  EXPECT_TRUE(automaton) << error;
  return automaton ? std::move(*automaton) : ExplicitAutomaton{};
}

// --- reference traces -------------------------------------------------------

struct Case {
  std::string plan;
  std::string trace;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const std::string& plan : reference_plans()) {
    for (const auto& file : fs::directory_iterator(traces_root() / plan)) {
      if (file.path().extension() == ".in") cases.push_back({plan, file.path().stem().string()});
    }
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.plan + a.trace < b.plan + b.trace; });
  return cases;
}

class ExplicitAutomatonReferenceTraces : public ::testing::TestWithParam<Case> {};

TEST_P(ExplicitAutomatonReferenceTraces, EngineReproducesTheTrace) {
  const Case& c = GetParam();
  const fs::path dir = traces_root() / c.plan;
  const auto app = compile_reference(c.plan);
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton automaton = explore_or_fail(*app);
  ASSERT_FALSE(automaton.states.empty());
  const std::string in_path = (dir / (c.trace + ".in")).string();
  const FileId in_file = app->sources.add_file(in_path, testing::read_text(in_path));
  const auto trace = read_trace(app->program, app->sources, in_file, *app->diags);
  ASSERT_TRUE(trace) << app->errors;
  const std::vector<std::string> expected = lines_of(testing::read_text((dir / (c.trace + ".out")).string()));

  AutomatonEngine engine(app->program, automaton);
  NetlistSimulator circuit(app->program, *app->netlist);
  bool terminated = false;
  for (std::size_t i = 0; i < trace->size(); ++i) {
    const InstantOutput out = engine.react((*trace)[i].input);
    EXPECT_EQ(out, circuit.react((*trace)[i].input)) << c.plan << "/" << c.trace << " instant " << i;
    const std::string got = without_kills(format_outputs(app->program, out));
    if (terminated) {
      EXPECT_EQ(got, "") << "instant " << i << ": the plan had terminated";
      continue;
    }
    ASSERT_LT(i, expected.size()) << "more instants than expected lines";
    EXPECT_EQ(got, without_kills(expected[i])) << c.plan << "/" << c.trace << " instant " << i;
    terminated = out.terminated;
  }
  EXPECT_TRUE(terminated || expected.size() == trace->size());
}

INSTANTIATE_TEST_SUITE_P(ExplicitAutomaton, ExplicitAutomatonReferenceTraces, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.plan + "_" + info.param.trace;
                         });

// --- random traces against the circuit ----------------------------------------

/// A random instant: each input signal (STOP) now and then, each DONE often (running
/// or not), each condition a new value now and then; rarely a presence VAL_c without
/// a value, or a value without its presence, which the engines must treat alike.
InstantInput random_input(const KirProgram& program, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  InstantInput input = InstantInput::empty_for(program);
  std::vector<bool> is_presence(program.signals.size(), false);
  for (const KirCondition& condition : program.conditions) {
    if (condition.presence < is_presence.size()) is_presence[condition.presence] = true;
  }
  for (SignalId s : program.input_signals()) {
    if (!is_presence[s] && u(rng) < 0.06) input.signal_present[s] = 1;
  }
  for (ConditionId c = 0; c < program.conditions.size(); ++c) {
    const double r = u(rng);
    if (r < 0.25) {
      input.set_value(program, c, u(rng) < 0.5);
    } else if (r < 0.27) {
      input.signal_present[program.conditions[c].presence] = 1;
    } else if (r < 0.29) {
      input.value_present[c] = 1;
      input.value[c] = u(rng) < 0.5 ? 1 : 0;
    }
  }
  for (ExecId x = 0; x < program.execs.size(); ++x) input.done[x] = u(rng) < 0.4 ? 1 : 0;
  return input;
}

class ExplicitAutomatonRandomTraces : public ::testing::TestWithParam<std::string> {};

TEST_P(ExplicitAutomatonRandomTraces, EngineAgreesWithTheCircuit) {
  const auto app = compile_reference(GetParam());
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton automaton = explore_or_fail(*app);
  ASSERT_FALSE(automaton.states.empty());
  AutomatonEngine engine(app->program, automaton);
  NetlistSimulator circuit(app->program, *app->netlist);
  std::mt19937 rng(20240611u + static_cast<unsigned>(std::hash<std::string>{}(GetParam()) & 0xFFFFu));
  std::size_t failures = 0;
  for (int trace = 0; trace < 2000 && failures < 5; ++trace) {
    engine.reset();
    circuit.reset();
    for (int instant = 0; instant < 30; ++instant) {
      const InstantInput input = random_input(app->program, rng);
      const InstantOutput expected = circuit.react(input);
      const InstantOutput got = engine.react(input);
      if (got != expected) {
        ADD_FAILURE() << GetParam() << " trace " << trace << " instant " << instant << ": automaton '"
                      << format_outputs(app->program, got) << "', circuit '"
                      << format_outputs(app->program, expected) << "'";
        ++failures;
        break;
      }
      // The engine's state is the circuit's register vector.
      ASSERT_EQ(automaton.states[engine.state()], circuit.registers()) << "trace " << trace << " instant " << instant;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ExplicitAutomaton, ExplicitAutomatonRandomTraces, ::testing::ValuesIn(reference_plans()));

// --- structure ------------------------------------------------------------------

TEST(ExplicitAutomatonStructure, EveryStateCoversEveryCanonicalValuationOnce) {
  for (const std::string& plan : reference_plans()) {
    const auto app = compile_reference(plan);
    ASSERT_TRUE(app->netlist) << app->errors;
    const ExplicitAutomaton a = explore_or_fail(*app);
    ASSERT_EQ(a.first_transition.size(), a.states.size() + 1) << plan;
    ASSERT_EQ(a.decision_root.size(), a.states.size()) << plan;
    std::size_t cubes = 0;
    for (std::uint32_t s = 0; s < a.states.size(); ++s) {
      std::size_t enumerated = 0;
      for (const InputVar& var : a.inputs) {
        if (var.kind != InputVarKind::Done || a.states[s][a.exec_register[var.index]]) ++enumerated;
      }
      ASSERT_LT(enumerated, 63u);
      std::uint64_t total = 0;
      for (std::uint32_t t = a.first_transition[s]; t < a.first_transition[s + 1]; ++t) {
        EXPECT_EQ(a.transitions[t].from, s);
        total += a.transitions[t].valuation_count;
        cubes += a.transitions[t].inputs.size();
        // Every cube of the transition leads to it through the tree.
        for (const InputCube& cube : a.transitions[t].inputs) {
          std::vector<std::uint8_t> valuation(a.inputs.size(), 0);
          for (const InputLiteral& literal : cube) valuation[literal.var] = literal.value;
          EXPECT_EQ(a.transition_for(s, valuation), t) << plan << " s" << s;
        }
      }
      EXPECT_EQ(total, std::uint64_t{1} << enumerated) << plan << " s" << s;
    }
    EXPECT_EQ(cubes, a.cube_count) << plan;
    // Along every path of a decision tree the variables increase (the trees are
    // ordered decision diagrams; equivalent_states relies on it).
    const auto ordered = [&](auto&& self, std::uint32_t ref, std::int64_t above) -> bool {
      if (ref & DecisionNode::kLeafBit) return true;
      const DecisionNode& node = a.decision_nodes[ref];
      return static_cast<std::int64_t>(node.var) > above && self(self, node.next[0], node.var) &&
             self(self, node.next[1], node.var);
    };
    for (std::uint32_t s = 0; s < a.states.size(); ++s) EXPECT_TRUE(ordered(ordered, a.decision_root[s], -1)) << plan;
  }
}

TEST(ExplicitAutomatonStructure, TerminationLeadsToASilentSink) {
  const auto app = testing::compile_app("SEQ( T1 , T2 ) .\nEND.\n");
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton a = explore_or_fail(*app);
  // boot; T1 running, T2 running, each with or without the sustained STOP request
  // (nothing reads it in this plan, but it is a register); terminated.
  EXPECT_EQ(a.states.size(), 6u);
  std::optional<std::uint32_t> sink;
  for (std::uint32_t s = 0; s < a.states.size(); ++s) {
    if (std::all_of(a.states[s].begin(), a.states[s].end(), [](std::uint8_t r) { return r == 0; })) sink = s;
  }
  ASSERT_TRUE(sink);
  ASSERT_EQ(a.first_transition[*sink + 1] - a.first_transition[*sink], 1u);
  const AutomatonTransition& loop = a.transitions[a.first_transition[*sink]];
  EXPECT_EQ(loop.to, *sink);
  EXPECT_TRUE(loop.started.empty() && loop.killed.empty() && loop.emitted.empty() && !loop.terminated);
  bool terminates = false;
  for (const AutomatonTransition& t : a.transitions) terminates = terminates || (t.terminated && t.to == *sink);
  EXPECT_TRUE(terminates);
}

TEST(ExplicitAutomatonStructure, DoneOfANonRunningExecIsNotAnInput) {
  const auto app = testing::compile_app("SEQ( T1 , T2 ) .\nEND.\n");
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton a = explore_or_fail(*app);
  const ExecId t2 = app->program.find_exec("T2");
  ASSERT_NE(t2, kNoId);
  std::uint32_t t2_var = kNoId;
  for (std::uint32_t v = 0; v < a.inputs.size(); ++v) {
    if (a.inputs[v].kind == InputVarKind::Done && a.inputs[v].index == t2) t2_var = v;
  }
  ASSERT_NE(t2_var, kNoId);
  for (const AutomatonTransition& t : a.transitions) {
    if (a.states[t.from][a.exec_register[t2]]) continue;
    for (const InputCube& cube : t.inputs) {
      for (const InputLiteral& literal : cube) EXPECT_NE(literal.var, t2_var) << "s" << t.from;
    }
  }
}

// --- precedence points cost nothing ----------------------------------------------

TEST(ExplicitAutomatonPrecedence, APrecedencePointCostsNoState) {
  const auto seq = testing::compile_app("SEQ( P1 , P2 ) .\nEND.\n", "", "seq");
  const auto par = testing::compile_app(
      "PRECED p .\nPAR( SEQ( P1 , UNBLOCK( p ) ) , SEQ( BLOCK( p ) , P2 ) ) .\nEND.\n", "", "par");
  ASSERT_TRUE(seq->netlist) << seq->errors;
  ASSERT_TRUE(par->netlist) << par->errors;
  const ExplicitAutomaton a = explore_or_fail(*seq);
  const ExplicitAutomaton b = explore_or_fail(*par);
  std::string why;
  EXPECT_TRUE(automata_trace_equivalent(seq->program, a, par->program, b, &why)) << why;
  // The register vectors differ in number: the point's dialogue runs for ever and
  // passes through pauses that change nothing observable (SEQ 6 states, PAR 8 when
  // written). Up to equivalent states the two are the same machine.
  const ExplicitAutomaton ma = minimize_automaton(a);
  const ExplicitAutomaton mb = minimize_automaton(b);
  EXPECT_EQ(ma.states.size(), mb.states.size())
      << "SEQ: " << a.states.size() << " -> " << ma.states.size() << " states; PAR with a point: " << b.states.size()
      << " -> " << mb.states.size() << "\n"
      << to_dot(par->program, mb);
  EXPECT_EQ(ma.transitions.size(), mb.transitions.size());
  EXPECT_TRUE(automata_trace_equivalent(seq->program, ma, par->program, mb, &why)) << why;
  ::testing::Test::RecordProperty("seq_states", static_cast<int>(a.states.size()));
  ::testing::Test::RecordProperty("par_states", static_cast<int>(b.states.size()));
  ::testing::Test::RecordProperty("minimal_states", static_cast<int>(ma.states.size()));
}

TEST(ExplicitAutomatonPrecedence, Fig9OneAndSevenAreTraceEquivalent) {
  const auto one = compile_reference("fig9_one");
  const auto seven = compile_reference("fig9_seven");
  ASSERT_TRUE(one->netlist && seven->netlist);
  const ExplicitAutomaton a = explore_or_fail(*one);
  const ExplicitAutomaton b = explore_or_fail(*seven);
  std::string why;
  EXPECT_TRUE(automata_trace_equivalent(one->program, a, seven->program, b, &why)) << why;
}

TEST(ExplicitAutomatonPrecedence, EquivalenceFindsADifference) {
  const auto seq = testing::compile_app("SEQ( P1 , P2 ) .\nEND.\n", "", "seq");
  const auto swapped = testing::compile_app("SEQ( P2 , P1 ) .\nEND.\n", "", "swapped");
  ASSERT_TRUE(seq->netlist && swapped->netlist);
  const ExplicitAutomaton a = explore_or_fail(*seq);
  const ExplicitAutomaton b = explore_or_fail(*swapped);
  std::string why;
  EXPECT_FALSE(automata_trace_equivalent(seq->program, a, swapped->program, b, &why));
  EXPECT_NE(why.find("START_P1"), std::string::npos) << why;
}

// --- equivalent states ----------------------------------------------------------

TEST(ExplicitAutomatonMinimize, SeqOfTwoTasksHasFourClasses) {
  const auto app = testing::compile_app("SEQ( T1 , T2 ) .\nEND.\n");
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton a = explore_or_fail(*app);
  const ExplicitAutomaton m = minimize_automaton(a);
  // boot, T1 running, T2 running, terminated: the unread STOP request disappears.
  EXPECT_EQ(m.states.size(), 4u);
  EXPECT_EQ(equivalent_states(m).block_count, m.states.size());  // already minimal
}

TEST(ExplicitAutomatonMinimize, QuotientRunsLikeTheCircuit) {
  for (const std::string& plan : reference_plans()) {
    const auto app = compile_reference(plan);
    ASSERT_TRUE(app->netlist) << app->errors;
    const ExplicitAutomaton a = explore_or_fail(*app);
    const ExplicitAutomaton m = minimize_automaton(a);
    EXPECT_LE(m.states.size(), a.states.size());
    EXPECT_EQ(equivalent_states(m).block_count, m.states.size()) << plan;
    std::string why;
    EXPECT_TRUE(automata_trace_equivalent(app->program, a, app->program, m, &why)) << plan << ": " << why;
    AutomatonEngine engine(app->program, m);
    NetlistSimulator circuit(app->program, *app->netlist);
    std::mt19937 rng(7u);
    for (int trace = 0; trace < 300; ++trace) {
      engine.reset();
      circuit.reset();
      for (int instant = 0; instant < 30; ++instant) {
        const InstantInput input = random_input(app->program, rng);
        ASSERT_EQ(engine.react(input), circuit.react(input)) << plan << " trace " << trace << " instant " << instant;
      }
    }
  }
}

// --- the assembly cell of plans/cell43 ------------------------------------------------

TEST(ExplicitAutomatonCell43, ParAndCascadeRunLikeTheCircuit) {
  const fs::path dir = fs::path(testing::source_dir()) / "plans/cell43";
  const std::string yaml = testing::read_text((dir / "tasks.yaml").string());
  const auto par = testing::compile_app(testing::read_text((dir / "par.tf").string()), yaml, "par");
  const auto cascade = testing::compile_app(testing::read_text((dir / "cascade.tf").string()), yaml, "cascade");
  ASSERT_TRUE(par->netlist) << par->errors;
  ASSERT_TRUE(cascade->netlist) << cascade->errors;
  const ExplicitAutomaton a = explore_or_fail(*par);
  const ExplicitAutomaton b = explore_or_fail(*cascade);
  ASSERT_FALSE(a.states.empty());
  ASSERT_FALSE(b.states.empty());
  ::testing::Test::RecordProperty("par_states", static_cast<int>(a.states.size()));
  ::testing::Test::RecordProperty("par_transitions", static_cast<int>(a.transitions.size()));
  std::string why;
  EXPECT_TRUE(automata_trace_equivalent(par->program, a, cascade->program, b, &why)) << why;
  AutomatonEngine engine(par->program, a);
  NetlistSimulator circuit(par->program, *par->netlist);
  std::mt19937 rng(43u);
  for (int trace = 0; trace < 200; ++trace) {
    engine.reset();
    circuit.reset();
    for (int instant = 0; instant < 30; ++instant) {
      const InstantInput input = random_input(par->program, rng);
      ASSERT_EQ(engine.react(input), circuit.react(input)) << "trace " << trace << " instant " << instant;
    }
  }
}

// --- exports ------------------------------------------------------------------

TEST(ExplicitAutomatonExport, AutHeaderMatchesItsLines) {
  for (const std::string& plan : reference_plans()) {
    const auto app = compile_reference(plan);
    ASSERT_TRUE(app->netlist) << app->errors;
    const ExplicitAutomaton a = explore_or_fail(*app);
    const std::string aut = to_aut(app->program, a);
    const std::vector<std::string> lines = lines_of(aut);
    ASSERT_FALSE(lines.empty());
    std::smatch m;
    ASSERT_TRUE(std::regex_match(lines[0], m, std::regex(R"(des \((\d+), (\d+), (\d+)\))"))) << lines[0];
    const std::size_t initial = std::stoul(m[1]);
    const std::size_t transitions = std::stoul(m[2]);
    const std::size_t states = std::stoul(m[3]);
    EXPECT_EQ(initial, a.initial);
    EXPECT_EQ(transitions, a.transitions.size());
    EXPECT_EQ(states, a.states.size());
    ASSERT_EQ(lines.size(), transitions + 1) << plan;
    const std::regex edge(R"re(\((\d+), "([^"\\]*)", (\d+)\))re");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      ASSERT_TRUE(std::regex_match(lines[i], m, edge)) << lines[i];
      EXPECT_LT(std::stoul(m[1]), states);
      EXPECT_LT(std::stoul(m[3]), states);
      EXPECT_NE(m[2].str().find('/'), std::string::npos) << lines[i];
    }
    EXPECT_EQ(aut.back(), '\n');
  }
}

TEST(ExplicitAutomatonExport, DotIsWellFormed) {
  for (const std::string& plan : reference_plans()) {
    const auto app = compile_reference(plan);
    ASSERT_TRUE(app->netlist) << app->errors;
    const ExplicitAutomaton a = explore_or_fail(*app);
    const std::string dot = to_dot(app->program, a);
    const std::vector<std::string> lines = lines_of(dot);
    ASSERT_GE(lines.size(), 2u);
    EXPECT_EQ(lines.front(), "digraph \"" + plan + "\" {");
    EXPECT_EQ(lines.back(), "}");
    const std::regex node(R"(  s(\d+)( \[[^\]]*\])?;)");
    const std::regex edge(R"re(  s(\d+) -> s(\d+) \[label="[^"\\]*"\];)re");
    std::size_t nodes = 0;
    std::size_t edges = 0;
    std::smatch m;
    for (const std::string& line : lines) {
      if (std::regex_match(line, m, node)) {
        EXPECT_EQ(std::stoul(m[1]), nodes);
        ++nodes;
      } else if (std::regex_match(line, m, edge)) {
        EXPECT_LT(std::stoul(m[1]), a.states.size());
        EXPECT_LT(std::stoul(m[2]), a.states.size());
        ++edges;
      }
    }
    EXPECT_EQ(nodes, a.states.size()) << plan;
    EXPECT_EQ(edges, a.transitions.size()) << plan;
    std::size_t open = 0;
    for (char ch : dot) open += ch == '{' ? 1 : 0;
    EXPECT_EQ(open, 1u);
  }
}

TEST(ExplicitAutomatonExport, ExportsAreDeterministic) {
  for (const std::string& plan : reference_plans()) {
    const auto first = compile_reference(plan);
    const auto second = compile_reference(plan);
    ASSERT_TRUE(first->netlist && second->netlist);
    const ExplicitAutomaton a = explore_or_fail(*first);
    const ExplicitAutomaton b = explore_or_fail(*second);
    EXPECT_EQ(to_dot(first->program, a), to_dot(second->program, b)) << plan;
    EXPECT_EQ(to_aut(first->program, a), to_aut(second->program, b)) << plan;
  }
}

TEST(ExplicitAutomatonExport, LabelsShowPresentInputsAndOutputs) {
  const auto app = testing::compile_app("SEQ( T1 , T2 ) .\nEND.\n");
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton a = explore_or_fail(*app);
  const std::string aut = to_aut(app->program, a);
  EXPECT_NE(aut.find("\"/ START_T1\""), std::string::npos) << aut;
  EXPECT_NE(aut.find("\"DONE_T1 / START_T2\""), std::string::npos) << aut;
  EXPECT_NE(aut.find("\"DONE_T2 / TERMINATED\""), std::string::npos) << aut;
  EXPECT_NE(aut.find("STOP"), std::string::npos) << aut;
}

TEST(ExplicitAutomatonExport, ConditionLabels) {
  const auto app = compile_reference("cond");
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton a = explore_or_fail(*app);
  const std::string aut = to_aut(app->program, a);
  // In the first instant C decides between T1 and T2: read 1 ("C") or 0 (nothing).
  EXPECT_NE(aut.find("\"C / START_T1\""), std::string::npos) << aut;
  EXPECT_NE(aut.find("\"/ START_T2\""), std::string::npos) << aut;
}

// --- caps ---------------------------------------------------------------------------

TEST(ExplicitAutomatonCaps, TooManyStatesIsAnError) {
  const auto app = compile_reference("fig9_seven");
  ASSERT_TRUE(app->netlist) << app->errors;
  ExploreOptions options;
  options.max_states = 3;
  std::string error;
  EXPECT_FALSE(testing::explore(*app, options, &error));
  EXPECT_NE(error.find("max_states"), std::string::npos) << error;
  EXPECT_FALSE(testing::explore(*app, options));
}

TEST(ExplicitAutomatonCaps, TooManyTransitionsIsAnError) {
  const auto app = compile_reference("fig9_seven");
  ASSERT_TRUE(app->netlist) << app->errors;
  ExploreOptions options;
  options.max_transitions = 10;
  std::string error;
  EXPECT_FALSE(testing::explore(*app, options, &error));
  EXPECT_NE(error.find("max_transitions"), std::string::npos) << error;
}

TEST(ExplicitAutomatonCaps, TooManyCubesIsAnError) {
  const auto app = compile_reference("fig9_seven");
  ASSERT_TRUE(app->netlist) << app->errors;
  ExploreOptions options;
  options.max_cubes = 10;
  std::string error;
  EXPECT_FALSE(testing::explore(*app, options, &error));
  EXPECT_NE(error.find("max_cubes"), std::string::npos) << error;
}

TEST(ExplicitAutomatonCaps, ExactCapsAreAccepted) {
  const auto app = compile_reference("fig9_seven");
  ASSERT_TRUE(app->netlist) << app->errors;
  const ExplicitAutomaton full = explore_or_fail(*app);
  ExploreOptions options;
  options.max_states = full.states.size();
  options.max_transitions = full.transitions.size();
  options.max_cubes = full.cube_count;
  std::string error;
  const auto again = testing::explore(*app, options, &error);
  ASSERT_TRUE(again) << error;
  EXPECT_EQ(again->states.size(), full.states.size());
}

}  // namespace
}  // namespace rtgen
