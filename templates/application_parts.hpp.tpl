// Parts of the application glue (application.hpp.tpl), one fragment per
// `//--- name` section (generator/control/src/application_glue.cpp).
//--- resource_id
inline constexpr rtgen_rt::ResourceId kResource{{NAME}} = {{ID}};  // {{WHERE}} ({{KIND}})
//--- sensor_id
inline constexpr rtgen_rt::SensorId kSensor{{NAME}} = {{ID}};
//--- force_sensor_id
inline constexpr rtgen_rt::SensorId kSensor{{NAME}} = {{ID}};  // force/torque: channels 0-2 force (N, base frame), 3-5 torque (N m)
//--- resources_comment
  // Resources: arms hold by PD + gravity bias, other resources by the drive (kHalHold).
//--- configure_resource
  if (error == rtgen_rt::ConfigError::kNone) {
    error = machine.configure_resource(kResource{{NAME}}, {{CONFIG}});
  }
//--- arm_config
{{ARM}}::resource_config(app.hold_{{ROBOT}})
//--- drive_config
rtgen_rt::ResourceConfig{1U, rtgen_rt::HoldConfig{rtgen_rt::HoldMode::kHalHold, {}, {}, {}, nullptr}}
//--- hold_member
  {{ARM}}::GravityHold hold_{{ROBOT}}{};
//--- bind_sensor
  if (error == rtgen_rt::ConfigError::kNone) {  // {{WHERE}}
    error = machine.bind_sensor(rtgen_rt::SensorBinding{{{CONDITION}}, {{SENSOR}}, 0U, rtgen_rt::Compare::kAbove, 0.5, 0.0});
  }
//--- control_member
  {{CLASS}} {{MEMBER}}{};  // {{WHERE}}, task {{TASK}} {{TASK_LOCATION}}
//--- contact_member
  ForceContactActivity {{MEMBER}}{{{SENSOR}}, {{CONDITION}}, {{THRESHOLD}}};  // {{WHERE}}, {{WHAT}} {{PROCEDURE}}: contact when |f| > {{THRESHOLD}} N
//--- sampling_member
  SamplingProcedureActivity {{MEMBER}}{{{SENSOR}}, {{CONDITION}}};  // {{WHERE}}, {{WHAT}} {{PROCEDURE}}: samples its sensor every tick until the waiting has its value
//--- one_tick_member
  OneTickActivity {{MEMBER}}{{{SENSOR}}, {{CONDITION}}};  // {{WHERE}}, {{WHAT}} {{PROCEDURE}} (user code: set_hook)
//--- job
rtgen_rt::JobSpec{{{EXEC}}, {{PART}}, {{PERIOD}}, 0U, 0U}
//--- exec_comment
  // {{INSTANCE}} ({{WHERE}})
//--- bind_exec
  if (error == rtgen_rt::ConfigError::kNone) {
    error = machine.bind_exec({{EXEC}}, app.{{MEMBER}}, {{RESOURCE}});
  }
//--- add_job
  if (error == rtgen_rt::ConfigError::kNone) {
    error = machine.add_job({{JOB}});
  }
//--- computed
    {{CONDITION}},  //{{RAISERS}}
