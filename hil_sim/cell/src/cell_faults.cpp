//===- cell_faults.cpp - Fault injection ----------------------------------===//
//
// Each fault is logged as a fault_injected event (detail: what was done) at the
// tick it is injected, and acts from the next step on.
//
//===----------------------------------------------------------------------===//
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cell_model_impl.hpp"
#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

SensorState& find_sensor(std::vector<SensorState>& sensors, const std::string& name) {
  for (SensorState& sensor : sensors) {
    if (sensor.layout.name == name) return sensor;
  }
  throw std::invalid_argument("no sensor '" + name + "' in the cell");
}

}  // namespace

void CellModelImpl::stick_sensor(const std::string& name, double value) {
  SensorState& sensor = find_sensor(sensors_, name);
  sensor.stuck = true;
  sensor.stuck_value = value;
  std::ostringstream detail;
  detail << "stick_sensor " << name << " = " << value;
  event("fault_injected", "", name, detail.str());
}

void CellModelImpl::unstick_sensor(const std::string& name) {
  SensorState& sensor = find_sensor(sensors_, name);
  sensor.stuck = false;
  event("fault_injected", "", name, "unstick_sensor " + name);
}

void CellModelImpl::remove_part(const std::string& id) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    PartRecord& part = parts_[p];
    if (part.id != id) continue;
    if (part.state == PartState::kRemoved) return;
    if (part.state == PartState::kHeld) detach(p);
    part.released_by = kNoIndex;
    part.state = PartState::kRemoved;
    part.location = "removed";
    dBodySetLinearVel(part.body, 0.0, 0.0, 0.0);
    dBodySetAngularVel(part.body, 0.0, 0.0, 0.0);
    dBodyDisable(part.body);
    dGeomDisable(part.geom);
    event("fault_injected", id, "", "remove_part " + id);
    return;
  }
  throw std::invalid_argument("no part '" + id + "' in the cell");
}

void CellModelImpl::add_obstacle(const WorldBox& box) {
  for (double edge : box.size) {
    if (!(edge > 0.0) || !std::isfinite(edge)) throw std::invalid_argument("add_obstacle: every edge must be > 0");
  }
  ObstacleState obstacle;
  obstacle.box = box;
  if (obstacle.box.name.empty()) obstacle.box.name = "obstacle" + std::to_string(obstacles_.size() + 1);
  obstacle.geom = make_box(space_, Eigen::Vector3d(box.center[0], box.center[1], box.center[2]),
                           Eigen::Vector3d(box.size[0], box.size[1], box.size[2]), box.yaw);
  classify_geom(obstacle.geom, GeomKind::kObstacle, obstacles_.size(), kCategoryObstacle, kCategoryPart | kCategoryArm);
  obstacles_.push_back(obstacle);
  wake_parts_on("");
  std::ostringstream detail;
  detail << "add_obstacle " << obstacle.box.name << " at [" << box.center[0] << ", " << box.center[1] << ", "
         << box.center[2] << "] size [" << box.size[0] << ", " << box.size[1] << ", " << box.size[2] << "]";
  event("fault_injected", "", obstacle.box.name, detail.str());
}

void CellModelImpl::push_joint(std::size_t resource, std::size_t axis, double torque, double duration_s) {
  ArmState& arm = arm_of(resource, "push_joint");
  if (axis >= arm.arm->dof()) throw std::out_of_range("push_joint: axis " + std::to_string(axis));
  if (!std::isfinite(torque) || !(duration_s >= 0.0)) throw std::invalid_argument("push_joint: bad torque or duration");
  const auto steps = static_cast<std::uint64_t>(std::ceil(duration_s / step_s() - 1.0e-9));
  arm.arm->push(axis, torque, steps);
  std::ostringstream detail;
  detail << "push_joint " << arm.arm->name() << " axis " << axis << " torque " << torque << " N m for " << duration_s
         << " s";
  event("fault_injected", "", arm.arm->name(), detail.str());
}

void CellModelImpl::engage_brakes() {
  for (ArmState& arm : arms_) arm.arm->latch_brakes(true);
  event("fault_injected", "", "", "engage_brakes");
}

void CellModelImpl::release_brakes() {
  for (ArmState& arm : arms_) arm.arm->latch_brakes(false);
  event("fault_injected", "", "", "release_brakes");
}

bool CellModelImpl::brakes_engaged(std::size_t resource) const {
  return arm_of(resource, "brakes_engaged").arm->braked();
}

}  // namespace rtgen_sil::internal
