//===- cell_model_impl.hpp - The state behind CellModel -------------*- C++ -*-===//
//
// One ODE world with one simple space (collision filtering by category bits):
//   parts      collide with belts, fixtures, the floor, obstacles and each other;
//   arm links  collide with obstacles only (no self-collision, none with parts:
//              a gripper reaches into a part, and the arms never meet in the cell);
//   belts, belt end stops, fixtures, the floor and obstacles are static geoms.
// The member functions are spread over one file per concern: cell_model_impl.cpp
// (construction order, the world, commands, step, inspection), cell_arms.cpp
// (arms, grippers, brake_state), cell_belts.cpp (conveyors), cell_fixtures.cpp
// (fixture boxes), cell_sensors.cpp (sensors), cell_contacts.cpp (collisions),
// cell_parts.cpp (spawning, grasps, releases, places and storage, where each
// part is), cell_assembly.cpp (fixture locks, insertions) and cell_faults.cpp
// (fault injection).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_CELL_SRC_CELL_MODEL_IMPL_HPP_
#define RTGEN_SIL_CELL_SRC_CELL_MODEL_IMPL_HPP_

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <ode/ode.h>

#include <Eigen/Geometry>

#include "cell_spec.hpp"
#include "ode_arm.hpp"
#include "ode_library.hpp"
#include "rtgen_sil/cell_model.hpp"

namespace rtgen_sil::internal {

enum class GeomKind { kPart, kArmLink, kBelt, kBeltStop, kFixture, kFloor, kObstacle };

/// dGeomGetData of every geom points at one of these.
struct GeomTag {
  GeomKind kind = GeomKind::kFloor;
  std::size_t index = 0;  ///< part, arm, belt, fixture or obstacle index
};

// Collision categories (dGeomSetCategoryBits / dGeomSetCollideBits).
inline constexpr unsigned long kCategoryPart = 1UL << 0;
inline constexpr unsigned long kCategoryArm = 1UL << 1;
inline constexpr unsigned long kCategoryStatic = 1UL << 2;
inline constexpr unsigned long kCategoryObstacle = 1UL << 3;

struct ArmState {
  std::unique_ptr<OdeArm> arm;
  std::size_t resource = kNoIndex;
  std::size_t held_part = kNoIndex;
  std::size_t gripper = kNoIndex;  ///< index into grippers_
  std::size_t place = kNoIndex;    ///< index into layout places (release_at)
  bool braked_last_step = true;    ///< for brake_state: every arm starts braked (no command yet)
  std::size_t obstacle_contacts = 0;
  std::size_t previous_contacts = 0;
  std::size_t touched_obstacle = kNoIndex;
};

struct BeltState {
  ConveyorLayout layout;
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();  ///< horizontal unit, towards the discharge end
  Eigen::Vector3d end = Eigen::Vector3d::Zero();   ///< discharge end, on the belt axis, at the surface
  double length = 0.0;
  dGeomID box = nullptr;
  dGeomID stop = nullptr;
  double speed = 0.0;   ///< surface speed (m/s)
  double travel = 0.0;  ///< integral of the speed (m)
};

struct GripperState {
  std::string name;
  std::size_t arm = kNoIndex;
  bool open = false;
  bool commanded_open = false;  ///< the command in force is "open"
};

/// kAssembled: an insert fixed into its base (geom off; the base stands for both).
enum class PartState { kFree, kHeld, kStored, kRemoved, kAssembled };

struct PartRecord {
  std::string id;
  std::size_t kind = 0;                ///< index into CellLayout::parts
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
  PartState state = PartState::kFree;
  std::size_t arm = kNoIndex;          ///< holding arm
  dJointID attach = nullptr;
  std::size_t released_by = kNoIndex;  ///< arm that let it go, not re-taken until away
  Eigen::Vector3d stored_at = Eigen::Vector3d::Zero();
  // Supports, from this step's contacts.
  int support_rank = 0;                ///< 0: none; higher wins (fixture > belt > floor > obstacle > part)
  std::string support;                 ///< name of the best support this step
  std::size_t support_part = kNoIndex; ///< when resting on another part
  std::string location;                ///< resolved after the step ("moving" when none)
  std::string settling;                ///< location being confirmed for part_on
  std::uint64_t settle_steps = 0;
  std::string reported_on;             ///< last part_on where
  std::vector<bool> cuts_beam;         ///< per sensor (photocells only)
  bool asleep = false;                 ///< body disabled while it rests (see cell_parts.cpp)
  std::uint64_t still_steps = 0;
  std::size_t assembly = kNoIndex;     ///< into assemblies_ (base or insert of it)
  dJointID clamp = nullptr;            ///< a locked fixture holds it (cell_assembly.cpp)
  std::size_t clamp_fixture = kNoIndex;
  dJointFeedback clamp_force{};        ///< the clamp's force, part of the fixture's load
};

/// The index of the entry of `items` named `name` (the layout's names are unique), or kNoIndex.
template <typename Named>
std::size_t index_named(const std::vector<Named>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return i;
  }
  return kNoIndex;
}

