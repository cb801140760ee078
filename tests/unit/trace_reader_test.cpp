//===- trace_reader_test.cpp - Located errors in input traces -------------===//
//
// A trace word that is not an input is an error at the word, saying what is
// wrong with it: an unknown name (with the closest name there is), a condition
// value other than 0 or 1, a condition without a value.
//
//===----------------------------------------------------------------------===//
#include <sstream>

#include <gtest/gtest.h>

#include "reference_app.hpp"
#include "rtgen/ir/trace_io.hpp"

namespace rtgen {
namespace {

struct TraceRead {
  bool ok = false;
  std::string rendered;
};

TraceRead read(const std::string& trace_text) {
  auto app = testing::compile_app("SEQ(WHEN(LHEmpty, RAgrip), RBgrip) . END.", "", "app");
  EXPECT_TRUE(app->netlist) << app->errors;
  DiagEngine diags(app->sources);
  const FileId file = app->sources.add_file("t.trace", trace_text);
  TraceRead result;
  result.ok = read_trace(app->program, app->sources, file, diags).has_value();
  std::ostringstream out;
  diags.render(out);
  result.rendered = out.str();
  return result;
}

TEST(TraceReader, GoodWordsAreRead) {
  const TraceRead r = read("VAL_LHEmpty=1 STOP\nDONE_RAgrip\n[\"DONE_RBgrip\", \"VAL_LHEmpty=0\"]\n");
  EXPECT_TRUE(r.ok) << r.rendered;
  EXPECT_EQ(r.rendered, "");
}

TEST(TraceReader, ABooleanWordIsABadValueNotAnUnknownInput) {
  const TraceRead r = read("STOP VAL_LHEmpty=true\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.rendered.find("t.trace:1:6: error: bad value 'true' for condition 'LHEmpty' (a condition's value is 0 or 1) [trace]"),
            std::string::npos)
      << r.rendered;
}

TEST(TraceReader, AConditionWithoutAValueSaysHowToGiveOne) {
  const TraceRead r = read("VAL_LHEmpty\n");
  EXPECT_NE(r.rendered.find("t.trace:1:1: error: 'VAL_LHEmpty' needs a value: VAL_LHEmpty=0 or =1"), std::string::npos)
      << r.rendered;
}

TEST(TraceReader, MisspeltNamesGetDidYouMean) {
  const TraceRead exec = read("\nDONE_RAgirp\n");
  EXPECT_NE(exec.rendered.find("t.trace:2:1: error: unknown exec instance 'RAgirp' in 'DONE_RAgirp'"), std::string::npos)
      << exec.rendered;
  EXPECT_NE(exec.rendered.find("t.trace:2:1: note: did you mean 'RAgrip'?"), std::string::npos) << exec.rendered;
  const TraceRead condition = read("VAL_LHempty=1\n");
  EXPECT_NE(condition.rendered.find("unknown condition 'LHempty' in 'VAL_LHempty=1'"), std::string::npos)
      << condition.rendered;
  EXPECT_NE(condition.rendered.find("did you mean 'LHEmpty'?"), std::string::npos) << condition.rendered;
  const TraceRead other = read("STOPP\n");
  EXPECT_NE(other.rendered.find("unknown input 'STOPP'"), std::string::npos) << other.rendered;
  EXPECT_NE(other.rendered.find("did you mean 'STOP'?"), std::string::npos) << other.rendered;
}

TEST(TraceReader, AWordFarFromEveryNameGetsNoGuess) {
  const TraceRead r = read("SOMETHING_ELSE\n");
  EXPECT_NE(r.rendered.find("unknown input 'SOMETHING_ELSE'"), std::string::npos) << r.rendered;
  EXPECT_EQ(r.rendered.find("did you mean"), std::string::npos) << r.rendered;
}

}  // namespace
}  // namespace rtgen
