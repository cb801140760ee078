//===- cpp_identifier.cpp - Plan and spec names as C++ names --------------===//
#include "rtgen/emit/cpp_identifier.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <string_view>

namespace rtgen {
namespace {

// C++20 keywords ([lex.key]), alternative tokens ([lex.digraph]), the identifiers
// with a special meaning (final, override, import), and macros of the standard
// headers the emitted code includes (<cstdint>, <cmath>, <cstdio>, <cassert>).
constexpr std::array<std::string_view, 106> kReservedWords = {
    "alignas",   "alignof",      "and",         "and_eq",    "asm",          "auto",          "bitand",
    "bitor",     "bool",         "break",       "case",      "catch",        "char",          "char16_t",
    "char32_t",  "char8_t",      "class",       "co_await",  "co_return",    "co_yield",      "compl",
    "concept",   "const",        "const_cast",  "consteval", "constexpr",    "constinit",     "continue",
    "decltype",  "default",      "delete",      "do",        "double",       "dynamic_cast",  "else",
    "enum",      "explicit",     "export",      "extern",    "false",        "float",         "for",
    "friend",    "goto",         "if",          "inline",    "int",          "long",          "mutable",
    "namespace", "new",          "noexcept",    "not",       "not_eq",       "nullptr",       "operator",
    "or",        "or_eq",        "private",     "protected", "public",       "register",      "reinterpret_cast",
    "requires",  "return",       "short",       "signed",    "sizeof",       "static",        "static_assert",
    "static_cast", "struct",     "switch",      "template",  "this",         "thread_local",  "throw",
    "true",      "try",          "typedef",     "typeid",    "typename",     "union",         "unsigned",
    "using",     "virtual",      "void",        "volatile",  "wchar_t",      "while",         "xor",
    "xor_eq",    "final",        "override",    "import",
    "NULL",      "EOF",          "assert",      "errno",     "offsetof",     "INFINITY",      "NAN",
    "HUGE_VAL",  "M_PI",         "stdin",       "stdout",
};

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

bool is_cpp_reserved_word(const std::string& text) {
  return std::find(kReservedWords.begin(), kReservedWords.end(), text) != kReservedWords.end();
}

std::string cpp_identifier(const std::string& name) {
  std::string id;
  for (char c : name) id += is_identifier_char(c) ? c : '_';
  if (id.empty() || id[0] == '_' || std::isdigit(static_cast<unsigned char>(id[0]))) id = "n" + id;
  for (std::size_t at = id.find("__"); at != std::string::npos; at = id.find("__", at)) id.replace(at, 2, "_n_");
  if (id.back() == '_') id += 'n';
  if (is_cpp_reserved_word(id)) id += "_k";
  return id;
}

std::optional<std::pair<std::size_t, std::size_t>> cpp_identifier_clash(const std::vector<std::string>& names) {
  std::map<std::string, std::size_t> first_with;
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto [it, inserted] = first_with.emplace(cpp_identifier(names[j]), j);
    if (!inserted && names[it->second] != names[j]) return std::make_pair(it->second, j);
  }
  return std::nullopt;
}

}  // namespace rtgen
