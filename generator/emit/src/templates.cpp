//===- templates.cpp - Text templates of the emitted code -----------------===//
#include "rtgen/emit/templates.hpp"

#include <cstdio>
#include <cstdlib>

namespace rtgen {

std::string_view get_template(std::string_view name) {
  for (std::size_t i = 0; i < templates_detail::kTemplateCount; ++i) {
    if (name == templates_detail::kTemplates[i].name) return templates_detail::kTemplates[i].text;
  }
  std::fprintf(stderr, "rtgen: internal error: no template '%.*s'\n", static_cast<int>(name.size()), name.data());
  std::abort();
}

std::string render_template(std::string_view text, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find("{{", pos);
    if (open == std::string_view::npos) break;
    // "{{{X}}}" is a brace followed by a placeholder.
    std::size_t start = open;
    while (start + 2 < text.size() && text[start + 2] == '{') ++start;
    const std::size_t close = text.find("}}", start + 2);
    if (close == std::string_view::npos) break;
    const std::string key(text.substr(start + 2, close - start - 2));
    const auto found = values.find(key);
    if (found == values.end()) {
      std::fprintf(stderr, "rtgen: internal error: template placeholder '%s' has no value\n", key.c_str());
      std::abort();
    }
    out.append(text.substr(pos, start - pos));
    out += found->second;
    pos = close + 2;
  }
  out.append(text.substr(pos));
  return out;
}

}  // namespace rtgen
