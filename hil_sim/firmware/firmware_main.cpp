//===- firmware_main.cpp - The SIL firmware process -----------------------===//
//
// The generated application (automaton + control laws + glue, the same sources
// as for the embedded target) on target_runtime, with the DDS-backed HAL. Built
// once per application by rtgen_sil_firmware() (hil_sim/CMakeLists.txt), which
// writes sil_app_config.hpp: the generated application header and
// `namespace sil_app = rtgen_app_<name>;`.
//
//   rtgen_sil_firmware_<app> --domain N [--clock lockstep|realtime]
//                            [--link-timeout-ms T] [--dds-config FILE]
//
// One tick per CellState received: the HAL serves its values, the machine
// ticks, the commands and the tick's events go back in one Command. When no
// state arrives for T ms the link is lost: every HAL read fails from then on,
// the machine stops at once (MachineCore::emergency_stop: every task killed,
// every resource holding, mode aborted) and an error event is published; the
// events reach the cell with the next command. The run is over when the cell
// says so.
// Exit codes: 0 run over, 1 usage, 2 DDS or configuration error, 3 the cell
// never came or vanished for good.
//
//===----------------------------------------------------------------------===//
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "rtgen_sil/dds_hal.hpp"
#include "rtgen_sil/dds_link.hpp"
#include "rtgen_sil/event_tracker.hpp"
#include "sil_app_config.hpp"

namespace {

using Machine = sil_app::Machine;
using Tracker = rtgen_sil::EventTracker<Machine, sil_app::kExecCount, sil_app::kConditionCount>;

struct Options {
  std::uint32_t domain = 0U;
  rtgen_sil::ClockKind clock = rtgen_sil::ClockKind::kLockStep;
  long link_timeout_ms = 500;
  long give_up_ms = 20000;
  std::string dds_config = RTGEN_SIL_DDS_CONFIG;
};

bool parse_options(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--domain" && has_value) {
      options.domain = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "--clock" && has_value) {
      const std::string clock = argv[++i];
      if (clock != "lockstep" && clock != "realtime") {
        return false;
      }
      options.clock = clock == "lockstep" ? rtgen_sil::ClockKind::kLockStep : rtgen_sil::ClockKind::kRealTime;
    } else if (arg == "--link-timeout-ms" && has_value) {
      options.link_timeout_ms = std::strtol(argv[++i], nullptr, 10);
    } else if (arg == "--dds-config" && has_value) {
      options.dds_config = argv[++i];
    } else {
      return false;
    }
  }
  return options.link_timeout_ms > 0;
}

rtgen_sil::FirmwareNames names_of(const Machine& machine) {
  rtgen_sil::FirmwareNames names;
  names.application = sil_app::kApplicationName;
  names.base_period_ns = machine.config().base_period_ns;
  for (std::uint16_t e = 0; e < sil_app::kExecCount; ++e) {
    names.exec_names.emplace_back(sil_app::kExecNames[e]);
    names.exec_procedures.emplace_back(sil_app::kExecProcedures[e]);
    names.exec_resources.push_back(machine.execs().slot(e).resource);
  }
  for (std::uint16_t c = 0; c < sil_app::kConditionCount; ++c) {
    names.condition_names.emplace_back(sil_app::kConditionNames[c]);
  }
  return names;
}

/// Publishes the tick's events one by one for monitors (names, not indices).
void publish_events(rtgen_sil::DdsLink& link, const rtgen_sil_Command& command, const rtgen_sil::FirmwareNames& names) {
  for (std::uint8_t i = 0; i < command.event_count; ++i) {
    const rtgen_sil_FirmwareEvent& event = command.events[i];
    rtgen_sil_EventRecord record{};
    record.tick = command.tick;
    record.kind = event.kind;
    record.value = event.value;
    const bool exec_event = event.kind <= rtgen_sil_kEventDone;
    const std::string& name = exec_event ? names.exec_names.at(event.index)
                              : event.kind == rtgen_sil_kEventCondition ? names.condition_names.at(event.index)
                                                                        : names.application;
    std::strncpy(record.name, name.c_str(), sizeof(record.name) - 1U);
    link.write_event(record);
  }
}

class Firmware {
 public:
  Firmware(const Options& options, rtgen_sil::DdsLink& link)
      : options_(options), link_(link), hal_(options.clock), machine_(hal_, machine_config()) {}

  int run() {
    if (sil_app::configure_application(machine_, application_) != rtgen_rt::ConfigError::kNone ||
        machine_.start() != rtgen_rt::ConfigError::kNone) {
      std::fprintf(stderr, "firmware: the generated application does not configure\n");
      return 2;
    }
    names_ = names_of(machine_);
    link_.write_firmware_info(names_);
    if (!link_.wait_for_peer(std::chrono::milliseconds(options_.give_up_ms))) {
      std::fprintf(stderr, "firmware: no cell on DDS domain %u\n", options_.domain);
      return 3;
    }
    return loop();
  }

