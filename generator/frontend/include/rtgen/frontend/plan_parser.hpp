//===- plan_parser.hpp - Parser of the plan language ----------*- C++ -*-===//
//
// Recursive descent over the grammar of report §3.2.2 + §3.6.2:
//
//   S            ::= declarations body . END.
//   decl         ::= PLAN compound-task : plan .  |  PRECED prec-point .
//   body         ::= cascade | plan
//   cascade      ::= CASCADE( compound-task { , compound-task } )
//   plan         ::= task | compound-task | NOTHING | SEQ( plan {, plan} )
//                  | PAR( plan {, plan} ) | COND( condition , plan , plan )
//                  | AS-LONG-AS( plan , task {, task} ) | UNTIL( condition , task {, task} )
//                  | loop-or-rule | ASSOC( plan , loop-or-rule {, loop-or-rule} )
//                  | UNTIL-R( condition , loop-or-rule {, loop-or-rule} )
//                  | BLOCK( prec-point ) | UNBLOCK( prec-point )
//                  | WEAK-ERROR( plan ) | STRONG-ERROR( plan {, plan} ) | FATAL-ERROR( plan )
//   loop-or-rule ::= WHEN( condition , plan ) | WHENEVER( condition , plan ) | LOOP( plan )
//   condition    ::= NOT condition-name | condition-name | TRUE
//
// The parser stops at the first syntax error (one precise message beats a cascade
// of guesses) and returns std::nullopt; the error is in the DiagEngine.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_FRONTEND_PLAN_PARSER_H_
#define RTGEN_FRONTEND_PLAN_PARSER_H_

#include <cstddef>
#include <optional>

#include "rtgen/frontend/plan_ast.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

struct PlanParserOptions {
  /// Deeper nesting is rejected (it is never written by hand, and it bounds the
  /// recursion of every later pass).
  std::size_t max_nesting = 200;
};

std::optional<PlanFile> parse_plan(const SourceManager& sources, FileId file, DiagEngine& diags,
                                   const PlanParserOptions& options = {});

}  // namespace rtgen

#endif  // RTGEN_FRONTEND_PLAN_PARSER_H_
