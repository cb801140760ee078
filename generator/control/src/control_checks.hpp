//===- control_checks.hpp - What --control cannot generate yet -*- C++ -*-===//
#ifndef RTGEN_CONTROL_CONTROL_CHECKS_H_
#define RTGEN_CONTROL_CONTROL_CHECKS_H_

#include "control_context.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

/// Reports every control section the generator does not support (tag
/// unsupported-control, at the spec's source); true when there is none.
bool check_control(const ControlContext& context, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_CONTROL_CHECKS_H_
