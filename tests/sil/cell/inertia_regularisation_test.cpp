//===- inertia_regularisation_test.cpp - Link data ODE can take -----------===//
#include "inertia_regularisation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace {

using rtgen_sil::InertiaPolicy;
using rtgen_sil::internal::BodyInertia;
using rtgen_sil::internal::regularise_link;

rtgen::LinkInertia link(double mass, std::array<double, 6> inertia) {
  rtgen::LinkInertia out;
  out.mass = mass;
  out.inertia = inertia;
  return out;
}

bool physical(const Eigen::Matrix3d& I) {
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  return m.minCoeff() > 0.0 && m[0] + m[1] >= m[2] * (1.0 - 1e-12);
}

TEST(CellInertia, PumaLink1GetsAMassAndKeepsItsJointAxisMoment) {
  std::vector<std::string> notes;
  const BodyInertia body = regularise_link(link(0.0, {0.0, 0.35, 0.0, 0, 0, 0}), InertiaPolicy::kPhysical, 0.1, "l1", notes);
  EXPECT_EQ(body.mass, 0.1);
  EXPECT_EQ(body.inertia(1, 1), 0.35);  // about y1 = the joint 1 axis: what the dynamics see
  EXPECT_DOUBLE_EQ(body.inertia(0, 0), 0.175);
  EXPECT_DOUBLE_EQ(body.inertia(2, 2), 0.175);
  EXPECT_TRUE(physical(body.inertia));
  EXPECT_EQ(notes.size(), 2U);
}

TEST(CellInertia, PumaLink3IsRaisedToTheTriangleInequality) {
  std::vector<std::string> notes;
  const BodyInertia body =
      regularise_link(link(4.8, {0.066, 0.086, 0.0125, 0, 0, 0}), InertiaPolicy::kPhysical, 0.1, "l3", notes);
  EXPECT_EQ(body.mass, 4.8);
  EXPECT_EQ(body.inertia(1, 1), 0.086);
  EXPECT_DOUBLE_EQ(body.inertia(0, 0), 0.066 + 0.00375);
  EXPECT_DOUBLE_EQ(body.inertia(2, 2), 0.0125 + 0.00375);
  EXPECT_TRUE(physical(body.inertia));
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_NE(notes[0].find("triangle inequality"), std::string::npos);
}

TEST(CellInertia, AsPublishedOnlyMakesItPositiveDefinite) {
  std::vector<std::string> notes;
  const BodyInertia l3 =
      regularise_link(link(4.8, {0.066, 0.086, 0.0125, 0, 0, 0}), InertiaPolicy::kAsPublished, 0.1, "l3", notes);
  EXPECT_EQ(l3.inertia(0, 0), 0.066);
  EXPECT_EQ(l3.inertia(2, 2), 0.0125);
  EXPECT_TRUE(notes.empty());
  const BodyInertia l1 =
      regularise_link(link(0.0, {0.0, 0.35, 0.0, 0, 0, 0}), InertiaPolicy::kAsPublished, 0.1, "l1", notes);
  EXPECT_GT(l1.inertia(0, 0), 0.0);
  EXPECT_LT(l1.inertia(0, 0), 1e-5);
  EXPECT_EQ(l1.inertia(1, 1), 0.35);
}

TEST(CellInertia, PhysicalDataIsLeftBitExact) {
  std::vector<std::string> notes;
  const BodyInertia body =
      regularise_link(link(17.4, {0.13, 0.524, 0.539, 0, 0, 0}), InertiaPolicy::kPhysical, 0.1, "l2", notes);
  EXPECT_EQ(body.inertia(0, 0), 0.13);
  EXPECT_EQ(body.inertia(1, 1), 0.524);
  EXPECT_EQ(body.inertia(2, 2), 0.539);
  EXPECT_TRUE(notes.empty());
}

TEST(CellInertia, ProductsOfInertiaAreRepairedAboutThePrincipalAxes) {
  std::vector<std::string> notes;
  // A rod-like tensor rotated 30 deg about z, with its small moments too small.
  const double c = std::cos(0.5236), s = std::sin(0.5236);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  const Eigen::Matrix3d I = R * Eigen::Vector3d(0.01, 0.2, 0.05).asDiagonal() * R.transpose();
  const BodyInertia body = regularise_link(link(1.0, {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}),
                                           InertiaPolicy::kPhysical, 0.1, "rod", notes);
  EXPECT_TRUE(physical(body.inertia));
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body.inertia).eigenvalues();
  EXPECT_NEAR(m[2], 0.2, 1e-12);  // the largest moment is kept
  EXPECT_NEAR((body.inertia - body.inertia.transpose()).norm(), 0.0, 1e-15);
  EXPECT_EQ(notes.size(), 1U);
}

}  // namespace
