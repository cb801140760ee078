//===- templates.hpp - Text templates of the emitted code -----*- C++ -*-===//
//
// The files of templates/ are embedded at build time. A template holds
// `{{NAME}}` placeholders; render_template() replaces every one and reports a
// placeholder left without a value (a generator bug) by aborting.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_BACKEND_TEMPLATES_H_
#define RTGEN_BACKEND_TEMPLATES_H_

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

namespace rtgen {

namespace templates_detail {
struct TemplateEntry {
  const char* name;
  const char* text;
};
extern const TemplateEntry kTemplates[];
extern const std::size_t kTemplateCount;
}  // namespace templates_detail

/// The text of templates/<name>; aborts when there is no such template.
std::string_view get_template(std::string_view name);

std::string render_template(std::string_view text, const std::map<std::string, std::string>& values);

}  // namespace rtgen

#endif  // RTGEN_BACKEND_TEMPLATES_H_
