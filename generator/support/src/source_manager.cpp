//===- source_manager.cpp - Source files and locations --------------------===//
#include "rtgen/support/source_manager.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace rtgen {

FileId SourceManager::add_file(std::string path, std::string text) {
  File file;
  file.path = std::move(path);
  file.text = std::move(text);
  file.line_starts.push_back(0);
  for (std::uint32_t i = 0; i < file.text.size(); ++i) {
    if (file.text[i] == '\n') file.line_starts.push_back(i + 1);
  }
  files_.push_back(std::move(file));
  return static_cast<FileId>(files_.size() - 1);
}

std::optional<FileId> SourceManager::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return add_file(path, buffer.str());
}

SourceLoc SourceManager::loc_at(FileId id, std::uint32_t offset) const {
  const File& file = files_.at(id);
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(file.text.size()));
  auto it = std::upper_bound(file.line_starts.begin(), file.line_starts.end(), offset);
  const auto line_index = static_cast<std::uint32_t>(it - file.line_starts.begin()) - 1;
  SourceLoc loc;
  loc.file = id;
  loc.offset = offset;
  loc.line = line_index + 1;
  loc.column = offset - file.line_starts[line_index] + 1;
  return loc;
}

SourceLoc SourceManager::loc_at_line_col(FileId id, std::uint32_t line,
                                         std::uint32_t column) const {
  const File& file = files_.at(id);
  const std::uint32_t line_count = static_cast<std::uint32_t>(file.line_starts.size());
  line = std::clamp<std::uint32_t>(line, 1, line_count);
  const std::uint32_t start = file.line_starts[line - 1];
  return loc_at(id, start + (column == 0 ? 0 : column - 1));
}

std::string_view SourceManager::line_text(FileId id, std::uint32_t line) const {
  const File& file = files_.at(id);
  if (line == 0 || line > file.line_starts.size()) return {};
  const std::uint32_t start = file.line_starts[line - 1];
  std::uint32_t end = start;
  while (end < file.text.size() && file.text[end] != '\n' && file.text[end] != '\r') ++end;
  return std::string_view(file.text).substr(start, end - start);
}

}  // namespace rtgen