 private:
  static rtgen_rt::MachineConfig machine_config() {
    rtgen_rt::MachineConfig config{};
    config.base_period_ns = 1000000U;
    return config;
  }

  int loop() {
    rtgen_sil_CellState state{};
    long silent_ms = 0;
    for (;;) {
      if (!link_.take_state(state, std::chrono::milliseconds(options_.link_timeout_ms))) {
        silent_ms += options_.link_timeout_ms;
        on_silence();
        if (silent_ms >= options_.give_up_ms) {
          std::fprintf(stderr, "firmware: the cell is gone\n");
          return 3;
        }
        continue;
      }
      silent_ms = 0;
      if (state.run_control == rtgen_sil_kRunOver) {
        report();
        return 0;
      }
      hal_.receive(state);
      tick(state.tick);
    }
  }

  void tick(std::uint64_t cell_tick) {
    const auto begin = std::chrono::steady_clock::now();
    machine_.tick();
    rtgen_sil_Command command{};
    command.tick = cell_tick;
    command.machine_mode = static_cast<std::uint8_t>(machine_.mode());
    hal_.take_commands(command, static_cast<std::uint8_t>(sil_app::kResourceCount));
    tracker_.collect(machine_, command);
    if (pending_link_error_) {
      Tracker::append(command, rtgen_sil_kEventError, 1U, true);
      pending_link_error_ = false;
    }
    link_.write_command(command);
    publish_events(link_, command, names_);
    const auto spent = std::chrono::steady_clock::now() - begin;
    const double us = std::chrono::duration<double, std::micro>(spent).count();
    max_tick_us_ = us > max_tick_us_ ? us : max_tick_us_;
    total_tick_us_ += us;
    ++ticks_;
  }

  /// No state within the timeout: the link is lost (once), the machine stops.
  void on_silence() {
    if (ticks_ == 0U || link_lost_) {
      return;
    }
    link_lost_ = true;
    pending_link_error_ = true;
    hal_.link_lost();
    machine_.emergency_stop();
    std::fprintf(stderr, "firmware: no state for %ld ms after tick %llu: link lost, emergency stop\n",
                 options_.link_timeout_ms, static_cast<unsigned long long>(hal_.state().tick));
    rtgen_sil_EventRecord record{};
    record.tick = hal_.state().tick;
    record.kind = rtgen_sil_kEventError;
    record.value = true;
    std::strncpy(record.name, "link_lost", sizeof(record.name) - 1U);
    link_.write_event(record);
  }

  void report() const {
    const double mean_us = ticks_ > 0U ? total_tick_us_ / static_cast<double>(ticks_) : 0.0;
    std::fprintf(stderr,
                 "firmware: %s: %llu ticks, %llu reactions, tick (machine + DDS write) mean %.1f us, longest %.1f us, "
                 "mode %u\n",
                 sil_app::kApplicationName, static_cast<unsigned long long>(ticks_),
                 static_cast<unsigned long long>(machine_.reactions()), mean_us, max_tick_us_,
                 static_cast<unsigned>(machine_.mode()));
  }

  Options options_;
  rtgen_sil::DdsLink& link_;
  rtgen_sil::DdsHal hal_;
  Machine machine_;
  sil_app::Application application_{};
  Tracker tracker_{};
  rtgen_sil::FirmwareNames names_;
  std::uint64_t ticks_ = 0U;
  double max_tick_us_ = 0.0;
  double total_tick_us_ = 0.0;
  bool link_lost_ = false;
  bool pending_link_error_ = false;
};

}  // namespace

constexpr const char* kUsage =
    "usage: %s --domain N [--clock lockstep|realtime] [--link-timeout-ms T] [--dds-config FILE]\n";

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf(kUsage, argv[0]);
      std::printf("Runs the generated application on a DDS HAL against the SIL cell on domain N (docs/sil.md).\n"
                  "Exit status: 0 run over, 1 usage, 2 DDS or configuration error, 3 the cell never came or vanished.\n");
      return 0;
    }
  }
  Options options;
  if (!parse_options(argc, argv, options)) {
    std::fprintf(stderr, kUsage, argv[0]);
    return 1;
  }
  rtgen_sil::use_dds_config(options.dds_config);
  std::string error;
  const auto link = rtgen_sil::DdsLink::open(options.domain, rtgen_sil::Role::kFirmware, error);
  if (!link) {
    std::fprintf(stderr, "firmware: %s\n", error.c_str());
    return 2;
  }
  static Firmware firmware(options, *link);  // large: static storage, as on the target
  return firmware.run();
}
