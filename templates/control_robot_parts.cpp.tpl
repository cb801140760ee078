// Parts of a robot's adapter (control_robot.{hpp,cpp}.tpl), one fragment per
// `//--- name` section (generator/control/src/control_codegen.cpp).
//--- det_declaration
/// det J(q) of the generated model.
double jacobian_determinant(const Vec& q) noexcept;
//--- det_definition
double jacobian_determinant(const Vec& q) noexcept {
  {{MODEL_NS}}::Configuration cfg{};
  {{MODEL_NS}}::make_configuration(to_model(q), cfg);
  {{MODEL_NS}}::Jacobian jac{};
  {{MODEL_NS}}::jacobian(cfg, jac);
  return {{MODEL_NS}}::jacobian_determinant(jac);
}
