//===- task_monitors.hpp - The monitors of a control class ---*- C++ -*-===//
//
// A task's monitors (control.monitors) publish their `raises:` condition as a
// level after each step of its law (docs/control-codegen.md, Monitors). The
// text comes from templates/control_monitor_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_TASK_MONITORS_H_
#define RTGEN_CONTROL_TASK_MONITORS_H_

#include <string>

#include "control_context.hpp"

namespace rtgen {

/// start(): every published monitor condition set false (MONITOR_RESET).
std::string monitor_reset_code(const TaskSpec& task, const ControlContext& context);
/// step(): every published monitor evaluated (MONITORS).
std::string monitor_step_code(const TaskSpec& task, const ControlContext& context);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_TASK_MONITORS_H_
