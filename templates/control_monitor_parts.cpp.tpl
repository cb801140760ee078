// The monitors of a control class (report §2.2.6), one fragment per `//--- name`
// section (generator/control/src/task_monitors.cpp).
//--- unread
  // {{WHERE}}: {{KIND}} raises {{RAISES}}, which the plan never reads: not published.
//--- reset
  context.publish({{CONDITION}}, false);  // {{WHERE}}
//--- no_force_sensor
  // force_threshold: the task binds no force_sensor; never raised.
//--- publish
  // {{WHERE}}: {{KIND}} -> {{RAISES}} ({{PROCESSING}})
  context.publish({{CONDITION}}, {{EXPR}});
//--- left_home
  left_home_ = left_home_ || (home_norm > {{RADIUS}});
//--- unused_norms
  static_cast<void>(tracking_norm);
  static_cast<void>(goal_norm);
  static_cast<void>(speed_norm);
  static_cast<void>(home_norm);
//--- force_norm
  static_cast<void>(read_force(context, kForceSensor, force_));  // {{SENSOR}} {{SENSOR_LOCATION}}
  const double force_norm = rtgen_rt::control::norm(force_);
