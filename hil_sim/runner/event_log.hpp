//===- event_log.hpp - The SIL run's JSONL event log ----------------------===//
//
// One JSON object per line, fields "t" (simulated seconds), "tick", "src"
// (firmware | cell | runner), "ev", then the event's own fields (docs/sil.md
// lists them). Only simulated quantities are written, never wall-clock ones,
// so that two lock-step runs give the same file byte for byte.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_RUNNER_EVENT_LOG_HPP_
#define RTGEN_SIL_RUNNER_EVENT_LOG_HPP_

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace rtgen_sil {

/// A JSON value written as given: a quoted string, a number or a raw literal.
struct JsonField {
  std::string key;
  std::string json;  ///< already encoded
};

std::string json_string(const std::string& text);
std::string json_number(double value, int decimals);
std::string json_bool(bool value);

class EventLog {
 public:
  /// Opens `path` for writing; an empty path writes nothing.
  bool open(const std::string& path);
  ~EventLog();

  void write(std::uint64_t tick, double time_s, const char* source, const std::string& event,
             const std::vector<JsonField>& fields);

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace rtgen_sil

#endif  // RTGEN_SIL_RUNNER_EVENT_LOG_HPP_
