//===- cell_model_impl.cpp - Building and stepping the cell ---------------===//
#include "cell_model_impl.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

constexpr double kSettleTime = 0.02;  // s on one support before part_on

void check_finite(const rtgen_rt::ActuatorCommand& command, const std::string& resource) {
  for (std::uint8_t i = 0; i < command.axis_count && i < rtgen_rt::kMaxAxes; ++i) {
    if (!std::isfinite(command.value[i])) {
      throw std::invalid_argument("command for '" + resource + "': value[" + std::to_string(i) + "] is not finite");
    }
  }
}

[[noreturn]] void bad_mode(const std::string& resource, const char* takes) {
  throw std::invalid_argument("command for '" + resource + "': " + takes);
}

void need_axes(const rtgen_rt::ActuatorCommand& command, std::size_t axes, const std::string& resource) {
  if (command.axis_count != axes) {
    throw std::invalid_argument("command for '" + resource + "': axis_count " + std::to_string(command.axis_count) +
                                ", expected " + std::to_string(axes));
  }
}

/// FNV-1a, 64 bits, over raw bytes.
class Digest {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 1099511628211ULL;
    }
  }
  void add(double value) { add(&value, sizeof value); }
  void add_body(dBodyID body) {
    add(dBodyGetPosition(body), 3 * sizeof(dReal));
    add(dBodyGetQuaternion(body), 4 * sizeof(dReal));
    add(dBodyGetLinearVel(body), 3 * sizeof(dReal));
    add(dBodyGetAngularVel(body), 3 * sizeof(dReal));
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

Frame to_frame(const Eigen::Isometry3d& pose) {
  Frame out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.R[static_cast<std::size_t>(3 * i + j)] = pose.linear()(i, j);
    out.p[static_cast<std::size_t>(i)] = pose.translation()[i];
  }
  return out;
}

}  // namespace

// ---- Construction ------------------------------------------------------------

CellModelImpl::CellModelImpl(CellSpec spec) : spec_(std::move(spec)) {
  build_world();
  build_arms();      // cell_arms.cpp
  build_grippers();
  build_belts();     // cell_belts.cpp
  build_fixtures();  // cell_fixtures.cpp
  init_assemblies(); // cell_assembly.cpp
  build_sensors();   // cell_sensors.cpp
  spawn_parts();     // cell_parts.cpp
  update_sensors();
}

/// The ODE world, its collision space and the floor.
void CellModelImpl::build_world() {
  const PhysicsLayout& physics = spec_.layout.physics;
  world_ = dWorldCreate();
  dWorldSetGravity(world_, spec_.gravity[0], spec_.gravity[1], spec_.gravity[2]);
  dWorldSetERP(world_, physics.erp);
  dWorldSetCFM(world_, physics.cfm);
  dWorldSetAutoDisableFlag(world_, 0);
  dWorldSetContactSurfaceLayer(world_, 0.0005);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  settle_steps_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::lround(kSettleTime / physics.step_s)));
  floor_ = dCreatePlane(space_, 0.0, 0.0, 1.0, 0.0);
  classify_geom(floor_, GeomKind::kFloor, 0, kCategoryStatic, kCategoryPart);
}

CellModelImpl::~CellModelImpl() {
  for (SensorState& sensor : sensors_) {
    if (sensor.ray != nullptr) dGeomDestroy(sensor.ray);
  }
  arms_.clear();
  if (contacts_ != nullptr) dJointGroupDestroy(contacts_);
  if (space_ != nullptr) dSpaceDestroy(space_);  // and the geoms in it
  if (world_ != nullptr) dWorldDestroy(world_);  // and the bodies and joints
}

GeomTag* CellModelImpl::tag(GeomKind kind, std::size_t index) {
  tags_.push_back(GeomTag{kind, index});
  return &tags_.back();
}

void CellModelImpl::classify_geom(dGeomID geom, GeomKind kind, std::size_t index, unsigned long category,
                                  unsigned long collide_with) {
  dGeomSetData(geom, tag(kind, index));
  dGeomSetCategoryBits(geom, category);
  dGeomSetCollideBits(geom, collide_with);
}

void CellModelImpl::event(std::string kind, std::string part, std::string where, std::string detail) {
  events_.push_back(CellEvent{tick_, std::move(kind), std::move(part), std::move(where), std::move(detail)});
}

std::vector<CellEvent> CellModelImpl::take_events() {
  std::vector<CellEvent> out;
  out.swap(events_);
  return out;
}

