// include/salto/pose.hpp: the equivalent-inertia ellipsoids reproduce each segment's inertia,
// and the posed body is centred on its centre of mass, turned by q_WB, with rigid distances.
#include <gtest/gtest.h>

#include <random>

#include "salto/pose.hpp"
#include "salto/presets/human.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

// Rounding of 3x3 products and an eigen-decomposition of moments of order 1 kg m^2.
constexpr double kTight = 1e-12;

TEST(Pose, EllipsoidsHaveTheSegmentsInertia) {
  std::mt19937_64 rng(3);
  const Dive dive = testing::RandomDive(rng, {.segments = 8});
  for (const Segment& s : dive.body.segments()) {
    const InertiaEllipsoid e = EquivalentEllipsoid(s);
    EXPECT_NEAR(e.R_SE.determinant(), 1.0, kTight);
    EXPECT_TRUE((e.R_SE.transpose() * e.R_SE).isIdentity(kTight));
    const Eigen::Vector3d a2 = e.radii.cwiseAbs2();
    const Eigen::Vector3d J =
        s.mass / 5 * Eigen::Vector3d(a2[1] + a2[2], a2[0] + a2[2], a2[0] + a2[1]);
    const Eigen::Matrix3d I = e.R_SE * J.asDiagonal() * e.R_SE.transpose();
    EXPECT_TRUE(I.isApprox(s.I_Scm_S, kTight)) << s.name << "\n" << I << "\n" << s.I_Scm_S;
  }
}

TEST(Pose, PosedBodyIsCentredTurnedAndRigid) {
  const BodyModel body = BodyModel::Build(Human());
  const Motion rest = Motion::Rigid(body);
  BodyPoser poser(body);
  const std::vector<SegmentPose> upright = poser.Pose(rest, 0, Eigen::Quaterniond::Identity());
  const Eigen::Quaterniond q_WB =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  // an unnormalised quaternion means the same rotation
  const Eigen::Quaterniond scaled(2 * q_WB.w(), 2 * q_WB.x(), 2 * q_WB.y(), 2 * q_WB.z());
  const std::vector<SegmentPose> turned = poser.Pose(rest, 0, scaled);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int i = 0; i < body.num_segments(); ++i) {
    centre += body.segment(i).mass * turned[i].p_CmScm_W;
    mass += body.segment(i).mass;
    EXPECT_TRUE(turned[i].p_CmScm_W.isApprox(q_WB * upright[i].p_CmScm_W, kTight));
    EXPECT_TRUE(turned[i].p_CmSo_W.isApprox(q_WB * upright[i].p_CmSo_W, kTight));
    EXPECT_TRUE(turned[i].R_WE.isApprox(q_WB.toRotationMatrix() * upright[i].R_WE, kTight));
    // the CoM keeps its place in the segment
    const Eigen::Vector3d p_SoScm = turned[i].p_CmScm_W - turned[i].p_CmSo_W;
    EXPECT_NEAR(p_SoScm.norm(), body.segment(i).p_SoScm_S.norm(), kTight);
  }
  EXPECT_LT((centre / mass).norm(), kTight);
}

}  // namespace
}  // namespace salto
