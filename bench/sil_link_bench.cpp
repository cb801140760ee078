// DDS round trip of the SIL link on loopback, real processes: this program
// forks itself as the firmware-side echo (`--echo DOMAIN`: take state(k), write
// command(k)), and the benchmark, on the cell side, times write state(k) ->
// command(k) received: the per-tick exchange of the lock-step bench, with the
// real sample types (CellState ~1.5 KB, Command ~0.6 KB). Reports median and
// p99 besides the mean. The domain comes from RTGEN_SIL_BENCH_DOMAIN (default
// 77) so that it never meets a test's processes.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rtgen_sil/dds_link.hpp"

namespace {

std::uint32_t bench_domain() {
  const char* text = std::getenv("RTGEN_SIL_BENCH_DOMAIN");
  return text != nullptr ? static_cast<std::uint32_t>(std::strtoul(text, nullptr, 10)) : 77U;
}

int run_echo(std::uint32_t domain) {
  std::string error;
  auto link = rtgen_sil::DdsLink::open(domain, rtgen_sil::Role::kFirmware, error);
  if (!link) {
    std::fprintf(stderr, "echo: %s\n", error.c_str());
    return 2;
  }
  rtgen_sil_CellState state{};
  rtgen_sil_Command command{};
  command.resource_count = 4;
  for (;;) {
    if (!link->take_state(state, std::chrono::seconds(20))) return 3;
    if (state.run_control == rtgen_sil_kRunOver) return 0;
    command.tick = state.tick;
    link->write_command(command);
  }
}

void BM_LockStepRoundTrip(benchmark::State& bench) {
  const std::uint32_t domain = bench_domain();
  const pid_t echo = fork();
  if (echo == 0) {
    char self[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    if (n > 0) {
      const std::string d = std::to_string(domain);
      execl(self, self, "--echo", d.c_str(), static_cast<char*>(nullptr));
    }
    _exit(127);
  }
  std::string error;
  auto link = rtgen_sil::DdsLink::open(domain, rtgen_sil::Role::kCell, error);
  if (!link || !link->wait_for_peer(std::chrono::seconds(20))) {
    bench.SkipWithError(("no echo peer: " + error).c_str());
    kill(echo, SIGKILL);
    waitpid(echo, nullptr, 0);
    return;
  }
  rtgen_sil_CellState state{};
  state.resource_count = 4;
  state.sensor_count = 4;
  rtgen_sil_Command command{};
  std::vector<double> samples_us;
  std::uint64_t tick = 0;
  for (int warm = 0; warm < 200; ++warm) {  // discovery settles, buffers warm
    state.tick = ++tick;
    link->write_state(state);
    link->take_command(tick, command, std::chrono::seconds(2));
  }
  for (auto _ : bench) {
    state.tick = ++tick;
    const auto begin = std::chrono::steady_clock::now();
    link->write_state(state);
    const bool ok = link->take_command(tick, command, std::chrono::seconds(2));
    const auto end = std::chrono::steady_clock::now();
    if (!ok) {
      bench.SkipWithError("round trip timed out");
      break;
    }
    samples_us.push_back(std::chrono::duration<double, std::micro>(end - begin).count());
  }
  state.run_control = rtgen_sil_kRunOver;
  link->write_state(state);
  waitpid(echo, nullptr, 0);
  if (!samples_us.empty()) {
    std::sort(samples_us.begin(), samples_us.end());
    bench.counters["median_us"] = samples_us[samples_us.size() / 2];
    bench.counters["p99_us"] = samples_us[samples_us.size() * 99 / 100];
    bench.counters["max_us"] = samples_us.back();
  }
}
BENCHMARK(BM_LockStepRoundTrip)->Iterations(20000)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  rtgen_sil::use_dds_config(RTGEN_SIL_DDS_CONFIG);
  if (argc == 3 && std::strcmp(argv[1], "--echo") == 0) {
    return run_echo(static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10)));
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
