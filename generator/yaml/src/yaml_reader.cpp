//===- yaml_reader.cpp - Strict, located reading of YAML ------------------===//
#include "rtgen/yaml/yaml_reader.hpp"

#include <cmath>
#include <set>

namespace rtgen {
namespace {

constexpr std::size_t kMaxFlowNesting = 64;
constexpr std::size_t kMaxVisitedNodes = 200000;
constexpr std::size_t kMaxFileBytes = 4u << 20;

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

}  // namespace

bool is_identifier(std::string_view text) {
  if (text.empty()) return false;
  const auto start = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!start(text[0])) return false;
  for (char c : text) {
    if (!start(c) && !(c >= '0' && c <= '9')) return false;
  }
  return true;
}

bool YamlReader::precheck_nesting(std::string_view text) {
  std::size_t depth = 0;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (comment) {
      if (c == '\n') comment = false;
      continue;
    }
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      comment = true;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxFlowNesting) {
        const SourceLoc loc = sources_.loc_at(file_, static_cast<std::uint32_t>(i));
        diags_.error("yaml-syntax", {loc, loc},
                     "YAML nested more than " + std::to_string(kMaxFlowNesting) + " levels deep");
        return false;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return true;
}

std::optional<YAML::Node> YamlReader::parse() {
  const std::string_view text = sources_.text(file_);
  if (text.size() > kMaxFileBytes) {
    diags_.error("spec", {sources_.loc_at(file_, 0), {}},
                 "file larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB");
    return std::nullopt;
  }
  if (text.find('\0') != std::string_view::npos) {
    const SourceLoc loc = sources_.loc_at(file_, static_cast<std::uint32_t>(text.find('\0')));
    diags_.error("yaml-syntax", {loc, loc}, "NUL byte in YAML text");
    return std::nullopt;
  }
  if (!precheck_nesting(text)) return std::nullopt;
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    const SourceLoc loc = sources_.loc_at_line_col(file_, static_cast<std::uint32_t>(e.mark.line + 1),
                                                   static_cast<std::uint32_t>(e.mark.column + 1));
    diags_.error("yaml-syntax", {loc, loc}, "invalid YAML: " + e.msg);
    return std::nullopt;
  } catch (const std::exception& e) {
    diags_.error("yaml-syntax", {sources_.loc_at(file_, 0), {}}, std::string("invalid YAML: ") + e.what());
    return std::nullopt;
  }
}

// yaml-cpp marks a missing value (`key:` at the end of a line) at the start of
// the next token, often lines later; the user wants the end of the key's line.
SourceLoc YamlReader::back_to_previous_text(SourceLoc loc) const {
  const std::string_view text = sources_.text(file_);
  std::size_t offset = loc.offset;
  while (offset > 0) {
    const char before = text[offset - 1];
    if (before != ' ' && before != '\t' && before != '\n' && before != '\r') break;
    --offset;
  }
  return sources_.loc_at(file_, static_cast<std::uint32_t>(offset));
}

SourceRange YamlReader::range_of(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0 || mark.column < 0) {
    const SourceLoc start = sources_.loc_at(file_, 0);
    return {start, start};
  }
  SourceLoc begin = sources_.loc_at_line_col(file_, static_cast<std::uint32_t>(mark.line + 1),
                                             static_cast<std::uint32_t>(mark.column + 1));
  if (node.IsNull()) begin = back_to_previous_text(begin);
  SourceLoc end = begin;
  if (node.IsScalar()) {
    std::size_t length = node.Scalar().size() + (is_quoted(node) ? 2 : 0);
    const std::string_view line = sources_.line_text(file_, begin.line);
    length = std::min<std::size_t>(length, line.size() - std::min<std::size_t>(line.size(), begin.column - 1));
    end = sources_.loc_at(file_, begin.offset + static_cast<std::uint32_t>(length));
  }
  return {begin, end};
}

void YamlReader::error(const YAML::Node& node, const std::string& message, const std::string& tag) {
  diags_.error(tag, range_of(node), message);
}

void YamlReader::warning(const YAML::Node& node, const std::string& message, const std::string& tag) {
  diags_.warning(tag, range_of(node), message);
}

bool YamlReader::visit() {
  if (++visited_ <= kMaxVisitedNodes) return true;
  if (!too_large_reported_) {
    too_large_reported_ = true;
    diags_.error("spec", {sources_.loc_at(file_, 0), {}},
                 "document has more than " + std::to_string(kMaxVisitedNodes) +
                     " nodes (are aliases expanding it?)");
  }
  return false;
}

std::string YamlReader::found(const YAML::Node& node) const {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar:
      return (is_quoted(node) ? "the string \"" : "'") + node.Scalar() + (is_quoted(node) ? "\"" : "'");
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "something else";
}

bool YamlReader::check_name_map(const YAML::Node& node, std::string_view what) {
  if (!visit()) return false;
  if (!node.IsMap()) {
    error(node, "expected " + std::string(what) + " as a map (name: entry), found " + found(node));
    return false;
  }
  std::set<std::string> seen;
  for (const auto& entry : node) {
    if (!visit()) return false;
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    if (!seen.insert(key).second) {
      error(entry.first, "duplicate entry '" + key + "' in " + std::string(what), "duplicate");
    }
  }
  return true;
}

