//===- cortex_m7_contour_main.cpp - Linked Cortex-M7 image of the contour app ===//
//
// Only for runtime.cross_compile_cortex_m7_contour: links the generated contour45
// control laws (contour_following of report App. D included), their glue and the
// automaton into a complete image (newlib-nano, nosys) so that its size is known
// and no heap allocator may end up in it. Every object lives on main's stack.
//
//===----------------------------------------------------------------------===//
#include "contour45_contour_application.hpp"
#include "rtgen_rt/memory_hal.hpp"

int main() {
  rtgen_rt::MemoryHal<rtgen_app_contour45_contour::kResourceCount, 1U> hal;
  const rtgen_rt::MachineConfig config{};
  rtgen_app_contour45_contour::Machine machine(hal, config);
  rtgen_app_contour45_contour::Application app;
  if (rtgen_app_contour45_contour::configure_application(machine, app) != rtgen_rt::ConfigError::kNone) {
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
