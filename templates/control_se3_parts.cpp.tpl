// Parts of an se3_tracking class (control_se3.cpp.tpl), one fragment per
// `//--- name` section (generator/control/src/se3_task_emitter.cpp).
//--- members
  static rtgen_rt::control::Pose goal_pose() noexcept;
  rtgen_rt::control::QuinticPoseTrajectory trajectory_{};
{{LAW_MEMBER}}  {{ARM}}::Dynamics dynamics_;
  rtgen_rt::control::Pose start_pose_{};
//--- newton_member
  rtgen_rt::control::TaskSpaceNewton<{{ARM}}::kDof> law_;
//--- newton_init
law_(rtgen_rt::control::TaskSpaceNewtonConfig{kGains, kTaskSpaceDamping, 0.0,
                                                 rtgen_rt::control::JdotModel::kBackwardDifference}),
//--- newton_start
  const double period_s = static_cast<double>(context.base_period_ns()) * 1.0e-9 * static_cast<double>(kPeriod);
  law_ = rtgen_rt::control::TaskSpaceNewton<{{ARM}}::kDof>(rtgen_rt::control::TaskSpaceNewtonConfig{
      kGains, kTaskSpaceDamping, period_s, rtgen_rt::control::JdotModel::kBackwardDifference});
  law_.reset();
//--- gradient_start
  // CONT.GRA: no law state.
//--- newton_step
  static_cast<void>(law_.step(dynamics_, q, q_dot, jac, error, tau));
//--- gradient_step
  {{ARM}}::Gravity{model_}(q, tau);
  for (std::uint32_t c = 0U; c < {{ARM}}::kDof; ++c) {
    double sum = 0.0;
    for (std::uint32_t i = 0U; i < 6U; ++i) {
      sum += error.jacobian.m[i][c] * (kGains.g.v[i] * error.e.v[i] + kGains.d.v[i] * error.e_dot.v[i]);
    }
    tau.v[c] -= sum;  // CONT.GRA in task space: -J_e^T (G e + D e')
  }
