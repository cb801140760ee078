//===- reaction.hpp - One instant of a kernel program ---------*- C++ -*-===//
//
// What goes into and comes out of one reaction, in the same dense form for every
// engine (reference interpreter, circuit simulator, generated C++, explicit
// automaton), so they can be compared instant by instant.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_REACTION_H_
#define RTGEN_IR_REACTION_H_

#include <cstdint>
#include <string>
#include <vector>

#include "rtgen/ir/kir.hpp"

namespace rtgen {

struct InstantInput {
  std::vector<std::uint8_t> signal_present;  ///< by SignalId; only Input signals are read
  std::vector<std::uint8_t> value_present;   ///< by ConditionId: VAL_c arrives in this instant
  std::vector<std::uint8_t> value;           ///< by ConditionId: its value (when present)
  std::vector<std::uint8_t> done;            ///< by ExecId: DONE_x

  static InstantInput empty_for(const KirProgram& program);
  /// A new value of condition c arrives: sets value_present, value and the presence
  /// signal VAL_c together (engines read the signal for `Present VAL_c`).
  void set_value(const KirProgram& program, ConditionId c, bool new_value);
};

struct InstantOutput {
  std::vector<std::uint8_t> emitted;  ///< by SignalId; only Output signals are set
  std::vector<std::uint8_t> started;  ///< by ExecId
  std::vector<std::uint8_t> killed;   ///< by ExecId
  bool terminated = false;

  static InstantOutput empty_for(const KirProgram& program);
  bool operator==(const InstantOutput& other) const = default;
};

/// An engine runs a program one instant at a time.
class ReactiveEngine {
public:
  virtual ~ReactiveEngine() = default;
  /// Back to the initial state (before the first instant).
  virtual void reset() = 0;
  virtual InstantOutput react(const InstantInput& input) = 0;
};

/// The outputs of an instant as the reference traces write them: START_x, KILL_x and
/// output signal names in ASCII order, then TERMINATED; space-separated.
std::string format_outputs(const KirProgram& program, const InstantOutput& output);

}  // namespace rtgen

#endif  // RTGEN_IR_REACTION_H_
