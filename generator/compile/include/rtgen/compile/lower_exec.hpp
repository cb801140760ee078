//===- lower_exec.hpp - exec as pure Esterel over START/KILL/DONE -*- C++ -*-===//
//
//   LoweredProgram lowered = lower_exec(program);
//   print_kir_module(lowered.program);   // rtgen build --strl --lower-exec
//
// A kernel-to-kernel pass: the result has no Exec node. Each exec instance x
// becomes pure Esterel talking to the environment through three interface
// signals, the ones rtgen's engines have: outputs START_x and KILL_x, input DONE_x.
// The reference interpreter runs the result trace-equivalent to the original:
// START_x in exactly the instants started(x) holds, KILL_x exactly where killed(x)
// holds (kir.hpp's exec rule, tests/unit/lower_exec_test.cpp).
//
// Why it is more than `emit START_x; await DONE_x`: a call entered and preempted
// in the same instant is never started, a started call that is preempted is
// killed, and the preemptions that do so are not visible at the exec:
//   * a trap exited from a parallel branch (`exit T` kills x in the same instant):
//     every trap enclosing an exec gets a local signal EXITED_T, emitted right
//     before each `exit T`; x emits START_x only if no enclosing trap's EXITED
//     signal is present (innermost first), and a waiting x emits KILL_x if one is;
//   * a weak abort firing: it becomes the trap
//       trap W in [ body ; exit W || loop pause ; present S then emit EXITED_W ; exit W end end ] end
//     (immediate: the test before the pause), so it is a trap like the others;
//   * a strong abort or a suspend: the body does not run, so x could not see it.
//     Each one that encloses an exec, and each one nested inside such a one, is
//     removed and its test moved to every control point of its body (pauses and
//     waiting execs), outermost first, as its resumption does: a strong abort
//     becomes `trap A in body end` and its test `present S then exit A end`
//     (a waiting x emits KILL_x first); a suspend's test makes the control point
//     pause again (a suspended x still emits KILL_x if a trap enclosing the
//     suspend is exited). An immediate strong abort also tests S when entered.
// Conditions: `?VAL_c` is undefined in Esterel before the first VAL_c (false in
// rtgen), so each IfValue on c reads a local HOLDS_c instead, kept by a branch in
// parallel with the program that reads ?VAL_c only when VAL_c is present.
// Every test reads a signal the original program tested at the same instant and
// the EXITED signals mirror exits the original executes, so the result is as
// constructive as the original (docs/esterel-export.md).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_COMPILE_LOWER_EXEC_H_
#define RTGEN_COMPILE_LOWER_EXEC_H_

#include <vector>

#include "rtgen/ir/kir.hpp"

namespace rtgen {

/// The interface signals of one exec instance in the lowered program.
struct LoweredExecSignals {
  SignalId start = kNoId;  ///< Output START_x: started(x)
  SignalId kill = kNoId;   ///< Output KILL_x: killed(x)
  SignalId done = kNoId;   ///< Input DONE_x: the call terminated
};

struct LoweredProgram {
  /// The signals, conditions and traps of the original keep their ids; the new
  /// ones follow. `execs` is empty.
  KirProgram program;
  /// By ExecId of the original program.
  std::vector<LoweredExecSignals> execs;
};

LoweredProgram lower_exec(const KirProgram& program);

}  // namespace rtgen

#endif  // RTGEN_COMPILE_LOWER_EXEC_H_
