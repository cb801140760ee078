//===- event_log.cpp - The SIL run's JSONL event log ----------------------===//
#include "event_log.hpp"

#include <cmath>

namespace rtgen_sil {

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20U) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double value, int decimals) {
  if (!std::isfinite(value)) {
    return "null";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string json_bool(bool value) { return value ? "true" : "false"; }

bool EventLog::open(const std::string& path) {
  if (path.empty()) {
    return true;
  }
  file_ = std::fopen(path.c_str(), "w");
  return file_ != nullptr;
}

EventLog::~EventLog() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void EventLog::write(std::uint64_t tick, double time_s, const char* source, const std::string& event,
                     const std::vector<JsonField>& fields) {
  if (file_ == nullptr) {
    return;
  }
  std::string line = "{\"t\":" + json_number(time_s, 3) + ",\"tick\":" + std::to_string(tick) +
                     ",\"src\":" + json_string(source) + ",\"ev\":" + json_string(event);
  for (const JsonField& field : fields) {
    line += "," + json_string(field.key) + ":" + field.json;
  }
  line += "}\n";
  std::fputs(line.c_str(), file_);
}

}  // namespace rtgen_sil
