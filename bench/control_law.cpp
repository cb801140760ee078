//===- control_law.cpp - One tick of a generated control law --------------===//
#include "control_law.hpp"

namespace rtgen::bench {

LawUnderTest::LawUnderTest() noexcept {
  const double q[6] = {2.147, 2.013, 0.342, 0.0, 0.804, 0.0};
  const double qd[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  set_joints(q, qd);
  rtgen_rt::ActivityContext context = rig.context(rtgen_rt::index_of(law_app::Exec::RAmoveToLH));
  law.start(context);
}

void LawUnderTest::set_joints(const double (&q)[6], const double (&qd)[6]) noexcept {
  rtgen_rt::JointState& s = rig.hal.joints(law_app::kResourceRobotA);
  s.axis_count = 6U;
  for (unsigned i = 0; i < 6; ++i) {
    s.position[i] = q[i];
    s.velocity[i] = qd[i];
  }
  rig.measure();
}

void generated_law_tick(LawUnderTest& law, unsigned long tick) {
  law.rig.environment.tick = static_cast<rtgen_rt::Tick>(tick);
  rtgen_rt::ActivityContext context = law.rig.context(rtgen_rt::index_of(law_app::Exec::RAmoveToLH));
  static_cast<void>(law.law.step(0U, context));
  static_cast<void>(law.law.step(1U, context));
}

}  // namespace rtgen::bench
