
// ---- {{TASK}} ({{LOCATION}}): redundant (position task + TF.RT.NS.JL) ---------
{{CLASS}}::{{CLASS}}() noexcept
    : dynamics_({{ARM}}::MassModel::{{MASS}}, {{ARM}}::NonlinearModel::{{NONLINEAR}}) {}

void {{CLASS}}::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  const {{ARM}}::Vec q = {{ARM}}::positions(context.joints());
  const {{ARM}}::Vec q_dot = {{ARM}}::velocities(context.joints());
  rtgen_rt::control::Pose pose{};
  {{ARM}}::Jac jac{};
  {{ARM}}::tool_frame(model_.at(q), pose, jac);
  start_position_ = pose.p;
  const rtgen_rt::control::Pose from{pose.p, rtgen_rt::control::Rotation::identity()};
  const rtgen_rt::control::Pose to{goal_position(), rtgen_rt::control::Rotation::identity()};
  trajectory_.configure(from, to, kDuration);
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
  rtgen_rt::control::PoseReference reference{};
  trajectory_.sample(t, reference);
  rtgen_rt::control::Pose pose{};
  {{ARM}}::Jac jac{};
  {{ARM}}::tool_frame(model_.at(q), pose, jac);
  rtgen_rt::control::Mat<3U, {{ARM}}::kDof> w{};
  rtgen_rt::control::Vec3 e1{};
  rtgen_rt::control::Vec3 de1_dt{};
  rtgen_rt::control::Vec3 d2e1_dt2{};
  const rtgen_rt::control::Vec3 goal = goal_position();
  rtgen_rt::control::Vec3 final_error{};
  rtgen_rt::control::Vec3 home{};
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    for (std::uint32_t k = 0U; k < {{ARM}}::kDof; ++k) {
      w.m[i][k] = jac.m[i][k];
    }
    e1.v[i] = pose.p.v[i] - reference.pose.p.v[i];
    de1_dt.v[i] = -reference.velocity.v[i];
    d2e1_dt2.v[i] = -reference.acceleration.v[i];
    final_error.v[i] = pose.p.v[i] - goal.v[i];
    home.v[i] = pose.p.v[i] - start_position_.v[i];
  }
  const {{ARM}}::Vec grad = {{GRADIENT}};
  rtgen_rt::control::JointReference<{{ARM}}::kDof> desired{};
  rtgen_rt::control::TaskError<{{ARM}}::kDof> error{};
  static_cast<void>(rtgen_rt::control::redundant_task_error(w, e1, de1_dt, d2e1_dt2, grad, kAlpha, q_dot, error,
                                                            desired.acceleration));
  {{ARM}}::Vec tau{};
{{LAW_STEP}}
  {{ARM}}::write_torque(context, tau);
  // Monitors ({{LOCATION}}).
  const double tracking_norm = rtgen_rt::control::norm(e1);
  const double goal_norm = rtgen_rt::control::norm(final_error);
  const double speed_norm = rtgen_rt::control::norm(rtgen_rt::control::multiply(w, q_dot));
  const double home_norm = rtgen_rt::control::norm(home);
{{MONITORS}}
  const bool reached = (goal_norm < kTargetTolerance) && (speed_norm < kTargetTolerance);
{{DONE}}
  return rtgen_rt::StepResult::kRunning;
}

void {{CLASS}}::kill(rtgen_rt::ActivityContext& context) {
  static_cast<void>(context);
  ++kills_;
}

rtgen_rt::control::Vec3 {{CLASS}}::goal_position() noexcept {
  // pose: {{POSE_TEXT}} (the main task is the position; the rotation is not tracked)
  return rtgen_rt::control::Vec3{{{GOAL_P}}};
}
