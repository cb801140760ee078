//===- compiled_cpp_engine.hpp - Running the generated C++ ----*- C++ -*-===//
//
// The `cpp` engine: writes the generated automaton and a trace driver into a
// folder, compiles them with the host compiler under the embedded warning flags
// of docs/design-rules.md (-Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions
// -fno-rtti), and runs traces through the real binary.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_BACKEND_COMPILED_CPP_ENGINE_H_
#define RTGEN_BACKEND_COMPILED_CPP_ENGINE_H_

#include <optional>
#include <string>
#include <vector>

#include "rtgen/backend/netlist_to_cpp.hpp"
#include "rtgen/ir/reaction.hpp"

namespace rtgen {

class CompiledCppEngine {
public:
  /// Generates and compiles in `work_dir` (created if needed); check ok()/error().
  CompiledCppEngine(const KirProgram& program, const std::vector<GeneratedFile>& sources, const std::string& app,
                    const std::string& work_dir);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  /// Runs every trace from the initial state; one output per input instant.
  std::optional<std::vector<std::vector<InstantOutput>>> run(const std::vector<std::vector<InstantInput>>& traces);

private:
  const KirProgram& program_;
  std::string work_dir_;
  std::string binary_;
  std::string error_;
};

/// The C++ compiler used (environment CXX, else c++).
std::string host_cxx();

}  // namespace rtgen

#endif  // RTGEN_BACKEND_COMPILED_CPP_ENGINE_H_
