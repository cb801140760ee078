
// ---- {{TASK}} ({{LOCATION}}): joint_tracking -----------------------------------
{{CLASS}}::{{CLASS}}() noexcept
    : {{TRAJECTORY_INIT}}dynamics_({{ARM}}::MassModel::{{MASS}}, {{ARM}}::NonlinearModel::{{NONLINEAR}}) {}

void {{CLASS}}::start(rtgen_rt::ActivityContext& context) {
  ++starts_;
  const {{ARM}}::Vec q = {{ARM}}::positions(context.joints());
  const {{ARM}}::Vec q_dot = {{ARM}}::velocities(context.joints());
  start_q_ = q;
{{TRAJECTORY_START}}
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
  rtgen_rt::control::JointReference<{{ARM}}::kDof> reference{};
{{TRAJECTORY_SAMPLE}}
  rtgen_rt::control::TaskError<{{ARM}}::kDof> error{};
  rtgen_rt::control::joint_tracking_error(q, q_dot, reference, error);
  {{ARM}}::Vec tau{};
{{LAW_STEP}}
  {{ARM}}::write_torque(context, tau);
  // Monitors ({{LOCATION}}).
  const double tracking_norm = rtgen_rt::control::norm(error.e);
  const double goal_norm = rtgen_rt::control::norm(rtgen_rt::control::difference(q, goal()));
  const double speed_norm = rtgen_rt::control::norm(q_dot);
  const double home_norm = rtgen_rt::control::norm(rtgen_rt::control::difference(q, start_q_));
{{MONITORS}}
  const bool reached = (goal_norm < kTargetTolerance) && (speed_norm < kTargetTolerance);
{{DONE}}
  return rtgen_rt::StepResult::kRunning;
}

void {{CLASS}}::kill(rtgen_rt::ActivityContext& context) {
  static_cast<void>(context);
  ++kills_;
}

{{ARM}}::Vec {{CLASS}}::goal() noexcept {
  return {{ARM}}::Vec{{{GOAL_Q}}};
}
