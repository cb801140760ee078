// Parts of a joint_tracking class (control_joint.cpp.tpl), one fragment per
// `//--- name` section (generator/control/src/joint_task_emitter.cpp).
//--- members
  static {{ARM}}::Vec goal() noexcept;  // {{TF_LOCATION}}
{{TRAJECTORY_MEMBER}}
  {{ARM}}::Dynamics dynamics_;
  {{ARM}}::Vec start_q_{};
//--- quintic_member
  rtgen_rt::control::QuinticTrajectory<{{ARM}}::kDof> trajectory_{};
//--- quintic_start
  trajectory_.configure(q, goal(), kDuration);
//--- quintic_sample
  trajectory_.sample(t, reference);
//--- reference_model_member
  rtgen_rt::control::SecondOrderReference<{{ARM}}::kDof> trajectory_;
//--- reference_model_init
trajectory_({{OMEGA}}, {{ZETA}}),
//--- reference_model_start
  trajectory_.reset(q);
//--- reference_model_sample
  static_cast<void>(t);
  const double dt = static_cast<double>(context.base_period_ns()) * 1.0e-9 * static_cast<double>(kPeriod);
  reference = trajectory_.step(goal(), dt);
