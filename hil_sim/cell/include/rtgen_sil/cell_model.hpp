//===- cell_model.hpp - The ODE physics model of a robot cell ---*- C++ -*-===//
//
// The plant of the software-in-the-loop bench: the assembly cell of report
// RR-1441 §4.2.3 / §4.3 (two PUMA 560 arms, a conveyor, a gripper, the LeftHand
// fixture and its weight sensor, the parts), simulated with ODE 0.16 and commanded
// through the same HAL records the firmware writes (rtgen_rt/hal_types.hpp).
//
// The cell reads the files the generator reads: the task spec named by the
// layout (resources, conditions and their sensors) and the robot models the spec
// names (DH table, link inertias, actuators). The layout file adds the geometry
// (cell_layout.hpp, docs/sil-cell.md). Resource and sensor indices are the
// firmware's HAL ids: resource id = position in tasks.yaml `resources:`, sensor
// id = position of the sensor name among the conditions' `sensor:` fields.
//
// Usage (one lock-step tick of the bench):
//
//   std::string error;
//   std::unique_ptr<rtgen_sil::CellModel> cell =
//       rtgen_sil::CellModel::load("hil_sim/cells/cell43.yaml", error);
//   if (!cell) { std::cerr << error; return 1; }   // "file:line:col: error: ..."
//   for (;;) {
//     for (std::size_t r = 0; r < cell->resource_count(); ++r) cell->read_joints(r, state[r]);
//     for (std::size_t s = 0; s < cell->sensor_count(); ++s) value[s] = cell->sensor_value(s);
//     ... send them, receive the firmware's commands ...
//     cell->set_command(r, command);    // or clear_command(r) when none came
//     cell->step();                     // one fixed step (1 ms by default)
//     for (const rtgen_sil::CellEvent& e : cell->take_events()) log(e);
//   }
//
// Physics, in one paragraph (docs/sil-cell.md has the details and the measured
// agreement with the generated robot model): every link is an ODE body at its
// centre of mass with the published mass and inertia (repaired where no rigid body
// could have them, see notes()), joined by hinges placed by the standard or
// modified DH table, with the joint limits as hinge stops. A torque command drives
// the hinge with dJointAddHingeTorque, clamped to the actuator's max_torque; the
// reflected rotor inertia G^2 Jm acts about the joint axis through an implicit
// hinge-motor row (exactly the diagonal term of the model's mass matrix) and the
// viscous friction G^2 B as a torque. Gravity is the robot models' (-9.81 z).
// dWorldStep only: two runs with the same commands are bit-identical.
//
// Commands (a command stays in force until replaced, like a DAC):
//   manipulator  kTorque: value[0..n) joint torques (N m); kVelocity: joint
//                velocities through the drive; kHold / kPosition: joint positions
//                held by the drive's own loop (velocity = hold_gain * error, at
//                most max_torque).
//   conveyor     kVelocity: value[0] = surface speed (m/s, times speed_scale,
//                bounded by max_speed); kHold / kPosition: stopped.
//   gripper      kPosition: value[0] >= 0.5 opens (releases the part), < 0.5
//                closes; kHold: keeps its state. The gripper also closes by
//                itself at the end of an approach (the spec's grasps close it
//                there): tool point within grasp_tolerance of a part's centre and
//                slower than grasp_speed, unless it is being commanded open.
//   no command   (never commanded, or clear_command(): a lost link): the arm's
//                brakes lock every joint, the belt stops, the gripper keeps its
//                state.
//
// Thread safety: a CellModel is used from one thread at a time. Several may live
// in one process (ODE is initialised with dInitODE2 by the first, closed with
// dCloseODE by the last).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_CELL_MODEL_HPP_
#define RTGEN_SIL_CELL_MODEL_HPP_

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rtgen_rt/hal_types.hpp"
#include "rtgen_sil/cell_layout.hpp"

