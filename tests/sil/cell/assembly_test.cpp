//===- assembly_test.cpp - The §4.4 cell: lock, insertion, assembly ----------===//
//
// hil_sim/cells/assembly44.yaml driven like its firmware (computed torque along
// straight wrist lines to the poses of plans/assembly44/tasks.yaml, discrete
// fixture commands as LHlocking / LHunlocking write them): part A from BeltA onto
// the LeftHand, the lock, part B from BeltB over it (InPlaceForInsertion), the
// insertion into an assembly, AssemblyReady, RobotB's grasp (refused while the
// LeftHand is locked) and the storage of the assembly as one part.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>

#include "cell_test_support.hpp"

namespace {

using namespace rtgen_sil_test;

// HAL ids of assembly44 (the generated assembly44_par_application.hpp; checked by
// name in Assembly44Layout.HalNumbering).
constexpr std::size_t kBeltB = 4, kLeftHand = 5;
constexpr std::size_t kBeltAEnd = 0, kBeltBEnd = 1, kLHWeight = 2, kLHInsertion = 3, kLHAssembly = 4, kLHForce = 5,
                      kRAProx44 = 6, kRBProx44 = 7;

std::string assembly44_path() { return source_path("hil_sim/cells/assembly44.yaml"); }

bool has_event(const std::vector<rtgen_sil::CellEvent>& events, const std::string& kind, const std::string& part,
               const std::string& where) {
  for (const rtgen_sil::CellEvent& e : events) {
    if (e.kind == kind && e.part == part && e.where == where) return true;
  }
  return false;
}

std::string location(const rtgen_sil::CellModel& cell, const std::string& id) {
  for (const rtgen_sil::PartStatus& p : cell.parts()) {
    if (p.id == id) return p.location;
  }
  return "(none)";
}

void command_discrete(rtgen_sil::CellModel& cell, std::size_t resource, rtgen_rt::CommandMode mode, double value) {
  rtgen_rt::ActuatorCommand c;
  c.mode = mode;
  c.axis_count = 1;
  c.value[0] = value;
  cell.set_command(resource, c);
}

TEST(Assembly44Layout, HalNumbering) {
  const auto cell = load_or_die(assembly44_path());
  const std::vector<std::string> resources = {"RobotA", "RobotB", "RAgripper", "BeltA", "BeltB", "LeftHand"};
  ASSERT_EQ(cell->resource_count(), resources.size());
  for (std::size_t r = 0; r < resources.size(); ++r) EXPECT_EQ(cell->resource_name(r), resources[r]);
  EXPECT_EQ(cell->resource_kind(kLeftHand), rtgen_sil::ResourceKind::kFixture);
  const std::vector<std::string> sensors = {"BeltA_end_cell", "BeltB_end_cell", "LH_weight", "LH_insertion_cell",
                                            "LH_assembly_cell", "LH_force", "RA_prox", "RB_prox"};
  ASSERT_EQ(cell->sensor_count(), sensors.size());
  for (std::size_t s = 0; s < sensors.size(); ++s) EXPECT_EQ(cell->sensor_name(s), sensors[s]);
  // Three parts of each kind; no assembly yet.
  const auto parts = cell->parts();
  ASSERT_EQ(parts.size(), 6U);
  EXPECT_EQ(parts[0].id, "A1");
  EXPECT_EQ(parts[3].id, "B1");
  EXPECT_EQ(parts[3].location, "BeltB");
  EXPECT_EQ(cell->sensor_value(kLHWeight), 1.0);     // LHEmpty
  EXPECT_EQ(cell->sensor_value(kLHInsertion), 0.0);
  EXPECT_EQ(cell->sensor_value(kLHAssembly), 0.0);
  EXPECT_EQ(cell->sensor_value(kLHForce), 0.0);
}

TEST(Assembly44Layout, LoadFromTextResolvesTasksAndReportsErrors) {
  std::string text;
  {
    std::string error;
    const auto cell = rtgen_sil::CellModel::load(assembly44_path(), error);
    ASSERT_TRUE(cell) << error;
  }
  std::FILE* f = std::fopen(assembly44_path().c_str(), "rb");
  ASSERT_NE(f, nullptr);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  std::string error;
  EXPECT_TRUE(rtgen_sil::CellModel::load_from_text(text, assembly44_path(), error)) << error;
  // The same text elsewhere: tasks: does not resolve, and the message says where.
  EXPECT_FALSE(rtgen_sil::CellModel::load_from_text(text, "/nonexistent/dir/a.yaml", error));
  EXPECT_NE(error.find("/nonexistent/dir/a.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("cannot read the task spec"), std::string::npos) << error;
  // An assembly of a kind that does not exist, a sensor key of another kind.
  std::string bad = text;
  bad.replace(bad.find("insert: B"), 9, "insert: C");
  EXPECT_FALSE(rtgen_sil::CellModel::load_from_text(bad, assembly44_path(), error));
  EXPECT_NE(error.find("'C' is not a part kind of the layout"), std::string::npos) << error;
  bad = text;
  bad.replace(bad.find("high_above: 30.0"), 16, "empty_below: 3.0");
  EXPECT_FALSE(rtgen_sil::CellModel::load_from_text(bad, assembly44_path(), error));
  EXPECT_NE(error.find("'empty_below' does not apply to a force sensor"), std::string::npos) << error;
}

class Assembly44Cycle : public ::testing::Test {
 protected:
  void SetUp() override {
    cell_ = load_or_die(assembly44_path());
    // Start on the forward branch with the tool down (cell43's initial configurations).
    Vec6 qa, qb;
    qa << -0.394700, 1.047744, -3.258289, 0.0, -0.931047, 2.746892;   // wrist at [0.45, -0.35, 0.10]
    qb << 1.232093, 1.179074, -3.467010, 0.0, -0.853657, -1.909500;   // wrist at [0.30, 0.40, 0.10]
    set_joints(*cell_, kRobotA, qa);
    set_joints(*cell_, kRobotB, qb);
    command_hold(*cell_, kRobotA, qa);
    command_hold(*cell_, kRobotB, qb);
  }
  void line(std::size_t arm, const Eigen::Vector3d& p, double duration, int until_sensor = -1) {
    const std::size_t other = arm == kRobotA ? kRobotB : kRobotA;
    command_hold(*cell_, other, joint_positions(*cell_, other));
    std::function<bool()> stop = [] { return false; };
    if (until_sensor >= 0) stop = [&] { return cell_->sensor_value(static_cast<std::size_t>(until_sensor)) > 0.5; };
    ASSERT_TRUE(drive_line(*cell_, arm, p, duration, 0.3, stop)) << "no IK on the way to " << p.transpose();
    command_hold(*cell_, arm, joint_positions(*cell_, arm));
  }
  void belt_to_end(std::size_t belt, std::size_t end_cell) {
    command_discrete(*cell_, belt, rtgen_rt::CommandMode::kVelocity, 0.1);
    ASSERT_GT(step_until(*cell_, 5.0, [&] { return cell_->sensor_value(end_cell) < 0.5; }), 0.0);
    command_discrete(*cell_, belt, rtgen_rt::CommandMode::kVelocity, 0.0);
    for (int k = 0; k < 100; ++k) cell_->step();
  }
  void steps(int n) {
    for (int k = 0; k < n; ++k) cell_->step();
  }
  void collect() {
    for (rtgen_sil::CellEvent& e : cell_->take_events()) events_.push_back(std::move(e));
  }
  std::unique_ptr<rtgen_sil::CellModel> cell_;
  std::vector<rtgen_sil::CellEvent> events_;
};

TEST_F(Assembly44Cycle, LockInsertAssembleStore) {
  const double g = 9.81;
  // Part A: BeltA, RAgripOnBeltA, RAmoveToLH, RAputOnLH.
  belt_to_end(kBeltA, kBeltAEnd);
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.02), 1.5, static_cast<int>(kRAProx44));
  ASSERT_EQ(location(*cell_, "A1"), "RobotA");
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.15), 1.0);
  line(kRobotA, Eigen::Vector3d(0.40, 0.35, 0.15), 3.0);
  command_gripper(*cell_, 1.0);
  steps(400);
  command_discrete(*cell_, kRAgripper, rtgen_rt::CommandMode::kHold, 1.0);
  EXPECT_EQ(location(*cell_, "A1"), "LeftHand");
  EXPECT_EQ(cell_->sensor_value(kLHWeight), 0.0);  // NOT LHEmpty
  EXPECT_NEAR(cell_->sensor_raw(kLHWeight), 0.04 * g, 0.01);

  // LHlocking: the clamp takes A1; its weight is still measured, through the clamp.
  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 0.0);
  steps(100);
  collect();
  EXPECT_TRUE(has_event(events_, "fixture_locked", "", "LeftHand"));
  EXPECT_NEAR(cell_->sensor_raw(kLHWeight), 0.04 * g, 0.01);
  EXPECT_EQ(cell_->sensor_value(kLHForce), 0.0);
  EXPECT_EQ(cell_->sensor_value(kLHInsertion), 0.0);  // only A is there

  // Part B: RAmoveToBeltB, BeltB, RAgripOnBeltB, RAmoveToLH: both parts in place.
  line(kRobotA, Eigen::Vector3d(0.50, 0.05, 0.10), 3.0);
  belt_to_end(kBeltB, kBeltBEnd);
  line(kRobotA, Eigen::Vector3d(0.50, 0.05, 0.02), 1.5, static_cast<int>(kRAProx44));
  ASSERT_EQ(location(*cell_, "B1"), "RobotA");
  line(kRobotA, Eigen::Vector3d(0.40, 0.35, 0.15), 3.0);
  EXPECT_EQ(cell_->sensor_value(kLHInsertion), 1.0);  // InPlaceForInsertion
  EXPECT_EQ(cell_->sensor_value(kLHAssembly), 0.0);

  // LHinserting + LHunlocking, RAinsertInLH: B1 reaches its seat and is fixed to A1.
  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 1.0);
  line(kRobotA, Eigen::Vector3d(0.40, 0.35, 0.09), 2.0);
  steps(100);
  collect();
  EXPECT_TRUE(has_event(events_, "part_assembled", "asm1", "LeftHand"));
  EXPECT_TRUE(has_event(events_, "part_released", "B1", "RobotA"));
  EXPECT_EQ(cell_->sensor_value(kRAProx44), 0.0);
  EXPECT_EQ(location(*cell_, "B1"), "asm1");
  EXPECT_EQ(location(*cell_, "asm1"), "LeftHand");
  EXPECT_EQ(cell_->sensor_value(kLHAssembly), 1.0);  // AssemblyReady: assembled, unlocked
  EXPECT_EQ(cell_->sensor_value(kLHInsertion), 1.0);
  EXPECT_NEAR(cell_->sensor_raw(kLHWeight), 0.06 * g, 0.01);
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.10), 3.0);  // RAmoveToBeltA: away

  // Locked again (the LeftHand's loop): RobotB's gripper cannot take a clamped part.
  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 0.0);
  steps(10);
  EXPECT_EQ(cell_->sensor_value(kLHAssembly), 0.0);
  line(kRobotB, Eigen::Vector3d(0.40, -0.35, 0.20), 3.0);
  line(kRobotB, Eigen::Vector3d(0.40, -0.35, 0.12), 1.5, static_cast<int>(kRBProx44));
  steps(200);
  EXPECT_EQ(cell_->sensor_value(kRBProx44), 0.0);
  // Unlocked: the waiting gripper closes on the assembly's grip point.
  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 1.0);
  ASSERT_GT(step_until(*cell_, 0.1, [&] { return cell_->sensor_value(kRBProx44) > 0.5; }), 0.0);
  collect();
  EXPECT_TRUE(has_event(events_, "part_grasped", "A1", "RobotB"));
  EXPECT_EQ(location(*cell_, "asm1"), "RobotB");

  // RBmoveToInsertPlace, RBinsertInPlace: stored as one, with the assembly's id.
  line(kRobotB, Eigen::Vector3d(0.30, 0.40, 0.10), 3.0);
  EXPECT_EQ(cell_->sensor_value(kLHWeight), 1.0);  // LHEmpty again
  EXPECT_EQ(location(*cell_, "B1"), "asm1");       // came along
  line(kRobotB, Eigen::Vector3d(0.30, 0.40, 0.04), 2.0);
  collect();
  EXPECT_TRUE(has_event(events_, "part_stored", "asm1", "InsertPlace"));
  EXPECT_EQ(location(*cell_, "A1"), "stored");
  EXPECT_EQ(location(*cell_, "B1"), "stored");
  EXPECT_EQ(location(*cell_, "asm1"), "stored");
  EXPECT_EQ(cell_->parts().size(), 7U);  // 6 parts and the assembly
  for (const char* id : {"A2", "A3"}) EXPECT_EQ(location(*cell_, id), "BeltA");
  for (const char* id : {"B2", "B3"}) EXPECT_EQ(location(*cell_, id), "BeltB");
}

}  // namespace

