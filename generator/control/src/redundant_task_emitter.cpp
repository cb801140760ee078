//===- redundant_task_emitter.cpp - redundant (TF.RT, TF.RT.NS.JL) --------===//
//
// templates/control_redundant.cpp.tpl: the position of the last link's frame as
// main task (m = 3) along a QuinticPoseTrajectory, the joint-limit cost as
// secondary goal weighted by alpha. Text: control_redundant_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "rtgen/control/expr_emitter.hpp"
#include "task_emitter.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "control_redundant_parts.cpp.tpl";

class RedundantTaskEmitter final : public ManipulatorTaskEmitter {
 public:
  const char* cpp_template() const override { return "control_redundant.cpp.tpl"; }

 protected:
  void emit_law(const TaskSpec& task, const ManipulatorLaw& m, const ControlContext& context,
                TaskEmission& out) const override {
    static_cast<void>(context);
    const TaskFunctionSpec& tf = task.control->task_function;
    TemplateValues& v = out.values;
    const TemplateValues arm = {{"ARM", m.arm}};
    out.members += render_lines(kParts, "members", {{"ARM", m.arm}, {"ALPHA", double_literal(tf.alpha)}});
    v["GRADIENT"] = render_section(kParts, tf.joint_limit_cost ? "joint_limit_gradient" : "no_gradient", arm);
    v["LAW_STEP"] = m.newton ? render_section("control_task_parts.cpp.tpl", "newton_step", {{"REFERENCE", "desired"}})
                             : render_section("control_task_parts.cpp.tpl", "gradient_step", arm);
  }
};

}  // namespace

const TaskEmitter& redundant_task_emitter() { return emitter_instance<RedundantTaskEmitter>(); }

}  // namespace rtgen