/// Two parts made one by an insertion (cell_assembly.cpp).
struct AssemblyRecord {
  std::string id;                      ///< asm1, asm2 ...
  std::size_t layout = kNoIndex;       ///< into CellLayout::assemblies
  std::size_t base = kNoIndex;         ///< parts
  std::size_t insert = kNoIndex;
  dJointID joint = nullptr;            ///< insert fixed to base
};

struct SensorState {
  SensorLayout layout;
  std::size_t target = kNoIndex;  ///< belt, fixture or arm index
  dGeomID ray = nullptr;
  double weight = 0.0;            ///< filtered (N): weight and force sensors
  double raw = 0.0;
  double value = 0.0;
  bool stuck = false;
  double stuck_value = 0.0;
};

struct ObstacleState {
  WorldBox box;
  dGeomID geom = nullptr;
};

/// One contact between a part and a fixture, whose force feeds a weight sensor.
struct FixtureContact {
  std::size_t fixture = kNoIndex;
  std::size_t part = kNoIndex;
};

class CellModelImpl {
 public:
  explicit CellModelImpl(CellSpec spec);
  ~CellModelImpl();
  CellModelImpl(const CellModelImpl&) = delete;
  CellModelImpl& operator=(const CellModelImpl&) = delete;

  // The public API (cell_model.cpp forwards to these after checking indices).
  void set_command(std::size_t resource, const rtgen_rt::ActuatorCommand& command);
  void clear_command(std::size_t resource);
  void step();
  void read_joints(std::size_t resource, rtgen_rt::JointState& state) const;
  double sensor_value(std::size_t sensor) const;
  double sensor_raw(std::size_t sensor) const { return sensors_[sensor].raw; }
  std::vector<CellEvent> take_events();
  std::vector<PartStatus> parts() const;
  void stick_sensor(const std::string& name, double value);
  void unstick_sensor(const std::string& name);
  void remove_part(const std::string& id);
  void add_obstacle(const WorldBox& box);
  void push_joint(std::size_t resource, std::size_t axis, double torque, double duration_s);
  void engage_brakes();
  void release_brakes();
  bool brakes_engaged(std::size_t resource) const;
  Frame link_frame(std::size_t resource, std::size_t link) const;
  std::array<double, 3> tool_point(std::size_t resource) const;
  void set_joint_state(std::size_t resource, const rtgen_rt::JointState& state);
  std::size_t obstacle_contacts(std::size_t resource) const;
  std::uint64_t state_digest() const;

  const CellSpec& spec() const { return spec_; }
  const std::vector<std::string>& notes() const { return notes_; }
  std::uint64_t tick() const { return tick_; }
  double step_s() const { return spec_.layout.physics.step_s; }
  /// The arm of a manipulator resource (throws std::invalid_argument otherwise).
  std::size_t arm_index(std::size_t resource, const char* what) const;
  ArmState& arm_of(std::size_t resource, const char* what);
  const ArmState& arm_of(std::size_t resource, const char* what) const;

