//===- cell_arms.cpp - The arms and their grippers ------------------------===//
//
// Building: one OdeArm per layout arm (its link geoms collide with obstacles
// only), bound to its manipulator resource and to the place it gives parts to
// (release_at); one gripper per gripper resource, on its arm. The arms' brakes
// are reported here too (brake_state, see cell_model.hpp).
//
//===----------------------------------------------------------------------===//
#include "cell_model_impl.hpp"

namespace rtgen_sil::internal {

void CellModelImpl::build_arms() {
  const CellLayout& L = spec_.layout;
  for (std::size_t a = 0; a < L.arms.size(); ++a) {
    ArmState state;
    state.arm = std::make_unique<OdeArm>(world_, space_, spec_.arm_robots[a], L.arms[a], L.physics, notes_);
    state.resource = manipulator_resource(a);
    state.place = index_named(L.places, L.arms[a].release_at);
    for (dGeomID geom : state.arm->geoms()) classify_geom(geom, GeomKind::kArmLink, a, kCategoryArm, kCategoryObstacle);
    arms_.push_back(std::move(state));
  }
}

/// The resource whose manipulator is arm `arm` (kNoIndex: none drives it).
std::size_t CellModelImpl::manipulator_resource(std::size_t arm) const {
  for (std::size_t r = 0; r < spec_.resources.size(); ++r) {
    if (spec_.resources[r].kind == ResourceKind::kManipulator && spec_.resources[r].index == arm) return r;
  }
  return kNoIndex;
}

void CellModelImpl::build_grippers() {
  for (const GripperEntry& entry : spec_.grippers) {
    GripperState gripper;
    gripper.name = entry.name;
    gripper.arm = entry.arm;
    arms_[entry.arm].gripper = grippers_.size();
    grippers_.push_back(gripper);
  }
}

/// One brake_state event per arm whose brakes this step differ from the last
/// step's: commands given between two steps may flip them several times.
void CellModelImpl::report_brake_changes() {
  for (ArmState& arm : arms_) {
    const bool braked = arm.arm->braked();
    if (braked == arm.braked_last_step) continue;
    arm.braked_last_step = braked;
    event("brake_state", "", arm.arm->name(), braked ? "engaged" : "released");
  }
}

}  // namespace rtgen_sil::internal
