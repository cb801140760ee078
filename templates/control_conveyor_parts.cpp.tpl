// Parts of a conveyor class (control_conveyor.cpp.tpl), one fragment per
// `//--- name` section (generator/control/src/conveyor_task_emitter.cpp).
//--- members
  static constexpr double kSpeed = {{SPEED}};  // m/s, {{TF_LOCATION}}
  static void write(rtgen_rt::ActivityContext& context) noexcept;
