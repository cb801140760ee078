//===- cell_contacts.cpp - Collisions and contact joints ------------------===//
//
// Every pair that passes the category filter comes here once per step. Part
// contacts get Coulomb friction (pyramid, dContactApprox1) and a little softness;
// a contact on a belt's top face also gets the belt's surface speed along its
// direction (dContactMotion1 + dContactFDir1: ODE's conveyor); a contact on a
// fixture gets a dJointFeedback, summed after the step into the fixture's weight.
// The normal ODE gives for dCollide(part, other) points from `other` into the
// part, so a normal with z > 0.5 means `other` carries the part.
//
//===----------------------------------------------------------------------===//
#include <algorithm>
#include <cmath>

#include "cell_model_impl.hpp"

namespace rtgen_sil::internal {
namespace {

constexpr int kMaxContactsPerPair = 4;
constexpr double kSupportNormal = 0.5;    // |n_z| above which a contact carries a part
constexpr double kBeltTopNormal = 0.7;    // contacts this flat are on the moving surface
constexpr double kArmObstacleFriction = 0.5;

int support_rank(GeomKind kind) {
  switch (kind) {
    case GeomKind::kFixture: return 5;
    case GeomKind::kBelt:
    case GeomKind::kBeltStop: return 4;
    case GeomKind::kFloor: return 3;
    case GeomKind::kObstacle: return 2;
    case GeomKind::kPart: return 1;
    case GeomKind::kArmLink: return 0;
  }
  return 0;
}

}  // namespace

void CellModelImpl::near_callback(void* data, dGeomID a, dGeomID b) {
  static_cast<CellModelImpl*>(data)->collide_pair(a, b);
}

void CellModelImpl::collide_pair(dGeomID a, dGeomID b) {
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
  if (ta == nullptr || tb == nullptr) return;
  if (ta->kind == GeomKind::kPart) {
    collide_part(ta->index, a, b);
  } else if (tb->kind == GeomKind::kPart) {
    collide_part(tb->index, b, a);
  } else if (ta->kind == GeomKind::kArmLink && tb->kind == GeomKind::kObstacle) {
    collide_arm(ta->index, a, b);
  } else if (tb->kind == GeomKind::kArmLink && ta->kind == GeomKind::kObstacle) {
    collide_arm(tb->index, b, a);
  }
}

void CellModelImpl::collide_part(std::size_t p, dGeomID part_geom, dGeomID other) {
  const GeomTag& other_tag = *static_cast<const GeomTag*>(dGeomGetData(other));
  if (other_tag.kind == GeomKind::kArmLink) return;
  PartRecord& part = parts_[p];
  if (other_tag.kind == GeomKind::kPart) {
    const PartRecord& q = parts_[other_tag.index];
    if (part.state == PartState::kHeld && q.state == PartState::kHeld && part.arm == q.arm) return;
    if (part.asleep && q.asleep) return;
    if (!collides(part, q)) return;
  } else if (part.asleep) {
    return;  // resting on static geometry: nothing to solve (cell_parts.cpp, "Sleep")
  }
  dContact contact[kMaxContactsPerPair];
  const int n = dCollide(part_geom, other, kMaxContactsPerPair, &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const PhysicsLayout& physics = spec_.layout.physics;
  const dBodyID other_body = dGeomGetBody(other);
  for (int k = 0; k < n; ++k) {
    dContact& c = contact[k];
    c.surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
    c.surface.mu = spec_.layout.parts[part.kind].friction;
    if (other_tag.kind == GeomKind::kBeltStop || (other_tag.kind == GeomKind::kPart && std::abs(c.geom.normal[2]) < kSupportNormal)) {
      c.surface.mu = 0.0;  // side contacts (queue, end stop): one row each instead of three
    }
    c.surface.soft_cfm = physics.contact_cfm;
    c.surface.soft_erp = physics.contact_erp;
    const double nz = c.geom.normal[2];
    if (other_tag.kind == GeomKind::kBelt && std::abs(nz) > kBeltTopNormal) {
      const BeltState& belt = belts_[other_tag.index];
      c.surface.mode |= dContactMotion1 | dContactFDir1;
      c.fdir1[0] = belt.dir.x();
      c.fdir1[1] = belt.dir.y();
      c.fdir1[2] = belt.dir.z();
      c.surface.motion1 = belt.speed;  // the part (body 1) moves at +speed along fdir1
    }
    const dJointID joint = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(joint, part.body, other_body);
    if (other_tag.kind == GeomKind::kFixture && fixture_contacts_.size() < feedback_.size()) {
      dJointSetFeedback(joint, &feedback_[fixture_contacts_.size()]);
      fixture_contacts_.push_back(FixtureContact{other_tag.index, p});
    }
    // Who carries whom.
    const int rank = support_rank(other_tag.kind);
    if (nz > kSupportNormal && rank > part.support_rank) {
      part.support_rank = rank;
      part.support = support_name(other_tag);
      part.support_part = other_tag.kind == GeomKind::kPart ? other_tag.index : kNoIndex;
    } else if (nz < -kSupportNormal && other_tag.kind == GeomKind::kPart) {
      PartRecord& upper = parts_[other_tag.index];
      if (upper.support_rank < 1) {
        upper.support_rank = 1;
        upper.support_part = p;
      }
    }
  }
}

void CellModelImpl::collide_arm(std::size_t a, dGeomID link_geom, dGeomID obstacle) {
  dContact contact[kMaxContactsPerPair];
  const int n = dCollide(link_geom, obstacle, kMaxContactsPerPair, &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const PhysicsLayout& physics = spec_.layout.physics;
  for (int k = 0; k < n; ++k) {
    dContact& c = contact[k];
    c.surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
    c.surface.mu = kArmObstacleFriction;
    c.surface.soft_cfm = physics.contact_cfm;
    c.surface.soft_erp = physics.contact_erp;
    const dJointID joint = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(joint, dGeomGetBody(link_geom), nullptr);
  }
  arms_[a].obstacle_contacts += static_cast<std::size_t>(n);
  arms_[a].touched_obstacle = static_cast<const GeomTag*>(dGeomGetData(obstacle))->index;
}

void CellModelImpl::read_fixture_forces() {
  std::fill(fixture_force_.begin(), fixture_force_.end(), 0.0);
  for (std::size_t k = 0; k < fixture_contacts_.size(); ++k) {
    fixture_force_[fixture_contacts_[k].fixture] += feedback_[k].f1[2];  // up on the part = down on the fixture
  }
  for (const PartRecord& part : parts_) {  // a locked fixture's clamps carry their parts too
    if (part.clamp != nullptr) fixture_force_[part.clamp_fixture] += part.clamp_force.f1[2];
  }
}

/// Parts collide unless one is an assembly's insert and the other its base kind
/// (the base's hole is not modelled: cell_assembly.cpp).
bool CellModelImpl::collides(const PartRecord& a, const PartRecord& b) const {
  return kinds_collide_.empty() || kinds_collide_[a.kind * spec_.layout.parts.size() + b.kind] != 0;
}

}  // namespace rtgen_sil::internal
