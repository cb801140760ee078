//===- firmware_closed_loop_test.cpp - The generated cell43 firmware on the cell --===//
//
// In one process, without DDS: the application rtgen generates for
// plans/cell43/par.tf (automaton, control laws, execution machine on a
// MemoryHal) reads the cell's joints and sensors each tick and its commands
// drive the cell - what the SIL bench does over DDS. The parts must go the whole
// way: belt, RobotA, LeftHand, RobotB, insertion place. The run ends as the spec
// says it does: BeltAcontrol's watchdog (no part for 20 s) raises BeltATimeout,
// a type-3 observer, and the plan stops with ERROR. This test puts 6 parts on
// the belt, closer together than cell43.yaml's 4.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "cell43_par_application.hpp"
#include "cell_test_support.hpp"
#include "rtgen_rt/memory_hal.hpp"

namespace {

using namespace rtgen_sil_test;
namespace app = rtgen_app_cell43_par;

TEST(CellWithFirmware, Cell43StoresItsPartsUntilTheBeltRunsEmpty) {
  auto cell = load_or_die(write_variant("six_parts.yaml", {{"count: 4", "count: 6"}, {"spacing: 0.18", "spacing: 0.14"}}));
  rtgen_rt::MemoryHal<app::kResourceCount, app::kSensorBindingCount> hal;
  rtgen_rt::MachineConfig config{};
  config.base_period_ns = 1000000U;
  static app::Machine machine(hal, config);
  static app::Application application;  // large: static storage, as on the target
  ASSERT_EQ(app::configure_application(machine, application), rtgen_rt::ConfigError::kNone);
  ASSERT_EQ(machine.start(), rtgen_rt::ConfigError::kNone);

  std::uint32_t writes[app::kResourceCount] = {};
  std::vector<double> stored;
  std::map<std::string, std::size_t> counts;
  double last_off_belt = 0.0, end = -1.0, peak_weight = 0.0;
  for (long k = 0; k < 80000; ++k) {
    for (std::size_t r = 0; r < cell->resource_count(); ++r) {
      cell->read_joints(r, hal.joints(static_cast<rtgen_rt::ResourceId>(r)));
    }
    for (std::size_t s = 0; s < cell->sensor_count(); ++s) {
      hal.set_sensor(static_cast<rtgen_rt::SensorId>(s), 0U, cell->sensor_value(s));
    }
    hal.set_time(static_cast<rtgen_rt::Nanoseconds>(k) * config.base_period_ns);
    if (machine.tick().mode != rtgen_rt::MachineMode::kRunning) {
      end = cell->time_s();
      break;
    }
    for (std::size_t r = 0; r < cell->resource_count(); ++r) {
      const auto id = static_cast<rtgen_rt::ResourceId>(r);
      if (hal.writes(id) != writes[r]) {
        writes[r] = hal.writes(id);
        cell->set_command(r, hal.command(id));
      } else {
        cell->clear_command(r);
      }
    }
    cell->step();
    peak_weight = std::max(peak_weight, cell->sensor_raw(kWeightSensor));
    for (const rtgen_sil::CellEvent& e : cell->take_events()) {
      ++counts[e.kind + " " + e.where];
      if (e.kind == "part_stored") stored.push_back(cell->time_s());
      if (e.kind == "part_grasped" && e.where == "RobotA") last_off_belt = cell->time_s();
    }
  }
  std::printf("parts stored at:");
  for (double t : stored) std::printf(" %.2f", t);
  std::printf(" s; the plan stopped at %.2f s (last part off the belt at %.2f s); LeftHand weight peak %.2f N\n", end,
              last_off_belt, peak_weight);
  for (const rtgen_sil::PartStatus& p : cell->parts()) std::printf("  %s: %s\n", p.id.c_str(), p.location.c_str());

  ASSERT_GE(stored.size(), 4U);
  for (std::size_t i = 1; i < stored.size(); ++i) EXPECT_LT(stored[i] - stored[i - 1], 12.0);  // RobotB's cycle
  EXPECT_EQ(counts["part_grasped RobotA"], 6U);
  EXPECT_EQ(counts["part_on LeftHand"], 6U);
  EXPECT_EQ(counts["part_on floor"], 0U);
  EXPECT_EQ(counts["arm_contact RobotA"] + counts["arm_contact RobotB"], 0U);
  // The end: BeltAcontrol's watchdog, 20 s after the last part left the belt.
  EXPECT_TRUE(machine.conditions().value(rtgen_rt::index_of(app::Condition::BeltATimeout)));
  EXPECT_NEAR(end - last_off_belt, 20.0, 0.5);
  EXPECT_FALSE(machine.conditions().value(rtgen_rt::index_of(app::Condition::RAtrackingError)));
  EXPECT_FALSE(machine.conditions().value(rtgen_rt::index_of(app::Condition::RBtrackingError)));
}

}  // namespace
