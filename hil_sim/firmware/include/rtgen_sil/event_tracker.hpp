//===- event_tracker.hpp - What changed in the firmware during one tick ---===//
//
// Compares the execution machine after a tick with its state after the
// previous one and lists the changes as FirmwareEvents, in the order the exec
// manager serves them: kills, starts, terminations, then condition values the
// automaton saw change, then the machine mode. Works on any generated
// application: it reads only the machine's exec slots, the automaton's
// condition values and the mode.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_EVENT_TRACKER_HPP_
#define RTGEN_SIL_EVENT_TRACKER_HPP_

#include <array>
#include <cstdint>

#include "rtgen_rt/machine_core.hpp"
#include "rtgen_sil.h"

namespace rtgen_sil {

template <typename Machine, std::uint16_t kExecCount, std::uint16_t kConditionCount>
class EventTracker {
 public:
  /// Appends the tick's events to `command` (and counts what does not fit).
  void collect(const Machine& machine, rtgen_sil_Command& command) {
    command.event_count = 0U;
    command.events_lost = 0U;
    for (std::uint16_t e = 0; e < kExecCount; ++e) {
      const rtgen_rt::ExecSlot& slot = machine.execs().slot(e);
      emit_each(command, rtgen_sil_kEventKill, e, slot.kills, kills_[e]);
      emit_each(command, rtgen_sil_kEventStart, e, slot.starts, starts_[e]);
      emit_each(command, rtgen_sil_kEventDone, e, slot.completions, completions_[e]);
    }
    const auto& values = machine.automaton_state().value;
    for (std::uint16_t c = 0; c < kConditionCount; ++c) {
      if (values[c] != conditions_[c] || !seen_) {
        conditions_[c] = values[c];
        append(command, rtgen_sil_kEventCondition, c, values[c]);
      }
    }
    if (machine.mode() != mode_) {
      mode_ = machine.mode();
      append(command, rtgen_sil_kEventMode, static_cast<std::uint16_t>(mode_), false);
      if (mode_ == rtgen_rt::MachineMode::kAborted) {
        append(command, rtgen_sil_kEventError, 0U, true);
      }
    }
    seen_ = true;
  }

  static void append(rtgen_sil_Command& command, std::uint8_t kind, std::uint16_t index, bool value) {
    if (command.event_count >= rtgen_sil_kMaxEventsPerTick) {
      ++command.events_lost;
      return;
    }
    rtgen_sil_FirmwareEvent& event = command.events[command.event_count];
    event.kind = kind;
    event.index = index;
    event.value = value;
    ++command.event_count;
  }

 private:
  static void emit_each(rtgen_sil_Command& command, std::uint8_t kind, std::uint16_t exec, std::uint32_t now,
                        std::uint32_t& before) {
    for (; before < now; ++before) {
      append(command, kind, exec, false);
    }
  }

  std::array<std::uint32_t, kExecCount> starts_{}, kills_{}, completions_{};
  std::array<bool, kConditionCount> conditions_{};
  rtgen_rt::MachineMode mode_ = rtgen_rt::MachineMode::kConfiguring;
  bool seen_ = false;
};

}  // namespace rtgen_sil

#endif  // RTGEN_SIL_EVENT_TRACKER_HPP_
