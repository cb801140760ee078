//===- cortex_m7_app_main.cpp - Linked Cortex-M7 image of a generated app -===//
//
// Only for the runtime.cross_compile_cortex_m7_<app> tests (rtgen_control_app
// in tests/runtime/CMakeLists.txt): links a generated application's control
// laws, glue and automaton into a complete image (newlib-nano, nosys) so that
// its size is known and no heap allocator may end up in it. app_under_test.hpp
// (written next to the generated files) names the application. Every object
// lives on main's stack (no global objects).
//
//===----------------------------------------------------------------------===//
#include "app_under_test.hpp"
#include "rtgen_rt/memory_hal.hpp"

int main() {
  rtgen_rt::MemoryHal<app_under_test::kResourceCount, 8U> hal;
  const rtgen_rt::MachineConfig config{};
  app_under_test::Machine machine(hal, config);
  app_under_test::Application app;
  if (app_under_test::configure_application(machine, app) != rtgen_rt::ConfigError::kNone) {
    return 1;
  }
  if (machine.start() != rtgen_rt::ConfigError::kNone) {
    return 2;
  }
  for (std::uint32_t k = 0U; k < 10U; ++k) {
    hal.advance(config.base_period_ns);
    static_cast<void>(machine.tick());
  }
  return 0;
}