std::size_t CellModelImpl::arm_index(std::size_t resource, const char* what) const {
  const ResourceEntry& entry = spec_.resources.at(resource);
  if (entry.kind != ResourceKind::kManipulator) {
    throw std::invalid_argument(std::string(what) + ": '" + entry.name + "' is not a manipulator");
  }
  return entry.index;
}

ArmState& CellModelImpl::arm_of(std::size_t resource, const char* what) { return arms_[arm_index(resource, what)]; }

const ArmState& CellModelImpl::arm_of(std::size_t resource, const char* what) const {
  return arms_[arm_index(resource, what)];
}

// ---- Commands ----------------------------------------------------------------

void CellModelImpl::set_command(std::size_t resource, const rtgen_rt::ActuatorCommand& command) {
  const ResourceEntry& entry = spec_.resources.at(resource);
  check_finite(command, entry.name);
  using rtgen_rt::CommandMode;
  switch (entry.kind) {
    case ResourceKind::kManipulator: {
      OdeArm& arm = *arms_[entry.index].arm;
      need_axes(command, arm.dof(), entry.name);
      switch (command.mode) {
        case CommandMode::kTorque: arm.command_torque(command.value); break;
        case CommandMode::kVelocity: arm.command_velocity(command.value); break;
        case CommandMode::kPosition:
        case CommandMode::kHold: arm.command_hold(command.value); break;
      }
      break;
    }
    case ResourceKind::kConveyor: {
      BeltState& belt = belts_[entry.index];
      const double speed_before = belt.speed;
      if (command.mode == CommandMode::kVelocity) {
        need_axes(command, 1, entry.name);
        belt.speed = std::clamp(command.value[0] * belt.layout.speed_scale, -belt.layout.max_speed, belt.layout.max_speed);
      } else if (command.mode == CommandMode::kHold || command.mode == CommandMode::kPosition) {
        belt.speed = 0.0;
      } else {
        bad_mode(entry.name, "a conveyor takes kVelocity, kHold or kPosition");
      }
      if (belt.speed != speed_before) wake_parts_on(belt.layout.name);
      break;
    }
    case ResourceKind::kGripper: {
      GripperState& gripper = grippers_[entry.index];
      if (command.mode == CommandMode::kPosition) {
        need_axes(command, 1, entry.name);
        gripper.commanded_open = command.value[0] >= 0.5;
        if (!gripper.commanded_open) gripper.open = false;  // closes (on nothing, or on what is in reach)
      } else if (command.mode == CommandMode::kHold) {
        gripper.commanded_open = false;  // keeps its state
      } else {
        bad_mode(entry.name, "a gripper takes kPosition or kHold");
      }
      break;
    }
    case ResourceKind::kFixture: command_fixture(entry.index, command); break;
    case ResourceKind::kSensor: break;  // nothing in the cell moves for it
  }
}

void CellModelImpl::clear_command(std::size_t resource) {
  const ResourceEntry& entry = spec_.resources.at(resource);
  switch (entry.kind) {
    case ResourceKind::kManipulator: arms_[entry.index].arm->command_none(); break;
    case ResourceKind::kConveyor:
      if (belts_[entry.index].speed != 0.0) wake_parts_on(belts_[entry.index].layout.name);
      belts_[entry.index].speed = 0.0;
      break;
    case ResourceKind::kGripper: grippers_[entry.index].commanded_open = false; break;
    case ResourceKind::kFixture:
    case ResourceKind::kSensor: break;
  }
}

// ---- Stepping ------------------------------------------------------------------

void CellModelImpl::step() {
  const double h = step_s();
  report_brake_changes();
  release_by_grippers();
  for (ArmState& arm : arms_) {
    arm.arm->apply(h);
    arm.previous_contacts = arm.obstacle_contacts;
    arm.obstacle_contacts = 0;
  }
  for (PartRecord& part : parts_) {
    if (part.asleep) continue;  // keeps the support it fell asleep on
    part.support_rank = 0;
    part.support.clear();
    part.support_part = kNoIndex;
  }
  fixture_contacts_.clear();
  dSpaceCollide(space_, this, &CellModelImpl::near_callback);
  dWorldStep(world_, h);
  read_fixture_forces();
  dJointGroupEmpty(contacts_);
  ++tick_;
  for (ArmState& arm : arms_) {
    arm.arm->refresh();
    if (arm.obstacle_contacts > 0 && arm.previous_contacts == 0) {
      event("arm_contact", "", arm.arm->name(),
            arm.touched_obstacle < obstacles_.size() ? obstacles_[arm.touched_obstacle].box.name : "obstacle");
    }
  }
  for (BeltState& belt : belts_) belt.travel += belt.speed * h;
  update_part_locations();
  update_grasps();
  update_sleep();
  update_sensors();
}

