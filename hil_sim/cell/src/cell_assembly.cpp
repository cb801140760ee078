//===- cell_assembly.cpp - Fixture locks and insertions -------------------===//
//
// A fixture resource (the §4.4 LeftHand) takes discrete kPosition commands:
// value < 0.5 locks, >= 0.5 unlocks (the generated LHlocking / LHunlocking write 0
// and 1), kHold keeps its state. Locking closes the clamp on the free parts lying
// on the fixture at that moment. The clamp is self-centring (V-jaws): closing, it
// first brings each such part to the fixture's axis, upright, its faces square to
// the jaws (yaw to the nearest quarter turn, half turn for a part that is not
// square in plan), resting on the top face and at rest — a part A released a
// little tilted or off the axis by a position-only grasp is then where the
// insertion expects it (event part_centred, detail: how far it was moved). Then
// each gets a fixed joint to the world whose force is part of the fixture's load
// (the weight sensor still weighs them). A clamped part cannot be taken by an arm,
// and a part an arm holds is not clamped. Unlocking opens every clamp of the
// fixture; the parts stay where the clamp held them.
//
// Insertion (layout `assemblies:`): when an arm holds a part of an assembly's
// insert kind whose centre comes within the assembly's tolerance of the seat of a
// free base part lying on the assembly's fixture, the insert is fixed to the base
// where it is, the arm lets it go (its gripper is open), the insert's geom is
// switched off (it is inside the base) and the pair is one assembly: it moves
// with its base, is taken by its grip point and is stored as one (part_stored
// with the assembly's id). The hole is not modelled: an insert and a base of the
// same assembly never collide. The fixture's own cooperative motion (LHinserting)
// is not simulated: the generated firmware commands nothing for it.
//
//===----------------------------------------------------------------------===//
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cell_model_impl.hpp"
#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

Eigen::Vector3d centre_of(const PartRecord& part) { return from_ode_vector(dBodyGetPosition(part.body)); }

Eigen::Vector3d seat_of(const PartRecord& base, const AssemblyLayout& layout) {
  return body_pose(base.body) * Eigen::Vector3d(layout.seat[0], layout.seat[1], layout.seat[2]);
}

/// The pose the fixture's V-jaws give a part lying on it: centre on the fixture's
/// (vertical) axis, the part's z up, its bottom on the top face, its yaw the
/// nearest quarter turn (a square plan) or half turn (any other).
Eigen::Isometry3d centred_pose(const Eigen::Isometry3d& pose, const FixtureLayout& fixture,
                               const std::array<double, 3>& size) {
  const Eigen::Matrix3d& R = pose.linear();
  // Heading of the part's x axis in the horizontal plane (its y axis if x is nearly vertical).
  double yaw = 0.0;
  const Eigen::Vector3d x = R.col(0), y = R.col(1);
  if (std::hypot(x.x(), x.y()) >= std::hypot(y.x(), y.y())) {
    yaw = std::atan2(x.y(), x.x());
  } else {
    yaw = std::atan2(y.y(), y.x()) - M_PI / 2.0;
  }
  const double step = size[0] == size[1] ? M_PI / 2.0 : M_PI;
  yaw = step * std::round(yaw / step);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(fixture.position[0], fixture.position[1], fixture.position[2] + size[2] / 2.0);
  return out;
}

void stop_body(dBodyID body) {
  dBodySetLinearVel(body, 0.0, 0.0, 0.0);
  dBodySetAngularVel(body, 0.0, 0.0, 0.0);
}

}  // namespace

// ---- Locks ---------------------------------------------------------------------

void CellModelImpl::command_fixture(std::size_t f, const rtgen_rt::ActuatorCommand& command) {
  if (f >= fixture_locked_.size() || command.mode != rtgen_rt::CommandMode::kPosition || command.axis_count < 1) {
    return;  // kHold keeps the state; other modes move nothing
  }
  const bool lock = command.value[0] < 0.5;
  if (lock && fixture_locked_[f] == 0) lock_fixture(f);
  if (!lock && fixture_locked_[f] == 1) unlock_fixture(f);
}

void CellModelImpl::lock_fixture(std::size_t f) {
  fixture_locked_[f] = 1;
  const std::string& name = spec_.layout.fixtures[f].name;
  std::string clamped;
  for (PartRecord& part : parts_) {
    if (part.state != PartState::kFree || part.clamp != nullptr || part.location != name) continue;
    centre_on_fixture(part, f);
    part.clamp = dJointCreateFixed(world_, nullptr);
    dJointAttach(part.clamp, part.body, nullptr);
    dJointSetFixed(part.clamp);
    dJointSetFeedback(part.clamp, &part.clamp_force);
    part.clamp_force = dJointFeedback{};
    part.clamp_fixture = f;
    clamped += (clamped.empty() ? "" : " ") + part.id;
  }
  event("fixture_locked", "", name, clamped);
}

