//===- source_manager.hpp - Source files and locations --------*- C++ -*-===//
//
// Every input rtgen reads (plans, task specs, robot models) is registered with a
// SourceManager, which owns the text and maps byte offsets to line:column. A
// SourceLoc is cheap to copy and is what every diagnostic and AST node carries.
//
//   SourceManager sm;
//   FileId id = sm.add_file("plans/cell43/par.tf", text);
//   SourceLoc loc = sm.loc_at(id, 120);   // line/column computed once here
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SUPPORT_SOURCE_MANAGER_H_
#define RTGEN_SUPPORT_SOURCE_MANAGER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rtgen {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0xFFFFFFFFu;

/// A point in a source file. `line` and `column` are 1-based; the column counts
/// bytes (a tab is one column), as GCC and Clang do.
struct SourceLoc {
  FileId file = kNoFile;
  std::uint32_t offset = 0;
  std::uint32_t line = 0;
  std::uint32_t column = 0;

  bool valid() const { return file != kNoFile; }
};

/// A half-open range [begin, end) of one file.
struct SourceRange {
  SourceLoc begin;
  SourceLoc end;
};

class SourceManager {
public:
  /// Registers `text` under `path` and returns its id. The text is kept alive for
  /// the manager's lifetime.
  FileId add_file(std::string path, std::string text);

  /// Reads a file from disk; std::nullopt when it cannot be read.
  std::optional<FileId> load_file(const std::string& path);

  std::size_t file_count() const { return files_.size(); }
  const std::string& path(FileId id) const { return files_.at(id).path; }
  std::string_view text(FileId id) const { return files_.at(id).text; }

  /// The location of byte `offset` (clamped to the end of the file).
  SourceLoc loc_at(FileId id, std::uint32_t offset) const;
  /// The location of a 1-based line and column (as reported by yaml-cpp).
  SourceLoc loc_at_line_col(FileId id, std::uint32_t line, std::uint32_t column) const;
  /// The text of a 1-based line, without its line terminator.
  std::string_view line_text(FileId id, std::uint32_t line) const;

private:
  struct File {
    std::string path;
    std::string text;
    std::vector<std::uint32_t> line_starts;  // offset of the first byte of each line
  };
  std::vector<File> files_;
};

}  // namespace rtgen

#endif  // RTGEN_SUPPORT_SOURCE_MANAGER_H_