// ---- Measurements and inspection --------------------------------------------

void CellModelImpl::read_joints(std::size_t resource, rtgen_rt::JointState& state) const {
  const ResourceEntry& entry = spec_.resources.at(resource);
  state = rtgen_rt::JointState{};
  switch (entry.kind) {
    case ResourceKind::kManipulator: {
      const OdeArm& arm = *arms_[entry.index].arm;
      state.axis_count = static_cast<std::uint8_t>(arm.dof());
      for (std::size_t i = 0; i < arm.dof(); ++i) {
        state.position[i] = arm.q(i);
        state.velocity[i] = arm.qd(i);
      }
      break;
    }
    case ResourceKind::kConveyor:
      state.axis_count = 1;
      state.position[0] = belts_[entry.index].travel;
      state.velocity[0] = belts_[entry.index].speed;
      break;
    case ResourceKind::kGripper:
      state.axis_count = 1;
      state.position[0] = grippers_[entry.index].open ? 1.0 : 0.0;
      break;
    case ResourceKind::kFixture:
    case ResourceKind::kSensor: break;
  }
}

Frame CellModelImpl::link_frame(std::size_t resource, std::size_t link) const {
  const OdeArm& arm = *arm_of(resource, "link_frame").arm;
  if (link > arm.dof()) throw std::out_of_range("link_frame: link " + std::to_string(link) + " of " + arm.name());
  return to_frame(arm.link_frame(link));
}

std::array<double, 3> CellModelImpl::tool_point(std::size_t resource) const {
  const Eigen::Vector3d p = arm_of(resource, "tool_point").arm->tool_point();
  return {p.x(), p.y(), p.z()};
}

void CellModelImpl::set_joint_state(std::size_t resource, const rtgen_rt::JointState& state) {
  ArmState& arm = arm_of(resource, "set_joint_state");
  if (state.axis_count != arm.arm->dof()) {
    throw std::invalid_argument("set_joint_state: axis_count " + std::to_string(state.axis_count) + ", expected " +
                                std::to_string(arm.arm->dof()));
  }
  Eigen::Isometry3d part_in_tip = Eigen::Isometry3d::Identity();
  if (arm.held_part != kNoIndex) part_in_tip = body_pose(arm.arm->tip()).inverse() * body_pose(parts_[arm.held_part].body);
  arm.arm->place(state.position, state.velocity);
  if (arm.held_part != kNoIndex) {
    const dBodyID tip = arm.arm->tip();
    const dBodyID part = parts_[arm.held_part].body;
    const Eigen::Isometry3d pose = body_pose(tip) * part_in_tip;
    set_body_pose(part, pose);
    const Eigen::Vector3d w = from_ode_vector(dBodyGetAngularVel(tip));
    const Eigen::Vector3d v = from_ode_vector(dBodyGetLinearVel(tip)) +
                              w.cross(pose.translation() - from_ode_vector(dBodyGetPosition(tip)));
    dBodySetLinearVel(part, v.x(), v.y(), v.z());
    dBodySetAngularVel(part, w.x(), w.y(), w.z());
  }
}

std::size_t CellModelImpl::obstacle_contacts(std::size_t resource) const {
  return arm_of(resource, "obstacle_contacts").obstacle_contacts;
}

std::uint64_t CellModelImpl::state_digest() const {
  Digest digest;
  digest.add(&tick_, sizeof tick_);
  for (const ArmState& arm : arms_) {
    for (dBodyID body : arm.arm->bodies()) digest.add_body(body);
  }
  for (const PartRecord& part : parts_) {
    digest.add_body(part.body);
    const int state = static_cast<int>(part.state);
    digest.add(&state, sizeof state);
  }
  for (const BeltState& belt : belts_) {
    digest.add(belt.speed);
    digest.add(belt.travel);
  }
  for (const GripperState& gripper : grippers_) {
    const bool open = gripper.open;
    digest.add(&open, sizeof open);
  }
  for (const SensorState& sensor : sensors_) digest.add(sensor.raw);
  for (const int locked : fixture_locked_) {  // fixture resources only: none in cell43
    if (locked >= 0) digest.add(&locked, sizeof locked);
  }
  return digest.value();
}

}  // namespace rtgen_sil::internal
