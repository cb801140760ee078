//===- random_kir.hpp - Random kernel programs ----------------*- C++ -*-===//
//
// Random programs over every statement of the kernel IR, for tests of passes
// that rewrite kernel programs: exec under nested traps, strong and weak aborts
// (immediate or not), suspends, loops and local signals, which the plan
// translation produces only in a few shapes. Each Exec node is its own instance,
// exits only target enclosing traps and loop bodies always take time; a program
// may still be non-constructive in some instant (the interpreter says so).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_TESTS_RANDOM_KIR_H_
#define RTGEN_TESTS_RANDOM_KIR_H_

#include <cstdint>
#include <random>
#include <vector>

#include "rtgen/ir/kir.hpp"
#include "rtgen/ir/reaction.hpp"

namespace rtgen::testing {

struct KirShape {
  int max_depth = 5;
  int inputs = 3;  ///< input signals I0..I(n-1); one output O; one condition c
};

KirProgram random_kir(std::uint32_t seed, const KirShape& shape = {});

/// Random inputs for any program: every input signal, condition value and DONE.
std::vector<InstantInput> random_kir_trace(const KirProgram& program, std::mt19937& rng, std::size_t length);

}  // namespace rtgen::testing

#endif  // RTGEN_TESTS_RANDOM_KIR_H_
