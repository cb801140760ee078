//===- plan_printer.hpp - Canonical text of a plan ------------*- C++ -*-===//
//
// Prints a PlanFile in the plan language, in one canonical layout: short
// constructs on one line, longer ones one argument per line indented by two
// spaces. Parsing the output gives back the same AST (same_structure); comments
// are not kept.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_FRONTEND_PLAN_PRINTER_H_
#define RTGEN_FRONTEND_PLAN_PRINTER_H_

#include <string>

#include "rtgen/frontend/plan_ast.hpp"

namespace rtgen {

std::string print_plan_file(const PlanFile& file);
/// One plan, with the canonical layout, starting at column `indent`.
std::string print_plan(const PlanNode& node, std::size_t indent = 0);
std::string print_condition(const Condition& condition);

}  // namespace rtgen

#endif  // RTGEN_FRONTEND_PLAN_PRINTER_H_
