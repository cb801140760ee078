//===- cpp_identifier.hpp - Plan and spec names as C++ names ---*- C++ -*-===//
//
// Names in plans, specs and robot files become C++ identifiers in the emitted
// code (enumerators, classes, namespaces, members, file names), alone and inside
// longer names ("hold_" + id, id + "_model"). The mapping is the identity on
// ordinary names and mangles only what C++ would reject or reserve (a leading
// underscore with a capital, or any "__", belongs to the implementation), the
// same way everywhere:
//   - a character outside [A-Za-z0-9_] becomes '_'          ("belt-A" -> "belt_A")
//   - a leading digit or underscore gets an 'n' in front    ("_A" -> "n_A", "9x" -> "n9x")
//   - every "__" becomes "_n_"                              ("a__b" -> "a_n_b")
//   - a trailing '_' gets an 'n' after it                   ("a_" -> "a_n")
//   - a C++ keyword, alternative token or standard macro    ("class" -> "class_k",
//     gets "_k" after it                                      "NULL" -> "NULL_k")
// Two different names can still meet in one C++ name ("class" and "class_k");
// cpp_identifier_clash() finds them so that the stage which knows where the
// names come from reports the clash at its source.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_EMIT_CPP_IDENTIFIER_H_
#define RTGEN_EMIT_CPP_IDENTIFIER_H_

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rtgen {

/// The C++ identifier emitted for `name` (never empty, never reserved, never a keyword).
std::string cpp_identifier(const std::string& name);

/// True when `text` is a C++20 keyword or alternative token, final/override/import,
/// or a macro of the standard headers the emitted code includes.
bool is_cpp_reserved_word(const std::string& text);

/// The first pair of positions (i < j) in `names` whose names differ but whose
/// cpp_identifier() is the same; std::nullopt when there is none.
std::optional<std::pair<std::size_t, std::size_t>> cpp_identifier_clash(const std::vector<std::string>& names);

}  // namespace rtgen

#endif  // RTGEN_EMIT_CPP_IDENTIFIER_H_