  // cell_arms.cpp
  void build_arms();
  std::size_t manipulator_resource(std::size_t arm) const;
  void build_grippers();
  void report_brake_changes();

  // cell_belts.cpp
  void build_belts();
  BeltState make_belt(std::size_t index);

  // cell_fixtures.cpp
  void build_fixtures();

  // cell_sensors.cpp
  void build_sensors();
  SensorState make_sensor(const SensorLayout& layout) const;
  void update_sensors();
  double measure(std::size_t sensor);
  bool beam_cut(std::size_t sensor);
  double filter_load(SensorState& sensor) const;

  // cell_contacts.cpp
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);
  void collide_part(std::size_t part, dGeomID part_geom, dGeomID other);
  void collide_arm(std::size_t arm, dGeomID link_geom, dGeomID obstacle);
  void read_fixture_forces();
  bool collides(const PartRecord& a, const PartRecord& b) const;

  // cell_parts.cpp
  void spawn_parts();
  void spawn_kind(std::size_t kind);
  void freeze_stored(PartRecord& part);
  void release_by_grippers();
  void update_grasps();
  void attach(std::size_t arm, std::size_t part);
  void detach(std::size_t part);
  void store(std::size_t part, std::size_t place);
  void update_part_locations();
  void update_sleep();
  void wake(std::size_t part);
  void wake_parts_on(const std::string& support);
  std::string support_name(const GeomTag& tag) const;
  Eigen::Vector3d grip_point(const PartRecord& part) const;

  // cell_assembly.cpp
  void init_assemblies();
  void command_fixture(std::size_t fixture, const rtgen_rt::ActuatorCommand& command);
  void lock_fixture(std::size_t fixture);
  void centre_on_fixture(PartRecord& part, std::size_t fixture);
  void unlock_fixture(std::size_t fixture);
  bool try_insert(std::size_t arm);
  void assemble(std::size_t base, std::size_t insert, std::size_t layout);
  bool insertion_in_place(const SensorLayout& sensor, std::size_t assembly_layout) const;
  bool assembly_ready(std::size_t assembly_layout) const;
  const std::string& unit_id(const PartRecord& part) const;

  // cell_model_impl.cpp
  void build_world();
  void event(std::string kind, std::string part, std::string where, std::string detail);
  GeomTag* tag(GeomKind kind, std::size_t index);
  /// Tags `geom` and puts it in collision category `category`, colliding with `collide_with`.
  void classify_geom(dGeomID geom, GeomKind kind, std::size_t index, unsigned long category,
                     unsigned long collide_with);

  // State, shared by the implementation files.
  OdeLibrary ode_;  // first: ODE is initialised before, closed after everything below
  CellSpec spec_;
  std::vector<std::string> notes_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dGeomID floor_ = nullptr;
  std::deque<GeomTag> tags_;  // stable addresses
  std::vector<ArmState> arms_;
  std::vector<BeltState> belts_;
  std::vector<GripperState> grippers_;
  std::vector<dGeomID> fixtures_;
  std::vector<int> fixture_locked_;        // per fixture: -1 not a resource, 0 unlocked, 1 locked
  std::vector<AssemblyRecord> assemblies_;
  std::vector<std::size_t> assembly_count_;  // per CellLayout::assemblies entry
  std::vector<char> kinds_collide_;        // part kind x part kind: 0 = an insert and its base
  std::vector<ObstacleState> obstacles_;
  std::vector<PartRecord> parts_;
  std::vector<SensorState> sensors_;
  std::vector<dJointFeedback> feedback_;   // one per fixture contact, sized once
  std::vector<FixtureContact> fixture_contacts_;
  std::vector<double> fixture_force_;      // per fixture, this step (N)
  std::vector<CellEvent> events_;
  std::uint64_t tick_ = 0;
  std::uint64_t settle_steps_ = 20;        // part_on after this many steps on the same support
};

}  // namespace rtgen_sil::internal

#endif  // RTGEN_SIL_CELL_SRC_CELL_MODEL_IMPL_HPP_
