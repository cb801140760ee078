//===- cell_model_impl.cpp - Building and stepping the cell ---------------===//
#include "cell_model_impl.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

constexpr std::size_t kMaxFixtureContacts = 256;
constexpr double kSettleTime = 0.02;     // s on one support before part_on
constexpr double kBeamMargin = 0.02;     // m: the photocell beam starts this far outside the belt
constexpr double kEndStopDepth = 0.01;   // m: thickness of the end stop plate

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

dGeomID make_box(dSpaceID space, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw) {
  dGeomID geom = dCreateBox(space, size.x(), size.y(), size.z());
  dGeomSetPosition(geom, centre.x(), centre.y(), centre.z());
  dMatrix3 R;
  to_ode(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(), R);
  dGeomSetRotation(geom, R);
  return geom;
}

}  // namespace

// ---- Construction ------------------------------------------------------------

CellModelImpl::CellModelImpl(CellSpec spec) : spec_(std::move(spec)) {
  const CellLayout& L = spec_.layout;
  const double h = L.physics.step_s;
  world_ = dWorldCreate();
  dWorldSetGravity(world_, spec_.gravity[0], spec_.gravity[1], spec_.gravity[2]);
  dWorldSetERP(world_, L.physics.erp);
  dWorldSetCFM(world_, L.physics.cfm);
  dWorldSetAutoDisableFlag(world_, 0);
  dWorldSetContactSurfaceLayer(world_, 0.0005);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  settle_steps_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::lround(kSettleTime / h)));

  floor_ = dCreatePlane(space_, 0.0, 0.0, 1.0, 0.0);
  dGeomSetData(floor_, tag(GeomKind::kFloor, 0));
  dGeomSetCategoryBits(floor_, kCategoryStatic);
  dGeomSetCollideBits(floor_, kCategoryPart);

  for (std::size_t a = 0; a < L.arms.size(); ++a) {
    ArmState state;
    state.arm = std::make_unique<OdeArm>(world_, space_, spec_.arm_robots[a], L.arms[a], L.physics, notes_);
    for (std::size_t r = 0; r < spec_.resources.size(); ++r) {
      if (spec_.resources[r].kind == ResourceKind::kManipulator && spec_.resources[r].index == a) state.resource = r;
    }
    for (std::size_t p = 0; p < L.places.size(); ++p) {
      if (L.places[p].name == L.arms[a].release_at) state.place = p;
    }
    for (dGeomID geom : state.arm->geoms()) {
      dGeomSetData(geom, tag(GeomKind::kArmLink, a));
      dGeomSetCategoryBits(geom, kCategoryArm);
      dGeomSetCollideBits(geom, kCategoryObstacle);
    }
    arms_.push_back(std::move(state));
  }
  for (const GripperEntry& entry : spec_.grippers) {
    GripperState gripper;
    gripper.name = entry.name;
    gripper.arm = entry.arm;
    arms_[entry.arm].gripper = grippers_.size();
    grippers_.push_back(gripper);
  }
  for (std::size_t b = 0; b < L.conveyors.size(); ++b) {
    const ConveyorLayout& c = L.conveyors[b];
    BeltState belt;
    belt.layout = c;
    const Eigen::Vector3d from(c.from[0], c.from[1], c.top);
    belt.end = Eigen::Vector3d(c.to[0], c.to[1], c.top);
    belt.length = (belt.end - from).norm();
    belt.dir = (belt.end - from) / belt.length;
    const double yaw = std::atan2(belt.dir.y(), belt.dir.x());
    belt.box = make_box(space_, 0.5 * (from + belt.end) - 0.5 * c.thickness * Eigen::Vector3d::UnitZ(),
                        Eigen::Vector3d(belt.length, c.width, c.thickness), yaw);
    dGeomSetData(belt.box, tag(GeomKind::kBelt, b));
    dGeomSetCategoryBits(belt.box, kCategoryStatic);
    dGeomSetCollideBits(belt.box, kCategoryPart);
    if (c.end_stop_height > 0.0) {
      const double height = c.thickness + c.end_stop_height;
      const Eigen::Vector3d centre = belt.end + 0.5 * kEndStopDepth * belt.dir +
                                     (0.5 * height - c.thickness) * Eigen::Vector3d::UnitZ();
      belt.stop = make_box(space_, centre, Eigen::Vector3d(kEndStopDepth, c.width, height), yaw);
      dGeomSetData(belt.stop, tag(GeomKind::kBeltStop, b));
      dGeomSetCategoryBits(belt.stop, kCategoryStatic);
      dGeomSetCollideBits(belt.stop, kCategoryPart);
    }
    belts_.push_back(belt);
  }
  for (std::size_t f = 0; f < L.fixtures.size(); ++f) {
    const FixtureLayout& fixture = L.fixtures[f];
    const Eigen::Vector3d size(fixture.size[0], fixture.size[1], fixture.size[2]);
    const Eigen::Vector3d top(fixture.position[0], fixture.position[1], fixture.position[2]);
    dGeomID geom = make_box(space_, top - 0.5 * size.z() * Eigen::Vector3d::UnitZ(), size, 0.0);
    dGeomSetData(geom, tag(GeomKind::kFixture, f));
    dGeomSetCategoryBits(geom, kCategoryStatic);
    dGeomSetCollideBits(geom, kCategoryPart);
    fixtures_.push_back(geom);
  }
  fixture_force_.assign(fixtures_.size(), 0.0);
  fixture_locked_.assign(fixtures_.size(), -1);
  for (const ResourceEntry& entry : spec_.resources) {
    if (entry.kind == ResourceKind::kFixture && entry.index < fixture_locked_.size()) fixture_locked_[entry.index] = 0;
  }
  init_assemblies();
  feedback_.resize(kMaxFixtureContacts);
  fixture_contacts_.reserve(kMaxFixtureContacts);

  for (const SensorLayout& layout : L.sensors) {
    SensorState sensor;
    sensor.layout = layout;
    switch (layout.kind) {
      case SensorKind::kPhotocell: {
        for (std::size_t b = 0; b < belts_.size(); ++b) {
          if (belts_[b].layout.name == layout.target) sensor.target = b;
        }
        const BeltState& belt = belts_[sensor.target];
        const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(belt.dir);
        const double half = 0.5 * belt.layout.width + kBeamMargin;
        const Eigen::Vector3d start = belt.end - layout.from_end * belt.dir + layout.height * Eigen::Vector3d::UnitZ() -
                                      half * across;
        sensor.ray = dCreateRay(nullptr, 2.0 * half);
        dGeomRaySet(sensor.ray, start.x(), start.y(), start.z(), across.x(), across.y(), across.z());
        break;
      }
      case SensorKind::kWeight:
      case SensorKind::kForce:
        for (std::size_t f = 0; f < L.fixtures.size(); ++f) {
          if (L.fixtures[f].name == layout.target) sensor.target = f;
        }
        break;
      case SensorKind::kInsertion:
      case SensorKind::kAssembled:
        for (std::size_t k = 0; k < L.assemblies.size(); ++k) {
          if (L.assemblies[k].name == layout.target) sensor.target = k;
        }
        break;
      case SensorKind::kProximity:
        for (std::size_t a = 0; a < L.arms.size(); ++a) {
          if (L.arms[a].name == layout.target) sensor.target = a;
        }
        break;
    }
    sensors_.push_back(sensor);
  }
  spawn_parts();
  update_sensors();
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

