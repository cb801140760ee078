//===- control_law.cpp - One tick of a generated control law --------------===//
#include "control_law.hpp"

#include "cell43_par_application.hpp"
#include "rtgen_rt/activity_context.hpp"
#include "rtgen_rt/condition_board.hpp"
#include "rtgen_rt/exec_slot.hpp"
#include "rtgen_rt/memory_hal.hpp"
#include "rtgen_rt/resource_table.hpp"

namespace rtgen::bench {

namespace app = rtgen_app_cell43_par;

struct LawUnderTest::Parts {
  rtgen_rt::MemoryHal<app::kResourceCount, 4U> hal;
  rtgen_rt::ResourceSlot resource_slots[app::kResourceCount];
  rtgen_rt::ResourceTable resources{resource_slots, app::kResourceCount};
  rtgen_rt::ConditionCell cells[app::kConditionCount];
  rtgen_rt::ConditionBoard conditions{cells, app::kConditionCount};
  rtgen_rt::ActivityEnvironment environment{};
  rtgen_rt::ExecSlot slot{};
  app::RAmoveToLHControl law;
  app::puma560_control::GravityHold hold;
};

LawUnderTest::LawUnderTest() : parts(new Parts) {
  Parts& p = *parts;
  static_cast<void>(p.resources.configure(app::kResourceRobotA, app::puma560_control::resource_config(p.hold)));
  p.environment.hal = &p.hal;
  p.environment.conditions = &p.conditions;
  p.environment.resources = &p.resources;
  p.environment.base_period_ns = 1000000U;
  p.slot.resource = app::kResourceRobotA;
  p.slot.started_at = 0U;
  const double q[6] = {2.147, 2.013, 0.342, 0.0, 0.804, 0.0};
  const double qd[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  set_joints(q, qd);
  rtgen_rt::ActivityContext context(p.environment, p.slot, rtgen_rt::index_of(app::Exec::RAmoveToLH));
  p.law.start(context);
}

LawUnderTest::~LawUnderTest() { delete parts; }

void LawUnderTest::set_joints(const double (&q)[6], const double (&qd)[6]) {
  rtgen_rt::JointState& s = parts->hal.joints(app::kResourceRobotA);
  s.axis_count = 6U;
  for (unsigned i = 0; i < 6; ++i) {
    s.position[i] = q[i];
    s.velocity[i] = qd[i];
  }
  parts->resources.refresh(parts->hal);
}

double LawUnderTest::torque0() const { return parts->slot.command.value[0]; }

void generated_law_tick(LawUnderTest& law, unsigned long tick) {
  LawUnderTest::Parts& p = *law.parts;
  p.environment.tick = static_cast<rtgen_rt::Tick>(tick);
  rtgen_rt::ActivityContext context(p.environment, p.slot, rtgen_rt::index_of(app::Exec::RAmoveToLH));
  static_cast<void>(p.law.step(0U, context));
  static_cast<void>(p.law.step(1U, context));
}

}  // namespace rtgen::bench
