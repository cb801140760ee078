//===- shell_command.hpp - Commands rtgen runs through the shell -*- C++ -*-===//
//
// rtgen runs a few external programs (the host C++ compiler for `trace --engine
// cpp`, Graphviz for `--svg`) through std::system. Every path or argument that
// goes into such a command line is quoted with shell_quote().
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SUPPORT_SHELL_COMMAND_H_
#define RTGEN_SUPPORT_SHELL_COMMAND_H_

#include <string>

namespace rtgen {

/// `text` as one POSIX shell word: in single quotes, each ' written as '\''.
std::string shell_quote(const std::string& text);

}  // namespace rtgen

#endif  // RTGEN_SUPPORT_SHELL_COMMAND_H_
