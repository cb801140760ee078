// Parts of a gripper or fixture class (control_discrete.cpp.tpl), one fragment per
// `//--- name` section (generator/control/src/discrete_task_emitter.cpp).
//--- members
  static constexpr double kSetpoint = {{SETPOINT}};  // {{ACTION}}, {{TF_LOCATION}}
  static void write(rtgen_rt::ActivityContext& context) noexcept;