/// The V-jaws close: the part (and the insert of its assembly, fixed to it) is
/// moved to centred_pose(), at rest. Deterministic: a pose set, no contact dynamics.
void CellModelImpl::centre_on_fixture(PartRecord& part, std::size_t f) {
  const FixtureLayout& fixture = spec_.layout.fixtures[f];
  const Eigen::Isometry3d before = body_pose(part.body);
  const Eigen::Isometry3d after = centred_pose(before, fixture, spec_.layout.parts[part.kind].size);
  const Eigen::Isometry3d move = after * before.inverse();
  set_body_pose(part.body, after);
  stop_body(part.body);
  if (part.assembly != kNoIndex) {
    PartRecord& insert = parts_[assemblies_[part.assembly].insert];
    if (&insert != &part) {
      set_body_pose(insert.body, move * body_pose(insert.body));
      stop_body(insert.body);
    }
  }
  part.still_steps = 0;
  const double shift = (after.translation() - before.translation()).norm();
  const double tilt = std::acos(std::clamp(before.linear().col(2).z(), -1.0, 1.0));
  const double turn = Eigen::AngleAxisd(after.linear() * before.linear().transpose()).angle();
  char detail[96];
  std::snprintf(detail, sizeof detail, "moved %.1f mm, tilt %.2f deg, turned %.2f deg", 1000.0 * shift,
                tilt * 180.0 / M_PI, turn * 180.0 / M_PI);
  event("part_centred", unit_id(part), fixture.name, detail);
}

void CellModelImpl::unlock_fixture(std::size_t f) {
  fixture_locked_[f] = 0;
  for (PartRecord& part : parts_) {
    if (part.clamp == nullptr || part.clamp_fixture != f) continue;
    dJointDestroy(part.clamp);
    part.clamp = nullptr;
    part.clamp_fixture = kNoIndex;
  }
  event("fixture_unlocked", "", spec_.layout.fixtures[f].name, "");
}

// ---- Insertion -------------------------------------------------------------------

bool CellModelImpl::try_insert(std::size_t a) {
  const std::size_t held = arms_[a].held_part;
  const PartRecord& insert = parts_[held];
  const std::string& kind = spec_.layout.parts[insert.kind].name;
  for (std::size_t k = 0; k < spec_.layout.assemblies.size(); ++k) {
    const AssemblyLayout& layout = spec_.layout.assemblies[k];
    if (layout.insert != kind) continue;
    for (std::size_t b = 0; b < parts_.size(); ++b) {
      const PartRecord& base = parts_[b];
      if (base.state != PartState::kFree || base.assembly != kNoIndex || base.location != layout.fixture ||
          spec_.layout.parts[base.kind].name != layout.base) {
        continue;
      }
      if ((centre_of(insert) - seat_of(base, layout)).norm() > layout.tolerance) continue;
      assemble(b, held, k);
      return true;
    }
  }
  return false;
}

void CellModelImpl::assemble(std::size_t b, std::size_t i, std::size_t layout) {
  PartRecord& insert = parts_[i];
  const std::string arm = arms_[insert.arm].arm->name();
  const std::size_t gripper = arms_[insert.arm].gripper;
  detach(i);
  insert.released_by = kNoIndex;
  if (gripper != kNoIndex) grippers_[gripper].open = true;
  AssemblyRecord assembly;
  assembly.id = spec_.layout.assemblies[layout].name + std::to_string(++assembly_count_[layout]);
  assembly.layout = layout;
  assembly.base = b;
  assembly.insert = i;
  assembly.joint = dJointCreateFixed(world_, nullptr);
  dJointAttach(assembly.joint, insert.body, parts_[b].body);
  dJointSetFixed(assembly.joint);
  dGeomDisable(insert.geom);
  insert.state = PartState::kAssembled;
  insert.assembly = parts_[b].assembly = assemblies_.size();
  assemblies_.push_back(assembly);
  insert.location = assemblies_.back().id;
  event("part_released", insert.id, arm, assemblies_.back().id);
  event("part_assembled", assemblies_.back().id, parts_[b].location, parts_[b].id + "+" + insert.id);
}

const std::string& CellModelImpl::unit_id(const PartRecord& part) const {
  return part.assembly != kNoIndex ? assemblies_[part.assembly].id : part.id;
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

// ---- Their sensors ---------------------------------------------------------------

bool CellModelImpl::insertion_in_place(const SensorLayout& sensor, std::size_t k) const {
  const AssemblyLayout& layout = spec_.layout.assemblies[k];
  for (const PartRecord& base : parts_) {
    if (base.state != PartState::kFree || base.location != layout.fixture ||
        spec_.layout.parts[base.kind].name != layout.base) {
      continue;
    }
    if (base.assembly != kNoIndex) return true;  // the insert is in it
    const Eigen::Vector3d seat = seat_of(base, layout);
    for (const PartRecord& insert : parts_) {
      if (insert.state != PartState::kHeld || spec_.layout.parts[insert.kind].name != layout.insert) continue;
      const Eigen::Vector3d d = centre_of(insert) - seat;
      if (std::hypot(d.x(), d.y()) <= sensor.reach && d.z() >= -layout.tolerance && d.z() <= sensor.range) return true;
    }
  }
  return false;
}

bool CellModelImpl::assembly_ready(std::size_t k) const {
  const std::string& fixture = spec_.layout.assemblies[k].fixture;
  for (const AssemblyRecord& assembly : assemblies_) {
    const PartRecord& base = parts_[assembly.base];
    if (assembly.layout == k && base.state == PartState::kFree && base.clamp == nullptr && base.location == fixture) {
      return true;
    }
  }
  return false;
}

}  // namespace rtgen_sil::internal
