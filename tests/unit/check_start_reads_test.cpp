//===- check_start_reads_test.cpp - NOT c before c can have a value -------===//
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtgen {
namespace {

using testing::Workspace;

// The abstract spec's conditions plus one bound to a sensor and a task whose
// pre-condition is a negated computed condition.
std::string spec() {
  std::string yaml = testing::abstract_spec();
  const std::string tasks = "tasks:\n";
  yaml.replace(yaml.find(tasks), tasks.size(),
               "  s: { kind: cheap, sensor: S_sensor }\n"
               "tasks:\n"
               "  P1: { resource: R7, pre: [ NOT k ] }\n");
  return yaml;
}

std::size_t warnings(const std::string& body, Workspace& ws) {
  EXPECT_TRUE(ws.check(body + " . END.", spec())) << ws.rendered();
  return ws.count("negated-at-start");
}

TEST(CheckStartReads, ANegatedUnboundCheapConditionAtBootWarns) {
  Workspace ws;
  EXPECT_EQ(warnings("WHEN(NOT c, T1)", ws), 1u);
  EXPECT_EQ(ws.where("negated-at-start"), "1:6");
  EXPECT_NE(ws.rendered().find("'NOT c' is tested in the first instant, before 'c' can have a value (it is cheap "
                               "with no 'sensor:'"),
            std::string::npos)
      << ws.rendered();
  EXPECT_NE(ws.rendered().find("so WHEN goes on at once"), std::string::npos) << ws.rendered();
}

TEST(CheckStartReads, EveryConstructThatTestsAtOnceCounts) {
  Workspace a, b, c, d, e, f;
  EXPECT_EQ(warnings("COND(NOT c, T1, T2)", a), 1u);
  EXPECT_EQ(warnings("WHENEVER(NOT k, T1)", b), 1u);  // computed: raised by a monitor, none has run
  EXPECT_EQ(warnings("UNTIL(NOT d, T1)", c), 1u);
  EXPECT_EQ(warnings("PAR(T2, SEQ(NOTHING, WHEN(NOT c, T1)))", d), 1u);
  EXPECT_EQ(warnings("P1", e), 1u);  // a robot-task's pre-condition
  EXPECT_NE(e.rendered().find("the pre-condition 'NOT k' of robot-task 'P1'"), std::string::npos) << e.rendered();
  EXPECT_NE(e.rendered().find("note: 'P1' can start in the first instant here"), std::string::npos) << e.rendered();
  EXPECT_EQ(warnings("STRONG-ERROR(T1, WHEN(NOT c, T2))", f), 0u);  // the processing runs later
}

TEST(CheckStartReads, ReadsThatCannotHappenAtBootOrHaveAValueDoNot) {
  Workspace a, b, c, d, e;
  EXPECT_EQ(warnings("SEQ(T1, WHEN(NOT c, T2))", a), 0u);  // after a robot-task: not in the first instant
  EXPECT_EQ(warnings("WHEN(c, T1)", b), 0u);               // not negated
  EXPECT_EQ(warnings("WHEN(NOT s, T1)", c), 0u);           // bound to a sensor: read in the boot instant
  EXPECT_EQ(warnings("WHEN(NOT e, T1)", d), 0u);           // expensive: its procedure's next value is awaited
  EXPECT_EQ(warnings("SEQ(WHEN(c, T1), WHEN(NOT c, T2))", e), 0u);  // after the robot-task T1
}

}  // namespace
}  // namespace rtgen
