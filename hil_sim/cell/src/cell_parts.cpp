//===- cell_parts.cpp - Parts: spawning, grasps, releases, storage --------===//
//
// Grasping is decided by the cell, not simulated with fingers: the spec's grasps
// close the gripper at the end of their approach, so an arm whose tool point has
// come within grasp_tolerance of a free part's centre and moves slower than
// grasp_speed takes the part (a fixed joint to its last link, the part where it
// is), unless its gripper is being commanded open in that tick. A
// part an arm has just let go is not taken again by that arm before it is
// 2 * grasp_tolerance away from its tool point. The gripper's open command
// (kPosition >= 0.5 while closed) releases the part; an arm without a gripper
// gives its part to its release_at place when the part's centre comes within the
// place's tolerance: the part is then stored (its body and geom disabled, where it
// stands: it has left the cell's physics).
//
// Sleep: a free part that rests still on a stopped belt or on the floor for
// kSleepTime has its body disabled (and its contacts with static geoms skipped):
// the LCP of its contacts is most of a step's cost otherwise. It wakes when its
// belt's speed changes, when an arm takes it, when an obstacle is added, and (by
// ODE's island rule) when an enabled body touches it. Parts on a fixture never
// sleep: their weight is measured from their contact forces.
//
//===----------------------------------------------------------------------===//
#include "cell_model_impl.hpp"

#include <cmath>
#include <stdexcept>

#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

const char* kMoving = "moving";
constexpr double kSleepTime = 0.05;        // s still before sleeping
constexpr double kSleepSpeed = 1.0e-3;     // m/s
constexpr double kSleepSpin = 1.0e-2;      // rad/s

Eigen::Vector3d centre(const PartRecord& part) { return from_ode_vector(dBodyGetPosition(part.body)); }

}  // namespace

void CellModelImpl::spawn_parts() {
  std::size_t total = 0;
  for (const PartsLayout& layout : spec_.layout.parts) total += layout.count;
  parts_.reserve(total);  // never grows: clamp feedback addresses stay valid
  for (std::size_t k = 0; k < spec_.layout.parts.size(); ++k) spawn_kind(k);
}

