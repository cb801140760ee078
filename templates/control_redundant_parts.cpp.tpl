// Parts of a redundant class (control_redundant.cpp.tpl), one fragment per
// `//--- name` section (generator/control/src/redundant_task_emitter.cpp).
//--- members
  static constexpr double kAlpha = {{ALPHA}};  // secondary cost weight
  static rtgen_rt::control::Vec3 goal_position() noexcept;
  rtgen_rt::control::QuinticPoseTrajectory trajectory_{};
  {{ARM}}::Dynamics dynamics_;
  rtgen_rt::control::Vec3 start_position_{};
//--- joint_limit_gradient
rtgen_rt::control::joint_limit_cost_gradient(q, {{ARM}}::lower_limits(), {{ARM}}::upper_limits())
//--- no_gradient
{{ARM}}::Vec{}
