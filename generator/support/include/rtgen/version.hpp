//===- version.hpp - rtgen version ----------------------------*- C++ -*-===//
#ifndef RTGEN_VERSION_H_
#define RTGEN_VERSION_H_

namespace rtgen {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace rtgen

#endif  // RTGEN_VERSION_H_
