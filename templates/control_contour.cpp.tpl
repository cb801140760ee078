
// ---- {{TASK}} ({{LOCATION}}): contour_following (report §4.5, App. D) ----------
{{CLASS}}::{{CLASS}}() noexcept
    : law_(config(0.0)), dynamics_({{ARM}}::MassModel::{{MASS}}, {{ARM}}::NonlinearModel::{{NONLINEAR}}) {}

rtgen_rt::control::ContourFollowingConfig {{CLASS}}::config(double period_s) noexcept {
  // task function {{TF_LOCATION}}, law {{LAW_LOCATION}}
  rtgen_rt::control::ContourFollowingConfig c{};
  c.force_d = kForce;                  // f_d (eq. 11)
  c.velocity_d = kVelocity;            // v_d (eq. 23)
  c.travel_direction = rtgen_rt::control::Vec3{{{DIRECTION}}};  // i_w: projected on the contact plane (eq. 20)
  c.force_compliance = kForceCompliance;  // normal_gain / stiffness: 1 / lambda of eq. 13 (m/N)
  c.force_integral = kForceIntegral;   // PI force loop (1/s)
  c.integral_limit = kIntegralLimit;   // N s
  c.beta = kBeta;                      // eq. 25
  c.normal = rtgen_rt::control::NormalEstimatorConfig{kNormalFilter, period_s, kMinForce, kMinSpeed, kNormalGate};
  c.law = rtgen_rt::control::TaskSpaceNewtonConfig{kGains, kTaskSpaceDamping, period_s,
                                                   rtgen_rt::control::JdotModel::kBackwardDifference};
  c.compensate_contact = false;        // CONT.NEW F = 0 (report §4.5)
  return c;
}

void {{CLASS}}::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  const {{ARM}}::Vec q = {{ARM}}::positions(context.joints());
  const {{ARM}}::Vec q_dot = {{ARM}}::velocities(context.joints());
  {{ARM}}::Jac jac{};
  {{ARM}}::tool_frame(model_.at(q), start_pose_, jac);
  force_ = rtgen_rt::control::Vec3{};
  static_cast<void>(read_force(context, kForceSensor, force_));
  const rtgen_rt::control::Rotation held = {{HELD_ORIENTATION}};  // {{HELD_TEXT}}
  // Initial normal: the measured force (the contact that started the task), else -k_6.
  rtgen_rt::control::Vec3 minus_k6{};
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    minus_k6.v[i] = -held.m[i][2];
  }
  const rtgen_rt::control::Vec3 normal = (rtgen_rt::control::norm(force_) > kMinForce)
                                             ? rtgen_rt::control::normalized_or(force_, minus_k6)
                                             : minus_k6;
  const double period_s = static_cast<double>(context.base_period_ns()) * 1.0e-9 * static_cast<double>(kPeriod);
  law_ = rtgen_rt::control::ContourFollowing<{{ARM}}::kDof>(config(period_s));
  law_.start(start_pose_.p, held, normal);  // x_d(0): the initial contact point
  dynamics_.update(model_.at(q), q_dot);
  left_home_ = false;
{{MONITOR_RESET}}}

rtgen_rt::StepResult {{CLASS}}::step(std::uint16_t part, rtgen_rt::ActivityContext& context) {
  const {{ARM}}::Vec q = {{ARM}}::positions(context.joints());
  const {{ARM}}::Vec q_dot = {{ARM}}::velocities(context.joints());
  if (part == 0U) {  // model part: M^, N^ ({{MODEL_TEXT}})
    dynamics_.update(model_.at(q), q_dot);
    return rtgen_rt::StepResult::kRunning;
  }
  const double t = context.seconds_since_start();
  static_cast<void>(read_force(context, kForceSensor, force_));  // held when the read fails
  rtgen_rt::control::Pose pose{};
  {{ARM}}::Jac jac{};
  {{ARM}}::tool_frame(model_.at(q), pose, jac);
  {{ARM}}::Vec tau{};
  // Eqs. 17-25, e (16), CONT.NEW (31).
  static_cast<void>(law_.step(dynamics_, q, q_dot, pose, jac, force_, tau));
  {{ARM}}::write_torque(context, tau);
  // Monitors ({{LOCATION}}).
  const rtgen_rt::control::Rotation& rw = law_.state().task_frame;
  const rtgen_rt::control::Vec3 dx = rtgen_rt::control::difference(pose.p, law_.state().x_d);
  double tangential[2] = {0.0, 0.0};  // e1 rows 1-2: x - x_d along i_w, j_w
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    tangential[0] += rw.m[i][0] * dx.v[i];
    tangential[1] += rw.m[i][1] * dx.v[i];
  }
  const double tracking_norm = std::sqrt(tangential[0] * tangential[0] + tangential[1] * tangential[1]);
  const double goal_norm = 0.0;  // no target: the contour is followed until the post-conditions
  const double speed_norm = rtgen_rt::control::norm(rtgen_rt::control::multiply(jac, q_dot));
  const double home_norm = rtgen_rt::control::norm(rtgen_rt::control::difference(pose.p, law_.initial_point()));
  const double force_norm = rtgen_rt::control::norm(force_);
  static_cast<void>(t);
  static_cast<void>(force_norm);
{{MONITORS}}
  const bool reached = left_home_ && (home_norm < kTargetTolerance);  // back at x_d(0)
  left_home_ = left_home_ || (home_norm > kTargetTolerance);
{{DONE}}
  return rtgen_rt::StepResult::kRunning;
}

void {{CLASS}}::kill(rtgen_rt::ActivityContext& context) {
  static_cast<void>(context);
  ++kills_;
}
{{HELD_DEFINITION}}