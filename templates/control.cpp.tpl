// {{BANNER}}
#include "{{HEADER}}"

#include <cmath>
#include <cstring>

namespace {{NAMESPACE}} {

{{ROBOTS}}
void OneTickActivity::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  if (hook_ != nullptr) {
    hook_(context);
  }
}

rtgen_rt::StepResult OneTickActivity::step(std::uint16_t part, rtgen_rt::ActivityContext& context) {
  static_cast<void>(part);
  if ((sensor_ != rtgen_rt::kNone) && (condition_ != rtgen_rt::kNone)) {
    rtgen_rt::SensorSample sample{};
    if (context.read_sensor(sensor_, sample) && (sample.channel_count > 0U)) {
      context.publish_sample(condition_, sample.value[0] > 0.5);
    }
  }
  return rtgen_rt::StepResult::kDone;
}

void OneTickActivity::kill(rtgen_rt::ActivityContext& context) { static_cast<void>(context); }

void SamplingProcedureActivity::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  if (hook_ != nullptr) {
    hook_(context);
  }
}

rtgen_rt::StepResult SamplingProcedureActivity::step(std::uint16_t part, rtgen_rt::ActivityContext& context) {
  static_cast<void>(part);
  rtgen_rt::SensorSample sample{};
  if (context.read_sensor(sensor_, sample) && (sample.channel_count > 0U)) {
    context.publish_sample(condition_, sample.value[0] > 0.5);
  }
  return rtgen_rt::StepResult::kRunning;
}

void SamplingProcedureActivity::kill(rtgen_rt::ActivityContext& context) { static_cast<void>(context); }

bool read_force(rtgen_rt::ActivityContext& context, rtgen_rt::SensorId sensor,
                rtgen_rt::control::Vec3& force) noexcept {
  rtgen_rt::SensorSample sample{};
  if (!context.read_sensor(sensor, sample) || (sample.channel_count < 3U)) {
    return false;
  }
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    if (!std::isfinite(sample.value[i])) {
      return false;
    }
  }
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    force.v[i] = sample.value[i];
  }
  return true;
}

void ForceContactActivity::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  force_ = rtgen_rt::control::Vec3{};
  if (hook_ != nullptr) {
    hook_(context);
  }
}

rtgen_rt::StepResult ForceContactActivity::step(std::uint16_t part, rtgen_rt::ActivityContext& context) {
  static_cast<void>(part);
  if (condition_ == rtgen_rt::kNone) {
    return rtgen_rt::StepResult::kDone;
  }
  static_cast<void>(read_force(context, sensor_, force_));
  const bool contact = rtgen_rt::control::norm(force_) > threshold_;
  context.publish_sample(condition_, contact);
  return contact ? rtgen_rt::StepResult::kDone : rtgen_rt::StepResult::kRunning;
}

void ForceContactActivity::kill(rtgen_rt::ActivityContext& context) { static_cast<void>(context); }
{{CLASSES}}
}  // namespace {{NAMESPACE}}
