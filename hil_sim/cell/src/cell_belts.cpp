//===- cell_belts.cpp - The conveyors: belt boxes and end stops -----------===//
//
// A belt is a static box whose top face is the belt's surface, from `from` to
// `to` (the discharge end), with an optional end-stop plate just past `to`. The
// surface does not move: its speed is given to the parts' contacts
// (cell_contacts.cpp), and its travel is integrated each step.
//
//===----------------------------------------------------------------------===//
#include <cmath>

#include "cell_model_impl.hpp"
#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

constexpr double kEndStopDepth = 0.01;  // m: thickness of the end stop plate

}  // namespace

void CellModelImpl::build_belts() {
  for (std::size_t b = 0; b < spec_.layout.conveyors.size(); ++b) belts_.push_back(make_belt(b));
}

BeltState CellModelImpl::make_belt(std::size_t index) {
  const ConveyorLayout& c = spec_.layout.conveyors[index];
  BeltState belt;
  belt.layout = c;
  const Eigen::Vector3d from(c.from[0], c.from[1], c.top);
  belt.end = Eigen::Vector3d(c.to[0], c.to[1], c.top);
  belt.length = (belt.end - from).norm();
  belt.dir = (belt.end - from) / belt.length;
  const double yaw = std::atan2(belt.dir.y(), belt.dir.x());
  belt.box = make_box(space_, 0.5 * (from + belt.end) - 0.5 * c.thickness * Eigen::Vector3d::UnitZ(),
                      Eigen::Vector3d(belt.length, c.width, c.thickness), yaw);
  classify_geom(belt.box, GeomKind::kBelt, index, kCategoryStatic, kCategoryPart);
  if (c.end_stop_height > 0.0) {
    const double height = c.thickness + c.end_stop_height;
    const Eigen::Vector3d centre = belt.end + 0.5 * kEndStopDepth * belt.dir +
                                   (0.5 * height - c.thickness) * Eigen::Vector3d::UnitZ();
    belt.stop = make_box(space_, centre, Eigen::Vector3d(kEndStopDepth, c.width, height), yaw);
    classify_geom(belt.stop, GeomKind::kBeltStop, index, kCategoryStatic, kCategoryPart);
  }
  return belt;
}

}  // namespace rtgen_sil::internal
