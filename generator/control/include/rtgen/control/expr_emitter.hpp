//===- expr_emitter.hpp - Symbolic expressions as straight-line C++ -*- C++ -*-===//
//
// Prints the part of an ExprGraph that some outputs need as C++17 statements, in
// the embedded subset: no loops, no calls, one `const double` per shared
// subexpression, in creation order.
//
//   const double c2 = cfg.cos_theta[1];          // every input read once, first
//   // joint 2 'shoulder' (puma560.yaml:37): forward kinematics
//   const double t4 = 0.4318 * c2;               // used twice or more: named
//   pose.p[0] = t4 * c1 - 0.15005 * s1;          // used once: written inline
//
// A comment naming the node's label comes before the first statement of each
// label (the traceability rule of docs/design-rules.md). Parentheses keep the exact evaluation
// order of the graph, so the compiled code rounds as the graph says.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_EXPR_EMITTER_H_
#define RTGEN_CONTROL_EXPR_EMITTER_H_

#include <cstddef>
#include <string>
#include <vector>

#include "rtgen/control/expr_graph.hpp"

namespace rtgen {

struct ExprAssignment {
  std::string target;   ///< a C++ lvalue, e.g. "tau.v[0]"
  Sym value;
  std::string comment;  ///< written as "// comment" before the assignment, when not empty
};

struct EmitStats {
  std::size_t multiplications = 0;
  std::size_t additions = 0;  ///< additions and subtractions
  std::size_t negations = 0;
};

struct EmittedCode {
  std::string text;                      ///< the statements, indented by two spaces
  std::vector<std::string> inputs_read;  ///< ExprInput::source of every input read
  EmitStats stats;
};

EmittedCode emit_straight_line(const ExprGraph& graph, const std::vector<ExprAssignment>& outputs);

/// The shortest literal that reads back as `value`, always a floating literal:
/// "0.4318", "2.0", "1e-05"; negative values in parentheses, "(-9.81)".
std::string double_literal(double value);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_EXPR_EMITTER_H_
