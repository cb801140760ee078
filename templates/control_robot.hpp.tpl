/// Robot '{{ROBOT}}' ({{ROBOT_SOURCE}}) seen by the control laws: the generated
/// model {{MODEL_NS}} on the building blocks' vector types.
namespace {{ARM}} {

inline constexpr std::uint32_t kDof = {{MODEL_NS}}::kDof;
using Vec = rtgen_rt::control::JointVec<kDof>;
using Jac = rtgen_rt::control::Mat<6U, kDof>;

/// MOD.DYN.KE (mass_model) and MOD.DYN.ETC (nonlinear_model) of a law.
enum class MassModel : std::uint8_t { kFull, kDiagonal, kConstant };
enum class NonlinearModel : std::uint8_t { kFull, kGravity, kNone };

/// The sines and cosines of the joint angles at one q, made once per tick and
/// shared by every model helper of a law: at(q) runs make_configuration only when
/// q differs, bit for bit, from the q it holds. So the model part and the torque
/// part of a tick, the tool frame, g(q) and det J read one configuration, and a
/// helper asked for another q gets that q's. Each law owns one (an arm runs one
/// law at a time); no heap.
class ModelCache {
 public:
  const {{MODEL_NS}}::Configuration& at(const Vec& q) noexcept;

 private:
  {{MODEL_NS}}::Configuration cfg_{};
  bool valid_ = false;
};

/// M^ and N^ of CONT.NEW, refreshed by a law's model part (update, at the
/// configuration of the tick's q), used by its torque part: tau = M^ qdd + N^.
class Dynamics {
 public:
  Dynamics(MassModel mass_model, NonlinearModel nonlinear_model) noexcept
      : mass_model_(mass_model), nonlinear_model_(nonlinear_model) {}
  void update(const {{MODEL_NS}}::Configuration& cfg, const Vec& q_dot) noexcept;
  void operator()(const Vec& q, const Vec& q_dot, const Vec& qdd, Vec& tau) const noexcept;

 private:
  MassModel mass_model_;
  NonlinearModel nonlinear_model_;
  {{MODEL_NS}}::JointMatrix mass_{};
  {{MODEL_NS}}::JointVector nonlinear_{};
};

/// g^(q), for CONT.GRA, at the configuration of the law's ModelCache.
struct Gravity {
  ModelCache& model;
  void operator()(const Vec& q, Vec& g) const noexcept;
};

/// The visceral hold's bias: the generated gravity torques of the measured q.
class GravityHold final : public rtgen_rt::HoldCompensation {
 public:
  void add_bias(rtgen_rt::ResourceId resource, const rtgen_rt::JointState& measured, double* torque,
                std::uint8_t axis_count) const override;
};

/// q (or q') of a measured joint state.
Vec positions(const rtgen_rt::JointState& state) noexcept;
Vec velocities(const rtgen_rt::JointState& state) noexcept;
/// Pose and geometric Jacobian (base frame) of the last link's frame at a
/// configuration (ModelCache::at(q)).
void tool_frame(const {{MODEL_NS}}::Configuration& cfg, rtgen_rt::control::Pose& pose, Jac& jac) noexcept;
/// Smallest distance of a joint to one of its limits (negative beyond it).
double limit_distance(const Vec& q) noexcept;
{{DET_DECLARATION}}Vec lower_limits() noexcept;
Vec upper_limits() noexcept;
/// Writes tau as a kTorque command, each joint clamped to its effort limit.
void write_torque(rtgen_rt::ActivityContext& context, const Vec& tau) noexcept;
/// The resource configuration of an arm: PD hold with gravity bias.
rtgen_rt::ResourceConfig resource_config(const GravityHold& hold) noexcept;

}  // namespace {{ARM}}
