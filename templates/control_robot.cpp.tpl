namespace {{ARM}} {

namespace {

{{MODEL_NS}}::JointVector to_model(const Vec& x) noexcept {
  {{MODEL_NS}}::JointVector out{};
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    out.v[i] = x.v[i];
  }
  return out;
}

void gravity_at(const {{MODEL_NS}}::Configuration& cfg, Vec& g) noexcept {
  {{MODEL_NS}}::JointVector out{};
  {{MODEL_NS}}::gravity_torque(cfg, out);
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    g.v[i] = out.v[i];
  }
}

}  // namespace

const {{MODEL_NS}}::Configuration& ModelCache::at(const Vec& q) noexcept {
  // Bit for bit (0.0 and -0.0 differ, a NaN equals itself): the result is always
  // make_configuration(q)'s.
  if (!valid_ || (std::memcmp(cfg_.q.v, q.v, sizeof(cfg_.q.v)) != 0)) {
    {{MODEL_NS}}::make_configuration(to_model(q), cfg_);
    valid_ = true;
  }
  return cfg_;
}

void Dynamics::update(const {{MODEL_NS}}::Configuration& cfg, const Vec& q_dot) noexcept {
  if (mass_model_ == MassModel::kFull) {
    {{MODEL_NS}}::mass_matrix(cfg, mass_);
  } else if (mass_model_ == MassModel::kDiagonal) {
    {{MODEL_NS}}::JointVector diag{};
    {{MODEL_NS}}::mass_matrix_diagonal(cfg, diag);
    mass_ = {{MODEL_NS}}::JointMatrix{};
    for (std::uint32_t i = 0U; i < kDof; ++i) {
      mass_.m[i][i] = diag.v[i];
    }
  } else {
    {{MODEL_NS}}::mass_matrix_nominal(mass_);
  }
  if (nonlinear_model_ == NonlinearModel::kFull) {
    {{MODEL_NS}}::nonlinear_torque(cfg, to_model(q_dot), nonlinear_);
  } else if (nonlinear_model_ == NonlinearModel::kGravity) {
    {{MODEL_NS}}::gravity_torque(cfg, nonlinear_);
  } else {
    nonlinear_ = {{MODEL_NS}}::JointVector{};
  }
}

void Dynamics::operator()(const Vec& q, const Vec& q_dot, const Vec& qdd, Vec& tau) const noexcept {
  static_cast<void>(q);
  static_cast<void>(q_dot);
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    double sum = nonlinear_.v[i];
    for (std::uint32_t k = 0U; k < kDof; ++k) {
      sum += mass_.m[i][k] * qdd.v[k];
    }
    tau.v[i] = sum;
  }
}

void Gravity::operator()(const Vec& q, Vec& g) const noexcept { gravity_at(model.at(q), g); }

void GravityHold::add_bias(rtgen_rt::ResourceId resource, const rtgen_rt::JointState& measured, double* torque,
                           std::uint8_t axis_count) const {
  static_cast<void>(resource);
  {{MODEL_NS}}::Configuration cfg{};
  {{MODEL_NS}}::make_configuration(to_model(positions(measured)), cfg);
  Vec g{};
  gravity_at(cfg, g);
  for (std::uint32_t i = 0U; (i < kDof) && (i < axis_count); ++i) {
    torque[i] += g.v[i];
  }
}

Vec positions(const rtgen_rt::JointState& state) noexcept {
  Vec out{};
  for (std::uint32_t i = 0U; (i < kDof) && (i < state.axis_count); ++i) {
    out.v[i] = state.position[i];
  }
  return out;
}

Vec velocities(const rtgen_rt::JointState& state) noexcept {
  Vec out{};
  for (std::uint32_t i = 0U; (i < kDof) && (i < state.axis_count); ++i) {
    out.v[i] = state.velocity[i];
  }
  return out;
}

void tool_frame(const {{MODEL_NS}}::Configuration& cfg, rtgen_rt::control::Pose& pose, Jac& jac) noexcept {
  {{MODEL_NS}}::Frame frame{};
  {{MODEL_NS}}::end_effector_pose(cfg, frame);
  {{MODEL_NS}}::Jacobian mj{};
  {{MODEL_NS}}::jacobian(cfg, mj);
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    pose.p.v[i] = frame.p[i];
    for (std::uint32_t k = 0U; k < 3U; ++k) {
      pose.r.m[i][k] = frame.R[i][k];
    }
  }
  for (std::uint32_t i = 0U; i < 6U; ++i) {
    for (std::uint32_t k = 0U; k < kDof; ++k) {
      jac.m[i][k] = mj.m[i][k];
    }
  }
}

double limit_distance(const Vec& q) noexcept {
  double nearest = q.v[0] - {{MODEL_NS}}::kLowerLimit[0];
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    const double low = q.v[i] - {{MODEL_NS}}::kLowerLimit[i];
    const double high = {{MODEL_NS}}::kUpperLimit[i] - q.v[i];
    nearest = (low < nearest) ? low : nearest;
    nearest = (high < nearest) ? high : nearest;
  }
  return nearest;
}
{{DET_DEFINITION}}
Vec lower_limits() noexcept {
  Vec out{};
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    out.v[i] = {{MODEL_NS}}::kLowerLimit[i];
  }
  return out;
}

Vec upper_limits() noexcept {
  Vec out{};
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    out.v[i] = {{MODEL_NS}}::kUpperLimit[i];
  }
  return out;
}

void write_torque(rtgen_rt::ActivityContext& context, const Vec& tau) noexcept {
  rtgen_rt::ActuatorCommand command{};
  command.mode = rtgen_rt::CommandMode::kTorque;
  command.axis_count = static_cast<std::uint8_t>(kDof);
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    const double limit = {{MODEL_NS}}::kEffortLimit[i];
    const double value = tau.v[i];
    // A non-finite torque (a failed model evaluation: NaN or +-inf) is sent as 0.
    const double finite = std::isfinite(value) ? value : 0.0;
    command.value[i] = (finite > limit) ? limit : ((finite < -limit) ? -limit : finite);
  }
  context.write_command(command);
}

rtgen_rt::ResourceConfig resource_config(const GravityHold& hold) noexcept {
  rtgen_rt::ResourceConfig config{};
  config.axis_count = static_cast<std::uint8_t>(kDof);
  config.hold.mode = rtgen_rt::HoldMode::kPdTorque;
  for (std::uint32_t i = 0U; i < kDof; ++i) {
    config.hold.kp[i] = kHoldStiffness;
    config.hold.kd[i] = kHoldDamping;
    config.hold.max_effort[i] = {{MODEL_NS}}::kEffortLimit[i];
  }
  config.hold.compensation = &hold;
  return config;
}

}  // namespace {{ARM}}
