//===- plan_semantics_test.cpp - What each construct does, instant by instant -===//
//
// One small plan per behaviour the report states, with scripted inputs per instant
// and the outputs the report's *prose* asks for (RR-1441 §2.2.6, §3.4, §3.5, §3.6;
// where its Esterel code and its prose disagree, the prose wins, and the choice is
// recorded in docs/semantics.md). Every script runs on every in-process engine: the
// reference interpreter, the circuit simulator and the explicit automaton.
//
// A script is a table, one row per instant:
//   { inputs,  outputs }
// inputs in the trace line syntax of docs/trace-format.md (`DONE_T1 VAL_C=1 STOP`),
// outputs as format_outputs() writes them (START_x, KILL_x, ERROR, TERMINATED), in
// any order here. The last row of a plan that ends holds TERMINATED.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "reference_app.hpp"
#include "rtgen/automaton/explicit_automaton.hpp"
#include "rtgen/ir/kir_interpreter.hpp"
#include "rtgen/ir/netlist.hpp"
#include "rtgen/ir/trace_io.hpp"
#include "test_support.hpp"

namespace rtgen {
namespace {

struct Instant {
  std::string inputs;
  std::string outputs;
};
using Script = std::vector<Instant>;

// The robot-tasks and conditions of these tests. T1..T6 are reduced to "start, then
// await termination" (the tasks of the reference traces); the others each show one
// feature of the robot-task skeleton (§2.2.6) or of error conditions (§3.6.2).
const char* const kSpec = R"(rtgen: 1
resources:
  R1: { kind: fixture }
  R2: { kind: fixture }
  R3: { kind: fixture }
  R4: { kind: fixture }
  R5: { kind: fixture }
  R6: { kind: fixture }
  RPre: { kind: fixture }
  RPreE: { kind: fixture }
  RPost: { kind: fixture }
  RPost1: { kind: fixture }
  RObs1: { kind: fixture }
  RObs2: { kind: fixture }
  RKill: { kind: fixture }
  RObs3: { kind: fixture }
  RObs3h: { kind: fixture }
  RF1: { kind: fixture }
  RF2: { kind: fixture }
  RFpost: { kind: fixture }
  RPostKill: { kind: fixture }
conditions:
  C: { kind: cheap }
  D: { kind: cheap }
  E: { kind: expensive, procedure: read_E }
  Pre1: { kind: cheap }
  Pre2: { kind: cheap }
  Post1: { kind: cheap }
  Post2: { kind: cheap }
  Obs1: { kind: cheap }
  Obs2: { kind: cheap }
  Obs3: { kind: cheap }
  Err1: { kind: cheap }
  Err2: { kind: cheap }
tasks:
  T1: { resource: R1 }
  T2: { resource: R2 }
  T3: { resource: R3 }
  T4: { resource: R4 }
  T5: { resource: R5 }
  T6: { resource: R6 }
  Tpre: { resource: RPre, pre: [ Pre1, Pre2 ] }
  TpreE: { resource: RPreE, pre: [ E ] }
  Tpost: { resource: RPost, post: [ Post1, Post2 ] }
  Tpost1: { resource: RPost1, post: [ Post1 ] }
  Tobs1:
    resource: RObs1
    observers: [ { condition: Obs1, type: 1, handler: Fix1 } ]
  Tobs2:
    resource: RObs2
    observers: [ { condition: Obs2, type: 2, handler: Recover2 } ]
  Tkill:
    resource: RKill
    observers: [ { condition: Obs2, type: 2 } ]
  Tobs3:
    resource: RObs3
    post: [ Post1 ]
    observers: [ { condition: Obs3, type: 3 } ]
  Tobs3h:
    resource: RObs3h
    observers: [ { condition: Obs3, type: 3, handler: Shutdown3 } ]
  F1: { resource: RF1, errors: [ Err1 ] }
  F2: { resource: RF2, errors: [ Err2 ] }
  Fpost: { resource: RFpost, post: [ Post1 ], errors: [ Err1 ] }
  TpostKill:
    resource: RPostKill
    post: [ Post1 ]
    observers: [ { condition: Obs2, type: 2, handler: Recover2 } ]
)";

/// The words of an output line sorted as format_outputs() sorts them.
std::string normalized(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  bool terminated = false;
  for (std::string word; in >> word;) {
    if (word == "TERMINATED") {
      terminated = true;
    } else {
      words.push_back(word);
    }
  }
  std::sort(words.begin(), words.end());
  if (terminated) words.push_back("TERMINATED");
  std::string out;
  for (const std::string& word : words) out += (out.empty() ? "" : " ") + word;
  return out;
}

std::string script_text(const Script& script) {
  std::string text;
  for (const Instant& instant : script) text += "  {\"" + instant.inputs + "\", \"" + instant.outputs + "\"}\n";
  return text;
}

/// Compiles `plan` with `spec` and runs `script` on every in-process engine.
void expect_script(const std::string& plan, const Script& script, const std::string& spec = kSpec) {
  SCOPED_TRACE(plan);
  for (std::size_t i = 0; i + 1 < script.size(); ++i) {
    ASSERT_EQ(normalized(script[i].outputs).find("TERMINATED"), std::string::npos)
        << "malformed script: TERMINATED before its last row";
  }
  const auto app = testing::compile_app(plan, spec, "semantics");
  ASSERT_TRUE(app->netlist) << app->errors;
  std::string lines;
  for (const Instant& instant : script) lines += instant.inputs + "\n";
  const FileId file = app->sources.add_file("script.trace", lines);
  const auto trace = read_trace(app->program, app->sources, file, *app->diags);
  ASSERT_TRUE(trace) << app->errors;
  ASSERT_EQ(trace->size(), script.size());

  std::string explore_error;
  const std::optional<ExplicitAutomaton> automaton = testing::explore(*app, {}, &explore_error);
  ASSERT_TRUE(automaton) << explore_error;

  KirInterpreter interpreter(app->program);
  NetlistSimulator circuit(app->program, *app->netlist);
  AutomatonEngine explicit_automaton(app->program, *automaton);
  const std::vector<std::pair<std::string, ReactiveEngine*>> engines = {
      {"interp", &interpreter}, {"circuit", &circuit}, {"automaton", &explicit_automaton}};
  for (const auto& [name, engine] : engines) {
    engine->reset();
    std::string got_script;
    bool differs = false;
    for (std::size_t i = 0; i < script.size(); ++i) {
      const InstantOutput out = engine->react((*trace)[i].input);
      if (engine == &interpreter) {
        ASSERT_EQ(interpreter.error(), "") << "instant " << i;
      }
      const std::string got = format_outputs(app->program, out);
      got_script += "  {\"" + script[i].inputs + "\", \"" + got + "\"}\n";
      if (got != normalized(script[i].outputs)) differs = true;
    }
    EXPECT_FALSE(differs) << "engine " << name << "\nexpected:\n"
                          << script_text(script) << "got:\n"
                          << got_script;
  }
}

std::string read_plan(const std::string& relative) {
  return testing::read_text(testing::source_dir() + "/" + relative);
}

// =============================================================================
// §3.4.1 / §3.5.3: environment-independent primitives
// =============================================================================

// §3.4.1 "The plans in the list are to be executed one immediately after the other,
// in the order of the list".
TEST(Seq, RunsThePlansOneImmediatelyAfterTheOther) {
  expect_script("SEQ( T1 , T2 , T3 ) . END.", {
                                                  {"", "START_T1"},
                                                  {"DONE_T1", "START_T2"},
                                                  {"", ""},
                                                  {"DONE_T2", "START_T3"},
                                                  {"DONE_T3", "TERMINATED"},
                                              });
}

// docs/semantics.md "Robot-tasks take time" (and the reference traces' convention):
// a termination reported in the instant a task starts, or while it is not running,
// has no effect.
TEST(Seq, ADoneInTheInstantATaskStartsHasNoEffect) {
  expect_script("SEQ( T1 , T2 ) . END.", {
                                             {"DONE_T2", "START_T1"},
                                             {"DONE_T1 DONE_T2", "START_T2"},
                                             {"", ""},
                                             {"DONE_T2", "TERMINATED"},
                                         });
}

// §3.4.1 NOTHING "does nothing and takes no time".
TEST(Nothing, TakesNoTime) {
  expect_script("NOTHING . END.", {{"", "TERMINATED"}});
  expect_script("SEQ( NOTHING , T1 , NOTHING ) . END.", {
                                                            {"", "START_T1"},
                                                            {"DONE_T1", "TERMINATED"},
                                                        });
}

// §3.4.1 "The plans in the list all start at the beginning of the construct, which
// ends with the latest terminating plan".
TEST(Par, AllStartAtTheBeginningAndItEndsWithTheLatest) {
  expect_script("PAR( T1 , T2 , T3 ) . END.", {
                                                  {"", "START_T1 START_T2 START_T3"},
                                                  {"DONE_T2", ""},
                                                  {"", ""},
                                                  {"DONE_T1 DONE_T3", "TERMINATED"},
                                              });
}

// §3.3.3 "The cascade form behaves like a parallel construct".
TEST(Cascade, BehavesLikeAParallelConstruct) {
  expect_script("PLAN A : SEQ( T1 , T2 ) . PLAN B : T3 . CASCADE( A , B ) . END.", {
                                                                                       {"", "START_T1 START_T3"},
                                                                                       {"DONE_T1", "START_T2"},
                                                                                       {"DONE_T3", ""},
                                                                                       {"DONE_T2", "TERMINATED"},
                                                                                   });
}

// §3.4.1 "If it is true, the first plan is chosen, else the second one is";
// evaluated at once, on the last value received (false before the first one).
TEST(Cond, ChoosesABranchOnTheCurrentValue) {
  expect_script("COND( C , T1 , T2 ) . END.", {
                                                  {"VAL_C=1", "START_T1"},
                                                  {"DONE_T1", "TERMINATED"},
                                              });
  expect_script("COND( C , T1 , T2 ) . END.", {
                                                  {"", "START_T2"},
                                                  {"VAL_C=1", ""},
                                                  {"DONE_T2", "TERMINATED"},
                                              });
  expect_script("COND( NOT C , T1 , T2 ) . END.", {
                                                      {"VAL_C=0", "START_T1"},
                                                      {"DONE_T1", "TERMINATED"},
                                                  });
  // The value is remembered: evaluated later, it is the last one received.
  expect_script("SEQ( T3 , COND( C , T1 , T2 ) ) . END.", {
                                                              {"VAL_C=1", "START_T3"},
                                                              {"", ""},
                                                              {"DONE_T3", "START_T1"},
                                                              {"DONE_T1", "TERMINATED"},
                                                          });
}

// §3.4.1 AS-LONG-AS "they are started together and the termination of the plan
// causes that of the tasks, and of the construct".
TEST(AsLongAs, ThePlanEndingKillsTheTasksAndEndsTheConstruct) {
  expect_script("AS-LONG-AS( SEQ( T1 , T2 ) , T3 , T4 ) . END.", {
                                                                     {"", "START_T1 START_T3 START_T4"},
                                                                     {"DONE_T3", ""},
                                                                     {"DONE_T1", "START_T2"},
                                                                     {"DONE_T2", "KILL_T4 TERMINATED"},
                                                                 });
}

// =============================================================================
// §3.4.2 / §3.5.3: reaction primitives
// =============================================================================

// §3.4.2 UNTIL "The tasks are executed until the condition is encountered in the
// environment" (§3.5.3: the waiting's end exits the trap and kills the tasks).
TEST(Until, TheConditionKillsTheTasksAndEndsTheConstruct) {
  expect_script("UNTIL( C , T1 , T2 ) . END.", {
                                                   {"", "START_T1 START_T2"},
                                                   {"DONE_T1", ""},
                                                   {"VAL_C=1", "KILL_T2 TERMINATED"},
                                               });
}

// §3.5.3: only the waiting ends UNTIL (docs/semantics.md): tasks that end first do
// not end the construct.
TEST(Until, EndsOnlyOnItsCondition) {
  expect_script("UNTIL( C , T1 ) . END.", {
                                              {"", "START_T1"},
                                              {"DONE_T1", ""},
                                              {"VAL_C=0", ""},
                                              {"VAL_C=1", "TERMINATED"},
                                          });
}

// §3.4.2 WHEN "The condition is awaited to become true ..., and as soon as it is
// true, the plan is executed in reaction. The termination of the plan is the
// termination of the rule."
TEST(When, AwaitsTheConditionThenRunsTheReaction) {
  expect_script("WHEN( C , T1 ) . END.", {
                                             {"", ""},
                                             {"VAL_C=0", ""},
                                             {"VAL_C=1", "START_T1"},
                                             {"VAL_C=0", ""},
                                             {"DONE_T1", "TERMINATED"},
                                         });
}

// §3.5.2 waiting: the current value is tested when the waiting begins (a level, not
// an edge); a condition reads false before its first value, so NOT C holds.
TEST(When, TheConditionIsALevel) {
  expect_script("SEQ( T2 , WHEN( C , T1 ) ) . END.", {
                                                         {"", "START_T2"},
                                                         {"VAL_C=1", ""},
                                                         {"DONE_T2", "START_T1"},
                                                         {"DONE_T1", "TERMINATED"},
                                                     });
  expect_script("WHEN( NOT C , T1 ) . END.", {
                                                 {"", "START_T1"},
                                                 {"DONE_T1", "TERMINATED"},
                                             });
  expect_script("WHEN( C , T1 ) . END.", {{"VAL_C=1", "START_T1"}, {"DONE_T1", "TERMINATED"}});
}

// §3.5.3 WHEN: "When received during the waiting for the condition, the signal
// STOP interrupts it, and the watching statement terminates by causing the exit of
// the trap": the rule ends, nothing fires, and the sequence goes on.
TEST(When, AStopDuringTheWaitingEndsTheRule) {
  expect_script("SEQ( WHEN( C , T1 ) , T2 ) . END.", {
                                                         {"", ""},
                                                         {"STOP", "START_T2"},
                                                         {"VAL_C=1", ""},
                                                         {"DONE_T2", "TERMINATED"},
                                                     });
}

// docs/semantics.md "Translation": the operator's STOP is latched (STOP_REQUESTED),
// so a rule reached after it ends at once, without firing (the report's pulse would
// be lost, and a WHENEVER reached later could then never be stopped).
TEST(When, ARuleReachedAfterTheStopEndsAtOnce) {
  expect_script("SEQ( T2 , WHEN( C , T1 ) , T3 ) . END.", {
                                                              {"", "START_T2"},
                                                              {"STOP", ""},
                                                              {"VAL_C=1 DONE_T2", "START_T3"},
                                                              {"DONE_T3", "TERMINATED"},
                                                          });
  expect_script("SEQ( T2 , WHENEVER( C , T1 ) ) . END.", {
                                                             {"", "START_T2"},
                                                             {"STOP", ""},
                                                             {"VAL_C=1 DONE_T2", "TERMINATED"},
                                                         });
}

// §3.5.3 WHEN: "the execution of a rule must be interruptible, except when the
// reaction plan is executing".
TEST(When, AStopDoesNotInterruptAFiredReaction) {
  expect_script("WHEN( C , T1 ) . END.", {
                                             {"VAL_C=1", "START_T1"},
                                             {"STOP", ""},
                                             {"", ""},
                                             {"DONE_T1", "TERMINATED"},
                                         });
}

// §3.4.2 WHENEVER "corresponds to an endless iteration on a simple rule": it fires
// at each occurrence; a new waiting begins in the instant the reaction ends, and as
// the waiting tests a level, a condition still true fires again at once.
TEST(Whenever, FiresAtEachOccurrence) {
  expect_script("WHENEVER( C , T1 ) . END.", {
                                                 {"", ""},
                                                 {"VAL_C=1", "START_T1"},
                                                 {"VAL_C=0", ""},
                                                 {"DONE_T1", ""},
                                                 {"VAL_C=1", "START_T1"},
                                                 {"DONE_T1", "START_T1"},
                                                 {"VAL_C=0", ""},
                                                 {"DONE_T1", ""},
                                                 {"", ""},
                                             });
}

// §3.5.3 WHENEVER: "It must be interruptible, but only between executions of the
// reaction plan": a STOP while the reaction runs lets it end, then no new reaction
// fires (C is still true).
TEST(Whenever, DoesNotInterruptARunningReactionWhenStopped) {
  expect_script("WHENEVER( C , T1 ) . END.", {
                                                 {"VAL_C=1", "START_T1"},
                                                 {"STOP", ""},
                                                 {"", ""},
                                                 {"DONE_T1", "TERMINATED"},
                                             });
  // Between reactions, the STOP ends it at once.
  expect_script("WHENEVER( C , T1 ) . END.", {
                                                 {"VAL_C=1", "START_T1"},
                                                 {"VAL_C=0 DONE_T1", ""},
                                                 {"STOP", "TERMINATED"},
                                             });
}

// §3.4.2 ASSOC "If a reaction is busy being executed when the plan terminates, then
// the ASSOC construct terminates only when the reaction is terminated ... when the
// plan terminates, loops and rules that are waiting for their condition to become
// true are terminated by the construct".
TEST(Assoc, EndsOnlyAfterAFiredReactionEndsWhileWaitingRulesAreDropped) {
  expect_script("ASSOC( T1 , WHEN( C , T2 ) , WHEN( D , T3 ) ) . END.", {
                                                                            {"", "START_T1"},
                                                                            {"VAL_C=1", "START_T2"},
                                                                            {"DONE_T1", ""},
                                                                            {"VAL_D=1", ""},
                                                                            {"DONE_T2", "TERMINATED"},
                                                                        });
}

// §3.4.2 ASSOC: with no reaction busy, it ends with its plan; a reaction that has
// already ended does not hold it.
TEST(Assoc, EndsWithItsPlanWhenNoReactionIsBusy) {
  expect_script("ASSOC( T1 , WHEN( C , T2 ) ) . END.", {
                                                           {"", "START_T1"},
                                                           {"DONE_T1", "TERMINATED"},
                                                       });
  expect_script("ASSOC( T1 , WHEN( C , T2 ) ) . END.", {
                                                           {"", "START_T1"},
                                                           {"VAL_C=1", "START_T2"},
                                                           {"DONE_T2", ""},
                                                           {"DONE_T1", "TERMINATED"},
                                                       });
}

// §3.5.3 ASSOC: "Once the STOP signal is emitted ... no condition is awaited
// anymore, and none of the reactions will be fired": a condition arriving in the
// very instant the plan ends fires nothing (a construct that ends starts nothing in
// its last instant).
TEST(Assoc, AConditionInTheInstantThePlanEndsFiresNothing) {
  expect_script("ASSOC( T1 , WHEN( C , T2 ) ) . END.", {
                                                           {"", "START_T1"},
                                                           {"DONE_T1 VAL_C=1", "TERMINATED"},
                                                       });
}

// §3.4.2 / §3.5.3: a WHENEVER in an ASSOC is not interrupted while its reaction
// runs, and does not fire again once stopped, although C is still true.
TEST(Assoc, AWheneverFinishesItsReactionAndDoesNotFireAgain) {
  expect_script("ASSOC( T1 , WHENEVER( C , T2 ) ) . END.", {
                                                               {"", "START_T1"},
                                                               {"VAL_C=1", "START_T2"},
                                                               {"DONE_T2", "START_T2"},
                                                               {"DONE_T1", ""},
                                                               {"DONE_T2", "TERMINATED"},
                                                           });
}

// §3.4.2 UNTIL-R "The set of loops-or-rules is active ... until the condition is met
// ... As in the ASSOC construct, if a reaction is then busy, it is not interrupted."
TEST(UntilR, ABusyReactionIsNotInterrupted) {
  expect_script("UNTIL-R( C , WHENEVER( D , T1 ) ) . END.", {
                                                                {"", ""},
                                                                {"VAL_D=1", "START_T1"},
                                                                {"VAL_C=1", ""},
                                                                {"DONE_T1", "TERMINATED"},
                                                            });
  // Rules that have ended do not end the construct: the condition does.
  expect_script("UNTIL-R( C , WHEN( D , T1 ) ) . END.", {
                                                            {"VAL_D=1", "START_T1"},
                                                            {"DONE_T1", ""},
                                                            {"VAL_C=1", "TERMINATED"},
                                                        });
}

// =============================================================================
// §3.4.1 / §3.5.3: LOOP
// =============================================================================

// §3.5.3 LOOP: "the plan in the loop is not interrupted: exiting the loop is
// possible only at the beginning of an iteration".
TEST(Loop, LeavesOnlyAtTheStartOfAnIteration) {
  expect_script("ASSOC( T1 , LOOP( SEQ( T2 , T3 ) ) ) . END.", {
                                                                   {"", "START_T1 START_T2"},
                                                                   {"DONE_T2", "START_T3"},
                                                                   {"DONE_T3", "START_T2"},
                                                                   {"DONE_T1", ""},
                                                                   {"DONE_T2", "START_T3"},
                                                                   {"DONE_T3", "TERMINATED"},
                                                               });
}

// §3.4.1 LOOP: its termination "has to be determined from outside, either through
// the user interface" (the STOP input, §3.5.1) ...; a STOP in the instant an
// iteration would start ends the loop then.
TEST(Loop, TheOperatorsStopEndsItAtTheNextIteration) {
  expect_script("LOOP( T1 ) . END.", {
                                         {"", "START_T1"},
                                         {"DONE_T1", "START_T1"},
                                         {"STOP", ""},
                                         {"", ""},
                                         {"DONE_T1", "TERMINATED"},
                                     });
  expect_script("LOOP( T1 ) . END.", {
                                         {"", "START_T1"},
                                         {"DONE_T1 STOP", "TERMINATED"},
                                     });
}

// §3.5.3 "a conditional iteration can be written: UNTIL-R( condition, LOOP( plan ) )
// where the execution of the plan will be repeated until the condition is met".
TEST(Loop, UntilROfALoopIsAConditionalIteration) {
  expect_script("UNTIL-R( C , LOOP( SEQ( T1 , T2 ) ) ) . END.", {
                                                                    {"VAL_C=0", "START_T1"},
                                                                    {"DONE_T1", "START_T2"},
                                                                    {"DONE_T2", "START_T1"},
                                                                    {"VAL_C=1", ""},
                                                                    {"DONE_T1", "START_T2"},
                                                                    {"DONE_T2", "TERMINATED"},
                                                                });
  // The condition is tested before the first iteration too.
  expect_script("UNTIL-R( C , LOOP( SEQ( T1 , T2 ) ) ) . END.", {{"VAL_C=1", "TERMINATED"}});
  // Met in the instant an iteration ends: no new iteration starts.
  expect_script("UNTIL-R( C , LOOP( SEQ( T1 , T2 ) ) ) . END.", {
                                                                    {"", "START_T1"},
                                                                    {"DONE_T1", "START_T2"},
                                                                    {"DONE_T2 VAL_C=1", "TERMINATED"},
                                                                });
}

// =============================================================================
// §3.4.3 / §3.5.3: precedence points
// =============================================================================

const char* const kBlockPlan =
    "PRECED p . PAR( SEQ( T1 , UNBLOCK( p ) , T3 ) , SEQ( T2 , BLOCK( p ) , T4 ) ) . END.";

// §3.4.3 BLOCK "is a blocking statement, waiting until some parallel branch of the
// plan executes the UNBLOCK construct on the same precedence point".
TEST(Precedence, BlockBeforeUnblockWaits) {
  expect_script(kBlockPlan, {
                                {"", "START_T1 START_T2"},
                                {"DONE_T2", ""},
                                {"", ""},
                                {"DONE_T1", "START_T3 START_T4"},
                                {"DONE_T3 DONE_T4", "TERMINATED"},
                            });
}

// §3.4.3 "However, if this has been done before already, then the BLOCK statement,
// being immediately released, is not blocking".
TEST(Precedence, BlockAfterUnblockPassesAtOnce) {
  expect_script(kBlockPlan, {
                                {"", "START_T1 START_T2"},
                                {"DONE_T1", "START_T3"},
                                {"", ""},
                                {"DONE_T2", "START_T4"},
                                {"DONE_T3 DONE_T4", "TERMINATED"},
                            });
  expect_script(kBlockPlan, {
                                {"", "START_T1 START_T2"},
                                {"DONE_T1 DONE_T2", "START_T3 START_T4"},
                                {"DONE_T3 DONE_T4", "TERMINATED"},
                            });
}

// §3.4.3 UNBLOCK: "releasing all the other branches blocked on the same precedence
// point".
TEST(Precedence, UnblockReleasesEveryBlockedBranch) {
  expect_script("PRECED p . PAR( SEQ( T1 , UNBLOCK( p ) ) , SEQ( BLOCK( p ) , T2 ) , SEQ( BLOCK( p ) , T3 ) ) . END.",
                {
                    {"", "START_T1"},
                    {"DONE_T1", "START_T2 START_T3"},
                    {"DONE_T2 DONE_T3", "TERMINATED"},
                });
}

// §3.4.3 "Making a Rendez-Vous then consists in crossing two precedence
// relationships": P2 and P4 start together, after both P1 and P3.
TEST(Precedence, TheRendezVous) {
  const std::string plan =
      "PRECED p1 . PRECED p2 . PAR( SEQ( T1 , BLOCK( p1 ) , UNBLOCK( p2 ) , T2 ) ,"
      " SEQ( T3 , UNBLOCK( p1 ) , BLOCK( p2 ) , T4 ) ) . END.";
  expect_script(plan, {
                          {"", "START_T1 START_T3"},
                          {"DONE_T1", ""},
                          {"", ""},
                          {"DONE_T3", "START_T2 START_T4"},
                          {"DONE_T2 DONE_T4", "TERMINATED"},
                      });
  expect_script(plan, {
                          {"", "START_T1 START_T3"},
                          {"DONE_T3", ""},
                          {"DONE_T1", "START_T2 START_T4"},
                          {"DONE_T4", ""},
                          {"DONE_T2", "TERMINATED"},
                      });
}

// docs/semantics.md "Translation": a point lives at the smallest construct holding
// its uses, so in a loop body each iteration has its own point. A release nobody
// used in one iteration (the BLOCK was not reached: C false) does not let the next
// iteration's BLOCK pass before that iteration's UNBLOCK.
TEST(Precedence, EachIterationOfALoopHasItsOwnPoint) {
  expect_script("PRECED p . LOOP( PAR( SEQ( T1 , UNBLOCK( p ) ) , SEQ( T2 , COND( C , BLOCK( p ) , NOTHING ) , T3 ) ) ) . END.",
                {
                    {"", "START_T1 START_T2"},
                    {"DONE_T1", ""},
                    {"DONE_T2", "START_T3"},
                    {"DONE_T3 VAL_C=1", "START_T1 START_T2"},
                    {"DONE_T2", ""},
                    {"DONE_T1", "START_T3"},
                    {"DONE_T3", "START_T1 START_T2"},
                });
}

// §3.5.3 "using a SEQ construct, or programming the sequence with precedence points
// produces the same automaton": trace-equivalent (the same automaton up to
// behaviourally equivalent states).
TEST(Precedence, ASequenceAndTheSameOrderByPrecedencePointsAreTraceEquivalent) {
  const auto seq = testing::compile_app("SEQ( T1 , T2 , T3 ) . END.", kSpec, "seq");
  const auto points = testing::compile_app(
      "PRECED a . PRECED b . PAR( SEQ( T1 , UNBLOCK( a ) ) , SEQ( BLOCK( a ) , T2 , UNBLOCK( b ) ) ,"
      " SEQ( BLOCK( b ) , T3 ) ) . END.",
      kSpec, "points");
  const auto swapped = testing::compile_app(
      "PRECED a . PRECED b . PAR( SEQ( T1 , UNBLOCK( a ) ) , SEQ( BLOCK( b ) , T2 ) ,"
      " SEQ( BLOCK( a ) , T3 , UNBLOCK( b ) ) ) . END.",
      kSpec, "swapped");
  ASSERT_TRUE(seq->netlist && points->netlist && swapped->netlist) << seq->errors << points->errors << swapped->errors;
  const auto a = testing::explore(*seq);
  const auto b = testing::explore(*points);
  const auto c = testing::explore(*swapped);
  ASSERT_TRUE(a && b && c);
  std::string why;
  EXPECT_TRUE(automata_trace_equivalent(seq->program, *a, points->program, *b, &why)) << why;
  EXPECT_EQ(minimize_automaton(*a).states.size(), minimize_automaton(*b).states.size());
  // The test can fail: the order T1, T3, T2 is another behaviour.
  EXPECT_FALSE(automata_trace_equivalent(seq->program, *a, swapped->program, *c, &why));
}

// =============================================================================
// §2.2.6 / §3.5.2: robot-tasks
// =============================================================================

// §2.2.6 "a task can not be started until all the pre-conditions of the system are
// satisfied"; §3.5.2 they are awaited in parallel, each as a level.
TEST(RobotTask, PreConditionsAreAwaitedBeforeTheControlStarts) {
  expect_script("Tpre . END.", {
                                   {"", ""},
                                   {"VAL_Pre1=1", ""},
                                   {"VAL_Pre2=1", "START_Tpre"},
                                   {"DONE_Tpre", "TERMINATED"},
                               });
  expect_script("Tpre . END.", {
                                   {"VAL_Pre1=1 VAL_Pre2=1", "START_Tpre"},
                                   {"DONE_Tpre", "TERMINATED"},
                               });
  // Each wait ends when its condition is met (§3.5.2: [<waiting(pre1)> ||
  // <waiting(pre2)>]): they need not hold in the same instant.
  expect_script("Tpre . END.", {
                                   {"VAL_Pre1=1", ""},
                                   {"VAL_Pre1=0", ""},
                                   {"VAL_Pre2=1", "START_Tpre"},
                                   {"DONE_Tpre", "TERMINATED"},
                               });
}

// §2.2.6 "the task is stopped when the target point is reached" and docs/design-rules.md: a task
// with post-conditions ends when they hold, its control call is then killed.
TEST(RobotTask, PostConditionsEndTheTaskAndKillItsControl) {
  expect_script("SEQ( Tpost , T1 ) . END.", {
                                                {"", "START_Tpost"},
                                                {"VAL_Post1=1", ""},
                                                {"DONE_Tpost", ""},
                                                {"VAL_Post2=1", "START_T1"},
                                                {"DONE_T1", "TERMINATED"},
                                            });
  expect_script("SEQ( Tpost , T1 ) . END.", {
                                                {"", "START_Tpost"},
                                                {"VAL_Post1=1 VAL_Post2=1", "KILL_Tpost START_T1"},
                                                {"DONE_T1", "TERMINATED"},
                                            });
  // docs/semantics.md "Robot-tasks take time": post-conditions already true are
  // seen from the instant after the start.
  expect_script("SEQ( Tpost , T1 ) . END.", {
                                                {"VAL_Post1=1 VAL_Post2=1", "START_Tpost"},
                                                {"", "KILL_Tpost START_T1"},
                                                {"DONE_T1", "TERMINATED"},
                                            });
}

// §2.2.6 type 1: "the failure ... requires an adequate processing performed without
// interrupting the task"; the skeleton's `loop <waiting(OBS1)>; exec PROCESSING1`
// runs it at each occurrence. The task's end ends its processing too.
TEST(RobotTask, ATypeOneObserverRunsItsHandlerWithoutStoppingTheTask) {
  expect_script("SEQ( Tobs1 , T1 ) . END.", {
                                                {"", "START_Tobs1"},
                                                {"VAL_Obs1=1", "START_Fix1"},
                                                {"VAL_Obs1=0 DONE_Fix1", ""},
                                                {"VAL_Obs1=1", "START_Fix1"},
                                                {"VAL_Obs1=0", ""},
                                                {"DONE_Tobs1", "KILL_Fix1 START_T1"},
                                                {"DONE_T1", "TERMINATED"},
                                            });
}

// §2.2.6 type 2: "Upon reception of a critical signal, the task must be killed and
// instead another one must be executed" (the handler, then the plan goes on).
TEST(RobotTask, ATypeTwoObserverKillsTheTask) {
  expect_script("SEQ( Tobs2 , T1 ) . END.", {
                                                {"", "START_Tobs2"},
                                                {"VAL_Obs2=1", "KILL_Tobs2 START_Recover2"},
                                                {"DONE_Recover2", "START_T1"},
                                                {"DONE_T1", "TERMINATED"},
                                            });
  expect_script("SEQ( Tkill , T1 ) . END.", {
                                                {"", "START_Tkill"},
                                                {"VAL_Obs2=1", "KILL_Tkill START_T1"},
                                                {"DONE_T1", "TERMINATED"},
                                            });
}

// §2.2.6 type 3: "the detected error is critical for the execution of the whole
// application"; §3.6.1 "the whole application is stopped, and the control is given
// to the operator" (output ERROR, §3.6.4).
TEST(RobotTask, ATypeThreeObserverStopsTheApplication) {
  expect_script("SEQ( PAR( Tobs3 , T1 ) , T2 ) . END.", {
                                                            {"", "START_Tobs3 START_T1"},
                                                            {"VAL_Obs3=1", "ERROR KILL_Tobs3 KILL_T1 TERMINATED"},
                                                        });
  // docs/semantics.md: in the same instant as its post-condition, type 3 wins.
  expect_script("SEQ( Tobs3 , T2 ) . END.", {
                                                {"", "START_Tobs3"},
                                                {"VAL_Obs3=1 VAL_Post1=1", "ERROR KILL_Tobs3 TERMINATED"},
                                            });
  expect_script("SEQ( Tobs3 , T2 ) . END.", {
                                                {"", "START_Tobs3"},
                                                {"VAL_Post1=1", "KILL_Tobs3 START_T2"},
                                                {"VAL_Obs3=1", ""},
                                                {"DONE_T2", "TERMINATED"},
                                            });
}

// docs/semantics.md "Priorities in one instant": post-conditions met together with a
// type-2 observer end the task normally (no recovery for a task that reached its
// goal); an error condition met together with the post-conditions is still raised.
TEST(RobotTask, PrioritiesBetweenPostConditionsTypeTwoAndErrors) {
  expect_script("SEQ( TpostKill , T1 ) . END.", {
                                                    {"", "START_TpostKill"},
                                                    {"VAL_Post1=1 VAL_Obs2=1", "KILL_TpostKill START_T1"},
                                                    {"DONE_T1", "TERMINATED"},
                                                });
  expect_script("SEQ( STRONG-ERROR( Fpost , T2 ) , T1 ) . END.", {
                                                                     {"", "START_Fpost"},
                                                                     {"VAL_Post1=1 VAL_Err1=1", "KILL_Fpost START_T2"},
                                                                     {"DONE_T2", "START_T1"},
                                                                     {"DONE_T1", "TERMINATED"},
                                                                 });
}

// §2.2.6 type 3 with a processing: "a controlled system shutdown must be performed";
// the whole application is stopped at once (every other task killed), then the
// processing runs, then the application ends with ERROR.
TEST(RobotTask, ATypeThreeHandlerRunsAfterTheWholeApplicationIsStopped) {
  expect_script("SEQ( PAR( Tobs3h , SEQ( T1 , T3 ) ) , T2 ) . END.",
                {
                    {"", "START_Tobs3h START_T1"},
                    {"VAL_Obs3=1", "KILL_Tobs3h KILL_T1 START_Shutdown3"},
                    {"DONE_T1", ""},
                    {"DONE_Shutdown3", "ERROR TERMINATED"},
                });
  // It is not an error of the plan: a STRONG-ERROR around it does not catch it.
  expect_script("STRONG-ERROR( PAR( Tobs3h , T1 ) , T2 ) . END.", {
                                                                      {"", "START_Tobs3h START_T1"},
                                                                      {"VAL_Obs3=1", "KILL_Tobs3h KILL_T1 START_Shutdown3"},
                                                                      {"DONE_Shutdown3", "ERROR TERMINATED"},
                                                                  });
  // docs/semantics.md: in the same instant as a fatal error, the processing still runs.
  expect_script("PAR( Tobs3h , FATAL-ERROR( F1 ) ) . END.", {
                                                                {"", "START_Tobs3h START_F1"},
                                                                {"VAL_Obs3=1 VAL_Err1=1", "KILL_Tobs3h KILL_F1 START_Shutdown3"},
                                                                {"DONE_Shutdown3", "ERROR TERMINATED"},
                                                            });
}

// §3.5.2 "In the case of a condition acquired by a sensor driven by a procedure
// sensor_function": the waiting execs the procedure and ends on a true value
// (`every VAL_condition`: the next value), killing the procedure.
TEST(ExpensiveCondition, AWaitingStartsItsSensorProcedure) {
  expect_script("WHEN( E , T1 ) . END.", {
                                             {"", "START_read_E"},
                                             {"VAL_E=0", ""},
                                             {"VAL_E=1", "KILL_read_E START_T1"},
                                             {"DONE_T1", "TERMINATED"},
                                         });
  // A procedure that reports its end first is not killed.
  expect_script("WHEN( E , T1 ) . END.", {
                                             {"", "START_read_E"},
                                             {"DONE_read_E", ""},
                                             {"VAL_E=1", "START_T1"},
                                             {"DONE_T1", "TERMINATED"},
                                         });
  // Pre-conditions are waitings too (§2.2.6 "through the activation of an
  // observation task").
  expect_script("TpreE . END.", {
                                    {"", "START_read_E"},
                                    {"VAL_E=1", "KILL_read_E START_TpreE"},
                                    {"DONE_TpreE", "TERMINATED"},
                                });
}

// §3.5.2 evaluation: `do exec sensor_function watching VAL_condition; if ...`.
TEST(ExpensiveCondition, AnEvaluationStartsItsSensorProcedureAndTakesItsValue) {
  expect_script("COND( E , T1 , T2 ) . END.", {
                                                  {"VAL_E=1", "START_read_E"},
                                                  {"VAL_E=0", "KILL_read_E START_T2"},
                                                  {"DONE_T2", "TERMINATED"},
                                              });
}

// §3.4.2 ASSOC drops a waiting rule: its sensor procedure is killed with it.
TEST(ExpensiveCondition, ADroppedWaitingKillsItsSensorProcedure) {
  expect_script("ASSOC( T1 , WHEN( E , T2 ) ) . END.", {
                                                           {"", "START_T1 START_read_E"},
                                                           {"DONE_T1", "KILL_read_E TERMINATED"},
                                                       });
}

// =============================================================================
// A construct that ends starts nothing in its last instant (kir.hpp: an exec entered
// and preempted in the same instant is neither started nor killed).
// =============================================================================

TEST(LastInstant, AConstructThatEndsStartsNothing) {
  // AS-LONG-AS of an instantaneous plan: its tasks never start.
  expect_script("AS-LONG-AS( NOTHING , T1 , T2 ) . END.", {{"", "TERMINATED"}});
  // UNTIL whose condition already holds.
  expect_script("UNTIL( C , T1 ) . END.", {{"VAL_C=1", "TERMINATED"}});
  // STRONG-ERROR's processing is not started when the plan ends normally.
  expect_script("STRONG-ERROR( T1 , T2 ) . END.", {{"", "START_T1"}, {"DONE_T1", "TERMINATED"}});
}

// A task killed and entered again in the same instant is both killed and started.
TEST(LastInstant, ATaskKilledAndRestartedInOneInstantIsKilledThenStarted) {
  expect_script("LOOP( Tpost1 ) . END.", {
                                             {"", "START_Tpost1"},
                                             {"VAL_Post1=1", "KILL_Tpost1 START_Tpost1"},
                                             {"VAL_Post1=0", ""},
                                             {"STOP", ""},
                                             {"VAL_Post1=1", "KILL_Tpost1 TERMINATED"},
                                         });
}

// =============================================================================
// §3.6: errors
// =============================================================================

// §3.6.2 STRONG-ERROR: "in case of strong error occurrence in it, aborting it, and
// executing immediately in sequence the processing-plan ... which then terminates
// the STRONG-ERROR construct. If no error occurs, then only the plan is executed".
TEST(StrongError, AbortsItsPlanAndRunsTheProcessing) {
  const std::string plan = "SEQ( STRONG-ERROR( PAR( F1 , T2 ) , T3 ) , T4 ) . END.";
  expect_script(plan, {
                          {"", "START_F1 START_T2"},
                          {"VAL_Err1=1", "KILL_F1 KILL_T2 START_T3"},
                          {"DONE_T3", "START_T4"},
                          {"DONE_T4", "TERMINATED"},
                      });
  expect_script(plan, {
                          {"", "START_F1 START_T2"},
                          {"DONE_F1", ""},
                          {"VAL_Err1=1 DONE_T2", "START_T4"},
                          {"DONE_T4", "TERMINATED"},
                      });
  // docs/semantics.md "Robot-tasks take time": an error condition is watched from
  // the instant after the start.
  expect_script(plan, {
                          {"VAL_Err1=1", "START_F1 START_T2"},
                          {"", "KILL_F1 KILL_T2 START_T3"},
                          {"DONE_T3", "START_T4"},
                          {"DONE_T4", "TERMINATED"},
                      });
}

// §3.6.2 WEAK-ERROR: "the robot task, from where the error signal was issued, is
// aborted, and the execution of the plan continues in sequence"; it is the default
// mode of the top level. No ERROR is emitted.
TEST(WeakError, AbsorbsTheErrorTheTaskIsAbortedThePlanGoesOn) {
  expect_script("SEQ( WEAK-ERROR( SEQ( F1 , T2 ) ) , T3 ) . END.", {
                                                                       {"", "START_F1"},
                                                                       {"VAL_Err1=1", "KILL_F1 START_T2"},
                                                                       {"DONE_T2", "START_T3"},
                                                                       {"DONE_T3", "TERMINATED"},
                                                                   });
  expect_script("SEQ( F1 , T2 ) . END.", {
                                             {"", "START_F1"},
                                             {"VAL_Err1=1", "KILL_F1 START_T2"},
                                             {"DONE_T2", "TERMINATED"},
                                         });
  // "it will be invisible outside the WEAK-ERROR construct": STRONG-ERROR above does
  // not run its processing.
  expect_script("STRONG-ERROR( SEQ( WEAK-ERROR( F1 ) , T1 ) , T2 ) . END.", {
                                                                                {"", "START_F1"},
                                                                                {"VAL_Err1=1", "KILL_F1 START_T1"},
                                                                                {"DONE_T1", "TERMINATED"},
                                                                            });
}

// §3.6.2 FATAL-ERROR: "transforming an error emitted in the plan, into a global error
// signal that will not be absorbed ... interrupting and aborting the global
// application"; §3.6.4 the top level then emits ERROR.
TEST(FatalError, BreaksThroughWeakAndStrongAndEmitsError) {
  expect_script("STRONG-ERROR( WEAK-ERROR( PAR( FATAL-ERROR( F1 ) , T2 ) ) , T3 ) . END.",
                {
                    {"", "START_F1 START_T2"},
                    {"VAL_Err1=1", "ERROR KILL_F1 KILL_T2 TERMINATED"},
                });
  // No error: the plan is executed normally.
  expect_script("SEQ( FATAL-ERROR( F1 ) , T1 ) . END.", {
                                                            {"", "START_F1"},
                                                            {"DONE_F1", "START_T1"},
                                                            {"DONE_T1", "TERMINATED"},
                                                        });
}

// §3.6.3 "In a sequence, in case of error occurrence in the sub-plan Pi": STRONG-ERROR
// "aborting its execution, executing an associated processing plan Ti, and proceeding
// in sequence to Pi+1"; FATAL-ERROR "aborting the whole application, aborting Pi and
// withdrawing all subsequent sub-plans".
TEST(ErrorExamples, InASequence) {
  const std::string spec = read_plan("plans/errors363/tasks.yaml");
  expect_script(read_plan("plans/errors363/seq_strong.tf"), {
                                                                {"", "START_P1"},
                                                                {"DONE_P1", "START_Pi"},
                                                                {"VAL_ErrPi=1", "KILL_Pi START_Ti"},
                                                                {"DONE_Ti", "START_Pnext"},
                                                                {"DONE_Pnext", "TERMINATED"},
                                                            },
                spec);
  expect_script(read_plan("plans/errors363/seq_fatal.tf"), {
                                                               {"", "START_P1"},
                                                               {"DONE_P1", "START_Pi"},
                                                               {"VAL_ErrPi=1", "ERROR KILL_Pi TERMINATED"},
                                                           },
                spec);
}

// §3.6.3 STRONG-ERROR( PAR( B1, B2, WEAK-ERROR( B3 ), B4 ), Pprocessing ): "if an error
// occurs in B1, B2 or B4, then Pprocessing is executed after all the branches are
// aborted; but errors from B3 are not taken into account"; FATAL-ERROR( ...,
// WEAK-ERROR( P ), ... ): "an error occurring in P is filtered out".
TEST(ErrorExamples, WeakErrorFiltersInsideStrongAndFatal) {
  const std::string spec = read_plan("plans/errors363/tasks.yaml");
  const std::string filter = read_plan("plans/errors363/strong_weak_filter.tf");
  expect_script(filter, {
                            {"", "START_B1 START_B2 START_B3 START_B4"},
                            {"VAL_ErrB3=1", "KILL_B3"},
                            {"VAL_ErrB2=1", "KILL_B1 KILL_B2 KILL_B4 START_Pprocessing"},
                            {"DONE_Pprocessing", "TERMINATED"},
                        },
                spec);
  expect_script(read_plan("plans/errors363/fatal_weak.tf"), {
                                                                {"", "START_P1"},
                                                                {"DONE_P1", "START_P"},
                                                                {"VAL_ErrP=1", "KILL_P START_Pnext"},
                                                                {"DONE_Pnext", "TERMINATED"},
                                                            },
                spec);
}

// §3.6.3, the last example (plans/errors363/nested.tf):
//   STRONG-ERROR( PAR( B1 , STRONG-ERROR( B2 , T2 ) ,
//                      WEAK-ERROR( SEQ( P1 , FATAL-ERROR( P2 ) , P3 ) ) , B4 ) , Pprocessing )
class NestedErrorExample : public ::testing::Test {
protected:
  void expect(const Script& script) {
    expect_script(read_plan("plans/errors363/nested.tf"), script, read_plan("plans/errors363/tasks.yaml"));
  }
  static constexpr const char* kStart = "START_B1 START_B2 START_B4 START_P1";
  static constexpr const char* kAllKilled = "KILL_B1 KILL_B2 KILL_B4 KILL_P1";
};

// "B1 or B4: then the plan Pprocessing is executed, after everything has been aborted
// in the PAR statement."
TEST_F(NestedErrorExample, AnErrorInB1RunsPprocessingAfterEverythingIsAborted) {
  expect({{"", kStart},
          {"VAL_ErrB1=1", std::string(kAllKilled) + " START_Pprocessing"},
          {"DONE_Pprocessing", "TERMINATED"}});
}

TEST_F(NestedErrorExample, AnErrorInB4RunsPprocessingAfterEverythingIsAborted) {
  expect({{"", kStart},
          {"DONE_P1", "START_P2"},
          {"VAL_ErrB4=1", "KILL_B1 KILL_B2 KILL_B4 KILL_P2 START_Pprocessing"},
          {"DONE_Pprocessing", "TERMINATED"}});
}

// "B2: then B2 is aborted and the processing T2 is executed; it is a local error
// processing: the other branches in the PAR statement proceed undisturbed".
TEST_F(NestedErrorExample, AnErrorInB2RunsT2AndTheOtherBranchesProceed) {
  expect({{"", kStart},
          {"VAL_ErrB2=1", "KILL_B2 START_T2"},
          {"DONE_B1 DONE_P1", "START_P2"},
          {"DONE_T2 DONE_P2", "START_P3"},
          {"DONE_B4", ""},
          {"DONE_P3", "TERMINATED"}});
}

// "P1 or P3: only the task from where the error comes is aborted, the sub-plan
// containing it is continued in sequence, the error is not propagated".
TEST_F(NestedErrorExample, AnErrorInP1AbortsOnlyP1AndTheSequenceGoesOn) {
  expect({{"", kStart},
          {"VAL_ErrP1=1", "KILL_P1 START_P2"},
          {"DONE_B1 DONE_B2 DONE_B4", ""},
          {"DONE_P2", "START_P3"},
          {"DONE_P3", "TERMINATED"}});
}

TEST_F(NestedErrorExample, AnErrorInP3AbortsOnlyP3) {
  expect({{"", kStart},
          {"DONE_P1", "START_P2"},
          {"DONE_P2", "START_P3"},
          {"VAL_ErrP3=1", "KILL_P3"},
          {"DONE_B1 DONE_B2", ""},
          {"DONE_B4", "TERMINATED"}});
}

// "P2: the whole application is aborted: the fatal error signal is propagated upto
// the top-level, it breaks through the WEAK-ERROR and STRONG-ERROR constructs."
TEST_F(NestedErrorExample, AnErrorInP2AbortsTheWholeApplication) {
  expect({{"", kStart},
          {"DONE_P1", "START_P2"},
          {"VAL_ErrP2=1", "ERROR KILL_B1 KILL_B2 KILL_B4 KILL_P2 TERMINATED"}});
}

// =============================================================================
// Nested uses
// =============================================================================

// §3.4.2 "there is no interruption of a reaction that has been fired": a rule inside
// a fired reaction is part of that reaction, so the ASSOC's end does not stop it
// (the report's Esterel code would let the ASSOC's STOP end it: the prose wins,
// docs/semantics.md).
TEST(Nested, ARuleInsideAFiredReactionIsNotStopped) {
  expect_script("ASSOC( T1 , WHEN( C , WHEN( D , T2 ) ) ) . END.", {
                                                                       {"", "START_T1"},
                                                                       {"VAL_C=1", ""},
                                                                       {"DONE_T1", ""},
                                                                       {"", ""},
                                                                       {"VAL_D=1", "START_T2"},
                                                                       {"DONE_T2", "TERMINATED"},
                                                                   });
}

// A loop inside a fired reaction is iterated until its own UNTIL-R ends it, not by
// the enclosing ASSOC's end; it still leaves at the start of an iteration.
TEST(Nested, ALoopInsideARuleFollowsItsOwnUntilR) {
  expect_script("ASSOC( T1 , WHEN( C , UNTIL-R( D , LOOP( T2 ) ) ) ) . END.", {
                                                                                  {"", "START_T1"},
                                                                                  {"VAL_C=1", "START_T2"},
                                                                                  {"DONE_T1", ""},
                                                                                  {"DONE_T2", "START_T2"},
                                                                                  {"VAL_D=1", ""},
                                                                                  {"DONE_T2", "TERMINATED"},
                                                                              });
}

// §3.5.3 LOOP "the plan in the loop is not interrupted": a rule in the body of a loop
// is not ended by the STOP; the loop ends at its next iteration.
TEST(Nested, ARuleInALoopBodyIsNotStopped) {
  expect_script("LOOP( SEQ( T1 , WHEN( C , T2 ) ) ) . END.", {
                                                                 {"", "START_T1"},
                                                                 {"DONE_T1", ""},
                                                                 {"STOP", ""},
                                                                 {"VAL_C=1", "START_T2"},
                                                                 {"DONE_T2", "TERMINATED"},
                                                             });
}

// §3.6.3 "In a parallel construct, the different branches can be provided with
// different behaviours": a STRONG-ERROR in one branch leaves the others alone; the
// default WEAK mode aborts only the failing task.
TEST(Nested, ErrorsInsideParallelBranches) {
  expect_script("PAR( STRONG-ERROR( F1 , T3 ) , F2 , T2 ) . END.", {
                                                                       {"", "START_F1 START_F2 START_T2"},
                                                                       {"VAL_Err1=1", "KILL_F1 START_T3"},
                                                                       {"VAL_Err2=1", "KILL_F2"},
                                                                       {"DONE_T2 DONE_T3", "TERMINATED"},
                                                                   });
}

// An error in a fired reaction is an error of the plan around the rule.
TEST(Nested, AnErrorInsideAReactionAbortsTheEnclosingStrongError) {
  expect_script("STRONG-ERROR( ASSOC( T1 , WHEN( C , F1 ) ) , T2 ) . END.", {
                                                                                {"", "START_T1"},
                                                                                {"VAL_C=1", "START_F1"},
                                                                                {"VAL_Err1=1", "KILL_T1 KILL_F1 START_T2"},
                                                                                {"DONE_T2", "TERMINATED"},
                                                                            });
}

// §3.4.1 a compound task "is replaced by the text of the plan": each use is its own
// exec instance, named procedure_k (docs/trace-format.md).
TEST(Nested, ACompoundTaskIsExpandedAtEachUse) {
  expect_script("PLAN Twice : SEQ( T1 , T1 ) . SEQ( Twice , T2 , Twice ) . END.", {
                                                                                      {"", "START_T1_1"},
                                                                                      {"DONE_T1_1", "START_T1_2"},
                                                                                      {"DONE_T1_2", "START_T2"},
                                                                                      {"DONE_T2", "START_T1_3"},
                                                                                      {"DONE_T1_3", "START_T1_4"},
                                                                                      {"DONE_T1_4", "TERMINATED"},
                                                                                  });
}

}  // namespace
}  // namespace rtgen
