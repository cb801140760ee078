//===- explore_option.hpp - The explicit automaton from the command line -*- C++ -*-===//
//
// `build --automaton` and `trace --engine automaton` both explore the compiled
// netlist's reachable states, capped by `--max-states N` (default 100000).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_DRIVER_EXPLORE_OPTION_H_
#define RTGEN_DRIVER_EXPLORE_OPTION_H_

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>

#include "commands.hpp"
#include "compile_application.hpp"
#include "rtgen/automaton/explicit_automaton.hpp"

namespace rtgen {

/// The value of `option` (a positive integer), `fallback` when it is not given;
/// std::nullopt (and a usage message on `err`) when it is not a positive integer.
std::optional<std::size_t> positive_integer_option(const CommandLine& line, const std::string& option,
                                                   std::size_t fallback, std::ostream& err);

/// The exploration caps given on the command line; std::nullopt (and a usage
/// message on `err`) when --max-states is not a positive integer.
std::optional<ExploreOptions> explore_options_from(const CommandLine& line, std::ostream& err);

/// Explores `compiled`; on a cap exceeded reports the error to `diags` and
/// returns std::nullopt.
std::optional<ExplicitAutomaton> explore_application(const CompiledApplication& compiled,
                                                     const ExploreOptions& options, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_DRIVER_EXPLORE_OPTION_H_
