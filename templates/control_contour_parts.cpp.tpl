// Parts of a contour_following class (control_contour.cpp.tpl), one fragment per
// `//--- name` section (generator/control/src/contour_task_emitter.cpp).
//--- location
  // {{TF_LOCATION}}
//--- constant
  static constexpr double {{NAME}} = {{VALUE}};  // {{WHAT}}
//--- config_member
  static rtgen_rt::control::ContourFollowingConfig config(double period_s) noexcept;
//--- held_member
  static rtgen_rt::control::Rotation held_orientation() noexcept;
//--- law_members
  rtgen_rt::control::ContourFollowing<{{ARM}}::kDof> law_;
  {{ARM}}::Dynamics dynamics_;
  rtgen_rt::control::Pose start_pose_{};
//--- held_definition
rtgen_rt::control::Rotation {{CLASS}}::held_orientation() noexcept {
  // orientation [{{AXIS_ANGLE}}] {{TF_LOCATION}}
  return rtgen_rt::control::Rotation{{{ROTATION}}};
}
