//===- cpp_identifier.hpp - Plan and spec names as C++ names ---*- C++ -*-===//
//
// Names in plans, specs and robot files become C++ identifiers in the emitted
// code (enumerators, classes, namespaces, file names).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_EMIT_CPP_IDENTIFIER_H_
#define RTGEN_EMIT_CPP_IDENTIFIER_H_

#include <string>

namespace rtgen {

/// A C++ identifier made of `name` ([A-Za-z0-9_], not starting with a digit).
std::string cpp_identifier(const std::string& name);

}  // namespace rtgen

#endif  // RTGEN_EMIT_CPP_IDENTIFIER_H_
