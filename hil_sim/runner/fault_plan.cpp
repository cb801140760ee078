//===- fault_plan.cpp - Faults the runner injects into a SIL run ----------===//
#include "fault_plan.hpp"

#include <cstdlib>
#include <sstream>

namespace rtgen_sil {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) {
    parts.push_back(part);
  }
  return parts;
}

bool to_number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0';
}

bool parse_arguments(const std::vector<std::string>& args, Fault& out, std::string& error) {
  const auto bad = [&](const char* what) {
    error = "--fault '" + out.text + "': " + what;
    return false;
  };
  switch (out.kind) {
    case FaultKind::kLinkCut:
      if (args.size() != 1U || !to_number(args[0], out.duration_s) || out.duration_s <= 0.0) {
        return bad("expected link_cut@T:D with D > 0");
      }
      return true;
    case FaultKind::kLinkDelay:
      if (args.size() != 2U || !to_number(args[0], out.duration_s) || !to_number(args[1], out.delay_us) ||
          out.delay_us < 0.0) {
        return bad("expected link_delay@T:D:US");
      }
      return true;
    case FaultKind::kSensorStuck: {
      const std::vector<std::string> pair = args.size() == 1U ? split(args[0], '=') : std::vector<std::string>{};
      if (pair.size() != 2U || pair[0].empty() || !to_number(pair[1], out.value)) {
        return bad("expected sensor_stuck@T:NAME=VALUE");
      }
      out.name = pair[0];
      return true;
    }
    case FaultKind::kPartMissing:
      if (args.size() != 1U || args[0].empty()) {
        return bad("expected part_missing@T:PART");
      }
      out.name = args[0];
      return true;
    case FaultKind::kJointPush: {
      double axis = 0.0;
      if (args.size() != 4U || !to_number(args[1], axis) || axis < 1.0 || !to_number(args[2], out.value) ||
          !to_number(args[3], out.duration_s)) {
        return bad("expected joint_push@T:ARM:AXIS:TORQUE:D (AXIS from 1)");
      }
      out.name = args[0];
      out.axis = static_cast<unsigned>(axis) - 1U;
      return true;
    }
    case FaultKind::kObstacle: {
      const std::vector<std::string> numbers = args.size() == 1U ? split(args[0], ',') : std::vector<std::string>{};
      if (numbers.size() != 6U) {
        return bad("expected obstacle@T:X,Y,Z,SX,SY,SZ");
      }
      for (std::size_t i = 0; i < 6U; ++i) {
        if (!to_number(numbers[i], out.box[i])) {
          return bad("obstacle numbers must be numbers");
        }
      }
      return true;
    }
  }
  return bad("unknown fault");
}

}  // namespace

const char* fault_kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::kLinkCut: return "link_cut";
    case FaultKind::kLinkDelay: return "link_delay";
    case FaultKind::kSensorStuck: return "sensor_stuck";
    case FaultKind::kPartMissing: return "part_missing";
    case FaultKind::kJointPush: return "joint_push";
    case FaultKind::kObstacle: return "obstacle";
  }
  return "?";
}

bool parse_fault(const std::string& text, Fault& out, std::string& error) {
  out = Fault{};
  out.text = text;
  const std::size_t at = text.find('@');
  if (at == std::string::npos) {
    error = "--fault '" + text + "': expected KIND@T[:ARGS]";
    return false;
  }
  const std::string kind = text.substr(0, at);
  const FaultKind kinds[] = {FaultKind::kLinkCut,     FaultKind::kLinkDelay, FaultKind::kSensorStuck,
                             FaultKind::kPartMissing, FaultKind::kJointPush, FaultKind::kObstacle};
  bool known = false;
  for (const FaultKind k : kinds) {
    if (kind == fault_kind_name(k)) {
      out.kind = k;
      known = true;
    }
  }
  if (!known) {
    error = "--fault '" + text +
            "': unknown kind '" + kind + "' (link_cut, link_delay, sensor_stuck, part_missing, joint_push, obstacle)";
    return false;
  }
  std::vector<std::string> args = split(text.substr(at + 1U), ':');
  if (args.empty() || !to_number(args[0], out.at_s) || out.at_s < 0.0) {
    error = "--fault '" + text + "': the time after '@' must be a number of seconds >= 0";
    return false;
  }
  args.erase(args.begin());
  return parse_arguments(args, out, error);
}

}  // namespace rtgen_sil
