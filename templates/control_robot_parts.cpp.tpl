// Parts of a robot's adapter (control_robot.{hpp,cpp}.tpl), one fragment per
// `//--- name` section (generator/control/src/control_codegen.cpp).
//--- det_declaration
/// det J of the generated model at a configuration (ModelCache::at(q)).
double jacobian_determinant(const {{MODEL_NS}}::Configuration& cfg) noexcept;
//--- det_definition
double jacobian_determinant(const {{MODEL_NS}}::Configuration& cfg) noexcept {
  {{MODEL_NS}}::Jacobian jac{};
  {{MODEL_NS}}::jacobian(cfg, jac);
  return {{MODEL_NS}}::jacobian_determinant(jac);
}
