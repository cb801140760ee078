//===- explore_option.cpp - The explicit automaton from the command line --===//
#include "explore_option.hpp"

#include <charconv>
#include <string>

namespace rtgen {

std::optional<ExploreOptions> explore_options_from(const CommandLine& line, std::ostream& err) {
  ExploreOptions options;
  if (!line.has("--max-states")) return options;
  const std::string text = line.value("--max-states");
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value == 0) {
    err << "rtgen: error: --max-states needs a positive integer, got '" << text << "'\n";
    return std::nullopt;
  }
  options.max_states = value;
  return options;
}

std::optional<ExplicitAutomaton> explore_application(const CompiledApplication& compiled,
                                                     const ExploreOptions& options, DiagEngine& diags) {
  return explore_automaton(compiled.program, compiled.netlist, options, diags);
}

}  // namespace rtgen
