// Parts of the control classes that every task kind shares, one fragment per
// `//--- name` section (render_section in generator/control/src/control_context.cpp).
//--- period
  static constexpr std::uint32_t kPeriod = {{PERIOD}};  // base ticks
//--- duration
  static constexpr double kDuration = {{DURATION}};  // s
//--- target_tolerance
  static constexpr double kTargetTolerance = {{TOLERANCE}};
//--- newton_gains
  // law {{LAW_LOCATION}}: NewtonGains::from_report(k, mu, G, D)
  static constexpr rtgen_rt::control::NewtonGains<{{ROWS}}U> kGains = rtgen_rt::control::NewtonGains<{{ROWS}}U>::from_report({{K}}, {{MU}}, {{VEC}}{{{G}}}, {{VEC}}{{{D}}});
//--- gradient_gains
  // law {{LAW_LOCATION}}: CONT.GRA, Gamma = -G e - D e' + g(q)
  static constexpr rtgen_rt::control::GradientGains<{{ROWS}}U> kGains{{{VEC}}{{{G}}}, {{VEC}}{{{D}}}};
//--- done_by_post
  static_cast<void>(reached);  // the post-conditions end the task
//--- done_when_reached
  if (reached) {
    return rtgen_rt::StepResult::kDone;  // no post-condition
  }
//--- left_home_member
  {{ARM}}::ModelCache model_{};  // one make_configuration per tick, shared by the law's helpers
  bool left_home_ = false;
//--- force_sensor_members
  static constexpr rtgen_rt::SensorId kForceSensor = {{SENSOR_ID}};  // force_sensor {{SENSOR}} {{SENSOR_LOCATION}}
  rtgen_rt::control::Vec3 force_{};  // N, base frame; held when a read fails
//--- newton_step
  rtgen_rt::control::newton_control(dynamics_, q, q_dot, {{REFERENCE}}, error, kGains, tau);
//--- gradient_step
  {{ARM}}::Gravity gravity{model_};
  rtgen_rt::control::gradient_control(gravity, q, error, kGains, tau);
