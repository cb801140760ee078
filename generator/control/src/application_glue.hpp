//===- application_glue.hpp - <app>_application.hpp -----------*- C++ -*-===//
//
// The glue that runs the application on target_runtime (docs/control-codegen.md):
// resource and sensor ids, the activity object of every exec instance, and
// configure_application() — resources, sensor bindings, exec bindings and
// scheduler rows — from templates/application.hpp.tpl and application_parts.hpp.tpl.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_APPLICATION_GLUE_H_
#define RTGEN_CONTROL_APPLICATION_GLUE_H_

#include <string>
#include <vector>

#include "control_context.hpp"

namespace rtgen {

/// The text of <app>_application.hpp; `robots`: the arms' models, in resource order.
std::string application_header(const ControlContext& context, const std::vector<const RobotModel*>& robots,
                               const ApplicationNames& names);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_APPLICATION_GLUE_H_
