//===- fault_plan.hpp - Faults the runner injects into a SIL run ----------===//
//
// `--fault KIND@T[:ARGS]`, T in simulated seconds (docs/sil.md):
//   link_cut@T:D               the link carries nothing for D s (the cell paces
//                              its steps in real time meanwhile, so that both
//                              sides' wall-clock watchdogs see D)
//   link_delay@T:D:US          every state is sent US microseconds late for D s
//   sensor_stuck@T:NAME=V      sensor NAME reads V from T on
//   part_missing@T:PART        PART vanishes from wherever it is (T = 0: never there)
//   joint_push@T:ARM:AXIS:TAU:D  an external torque TAU (N m) on joint AXIS
//                              (1-based) of ARM for D s
//   obstacle@T:X,Y,Z,SX,SY,SZ  a fixed box (centre, size; world frame, m)
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_RUNNER_FAULT_PLAN_HPP_
#define RTGEN_SIL_RUNNER_FAULT_PLAN_HPP_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rtgen_sil {

enum class FaultKind : std::uint8_t { kLinkCut, kLinkDelay, kSensorStuck, kPartMissing, kJointPush, kObstacle };

struct Fault {
  FaultKind kind = FaultKind::kLinkCut;
  std::string text;            ///< as given on the command line
  double at_s = 0.0;
  double duration_s = 0.0;     ///< link_cut, link_delay, joint_push
  double delay_us = 0.0;       ///< link_delay
  std::string name;            ///< sensor, part or arm
  double value = 0.0;          ///< stuck value or torque
  unsigned axis = 0U;          ///< joint_push, 0-based
  std::array<double, 6> box{}; ///< obstacle centre and size
  bool applied = false;
};

/// Parses one --fault argument; false with `error` set on a malformed one.
bool parse_fault(const std::string& text, Fault& out, std::string& error);

const char* fault_kind_name(FaultKind kind);

}  // namespace rtgen_sil

#endif  // RTGEN_SIL_RUNNER_FAULT_PLAN_HPP_
