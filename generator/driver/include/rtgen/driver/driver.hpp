//===- driver.hpp - The rtgen command line --------------------*- C++ -*-===//
//
//   rtgen check PLAN.tf --tasks SPEC.yaml [--robots ROBOT.yaml ...] [--werror]
//   rtgen print PLAN.tf
//   rtgen --help | --version
//
// Exit status: 0 clean (warnings allowed unless --werror), 1 errors in the
// inputs, 2 bad usage. Diagnostics go to `err` as file:line:col: lines.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_DRIVER_DRIVER_H_
#define RTGEN_DRIVER_DRIVER_H_

#include <ostream>
#include <string>
#include <vector>

namespace rtgen {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInputErrors = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

/// Runs rtgen with `args` (without the program name).
int run_rtgen(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace rtgen

#endif  // RTGEN_DRIVER_DRIVER_H_
