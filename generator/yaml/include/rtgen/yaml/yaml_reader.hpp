//===- yaml_reader.hpp - Strict, located reading of YAML ------*- C++ -*-===//
//
// The spec loaders read YAML through this class so that every rule is applied the
// same way and every error has a file:line:col:
//   - unknown keys (with a "did you mean" note), duplicate keys, missing keys;
//   - wrong types: a quoted "5" is a string, not a number; `key:` with no value is
//     "nothing", not zero; numbers must be finite;
//   - names must be identifiers ([A-Za-z_][A-Za-z0-9_]*).
// yaml-cpp itself is hardened against hostile input: the text is pre-scanned for
// absurd nesting before yaml-cpp sees it (its parser recurses), and the number of
// nodes visited is capped (aliases can make a small file a huge tree).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SPEC_YAML_READER_H_
#define RTGEN_SPEC_YAML_READER_H_

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

class YamlReader {
public:
  YamlReader(const SourceManager& sources, FileId file, DiagEngine& diags)
      : sources_(sources), file_(file), diags_(diags) {}

  /// Parses the whole file; std::nullopt (with an error reported) on bad YAML.
  std::optional<YAML::Node> parse();

  SourceRange range_of(const YAML::Node& node) const;
  void error(const YAML::Node& node, const std::string& message, const std::string& tag = "spec");
  void warning(const YAML::Node& node, const std::string& message, const std::string& tag = "spec");
  DiagEngine& diags() { return diags_; }
  FileId file() const { return file_; }

  /// Checks `node` is a map whose keys are among `allowed`, each at most once, and
  /// that every key of `required` is present. `what` names the map in messages
  /// ("task 'RAmoveToLH'"). Returns false if `node` is not a map.
  bool check_map(const YAML::Node& node, std::string_view what,
                 std::initializer_list<std::string_view> allowed,
                 std::initializer_list<std::string_view> required);
  /// Checks `node` is a map (used for name → entry maps); reports duplicates.
  bool check_name_map(const YAML::Node& node, std::string_view what);
  bool check_sequence(const YAML::Node& node, std::string_view what);

  // Scalar reads. Each reports its own error and returns false on failure.
  bool read_name(const YAML::Node& node, std::string_view what, std::string& out);
  bool read_string(const YAML::Node& node, std::string_view what, std::string& out);
  bool read_number(const YAML::Node& node, std::string_view what, double& out);
  bool read_integer(const YAML::Node& node, std::string_view what, std::int64_t min,
                    std::int64_t max, std::int64_t& out);
  /// Reads one of `choices`, returns its index.
  bool read_enum(const YAML::Node& node, std::string_view what,
                 const std::vector<std::string_view>& choices, std::size_t& out);
  /// Reads a list of numbers; `size` 0 accepts any non-empty length.
  bool read_numbers(const YAML::Node& node, std::string_view what, std::size_t size,
                    std::vector<double>& out);

  /// Counts a visited node; false once the document is too large to be a spec.
  bool visit();

private:
  std::string found(const YAML::Node& node) const;
  bool precheck_nesting(std::string_view text);
  SourceLoc back_to_previous_text(SourceLoc loc) const;

  const SourceManager& sources_;
  FileId file_;
  DiagEngine& diags_;
  std::size_t visited_ = 0;
  bool too_large_reported_ = false;
};

bool is_identifier(std::string_view text);

}  // namespace rtgen

#endif  // RTGEN_SPEC_YAML_READER_H_
