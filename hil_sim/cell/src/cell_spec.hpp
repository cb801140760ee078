//===- cell_spec.hpp - A layout joined with its task spec and robots -*- C++ -*-===//
//
// What CellModel is built from: the layout file (cell_layout.hpp), and what the
// generator's own loaders read from the task spec and robot models it names. The
// HAL numbering is decided here, the way the generated application numbers it:
//   resource id = position in tasks.yaml `resources:`;
//   sensor id   = first occurrence of the name among the conditions' `sensor:`
//                 fields (file order), then the tasks' `force_sensor:` fields.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_CELL_SRC_CELL_SPEC_HPP_
#define RTGEN_SIL_CELL_SRC_CELL_SPEC_HPP_

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rtgen/spec/robot_model.hpp"
#include "rtgen_sil/cell_layout.hpp"
#include "rtgen_sil/cell_model.hpp"

namespace rtgen_sil::internal {

inline constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

/// One resource of tasks.yaml, in HAL order.
struct ResourceEntry {
  std::string name;
  ResourceKind kind = ResourceKind::kFixture;
  std::size_t index = kNoIndex;  ///< into CellLayout::arms / conveyors, or CellSpec::grippers
};

/// A gripper resource and the arm it sits on.
struct GripperEntry {
  std::string name;
  std::size_t arm = kNoIndex;    ///< into CellLayout::arms
};

struct CellSpec {
  CellLayout layout;             ///< arms, conveyors and sensors in HAL order
  std::vector<ResourceEntry> resources;
  std::vector<GripperEntry> grippers;
  std::vector<rtgen::RobotModel> arm_robots;  ///< the robot model of each CellLayout::arms entry
  std::array<double, 3> gravity{0.0, 0.0, -9.81};
};

/// Reads a layout file, its task spec and robot models. On any error returns
/// std::nullopt and sets `error` to the diagnostics, `file:line:col: error: ...`.
std::optional<CellSpec> load_cell_spec(const std::filesystem::path& layout_yaml, std::string& error);
/// The same from the layout's text, read as if it were the file `as_if_at` (its
/// name in the diagnostics; `tasks:` is relative to its folder).
std::optional<CellSpec> load_cell_spec_text(std::string_view yaml, const std::filesystem::path& as_if_at,
                                            std::string& error);

}  // namespace rtgen_sil::internal

#endif  // RTGEN_SIL_CELL_SRC_CELL_SPEC_HPP_
