// What a body is at a shape (salto body): the principal axes of an inertia, and the whole-body
// summary against an independent sum over its segments.
#include "salto/body_summary.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "salto/presets/one_arm_diver.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

// An eigen-decomposition of a 3x3 matrix and its reassembly lose a few ulps of the norm.
constexpr double kDecompositionTolerance = 1e-12;  // relative to |I|
// Sums over a dozen segments in a different order: rounding only.
constexpr double kSumTolerance = 1e-12;  // relative

TEST(PrincipalAxes, AreAProperFrameThatDiagonalisesTheInertia) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    const Eigen::Vector3d J(1 + u(rng), 2 + u(rng), 2.5 + u(rng));
    const Eigen::Matrix3d I = R * J.asDiagonal() * R.transpose();
    const PrincipalAxes p = ComputePrincipalAxes(I);
    ASSERT_LE(p.moments[0], p.moments[1]);
    ASSERT_LE(p.moments[1], p.moments[2]);
    EXPECT_NEAR(p.axes.determinant(), 1, kDecompositionTolerance);
    EXPECT_LE((p.axes.transpose() * p.axes - Eigen::Matrix3d::Identity()).norm(),
              kDecompositionTolerance);
    EXPECT_LE((p.axes * p.moments.asDiagonal() * p.axes.transpose() - I).norm(),
              kDecompositionTolerance * I.norm());
    for (int k = 0; k < 2; ++k) EXPECT_GT(p.axes.col(k).maxCoeff(), -p.axes.col(k).minCoeff());
  }
}

// The whole body again, from the summary's own segment rows: each segment's inertia rebuilt
// from its principal moments and axes, shifted to the whole-body centre of mass.
void ExpectSegmentsAddUp(const BodySummary& s) {
  double mass = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const SegmentSummary& g : s.segments) {
    mass += g.mass;
    first += g.mass * g.p_BoScm_B;
  }
  EXPECT_NEAR(mass, s.mass, kSumTolerance * s.mass);
  const Eigen::Vector3d com = first / mass;
  EXPECT_LE((com - s.p_BoCm_B).norm(), kSumTolerance * (1 + com.norm()));
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const SegmentSummary& g : s.segments) {
    const Eigen::Vector3d r = g.p_BoScm_B - com;
    I += g.principal.axes * g.principal.moments.asDiagonal() * g.principal.axes.transpose() +
         g.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  EXPECT_LE((I - s.I_Cm_B).norm(), kSumTolerance * s.I_Cm_B.norm());
  const PrincipalAxes p = ComputePrincipalAxes(s.I_Cm_B);
  EXPECT_EQ(p.moments, s.principal.moments);
}

TEST(SummariseBody, TheWholeIsTheSumOfItsSegmentsOnRandomTrees) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int trial = 0; trial < 30; ++trial) {
    const Dive dive = testing::RandomDive(rng, {.segments = 3 + trial % 12});
    Eigen::VectorXd q(dive.body.num_coordinates());
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
    const BodySummary s = SummariseBody(dive.body, q);
    ASSERT_EQ(static_cast<int>(s.segments.size()), dive.body.num_segments());
    EXPECT_TRUE(s.segments[0].parent.empty());
    for (int i = 1; i < dive.body.num_segments(); ++i)
      EXPECT_EQ(s.segments[i].parent, dive.body.segment(dive.body.segment(i).parent).name);
    ExpectSegmentsAddUp(s);
  }
}

TEST(SummariseBody, OneArmDiverMatchesItsDocumentedNumbers) {
  // docs/bodies.md, the one-armed diver with the right arm down (rounded there to 1e-3)
  const BodyModel diver = BodyModel::Build(OneArmDiver({}));
  const BodySummary s = SummariseBody(diver, Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(s.principal.moments[0], 0.894, 1e-3);
  EXPECT_NEAR(s.principal.moments[1], 13.720, 1e-3);
  EXPECT_NEAR(s.principal.moments[2], 14.322, 1e-3);
  EXPECT_NEAR(s.p_BoCm_B.z(), 0.1013, 1e-4);
  EXPECT_NEAR(s.mass, 73.0, 1e-9);
  // the smallest moment is about the long axis, z (tilted about x by the arm's yz product)
  EXPECT_GT(std::abs(s.principal.axes(2, 0)), 0.99);
  ExpectSegmentsAddUp(s);
}

}  // namespace
}  // namespace salto
