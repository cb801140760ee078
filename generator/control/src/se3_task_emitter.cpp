//===- se3_task_emitter.cpp - se3_tracking (TF.TT.SE3) --------------------===//
//
// templates/control_se3.cpp.tpl: a QuinticPoseTrajectory from the pose measured
// at start to the spec's pose; CONT.NEW by TaskSpaceNewton, or CONT.GRA in task
// space. Text: control_se3_parts.cpp.tpl.
//
//===----------------------------------------------------------------------===//
#include "task_emitter.hpp"

namespace rtgen {
namespace {

constexpr const char* kParts = "control_se3_parts.cpp.tpl";

class Se3TaskEmitter final : public ManipulatorTaskEmitter {
 public:
  const char* cpp_template() const override { return "control_se3.cpp.tpl"; }

 protected:
  void emit_law(const TaskSpec& task, const ManipulatorLaw& m, const ControlContext& context,
                TaskEmission& out) const override {
    static_cast<void>(task);
    static_cast<void>(context);
    TemplateValues& v = out.values;
    const TemplateValues arm = {{"ARM", m.arm}};
    v["LAW_INIT"] = m.newton ? render_section(kParts, "newton_init") + "\n      " : "";
    v["LAW_START"] = render_section(kParts, m.newton ? "newton_start" : "gradient_start", arm);
    v["LAW_STEP"] = render_section(kParts, m.newton ? "newton_step" : "gradient_step", arm);
    const std::string law_member = m.newton ? render_lines(kParts, "newton_member", arm) : "";
    out.members += render_lines(kParts, "members", {{"ARM", m.arm}, {"LAW_MEMBER", law_member}});
  }
};

}  // namespace

const TaskEmitter& se3_task_emitter() { return emitter_instance<Se3TaskEmitter>(); }

}  // namespace rtgen
