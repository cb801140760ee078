
// ---- {{TASK}} ({{LOCATION}}): se3_tracking ------------------------------------
{{CLASS}}::{{CLASS}}() noexcept
    : {{LAW_INIT}}dynamics_({{ARM}}::MassModel::{{MASS}}, {{ARM}}::NonlinearModel::{{NONLINEAR}}) {}

void {{CLASS}}::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  const {{ARM}}::Vec q = {{ARM}}::positions(context.joints());
  const {{ARM}}::Vec q_dot = {{ARM}}::velocities(context.joints());
  {{ARM}}::Jac jac{};
  {{ARM}}::tool_frame(model_.at(q), start_pose_, jac);
  trajectory_.configure(start_pose_, goal_pose(), kDuration);
{{LAW_START}}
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
  rtgen_rt::control::PoseTaskError<{{ARM}}::kDof> error{};
  rtgen_rt::control::se3_tracking_error(pose, jac, q_dot, reference, error);
  {{ARM}}::Vec tau{};
{{LAW_STEP}}
  {{ARM}}::write_torque(context, tau);
  // Monitors ({{LOCATION}}).
  const rtgen_rt::control::Pose goal = goal_pose();
  const rtgen_rt::control::Vec3 attitude = rtgen_rt::control::attitude_error(pose.r, goal.r);
  rtgen_rt::control::Vec6 final_error{};
  rtgen_rt::control::Vec3 home{};
  for (std::uint32_t i = 0U; i < 3U; ++i) {
    final_error.v[i] = pose.p.v[i] - goal.p.v[i];
    final_error.v[3U + i] = attitude.v[i];
    home.v[i] = pose.p.v[i] - start_pose_.p.v[i];
  }
  const double tracking_norm = rtgen_rt::control::norm(error.e);
  const double goal_norm = rtgen_rt::control::norm(final_error);
  const double speed_norm = rtgen_rt::control::norm(rtgen_rt::control::multiply(jac, q_dot));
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

rtgen_rt::control::Pose {{CLASS}}::goal_pose() noexcept {
  // pose: {{POSE_TEXT}}
  return rtgen_rt::control::Pose{rtgen_rt::control::Vec3{{{GOAL_P}}}, rtgen_rt::control::Rotation{{{GOAL_R}}}};
}
