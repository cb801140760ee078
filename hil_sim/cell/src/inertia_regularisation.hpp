//===- inertia_regularisation.hpp - Link data an ODE body can take -*- C++ -*-===//
//
// ODE needs every body to have a positive mass and a positive-definite inertia
// tensor about its centre of mass; a real rigid body also satisfies the triangle
// inequality of its principal moments (I1 + I2 >= I3, for each ordering). The
// PUMA 560 data set breaks both (plans/robots/puma560.yaml, header):
//   link 1: mass 0, inertia [0, 0.35, 0]   (not positive definite, not a body);
//   link 3: inertia [0.066, 0.086, 0.0125] (0.066 + 0.0125 < 0.086).
// The repair, smallest that keeps every published moment:
//   - mass <= 0            -> min_link_mass;
//   - principal moment < floor (1e-6 of the largest, at least 1e-6 kg m^2) -> floor;
//   - kPhysical only: if the largest moment I3 exceeds I1 + I2 by d, raise I1 and
//     I2 by d / 2 each (I3 itself, often the one the dynamics depend on most, is
//     kept; equal shares are the smallest change in norm that only adds).
// For PUMA link 1 the repair is invisible to the joint-space dynamics (its COM is
// on joint 1's axis and it only turns about that axis, its y axis, whose moment is
// kept); for link 3 it changes M(q) by at most 0.0075 kg m^2 (docs/sil-cell.md).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_CELL_SRC_INERTIA_REGULARISATION_HPP_
#define RTGEN_SIL_CELL_SRC_INERTIA_REGULARISATION_HPP_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rtgen/spec/robot_model.hpp"
#include "rtgen_sil/cell_layout.hpp"

namespace rtgen_sil::internal {

/// Mass properties of one link body, in the link's DH frame.
struct BodyInertia {
  double mass = 0.0;                                   ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       ///< m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   ///< about the COM, kg m^2
};

/// The link data as ODE will take it; one line per change in `notes` (each
/// starting with `what`, e.g. "RobotA link 1 (waist)").
BodyInertia regularise_link(const rtgen::LinkInertia& link, InertiaPolicy policy, double min_mass,
                            const std::string& what, std::vector<std::string>& notes);

}  // namespace rtgen_sil::internal

#endif  // RTGEN_SIL_CELL_SRC_INERTIA_REGULARISATION_HPP_