// The LeftHand's clamp is self-centring (V-jaws): part A released off the axis
// (here 1.5 cm / 1 cm, as a position-only grasp may) and locked as soon as it is
// weighed — still bouncing, as the generated WHEN(NOT LHEmpty, LHlocking) does —
// is brought to the axis, upright, at rest on the top face, and stays there once
// unlocked (the insertion that follows needs it within 4 mm of the seat).
TEST_F(Assembly44Cycle, LockCentresThePartOnTheFixtureAxis) {
  const Eigen::Vector3d axis(0.40, 0.35, 0.74683 + 0.055 / 2.0);  // A's centre, centred on the LeftHand
  belt_to_end(kBeltA, kBeltAEnd);
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.02), 1.5, static_cast<int>(kRAProx44));
  line(kRobotA, Eigen::Vector3d(0.45, -0.35, 0.15), 1.0);
  line(kRobotA, Eigen::Vector3d(0.415, 0.34, 0.15), 3.0);
  collect();
  command_gripper(*cell_, 1.0);
  ASSERT_GT(step_until(*cell_, 1.0, [&] { return cell_->sensor_value(kLHWeight) < 0.5; }), 0.0);
  command_discrete(*cell_, kRAgripper, rtgen_rt::CommandMode::kHold, 1.0);
  const auto centre = [&]() -> Eigen::Vector3d {
    for (const rtgen_sil::PartStatus& p : cell_->parts()) {
      if (p.id == "A1") return Eigen::Vector3d(p.position[0], p.position[1], p.position[2]);
    }
    return Eigen::Vector3d::Zero();
  };
  const Eigen::Vector3d landed = centre();
  EXPECT_GT(std::hypot(landed.x() - axis.x(), landed.y() - axis.y()), 0.01);  // off the axis
  ASSERT_EQ(location(*cell_, "A1"), "LeftHand");

  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 0.0);
  const std::uint64_t locked_at = cell_->tick();
  std::vector<rtgen_sil::CellEvent> lock_events = cell_->take_events();
  ASSERT_GE(lock_events.size(), 2U);
  const rtgen_sil::CellEvent& centred = lock_events[lock_events.size() - 2];
  EXPECT_EQ(centred.kind, "part_centred");
  EXPECT_EQ(centred.part, "A1");
  EXPECT_EQ(centred.where, "LeftHand");
  EXPECT_EQ(centred.tick, locked_at);
  EXPECT_EQ(centred.detail.rfind("moved 1", 0), 0U) << centred.detail;  // 1x mm
  EXPECT_EQ(lock_events.back().kind, "fixture_locked");
  EXPECT_EQ(lock_events.back().detail, "A1");
  EXPECT_LT((centre() - axis).norm(), 1e-12);  // at once, exactly
  steps(500);
  EXPECT_LT((centre() - axis).norm(), 1e-5);   // held there (the clamp's fixed joint)
  EXPECT_NEAR(cell_->sensor_raw(kLHWeight), 0.04 * 9.81, 0.01);

  // Unlocked (LHinserting lasts one tick: the generated LHunlocking follows at once,
  // while RobotA is still on its way down): the part stays where the jaws put it,
  // and B reaches its seat on the axis.
  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 1.0);
  steps(500);
  EXPECT_LT((centre() - axis).norm(), 1e-5);
  line(kRobotA, Eigen::Vector3d(0.50, 0.05, 0.10), 3.0);
  belt_to_end(kBeltB, kBeltBEnd);
  line(kRobotA, Eigen::Vector3d(0.50, 0.05, 0.02), 1.5, static_cast<int>(kRAProx44));
  line(kRobotA, Eigen::Vector3d(0.40, 0.35, 0.15), 3.0);
  EXPECT_EQ(cell_->sensor_value(kLHInsertion), 1.0);
  line(kRobotA, Eigen::Vector3d(0.40, 0.35, 0.09), 2.0);
  collect();
  EXPECT_TRUE(has_event(events_, "part_assembled", "asm1", "LeftHand"));
  EXPECT_LT((centre() - axis).norm(), 1e-4);  // B's weight on the soft contacts

  // Locking the assembly centres it as one (the insert moves with its base): nothing to do here.
  command_discrete(*cell_, kLeftHand, rtgen_rt::CommandMode::kPosition, 0.0);
  lock_events = cell_->take_events();
  ASSERT_GE(lock_events.size(), 2U);
  EXPECT_EQ(lock_events[lock_events.size() - 2].kind, "part_centred");
  EXPECT_EQ(lock_events[lock_events.size() - 2].part, "asm1");
  EXPECT_EQ(lock_events[lock_events.size() - 2].detail.rfind("moved 0.0 mm", 0), 0U);
}
