//===- explore_option.cpp - The explicit automaton from the command line --===//
#include "explore_option.hpp"

#include <charconv>
#include <string>

namespace rtgen {

std::optional<std::size_t> positive_integer_option(const CommandLine& line, const std::string& option,
                                                   std::size_t fallback, std::ostream& err) {
  if (!line.has(option)) return fallback;
  const std::string text = line.value(option);
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value == 0) {
    err << "rtgen: error: " << option << " needs a positive integer, got '" << text << "'\n";
    return std::nullopt;
  }
  return value;
}

std::optional<ExploreOptions> explore_options_from(const CommandLine& line, std::ostream& err) {
  ExploreOptions options;
  const std::optional<std::size_t> max_states = positive_integer_option(line, "--max-states", options.max_states, err);
  if (!max_states) return std::nullopt;
  options.max_states = *max_states;
  return options;
}

std::optional<ExplicitAutomaton> explore_application(const CompiledApplication& compiled,
                                                     const ExploreOptions& options, DiagEngine& diags) {
  return explore_automaton(compiled.program, compiled.netlist, options, diags);
}

}  // namespace rtgen
