//===- shell_command.cpp - Commands rtgen runs through the shell ----------===//
#include "rtgen/support/shell_command.hpp"

namespace rtgen {

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace rtgen
