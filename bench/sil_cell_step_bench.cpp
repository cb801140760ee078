// One ODE step of the §4.3 SIL cell (hil_sim/cells/cell43.yaml: two PUMA 560
// with their link inertias, BeltA, the LeftHand, 4 parts): CellModel::step()
// with both arms on the generated model's gravity torque plus a joint PD
// holding their start pose (what the firmware's hold does), in two scenes: the
// belt running with the parts travelling, and the belt stopped with the parts
// resting (they sleep: docs/sil-cell.md). Its figures are in docs/sil-cell.md
// ("Performance") and docs/sil.md ("Cost per tick").
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>

#include "puma560_model.hpp"
#include "rtgen_sil/cell_model.hpp"

namespace {

namespace model = rtgen_robot_puma560;

std::unique_ptr<rtgen_sil::CellModel> load_cell() {
  std::string error;
  auto cell = rtgen_sil::CellModel::load(std::string(RTGEN_SOURCE_DIR) + "/hil_sim/cells/cell43.yaml", error);
  if (!cell) std::fprintf(stderr, "%s\n", error.c_str());
  return cell;
}

/// Gravity + PD towards `hold` for arm `arm` (resources 0 and 1 of cell43).
void command_hold(rtgen_sil::CellModel& cell, std::size_t arm, const rtgen_rt::JointState& hold) {
  rtgen_rt::JointState now{};
  cell.read_joints(arm, now);
  model::JointVector q{};
  for (unsigned i = 0; i < 6; ++i) q.v[i] = now.position[i];
  model::Configuration cfg{};
  model::make_configuration(q, cfg);
  model::JointVector g{};
  model::gravity_torque(cfg, g);
  rtgen_rt::ActuatorCommand command{};
  command.mode = rtgen_rt::CommandMode::kTorque;
  command.axis_count = 6U;
  for (unsigned i = 0; i < 6; ++i) {
    command.value[i] = g.v[i] + 200.0 * (hold.position[i] - now.position[i]) - 20.0 * now.velocity[i];
  }
  cell.set_command(arm, command);
}

void run_steps(benchmark::State& state, double belt_speed) {
  auto cell = load_cell();
  if (!cell) {
    state.SkipWithError("cell43.yaml does not load");
    return;
  }
  rtgen_rt::JointState hold[2]{};
  for (std::size_t arm = 0; arm < 2; ++arm) cell->read_joints(arm, hold[arm]);
  rtgen_rt::ActuatorCommand belt{};
  belt.mode = rtgen_rt::CommandMode::kVelocity;
  belt.axis_count = 1U;
  belt.value[0] = belt_speed;
  cell->set_command(3U, belt);  // BeltA
  for (auto _ : state) {
    for (std::size_t arm = 0; arm < 2; ++arm) command_hold(*cell, arm, hold[arm]);
    cell->step();
    if (cell->time_s() > 2.0) {  // before the first part reaches the belt's end
      state.PauseTiming();
      cell = load_cell();
      cell->set_command(3U, belt);
      state.ResumeTiming();
    }
  }
}

void BM_CellStepBeltRunning(benchmark::State& state) { run_steps(state, 0.1); }
void BM_CellStepPartsResting(benchmark::State& state) { run_steps(state, 0.0); }
BENCHMARK(BM_CellStepBeltRunning)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CellStepPartsResting)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
