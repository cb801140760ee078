//===- automaton_to_cpp.hpp - The explicit automaton as table-driven C++ -*- C++ -*-===//
//
// Writes <app>_automaton.{hpp,cpp} with the interface of netlist_to_cpp (Inputs,
// Outputs, reset, react; State holds the automaton's state number instead of the
// circuit's registers), from an explored and minimised ExplicitAutomaton: constant
// tables of decision nodes and transitions, and a reaction that walks one tree
// (at most one step per input variable) and copies one transition's outputs.
// Worth it when the automaton is small; the circuit form is the default because
// its size never explodes.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_BACKEND_AUTOMATON_TO_CPP_H_
#define RTGEN_BACKEND_AUTOMATON_TO_CPP_H_

#include <optional>
#include <string>
#include <vector>

#include "rtgen/automaton/explicit_automaton.hpp"
#include "rtgen/backend/netlist_to_cpp.hpp"

namespace rtgen {

/// std::nullopt, with an error (tag "table-backend", at the plan's body) reported to
/// `diags`, when the automaton has more than 65,535 states or its tables more than
/// 2^32 entries.
std::optional<std::vector<GeneratedFile>> automaton_to_cpp(const KirProgram& program,
                                                           const ExplicitAutomaton& automaton,
                                                           const CppEmitOptions& options, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_BACKEND_AUTOMATON_TO_CPP_H_
