//===- cpp_identifier.cpp - Plan and spec names as C++ names --------------===//
#include "rtgen/emit/cpp_identifier.hpp"

#include <cctype>

namespace rtgen {

std::string cpp_identifier(const std::string& name) {
  std::string id;
  for (char c : name) id += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "_" + id;
  return id;
}

}  // namespace rtgen
