//===- cell_model.cpp - CellModel: the public face ------------------------===//
#include "rtgen_sil/cell_model.hpp"

#include <stdexcept>

#include "cell_model_impl.hpp"
#include "cell_spec.hpp"

namespace rtgen_sil {
namespace {

void check_resource(std::size_t resource, std::size_t count) {
  if (resource >= count) {
    throw std::out_of_range("resource " + std::to_string(resource) + " (the cell has " + std::to_string(count) + ")");
  }
}

void check_sensor(std::size_t sensor, std::size_t count) {
  if (sensor >= count) {
    throw std::out_of_range("sensor " + std::to_string(sensor) + " (the cell has " + std::to_string(count) + ")");
  }
}

}  // namespace

std::unique_ptr<CellModel> CellModel::load(const std::filesystem::path& layout_yaml, std::string& error) {
  std::optional<internal::CellSpec> spec = internal::load_cell_spec(layout_yaml, error);
  if (!spec) return nullptr;
  return std::unique_ptr<CellModel>(new CellModel(std::make_unique<internal::CellModelImpl>(std::move(*spec))));
}

std::unique_ptr<CellModel> CellModel::load_from_text(std::string_view layout_yaml, const std::filesystem::path& as_if_at,
                                                     std::string& error) {
  std::optional<internal::CellSpec> spec = internal::load_cell_spec_text(layout_yaml, as_if_at, error);
  if (!spec) return nullptr;
  return std::unique_ptr<CellModel>(new CellModel(std::make_unique<internal::CellModelImpl>(std::move(*spec))));
}

CellModel::CellModel(std::unique_ptr<internal::CellModelImpl> impl) : impl_(std::move(impl)) {}
CellModel::~CellModel() = default;

const CellLayout& CellModel::layout() const { return impl_->spec().layout; }
std::size_t CellModel::resource_count() const { return impl_->spec().resources.size(); }

const std::string& CellModel::resource_name(std::size_t resource) const {
  check_resource(resource, resource_count());
  return impl_->spec().resources[resource].name;
}

ResourceKind CellModel::resource_kind(std::size_t resource) const {
  check_resource(resource, resource_count());
  return impl_->spec().resources[resource].kind;
}

std::size_t CellModel::axis_count(std::size_t resource) const {
  check_resource(resource, resource_count());
  rtgen_rt::JointState state;
  impl_->read_joints(resource, state);
  return state.axis_count;
}

std::size_t CellModel::sensor_count() const { return impl_->spec().layout.sensors.size(); }

const std::string& CellModel::sensor_name(std::size_t sensor) const {
  check_sensor(sensor, sensor_count());
  return impl_->spec().layout.sensors[sensor].name;
}

const std::vector<std::string>& CellModel::notes() const { return impl_->notes(); }

void CellModel::set_command(std::size_t resource, const rtgen_rt::ActuatorCommand& command) {
  check_resource(resource, resource_count());
  impl_->set_command(resource, command);
}

void CellModel::clear_command(std::size_t resource) {
  check_resource(resource, resource_count());
  impl_->clear_command(resource);
}

void CellModel::step() { impl_->step(); }
std::uint64_t CellModel::tick() const { return impl_->tick(); }
double CellModel::time_s() const { return static_cast<double>(impl_->tick()) * impl_->step_s(); }
double CellModel::step_s() const { return impl_->step_s(); }

void CellModel::read_joints(std::size_t resource, rtgen_rt::JointState& state) const {
  check_resource(resource, resource_count());
  impl_->read_joints(resource, state);
}

double CellModel::sensor_value(std::size_t sensor) const {
  check_sensor(sensor, sensor_count());
  return impl_->sensor_value(sensor);
}

double CellModel::sensor_raw(std::size_t sensor) const {
  check_sensor(sensor, sensor_count());
  return impl_->sensor_raw(sensor);
}

void CellModel::read_sensor(std::size_t sensor, rtgen_rt::SensorSample& sample) const {
  check_sensor(sensor, sensor_count());
  sample = rtgen_rt::SensorSample{};
  sample.channel_count = 1;
  sample.value[0] = impl_->sensor_value(sensor);
}

std::vector<CellEvent> CellModel::take_events() { return impl_->take_events(); }
std::vector<PartStatus> CellModel::parts() const { return impl_->parts(); }

void CellModel::stick_sensor(const std::string& name, double value) { impl_->stick_sensor(name, value); }
void CellModel::unstick_sensor(const std::string& name) { impl_->unstick_sensor(name); }
void CellModel::remove_part(const std::string& id) { impl_->remove_part(id); }
void CellModel::add_obstacle(const WorldBox& box) { impl_->add_obstacle(box); }

void CellModel::add_obstacle(const std::array<double, 6>& centre_and_size) {
  WorldBox box;
  box.center = {centre_and_size[0], centre_and_size[1], centre_and_size[2]};
  box.size = {centre_and_size[3], centre_and_size[4], centre_and_size[5]};
  impl_->add_obstacle(box);
}

void CellModel::push_joint(std::size_t resource, std::size_t axis, double torque, double duration_s) {
  check_resource(resource, resource_count());
  impl_->push_joint(resource, axis, torque, duration_s);
}

void CellModel::engage_brakes() { impl_->engage_brakes(); }
void CellModel::release_brakes() { impl_->release_brakes(); }

bool CellModel::brakes_engaged(std::size_t resource) const {
  check_resource(resource, resource_count());
  return impl_->brakes_engaged(resource);
}

Frame CellModel::link_frame(std::size_t resource, std::size_t link) const {
  check_resource(resource, resource_count());
  return impl_->link_frame(resource, link);
}

std::array<double, 3> CellModel::tool_point(std::size_t resource) const {
  check_resource(resource, resource_count());
  return impl_->tool_point(resource);
}

void CellModel::set_joint_state(std::size_t resource, const rtgen_rt::JointState& state) {
  check_resource(resource, resource_count());
  impl_->set_joint_state(resource, state);
}

std::size_t CellModel::obstacle_contacts(std::size_t resource) const {
  check_resource(resource, resource_count());
  return impl_->obstacle_contacts(resource);
}

std::uint64_t CellModel::state_digest() const { return impl_->state_digest(); }

}  // namespace rtgen_sil
