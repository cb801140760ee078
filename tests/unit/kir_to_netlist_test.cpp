//===- kir_to_netlist_test.cpp - The circuit compiler's own guarantees ----===//
//
// What the differential tests cannot show: that programs which have no circuit
// are rejected with a diagnostic at their source (causality cycles, instantaneous
// loops), that a re-entered scope gets fresh signals (schizophrenia), and that
// folding after placeholders are resolved removes what no one can emit.
//
//===----------------------------------------------------------------------===//
#include "rtgen/compile/kir_to_netlist.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "rtgen/ir/kir_interpreter.hpp"

namespace rtgen {
namespace {

struct Fixture {
  SourceManager sources;
  DiagEngine diags{sources};
  FileId file = sources.add_file("cycle.tf", "PLAN cyclic\n  statement here\n");
  KirProgram program;

  SourceRange at(std::uint32_t line, std::uint32_t column) {
    const SourceLoc loc = sources.loc_at_line_col(file, line, column);
    return {loc, loc};
  }
  std::string rendered() const {
    std::ostringstream out;
    diags.render(out);
    return out.str();
  }
};

TEST(KirToNetlist, NonConstructivePresentIsACausalityCycleAtItsSource) {
  // signal S in present S else emit S end: S is emitted iff it is absent.
  Fixture f;
  const SignalId s = f.program.add_signal("S", SignalKind::Local);
  KirNodePtr test = kir::present(s, kir::nothing(), kir::emit(s));
  test->origin = f.at(2, 3);
  test->note = "the test of S";
  f.program.body = kir::signal(s, std::move(test));
  EXPECT_FALSE(kir_to_netlist(f.program, f.diags));
  const std::string text = f.rendered();
  EXPECT_NE(text.find("cycle.tf:2:3: error: causality cycle"), std::string::npos) << text;
  EXPECT_NE(text.find("signal S"), std::string::npos) << text;
  EXPECT_NE(text.find("[causality-cycle]"), std::string::npos) << text;
}

TEST(KirToNetlist, SelfJustifyingEmissionIsRejectedToo) {
  // present S then emit S end: constructively S is absent, but the circuit has a cycle.
  Fixture f;
  const SignalId s = f.program.add_signal("S", SignalKind::Local);
  f.program.body = kir::signal(s, kir::present(s, kir::emit(s), kir::nothing()));
  f.program.body->origin = f.at(1, 1);
  EXPECT_FALSE(kir_to_netlist(f.program, f.diags));
  EXPECT_NE(f.rendered().find("causality cycle"), std::string::npos) << f.rendered();
}

TEST(KirToNetlist, InstantaneousLoopIsRejectedAtTheLoop) {
  Fixture f;
  f.program.body = kir::loop(kir::nothing());
  f.program.body->origin = f.at(2, 3);
  EXPECT_FALSE(kir_to_netlist(f.program, f.diags));
  EXPECT_NE(f.rendered().find("cycle.tf:2:3: error: kernel loop whose body can terminate in the instant it starts"),
            std::string::npos)
      << f.rendered();
}

// loop { signal S in [ present S then emit O end ; pause ; emit S ] end }:
// the S emitted at the end of an iteration belongs to the old incarnation; the
// new one, tested in the same instant, is absent. O is never emitted.
TEST(KirToNetlist, ReenteredScopeGetsAFreshSignal) {
  Fixture f;
  const SignalId o = f.program.add_signal("O", SignalKind::Output);
  const SignalId s = f.program.add_signal("S", SignalKind::Local);
  std::vector<KirNodePtr> body;
  body.push_back(kir::present(s, kir::emit(o), kir::nothing()));
  body.push_back(kir::pause());
  body.push_back(kir::emit(s));
  f.program.body = kir::loop(kir::signal(s, kir::seq(std::move(body))));
  const std::optional<Netlist> netlist = kir_to_netlist(f.program, f.diags);
  ASSERT_TRUE(netlist) << f.rendered();
  NetlistSimulator circuit(f.program, *netlist);
  KirInterpreter interpreter(f.program);
  for (int i = 0; i < 6; ++i) {
    const InstantInput in = InstantInput::empty_for(f.program);
    const InstantOutput expected = interpreter.react(in);
    const InstantOutput got = circuit.react(in);
    EXPECT_EQ(got.emitted[o], 0) << "instant " << i;
    EXPECT_TRUE(got == expected) << "instant " << i;
  }
}

TEST(KirToNetlist, FoldingRemovesWhatNoOneEmits) {
  // await S (never emitted) in parallel with a pause: after folding, the test of S
  // and everything it guards are constants.
  Fixture f;
  const SignalId o = f.program.add_signal("O", SignalKind::Output);
  const SignalId s = f.program.add_signal("S", SignalKind::Local);
  std::vector<KirNodePtr> branch;
  branch.push_back(kir::pause());
  branch.push_back(kir::present(s, kir::emit(o), kir::nothing()));
  f.program.body = kir::signal(s, kir::seq(std::move(branch)));
  const std::optional<Netlist> netlist = kir_to_netlist(f.program, f.diags);
  ASSERT_TRUE(netlist) << f.rendered();
  EXPECT_EQ(netlist->signal_wire[o], 0u) << "O can never be emitted: its wire is the constant 0";
}

}  // namespace
}  // namespace rtgen
