//===- section_readers.hpp - Readers shared by the spec loaders -*- C++ -*-===//
//
// Internal to spec/: the parts of tasks.yaml that one loader file reads for
// another. They take yaml-cpp nodes, so they are not part of the public API.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SPEC_SECTION_READERS_H_
#define RTGEN_SPEC_SECTION_READERS_H_

#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "rtgen/spec/task_model.hpp"
#include "rtgen/yaml/yaml_reader.hpp"

namespace rtgen {

/// Reads the `control:` section of a task (control_spec_loader.cpp).
std::optional<ControlSpec> read_control_spec(YamlReader& reader, const YAML::Node& node,
                                             const std::string& task_name);

/// Parses "Name", "NOT Name" or "TRUE" from a spec string (task_spec_loader.cpp).
bool read_condition_ref(YamlReader& reader, const YAML::Node& node, std::string_view what,
                        ConditionRef& out);

}  // namespace rtgen

#endif  // RTGEN_SPEC_SECTION_READERS_H_
