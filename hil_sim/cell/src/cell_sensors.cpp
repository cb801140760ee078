//===- cell_sensors.cpp - The sensors: what they see after each step ------===//
//
// Each sensor has a raw value (the physical quantity, for the log) and a value
// (the truth value of its condition, what the firmware thresholds):
//   photocell  a ray across its belt, `from_end` before the discharge end at
//              `height` above the surface; raw 1 free / 0 cut by a part
//   weight     the fixture's vertical load (N) through a first-order filter;
//              value 1 below `empty_below`
//   force      the same load; value 1 above `high_above`
//   insertion, assembled
//              1 or 0 from the assembly's parts (cell_assembly.cpp, "Their sensors")
//   proximity  1 while its arm holds a part
// `invert: true` in the layout turns a sensor's value over (a normally-closed
// switch, a light-on photocell); the raw value stays the physical one.
// A stuck sensor (cell_faults.cpp) keeps its raw value; sensor_value() returns
// the stuck one.
//
//===----------------------------------------------------------------------===//
#include "cell_model_impl.hpp"

namespace rtgen_sil::internal {
namespace {

constexpr double kBeamMargin = 0.02;  // m: the photocell beam starts this far outside the belt

dGeomID photocell_ray(const BeltState& belt, const SensorLayout& layout) {
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(belt.dir);
  const double half = 0.5 * belt.layout.width + kBeamMargin;
  const Eigen::Vector3d start =
      belt.end - layout.from_end * belt.dir + layout.height * Eigen::Vector3d::UnitZ() - half * across;
  dGeomID ray = dCreateRay(nullptr, 2.0 * half);
  dGeomRaySet(ray, start.x(), start.y(), start.z(), across.x(), across.y(), across.z());
  return ray;
}

/// The kind's default polarity: the truth value from the raw value (and the filtered load).
double default_truth_value(const SensorState& sensor) {
  switch (sensor.layout.kind) {
    case SensorKind::kWeight: return sensor.weight < sensor.layout.empty_below ? 1.0 : 0.0;
    case SensorKind::kForce: return sensor.weight > sensor.layout.high_above ? 1.0 : 0.0;
    default: return sensor.raw;
  }
}

/// The condition's truth value: the default polarity, or its opposite with `invert`.
double truth_value(const SensorState& sensor) {
  const double value = default_truth_value(sensor);
  return sensor.layout.invert ? 1.0 - value : value;
}

}  // namespace

void CellModelImpl::build_sensors() {
  for (const SensorLayout& layout : spec_.layout.sensors) sensors_.push_back(make_sensor(layout));
}

SensorState CellModelImpl::make_sensor(const SensorLayout& layout) const {
  const CellLayout& L = spec_.layout;
  SensorState sensor;
  sensor.layout = layout;
  switch (layout.kind) {
    case SensorKind::kPhotocell:
      sensor.target = index_named(L.conveyors, layout.target);
      sensor.ray = photocell_ray(belts_[sensor.target], layout);
      break;
    case SensorKind::kWeight:
    case SensorKind::kForce: sensor.target = index_named(L.fixtures, layout.target); break;
    case SensorKind::kInsertion:
    case SensorKind::kAssembled: sensor.target = index_named(L.assemblies, layout.target); break;
    case SensorKind::kProximity: sensor.target = index_named(L.arms, layout.target); break;
  }
  return sensor;
}

void CellModelImpl::update_sensors() {
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    SensorState& sensor = sensors_[s];
    sensor.raw = measure(s);
    sensor.value = truth_value(sensor);
  }
}

double CellModelImpl::measure(std::size_t s) {
  SensorState& sensor = sensors_[s];
  switch (sensor.layout.kind) {
    case SensorKind::kPhotocell: return beam_cut(s) ? 0.0 : 1.0;
    case SensorKind::kWeight:
    case SensorKind::kForce: return filter_load(sensor);
    case SensorKind::kInsertion: return insertion_in_place(sensor.layout, sensor.target) ? 1.0 : 0.0;
    case SensorKind::kAssembled: return assembly_ready(sensor.target) ? 1.0 : 0.0;
    case SensorKind::kProximity: return arms_[sensor.target].held_part != kNoIndex ? 1.0 : 0.0;
  }
  return 0.0;
}

/// Whether a free or held part cuts photocell `s`'s beam; part_arrived for each
/// part that starts cutting it.
bool CellModelImpl::beam_cut(std::size_t s) {
  const SensorState& sensor = sensors_[s];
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
  return cut;
}

/// The fixture's load of this step through the sensor's first-order filter (N).
double CellModelImpl::filter_load(SensorState& sensor) const {
  const double h = step_s();
  const double measured = fixture_force_[sensor.target];
  if (sensor.layout.filter_s > 0.0) {
    sensor.weight += (h / (sensor.layout.filter_s + h)) * (measured - sensor.weight);
  } else {
    sensor.weight = measured;
  }
  return sensor.weight;
}

double CellModelImpl::sensor_value(std::size_t sensor) const {
  const SensorState& s = sensors_.at(sensor);
  return s.stuck ? s.stuck_value : s.value;
}

}  // namespace rtgen_sil::internal