namespace rtgen_sil {

namespace internal {
class CellModelImpl;
}  // namespace internal

/// The kind of a resource, as declared in tasks.yaml.
enum class ResourceKind { kManipulator, kConveyor, kGripper, kFixture, kSensor };

/// Something that happened in the cell during a step.
///
/// kinds (and their fields):
///   part_spawned   part, where = belt              a part was put on the belt (at load)
///   part_arrived   part, where = belt, detail = sensor   the part cut the photocell beam
///   part_grasped   part, where = arm               the arm's gripper closed on it
///   part_released  part, where = arm               the gripper opened
///   part_on        part, where = LeftHand | floor | BeltA | <obstacle> | ...
///                                                  the part came to rest there (20 ms)
///   part_stored    part, where = place             a place took it from the arm
///   fault_injected detail = what                   stick_sensor, remove_part, ...
///   brake_state    where = arm, detail = engaged | released
///                                                  the brakes of this step differ from
///                                                  the last step's: at most one per arm
///                                                  and step, tick() before the step (the
///                                                  tick of the command that caused it);
///                                                  none at load (every arm starts braked)
///   arm_contact    where = arm, detail = obstacle  a link started touching an obstacle
struct CellEvent {
  std::uint64_t tick = 0;  ///< tick() after the step in which it happened (0: at load; brake_state: above)
  std::string kind;
  std::string part;
  std::string where;
  std::string detail;
};

/// Where a part is. `location` is the arm holding it (RobotA, RobotB), the thing
/// it rests on (BeltA, LeftHand, floor, an obstacle's name), `stored`, `removed`,
/// or `moving` (in the air or sliding between supports).
struct PartStatus {
  std::string id;                       ///< part1, part2, ... (the first nearest the belt's end)
  std::string location;
  std::array<double, 3> position{};     ///< centre, world frame (m)
};

/// A box in the world frame: centre, edge lengths, rotation about z.
struct WorldBox {
  std::string name;                     ///< used in events and part locations
  std::array<double, 3> center{};
  std::array<double, 3> size{};
  double yaw = 0.0;
};

/// A rigid frame in the world: R row-major (its columns are the frame's axes), p in m.
struct Frame {
  std::array<double, 9> R{};
  std::array<double, 3> p{};
};

class CellModel {
 public:
  /// Reads the layout file, the task spec it names and the spec's robot models,
  /// and builds the cell at its initial state (tick 0, arms braked at initial_q,
  /// parts on the belt; part_spawned events pending).
  ///
  /// @retval nullptr  on any error in any of the files; `error` then holds every
  ///                  diagnostic, each `file:line:col: error: message [tag]` with
  ///                  the source line and a caret.
  static std::unique_ptr<CellModel> load(const std::filesystem::path& layout_yaml, std::string& error);
  /// The same from the layout's text, read as if it were the file `as_if_at`:
  /// that name is in the diagnostics and `tasks:` is relative to its folder.
  /// Never throws for malformed text (the fuzz target tests/fuzz/cell_layout_fuzz.cpp).
  static std::unique_ptr<CellModel> load_from_text(std::string_view layout_yaml, const std::filesystem::path& as_if_at,
                                                   std::string& error);

  ~CellModel();
  CellModel(const CellModel&) = delete;
  CellModel& operator=(const CellModel&) = delete;

  // ---- Description --------------------------------------------------------

  /// The layout as read (arms, conveyors and sensors in HAL order).
  const CellLayout& layout() const;
  /// Resources of tasks.yaml, in its order (HAL resource ids).
  std::size_t resource_count() const;
  const std::string& resource_name(std::size_t resource) const;
  ResourceKind resource_kind(std::size_t resource) const;
  /// Axes of a resource's JointState: the robot's joints, 1 for a conveyor
  /// (travel, speed) and a gripper (1 open / 0 closed), 0 otherwise.
  std::size_t axis_count(std::size_t resource) const;
  /// Sensors of tasks.yaml, in HAL order.
  std::size_t sensor_count() const;
  const std::string& sensor_name(std::size_t sensor) const;
  /// What the cell changed in the published robot data so that ODE can simulate it
  /// (zero masses, inertias no rigid body has), one line per change.
  const std::vector<std::string>& notes() const;

  // ---- Commands -------------------------------------------------------------

  /// The command of `resource` from now on (see the file comment for each kind).
  /// Throws std::out_of_range for a bad resource, std::invalid_argument for a
  /// mode the resource cannot take, a wrong axis_count or a non-finite value.
  void set_command(std::size_t resource, const rtgen_rt::ActuatorCommand& command);
  /// No command for `resource` any more (the link is lost): arm braked, belt stopped.
  void clear_command(std::size_t resource);

