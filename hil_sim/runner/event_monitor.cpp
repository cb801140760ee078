//===- event_monitor.cpp - Prints the firmware's events from DDS ----------===//
//
//   rtgen_sil_monitor --domain N [--seconds S]
//
// Any number of monitors may join a running SIL session: each subscribes to
// rtgen_sil_events (reliable, keep-all) and rtgen_sil_firmware_info
// (transient-local, so a late monitor still learns the application) and prints
// one JSON line per event: {"tick":..,"kind":"start|kill|done|cond|mode|error|overrun","name":..,"value":..}.
// Ends after S seconds without an event (default 5).
//
//===----------------------------------------------------------------------===//
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "event_log.hpp"
#include "rtgen_sil/dds_link.hpp"

namespace {

const char* kind_name(std::uint8_t kind) {
  static const char* const names[] = {"start", "kill", "done", "cond", "mode", "error", "overrun"};
  return kind < 7U ? names[kind] : "?";
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("usage: %s --domain N [--seconds S]\n"
                  "Prints the firmware events of a SIL session on DDS domain N by name; stops after S\n"
                  "seconds (default 5) without an event.\n",
                  argv[0]);
      return 0;
    }
  }
  long domain = -1, idle_s = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--domain") domain = std::atol(argv[i + 1]);
    else if (arg == "--seconds") idle_s = std::atol(argv[i + 1]);
  }
  if (domain < 0 || argc % 2 == 0) {
    std::fprintf(stderr, "usage: %s --domain N [--seconds S]\n", argv[0]);
    return 1;
  }
  rtgen_sil::use_dds_config(RTGEN_SIL_DDS_CONFIG);
  std::string error;
  auto link = rtgen_sil::DdsLink::open(static_cast<std::uint32_t>(domain), rtgen_sil::Role::kMonitor, error);
  if (!link) {
    std::fprintf(stderr, "rtgen_sil_monitor: %s\n", error.c_str());
    return 2;
  }
  if (!link->wait_for_peer(std::chrono::seconds(idle_s))) {
    std::fprintf(stderr, "rtgen_sil_monitor: no firmware on DDS domain %ld\n", domain);
    return 3;
  }
  rtgen_sil::FirmwareNames names;
  if (link->take_firmware_info(names, std::chrono::seconds(idle_s))) {
    std::printf("{\"application\":%s,\"execs\":%zu,\"conditions\":%zu}\n",
                rtgen_sil::json_string(names.application).c_str(), names.exec_names.size(),
                names.condition_names.size());
  }
  std::vector<rtgen_sil_EventRecord> events;
  while (link->take_events(events, std::chrono::seconds(idle_s)) > 0U) {
    for (const rtgen_sil_EventRecord& e : events) {
      std::printf("{\"tick\":%llu,\"kind\":\"%s\",\"name\":%s,\"value\":%s}\n", static_cast<unsigned long long>(e.tick),
                  kind_name(e.kind), rtgen_sil::json_string(e.name).c_str(), e.value ? "true" : "false");
    }
    events.clear();
    std::fflush(stdout);
  }
  return 0;
}