bool YamlReader::check_map(const YAML::Node& node, std::string_view what,
                           std::initializer_list<std::string_view> allowed,
                           std::initializer_list<std::string_view> required) {
  if (!visit()) return false;
  if (!node.IsMap()) {
    error(node, "expected " + std::string(what) + " to be a map, found " + found(node), "type");
    return false;
  }
  std::vector<std::string> allowed_names(allowed.begin(), allowed.end());
  std::set<std::string> seen;
  for (const auto& entry : node) {
    if (!visit()) return false;
    if (!entry.first.IsScalar()) {
      error(entry.first, "keys of " + std::string(what) + " must be plain words", "type");
      continue;
    }
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      error(entry.first, "duplicate key '" + key + "' in " + std::string(what), "duplicate");
      continue;
    }
    bool known = false;
    for (std::string_view name : allowed) known = known || name == key;
    if (!known) {
      Diagnostic& diag = diags_.error("unknown-key", range_of(entry.first),
                                      "unknown key '" + key + "' in " + std::string(what));
      const std::string suggestion = closest_name(key, allowed_names);
      std::string valid;
      for (std::string_view name : allowed) valid += (valid.empty() ? "" : ", ") + std::string(name);
      diag.notes.push_back({range_of(entry.first),
                            suggestion.empty() ? "valid keys: " + valid : "did you mean '" + suggestion + "'?"});
    }
  }
  for (std::string_view key : required) {
    if (seen.count(std::string(key)) == 0) {
      error(node, std::string(what) + " has no '" + std::string(key) + "' (required)", "missing-key");
    }
  }
  return true;
}

bool YamlReader::check_sequence(const YAML::Node& node, std::string_view what) {
  if (!visit()) return false;
  if (!node.IsSequence()) {
    error(node, "expected " + std::string(what) + " to be a list, found " + found(node), "type");
    return false;
  }
  return true;
}

bool YamlReader::read_string(const YAML::Node& node, std::string_view what, std::string& out) {
  if (!visit()) return false;
  if (!node.IsScalar()) {
    error(node, "expected " + std::string(what) + " to be a string, found " + found(node), "type");
    return false;
  }
  out = node.Scalar();
  return true;
}

bool YamlReader::read_name(const YAML::Node& node, std::string_view what, std::string& out) {
  if (!read_string(node, what, out)) return false;
  if (!is_identifier(out)) {
    error(node, "'" + out + "' is not a valid name for " + std::string(what) +
                    " (letters, digits and '_', not starting with a digit)", "bad-name");
    return false;
  }
  return true;
}

bool YamlReader::read_number(const YAML::Node& node, std::string_view what, double& out) {
  if (!visit()) return false;
  if (!node.IsScalar() || is_quoted(node) || !YAML::convert<double>::decode(node, out)) {
    error(node, "expected " + std::string(what) + " to be a number, found " + found(node), "type");
    return false;
  }
  if (!std::isfinite(out)) {
    error(node, std::string(what) + " must be a finite number", "type");
    return false;
  }
  return true;
}

bool YamlReader::read_integer(const YAML::Node& node, std::string_view what, std::int64_t min,
                              std::int64_t max, std::int64_t& out) {
  if (!visit()) return false;
  long long value = 0;
  if (!node.IsScalar() || is_quoted(node) || !YAML::convert<long long>::decode(node, value)) {
    error(node, "expected " + std::string(what) + " to be an integer, found " + found(node), "type");
    return false;
  }
  if (value < min || value > max) {
    error(node, std::string(what) + " must be between " + std::to_string(min) + " and " +
                    std::to_string(max) + ", found " + std::to_string(value), "range");
    return false;
  }
  out = value;
  return true;
}

bool YamlReader::read_enum(const YAML::Node& node, std::string_view what,
                           const std::vector<std::string_view>& choices, std::size_t& out) {
  std::string text;
  if (!read_string(node, what, text)) return false;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i] == text) {
      out = i;
      return true;
    }
  }
  std::string valid;
  for (std::string_view choice : choices) valid += (valid.empty() ? "" : ", ") + std::string(choice);
  error(node, "'" + text + "' is not a valid " + std::string(what) + " (expected one of: " + valid + ")",
        "bad-value");
  return false;
}

bool YamlReader::read_numbers(const YAML::Node& node, std::string_view what, std::size_t size,
                              std::vector<double>& out) {
  if (!check_sequence(node, what)) return false;
  if (size != 0 && node.size() != size) {
    error(node, std::string(what) + " must have " + std::to_string(size) + " numbers, found " +
                    std::to_string(node.size()), "type");
    return false;
  }
  if (size == 0 && node.size() == 0) {
    error(node, std::string(what) + " must not be empty", "type");
    return false;
  }
  out.clear();
  bool ok = true;
  for (const YAML::Node& item : node) {
    double value = 0.0;
    ok = read_number(item, "each entry of " + std::string(what), value) && ok;
    out.push_back(value);
  }
  return ok;
}

}  // namespace rtgen