  // ---- Time -----------------------------------------------------------------

  /// One fixed step of step_s(): actuators, collisions, dWorldStep, sensors,
  /// grasps and releases, events. Cost: docs/sil-cell.md ("Performance").
  void step();
  /// Steps done since load.
  std::uint64_t tick() const;
  /// tick() * step_s().
  double time_s() const;
  double step_s() const;

  // ---- Measurements ---------------------------------------------------------

  /// The joint state the firmware's HAL reads. Arms: q (rad, unwrapped, in the
  /// robot model's convention) and q dot; conveyor: travel (m) and surface speed
  /// (m/s); gripper: 1 open / 0 closed.
  void read_joints(std::size_t resource, rtgen_rt::JointState& state) const;
  /// The value the firmware thresholds (> 0.5 is true): the truth value of the
  /// sensor's condition (photocell: 1 = beam free; weight: 1 = below empty_below;
  /// proximity: 1 = part held). A stuck sensor returns its stuck value.
  double sensor_value(std::size_t sensor) const;
  /// The physical quantity behind it, for the log (photocell: 1 free / 0 cut;
  /// weight: filtered weight in N; proximity: 1 / 0). Not affected by stick_sensor.
  double sensor_raw(std::size_t sensor) const;
  /// sensor_value() as a one-channel sample.
  void read_sensor(std::size_t sensor, rtgen_rt::SensorSample& sample) const;

  // ---- Events and parts -----------------------------------------------------

  /// Events since the last call, in order.
  std::vector<CellEvent> take_events();
  /// Every part, in id order.
  std::vector<PartStatus> parts() const;

  // ---- Faults ---------------------------------------------------------------

  /// sensor_value(name) returns `value` from now on. Throws std::invalid_argument
  /// for an unknown sensor name.
  void stick_sensor(const std::string& name, double value);
  void unstick_sensor(const std::string& name);
  /// Takes a part out of the cell (it was never there). Throws
  /// std::invalid_argument for an unknown id.
  void remove_part(const std::string& id);
  /// A fixed box that parts and arm links collide with. Throws
  /// std::invalid_argument for an edge that is not > 0.
  void add_obstacle(const WorldBox& box);
  /// The same, axis-aligned, from {x, y, z, sx, sy, sz} (centre, edge lengths; the
  /// runner's fault plan `obstacle@T:X,Y,Z,SX,SY,SZ`), named obstacle<k>.
  void add_obstacle(const std::array<double, 6>& centre_and_size);
  /// Adds `torque` (N m) on joint `axis` of an arm during `duration_s`.
  void push_joint(std::size_t resource, std::size_t axis, double torque, double duration_s);
  /// Locks every joint of every arm (hinge motors at zero speed, each up to its
  /// actuator's max_torque) until release_brakes(); commands are ignored meanwhile.
  void engage_brakes();
  void release_brakes();
  /// True while an arm is braked (engage_brakes(), or no command).
  bool brakes_engaged(std::size_t resource) const;

  // ---- Inspection (tests, the bench) -----------------------------------------

  /// DH frame `link` of an arm in the world (0: the base frame, dof(): frame n),
  /// from the ODE bodies' poses.
  Frame link_frame(std::size_t resource, std::size_t link) const;
  /// The arm's tool point in the world (frame n origin + R_n tool).
  std::array<double, 3> tool_point(std::size_t resource) const;
  /// Places an arm at joint positions and velocities (a test and setup helper:
  /// no physics happens; a held part moves with the arm).
  void set_joint_state(std::size_t resource, const rtgen_rt::JointState& state);
  /// Contacts between the arm's links and obstacles in the last step.
  std::size_t obstacle_contacts(std::size_t resource) const;
  /// FNV-1a hash of the tick, every body's pose and velocity, the belts and the
  /// grippers: equal digests after equal commands show a deterministic run.
  std::uint64_t state_digest() const;

 private:
  explicit CellModel(std::unique_ptr<internal::CellModelImpl> impl);
  std::unique_ptr<internal::CellModelImpl> impl_;
};

}  // namespace rtgen_sil

#endif  // RTGEN_SIL_CELL_MODEL_HPP_
