//===- diagnostics.hpp - Compiler-style diagnostics ------------*- C++ -*-===//
//
// Passes never abort on user error: they report a Diagnostic to a DiagEngine and
// carry on (or return an empty result). The engine prints them the way GCC and
// Clang do, so editors and CI parse them:
//
//   plans/cell43/par.tf:4:9: error: unknown robot-task 'RAgrip' [undefined-name]
//       SEQ( RAgrip , RAmoveToLH )
//            ^~~~~~
//   plans/cell43/par.tf:4:9: note: did you mean 'RAgripOnBeltA'?
//
// The bracketed tag is a stable identifier of the kind of diagnostic; tests and
// docs refer to it (see docs/diagnostics.md).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SUPPORT_DIAGNOSTICS_H_
#define RTGEN_SUPPORT_DIAGNOSTICS_H_

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "rtgen/support/source_manager.hpp"

namespace rtgen {

enum class Severity { Note, Warning, Error };

struct DiagNote {
  SourceRange range;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string tag;  ///< stable kind, e.g. "undefined-name"
  SourceRange range;
  std::string message;
  std::vector<DiagNote> notes;
};

class DiagEngine {
public:
  explicit DiagEngine(const SourceManager& sources) : sources_(sources) {}

  /// Records a diagnostic and returns it so notes can be attached.
  Diagnostic& report(Severity severity, std::string tag, SourceRange range,
                     std::string message);
  Diagnostic& error(std::string tag, SourceRange range, std::string message) {
    return report(Severity::Error, std::move(tag), range, std::move(message));
  }
  Diagnostic& warning(std::string tag, SourceRange range, std::string message) {
    return report(Severity::Warning, std::move(tag), range, std::move(message));
  }

  std::size_t error_count() const { return error_count_; }
  std::size_t warning_count() const { return warning_count_; }
  bool has_errors() const { return error_count_ > 0; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  /// Prints every diagnostic with its source line and caret.
  void render(std::ostream& out) const;
  /// Prints one diagnostic.
  void render(std::ostream& out, const Diagnostic& diag) const;
  /// Prints the diagnostics reported since the last flush(), so a command that
  /// reports in several steps prints each diagnostic once, in order.
  void flush(std::ostream& out);

private:
  void render_line(std::ostream& out, Severity severity, const SourceRange& range,
                   const std::string& message, const std::string& tag) const;

  const SourceManager& sources_;
  std::vector<Diagnostic> diagnostics_;
  std::size_t error_count_ = 0;
  std::size_t warning_count_ = 0;
  std::size_t flushed_ = 0;
};

/// Returns the candidate closest to `name` by edit distance, or "" when none is
/// close enough to be a plausible typo.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace rtgen

#endif  // RTGEN_SUPPORT_DIAGNOSTICS_H_