void CellModelImpl::spawn_kind(std::size_t kind) {
  const PartsLayout& layout = spec_.layout.parts[kind];
  std::size_t belt_index = 0;
  for (std::size_t b = 0; b < belts_.size(); ++b) {
    if (belts_[b].layout.name == layout.belt) belt_index = b;
  }
  const BeltState& belt = belts_[belt_index];
  const double yaw = std::atan2(belt.dir.y(), belt.dir.x());
  for (std::size_t i = 0; i < layout.count; ++i) {
    PartRecord part;
    part.id = layout.name + std::to_string(i + 1);
    part.kind = kind;
    part.body = dBodyCreate(world_);
    dMass mass;
    dMassSetBoxTotal(&mass, layout.mass, layout.size[0], layout.size[1], layout.size[2]);
    dBodySetMass(part.body, &mass);
    dBodySetAutoDisableFlag(part.body, 0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = belt.end - (layout.first + static_cast<double>(i) * layout.spacing) * belt.dir +
                         0.5 * layout.size[2] * Eigen::Vector3d::UnitZ();
    set_body_pose(part.body, pose);
    part.geom = dCreateBox(space_, layout.size[0], layout.size[1], layout.size[2]);
    dGeomSetBody(part.geom, part.body);
    classify_geom(part.geom, GeomKind::kPart, parts_.size(), kCategoryPart,
                  kCategoryPart | kCategoryStatic | kCategoryObstacle);
    part.location = belt.layout.name;
    part.reported_on = belt.layout.name;
    part.settling = belt.layout.name;
    part.cuts_beam.assign(sensors_.size(), false);
    parts_.push_back(part);
    event("part_spawned", parts_.back().id, belt.layout.name, "");
  }
}

/// Where a tool takes the part and where a place wants it: the kind's grip point,
/// or the assembly's for the base of one.
Eigen::Vector3d CellModelImpl::grip_point(const PartRecord& part) const {
  const std::array<double, 3>& g = part.assembly != kNoIndex
                                       ? spec_.layout.assemblies[assemblies_[part.assembly].layout].grip
                                       : spec_.layout.parts[part.kind].grip;
  if (g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0) return centre(part);
  return body_pose(part.body) * Eigen::Vector3d(g[0], g[1], g[2]);
}

void CellModelImpl::attach(std::size_t a, std::size_t p) {
  ArmState& arm = arms_[a];
  PartRecord& part = parts_[p];
  wake(p);
  part.attach = dJointCreateFixed(world_, nullptr);
  dJointAttach(part.attach, part.body, arm.arm->tip());
  dJointSetFixed(part.attach);
  part.state = PartState::kHeld;
  part.location = arm.arm->name();
  part.arm = a;
  part.released_by = kNoIndex;
  arm.held_part = p;
  if (arm.gripper != kNoIndex) grippers_[arm.gripper].open = false;
  event("part_grasped", part.id, arm.arm->name(), "");
}

void CellModelImpl::detach(std::size_t p) {
  PartRecord& part = parts_[p];
  if (part.attach != nullptr) dJointDestroy(part.attach);
  part.attach = nullptr;
  if (part.arm != kNoIndex) arms_[part.arm].held_part = kNoIndex;
  part.released_by = part.arm;
  part.arm = kNoIndex;
  part.state = PartState::kFree;
  part.location = kMoving;
  part.reported_on.clear();
  part.settling.clear();
  part.settle_steps = 0;
}

void CellModelImpl::store(std::size_t p, std::size_t place) {
  PartRecord& part = parts_[p];
  const std::string arm = arms_[part.arm].arm->name();
  detach(p);
  part.released_by = kNoIndex;
  freeze_stored(part);
  if (part.assembly != kNoIndex) {  // the insert goes with its base
    AssemblyRecord& assembly = assemblies_[part.assembly];
    if (assembly.joint != nullptr) dJointDestroy(assembly.joint);
    assembly.joint = nullptr;
    freeze_stored(parts_[assembly.insert]);
  }
  event("part_stored", unit_id(part), spec_.layout.places[place].name, arm);
}

void CellModelImpl::freeze_stored(PartRecord& part) {
  part.state = PartState::kStored;
  part.stored_at = centre(part);
  dBodySetLinearVel(part.body, 0.0, 0.0, 0.0);
  dBodySetAngularVel(part.body, 0.0, 0.0, 0.0);
  dBodyDisable(part.body);
  dGeomDisable(part.geom);
  part.location = "stored";
}

void CellModelImpl::release_by_grippers() {
  for (GripperState& gripper : grippers_) {
    if (!gripper.commanded_open || gripper.open) continue;
    gripper.open = true;
    const std::size_t p = arms_[gripper.arm].held_part;
    if (p == kNoIndex) continue;
    detach(p);
    event("part_released", parts_[p].id, arms_[gripper.arm].arm->name(), gripper.name);
  }
}

void CellModelImpl::update_grasps() {
  for (std::size_t a = 0; a < arms_.size(); ++a) {
    ArmState& arm = arms_[a];
    const double tolerance = arm.arm->layout().grasp_tolerance;
    if (arm.held_part != kNoIndex) {
      if (try_insert(a)) continue;
      if (arm.place != kNoIndex) {
        const PlaceLayout& place = spec_.layout.places[arm.place];
        const Eigen::Vector3d target(place.position[0], place.position[1], place.position[2]);
        if ((grip_point(parts_[arm.held_part]) - target).norm() <= place.tolerance) store(arm.held_part, arm.place);
      }
      continue;
    }
    const Eigen::Vector3d tool = arm.arm->tool_point();
    dVector3 tool_velocity;
    dBodyGetPointVel(arm.arm->tip(), tool.x(), tool.y(), tool.z(), tool_velocity);
    const bool slow = from_ode_vector(tool_velocity).norm() <= arm.arm->layout().grasp_speed;
    std::size_t best = kNoIndex;
    double best_distance = tolerance;
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      PartRecord& part = parts_[p];
      if (part.state != PartState::kFree || part.clamp != nullptr) continue;  // a locked fixture holds it
      const double distance = (grip_point(part) - tool).norm();
      if (part.released_by == a) {
        if (distance > 2.0 * tolerance) part.released_by = kNoIndex;
        continue;
      }
      if (distance <= best_distance) {
        best = p;
        best_distance = distance;
      }
    }
    const bool opening = arm.gripper != kNoIndex && grippers_[arm.gripper].commanded_open;
    if (best != kNoIndex && slow && !opening) attach(a, best);
  }
}

