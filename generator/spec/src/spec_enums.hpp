//===- spec_enums.hpp - Spelling of the spec enumerations -----*- C++ -*-===//
//
// One table per enumeration of task_model.hpp: index i spells enumerator i. The
// loaders read with these tables and the printers write with them, so the YAML
// spelling is defined once.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SPEC_SPEC_ENUMS_H_
#define RTGEN_SPEC_SPEC_ENUMS_H_

#include <string_view>
#include <vector>

namespace rtgen::spelling {

const std::vector<std::string_view>& resource_kinds();
const std::vector<std::string_view>& condition_kinds();
const std::vector<std::string_view>& task_function_kinds();
const std::vector<std::string_view>& trajectory_kinds();
const std::vector<std::string_view>& law_kinds();
const std::vector<std::string_view>& mass_models();
const std::vector<std::string_view>& nonlinear_models();
const std::vector<std::string_view>& monitor_kinds();
/// The threshold key of each monitor kind ("tolerance" for target_reached ...).
const std::vector<std::string_view>& monitor_threshold_keys();

}  // namespace rtgen::spelling

#endif  // RTGEN_SPEC_SPEC_ENUMS_H_
