//===- cell_layout_fuzz.cpp - libFuzzer target for SIL cell layouts -------===//
//
// The bytes are read as a cell layout (hil_sim/cells/*.yaml) placed in
// hil_sim/cells/, so that `tasks: ../../plans/...` finds the real task specs and
// robot models; a layout that loads is built (ODE world, arms, parts, sensors) but
// not stepped. Nothing may crash, hang or escape as an exception; a rejection
// must say why.
//
//===----------------------------------------------------------------------===//
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "rtgen_sil/cell_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto cell = rtgen_sil::CellModel::load_from_text(text, RTGEN_SOURCE_DIR "/hil_sim/cells/fuzz.yaml", error);
  if (!cell && error.empty()) std::abort();
  if (cell && !error.empty()) std::abort();
  return 0;
}