std::string CellModelImpl::support_name(const GeomTag& tag) const {
  switch (tag.kind) {
    case GeomKind::kBelt:
    case GeomKind::kBeltStop: return belts_[tag.index].layout.name;
    case GeomKind::kFixture: return spec_.layout.fixtures[tag.index].name;
    case GeomKind::kFloor: return "floor";
    case GeomKind::kObstacle: return obstacles_[tag.index].box.name;
    case GeomKind::kPart: return parts_[tag.index].id;
    case GeomKind::kArmLink: return "";
  }
  return "";
}

void CellModelImpl::update_part_locations() {
  for (PartRecord& part : parts_) {
    switch (part.state) {
      case PartState::kHeld: part.location = arms_[part.arm].arm->name(); continue;
      case PartState::kStored: part.location = "stored"; continue;
      case PartState::kRemoved: part.location = "removed"; continue;
      case PartState::kAssembled: part.location = assemblies_[part.assembly].id; continue;
      case PartState::kFree: break;
    }
    std::string where = kMoving;
    if (part.support_rank > 1) {
      where = part.support;
    } else if (part.support_rank == 1 && part.support_part != kNoIndex) {
      // On another part: where that part rests, if it rests on something fixed.
      const PartRecord& below = parts_[part.support_part];
      if (below.state == PartState::kFree && below.support_rank > 1) where = below.support;
      if (below.state == PartState::kStored) where = "stored";
    }
    part.location = where;
    if (where == part.settling) {
      ++part.settle_steps;
    } else {
      part.settling = where;
      part.settle_steps = 1;
    }
    if (part.settle_steps == settle_steps_ && where != kMoving && where != part.reported_on) {
      part.reported_on = where;
      event("part_on", part.id, where, "");
    }
  }
}

void CellModelImpl::wake(std::size_t p) {
  PartRecord& part = parts_[p];
  part.still_steps = 0;
  if (!part.asleep) return;
  part.asleep = false;
  dBodyEnable(part.body);
}

void CellModelImpl::wake_parts_on(const std::string& support) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    if (parts_[p].asleep && (support.empty() || parts_[p].support == support)) wake(p);
  }
}

void CellModelImpl::update_sleep() {
  const auto steps_to_sleep = static_cast<std::uint64_t>(std::lround(kSleepTime / step_s()));
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    PartRecord& part = parts_[p];
    if (part.state != PartState::kFree) continue;
    if (part.asleep) {
      if (dBodyIsEnabled(part.body) != 0) {  // an enabled body touched it
        part.asleep = false;
        part.still_steps = 0;
      }
      continue;
    }
    bool resting = false;
    if (part.support_rank > 1 && part.support_part == kNoIndex) {
      resting = part.support == "floor";
      for (const BeltState& belt : belts_) {
        if (belt.layout.name == part.support && belt.speed == 0.0) resting = true;
      }
    }
    const Eigen::Vector3d v = from_ode_vector(dBodyGetLinearVel(part.body));
    const Eigen::Vector3d w = from_ode_vector(dBodyGetAngularVel(part.body));
    if (!resting || v.norm() > kSleepSpeed || w.norm() > kSleepSpin) {
      part.still_steps = 0;
      continue;
    }
    if (++part.still_steps < steps_to_sleep) continue;
    part.asleep = true;
    dBodySetLinearVel(part.body, 0.0, 0.0, 0.0);
    dBodySetAngularVel(part.body, 0.0, 0.0, 0.0);
    dBodyDisable(part.body);
  }
}

std::vector<PartStatus> CellModelImpl::parts() const {
  std::vector<PartStatus> out;
  out.reserve(parts_.size());
  for (const PartRecord& part : parts_) {
    const Eigen::Vector3d p = part.state == PartState::kStored ? part.stored_at : centre(part);
    out.push_back(PartStatus{part.id, part.location, {p.x(), p.y(), p.z()}});
  }
  for (const AssemblyRecord& assembly : assemblies_) {  // and each assembly, where its base is
    const PartStatus base = out[assembly.base];
    out.push_back(PartStatus{assembly.id, base.location, base.position});
  }
  return out;
}

}  // namespace rtgen_sil::internal
