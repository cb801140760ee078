//===- inertia_regularisation.cpp - Link data an ODE body can take --------===//
#include "inertia_regularisation.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include <Eigen/Eigenvalues>

namespace rtgen_sil::internal {
namespace {

constexpr double kRelativeFloor = 1.0e-6;
constexpr double kAbsoluteFloor = 1.0e-6;  // kg m^2

std::string moments_text(const std::array<double, 3>& m) {
  std::ostringstream out;
  out << "[" << m[0] << ", " << m[1] << ", " << m[2] << "]";
  return out.str();
}

/// Repairs principal moments in place; returns what it did ("" when nothing).
std::string repair_moments(std::array<double, 3>& m, InertiaPolicy policy) {
  const std::array<double, 3> before = m;
  std::string why;
  const double largest = std::max({m[0], m[1], m[2]});
  const double floor = std::max(kAbsoluteFloor, kRelativeFloor * largest);
  for (double& value : m) {
    if (value < floor) {
      value = floor;
      why = "not positive definite";
    }
  }
  if (policy == InertiaPolicy::kPhysical) {
    const std::size_t k = static_cast<std::size_t>(std::max_element(m.begin(), m.end()) - m.begin());
    const std::size_t a = (k + 1) % 3;
    const std::size_t b = (k + 2) % 3;
    const double excess = m[k] - m[a] - m[b];
    if (excess > 0.0) {
      m[a] += 0.5 * excess;
      m[b] += 0.5 * excess;
      why += std::string(why.empty() ? "" : "; ") + "breaks the triangle inequality";
    }
  }
  if (why.empty()) return "";
  return "principal moments " + moments_text(before) + " -> " + moments_text(m) + " kg m^2 (" + why + ")";
}

}  // namespace

BodyInertia regularise_link(const rtgen::LinkInertia& link, InertiaPolicy policy, double min_mass,
                            const std::string& what, std::vector<std::string>& notes) {
  BodyInertia out;
  out.mass = link.mass;
  out.com = Eigen::Vector3d(link.com[0], link.com[1], link.com[2]);
  const auto& i = link.inertia;  // Ixx Iyy Izz Ixy Ixz Iyz
  out.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  if (!(out.mass > 0.0)) {
    std::ostringstream note;
    note << what << ": mass " << link.mass << " kg -> " << min_mass << " kg (min_link_mass; ODE needs a mass)";
    notes.push_back(note.str());
    out.mass = min_mass;
  }
  const bool diagonal = i[3] == 0.0 && i[4] == 0.0 && i[5] == 0.0;
  if (diagonal) {
    // Work on the diagonal itself: an unchanged tensor stays bit-exact.
    std::array<double, 3> m = {i[0], i[1], i[2]};
    const std::string change = repair_moments(m, policy);
    if (!change.empty()) {
      notes.push_back(what + ": " + change);
      out.inertia = Eigen::Vector3d(m[0], m[1], m[2]).asDiagonal();
    }
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(out.inertia);
  std::array<double, 3> m = {eigen.eigenvalues()[0], eigen.eigenvalues()[1], eigen.eigenvalues()[2]};
  const std::string change = repair_moments(m, policy);
  if (!change.empty()) {
    notes.push_back(what + ": " + change + " (about its principal axes)");
    out.inertia = eigen.eigenvectors() * Eigen::Vector3d(m[0], m[1], m[2]).asDiagonal() *
                  eigen.eigenvectors().transpose();
  }
  return out;
}

}  // namespace rtgen_sil::internal