/// The kind pairs that do not collide (an insert and its base) and the counters.
void CellModelImpl::init_assemblies() {
  const CellLayout& L = spec_.layout;
  assembly_count_.assign(L.assemblies.size(), 0);
  if (L.assemblies.empty()) return;
  const std::size_t n = L.parts.size();
  kinds_collide_.assign(n * n, 1);
  auto kind_index = [&](const std::string& name) {
    for (std::size_t k = 0; k < n; ++k) {
      if (L.parts[k].name == name) return k;
    }
    return kNoIndex;
  };
  for (const AssemblyLayout& a : L.assemblies) {
    const std::size_t base = kind_index(a.base), insert = kind_index(a.insert);
    kinds_collide_[base * n + insert] = kinds_collide_[insert * n + base] = 0;
  }
}

GeomTag* CellModelImpl::tag(GeomKind kind, std::size_t index) {
  tags_.push_back(GeomTag{kind, index});
  return &tags_.back();
}

void CellModelImpl::event(std::string kind, std::string part, std::string where, std::string detail) {
  events_.push_back(CellEvent{tick_, std::move(kind), std::move(part), std::move(where), std::move(detail)});
}

/// One brake_state event per arm whose brakes this step differs from the last
/// step's: commands given between two steps may flip them several times.
void CellModelImpl::report_brake_changes() {
  for (ArmState& arm : arms_) {
    const bool braked = arm.arm->braked();
    if (braked == arm.braked_last_step) continue;
    arm.braked_last_step = braked;
    event("brake_state", "", arm.arm->name(), braked ? "engaged" : "released");
  }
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

// ---- Sensors -----------------------------------------------------------------

void CellModelImpl::update_sensors() {
  const double h = step_s();
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    SensorState& sensor = sensors_[s];
    switch (sensor.layout.kind) {
      case SensorKind::kPhotocell: {
        bool cut = false;
        for (PartRecord& part : parts_) {
          if (part.cuts_beam.size() != sensors_.size()) part.cuts_beam.assign(sensors_.size(), false);
          bool cuts = false;
          if (part.state == PartState::kFree || part.state == PartState::kHeld) {
            dContactGeom contact;
            cuts = dCollide(sensor.ray, part.geom, 1, &contact, sizeof(dContactGeom)) > 0;
          }
          if (cuts && !part.cuts_beam[s]) {
            event("part_arrived", part.id, belts_[sensor.target].layout.name, sensor.layout.name);
          }
          part.cuts_beam[s] = cuts;
          cut = cut || cuts;
        }
        sensor.raw = cut ? 0.0 : 1.0;
        sensor.value = sensor.raw;
        break;
      }
      case SensorKind::kWeight:
      case SensorKind::kForce: {
        const double measured = fixture_force_[sensor.target];
        if (sensor.layout.filter_s > 0.0) {
          sensor.weight += (h / (sensor.layout.filter_s + h)) * (measured - sensor.weight);
        } else {
          sensor.weight = measured;
        }
        sensor.raw = sensor.weight;
        if (sensor.layout.kind == SensorKind::kWeight) {
          sensor.value = sensor.weight < sensor.layout.empty_below ? 1.0 : 0.0;
        } else {
          sensor.value = sensor.weight > sensor.layout.high_above ? 1.0 : 0.0;
        }
        break;
      }
      case SensorKind::kInsertion:
        sensor.raw = insertion_in_place(sensor.layout, sensor.target) ? 1.0 : 0.0;
        sensor.value = sensor.raw;
        break;
      case SensorKind::kAssembled:
        sensor.raw = assembly_ready(sensor.target) ? 1.0 : 0.0;
        sensor.value = sensor.raw;
        break;
      case SensorKind::kProximity:
        sensor.raw = arms_[sensor.target].held_part != kNoIndex ? 1.0 : 0.0;
        sensor.value = sensor.raw;
        break;
    }
  }
}

double CellModelImpl::sensor_value(std::size_t sensor) const {
  const SensorState& s = sensors_.at(sensor);
  return s.stuck ? s.stuck_value : s.value;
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
