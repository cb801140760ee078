// Time and instructions per tick of a generated control law (bench/control_law.hpp):
// the cell43 application's RAmoveToLH (se3_tracking, CONT.NEW) on the PUMA 560,
// model part and torque part, at 64 joint states cycled.
//
//   bench_control_law [Google Benchmark flags]
//   bench_control_law --steps=N
//       N ticks and nothing else, for callgrind:
//       valgrind --tool=callgrind --toggle-collect='*generated_law_tick*' ...
//       (scripts/bench_control_step.sh divides the collected instructions by N).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "control_law.hpp"

namespace {

constexpr std::size_t kStates = 64;  // a power of two: the loops cycle with a mask

struct JointState {
  double q[6];
  double qd[6];
};

// States near the start configuration of the law, moderate velocities.
const std::vector<JointState>& states() {
  static const std::vector<JointState> all = [] {
    const double start[6] = {2.147, 2.013, 0.342, 0.0, 0.804, 0.0};
    std::mt19937_64 rng(560);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<JointState> out(kStates);
    for (JointState& s : out) {
      for (int i = 0; i < 6; ++i) {
        s.q[i] = start[i] + 0.05 * unit(rng);
        s.qd[i] = 0.2 * unit(rng);
      }
    }
    return out;
  }();
  return all;
}

double torque0(const rtgen::bench::LawUnderTest& law) { return law.rig.slot.command.value[0]; }

void BM_GeneratedLawTick(benchmark::State& state) {
  const auto law = std::make_unique<rtgen::bench::LawUnderTest>();
  unsigned long tick = 1;
  for (auto _ : state) {
    const JointState& s = states()[tick & (kStates - 1)];
    law->set_joints(s.q, s.qd);  // the machine's input processing (timed too, a copy)
    rtgen::bench::generated_law_tick(*law, tick);
    benchmark::DoNotOptimize(torque0(*law));
    ++tick;
  }
}
BENCHMARK(BM_GeneratedLawTick);

int run_steps(long steps) {
  const auto law = std::make_unique<rtgen::bench::LawUnderTest>();
  double sink = 0.0;
  for (long n = 1; n <= steps; ++n) {
    const JointState& s = states()[static_cast<std::size_t>(n) & (kStates - 1)];
    law->set_joints(s.q, s.qd);
    rtgen::bench::generated_law_tick(*law, static_cast<unsigned long>(n));
    sink += torque0(*law);
  }
  std::printf("%ld law ticks, checksum %.17g\n", steps, sink);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--steps=", 0) == 0) return run_steps(std::atol(arg.c_str() + 8));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
