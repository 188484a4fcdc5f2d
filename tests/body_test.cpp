#include "salto/body.hpp"

#include <gtest/gtest.h>

namespace salto {
namespace {

SegmentSpec Seg(const std::string& name, const std::string& parent) {
  SegmentSpec s;
  s.name = name;
  s.parent = parent;
  s.mass = 2;
  s.I_Scm_S = Eigen::Vector3d(0.1, 0.2, 0.25).asDiagonal();
  return s;
}

// Expects Build to throw a ModelError for segment `index` and `field`.
void ExpectError(const std::vector<SegmentSpec>& specs, int index, const std::string& field,
                 const std::string& fragment) {
  try {
    BodyModel::Build(specs);
    FAIL() << "no error; expected one on " << field;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.segment(), index);
    EXPECT_EQ(e.field(), field);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(BodyModel, StoresParentsFirstWhateverTheInputOrder) {
  auto root = Seg("trunk", "");
  auto hand = Seg("hand", "forearm");
  auto fore = Seg("forearm", "upper");
  auto upper = Seg("upper", "trunk");
  upper.coordinates = {{"a", {1, 0, 0}}, {"b", {0, 2, 0}}};
  fore.coordinates = {{"c", {0, 0, 3}}};
  BodyModel m = BodyModel::Build({root, hand, fore, upper});
  ASSERT_EQ(m.num_segments(), 4);
  for (int i = 1; i < 4; ++i) EXPECT_LT(m.segment(i).parent, i);
  EXPECT_EQ(m.segment(m.FindSegment("hand")).parent, m.FindSegment("forearm"));
  EXPECT_EQ(m.num_coordinates(), 3);
  EXPECT_NEAR(m.segment(m.FindSegment("upper")).axes[1].norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(m.total_mass(), 8);
  // round trip through specs
  BodyModel again = BodyModel::Build(m.ToSpecs());
  EXPECT_EQ(again.num_coordinates(), 3);
  EXPECT_EQ(again.coordinate(2).name, m.coordinate(2).name);
}

TEST(BodyModel, RejectsNonPhysicalSegments) {
  auto root = Seg("trunk", "");
  auto arm = Seg("arm", "trunk");
  auto bad = arm;
  bad.mass = -1;
  ExpectError({root, bad}, 1, "mass", "positive");
  bad = arm;
  bad.mass = std::nan("");
  ExpectError({root, bad}, 1, "mass", "positive");
  bad = arm;
  bad.I_Scm_S = Eigen::Vector3d(0.1, 0.1, 0.3).asDiagonal();
  ExpectError({root, bad}, 1, "inertia", "triangle");
  bad = arm;
  bad.I_Scm_S = Eigen::Vector3d(0.1, -0.1, 0.1).asDiagonal();
  ExpectError({root, bad}, 1, "inertia", "positive semi-definite");
  bad = arm;
  bad.I_Scm_S(0, 1) = 0.05;
  ExpectError({root, bad}, 1, "inertia", "symmetric");
  bad = arm;
  bad.coordinates = {{"q", {0, 0, 0}}};
  ExpectError({root, bad}, 1, "joint.coordinates[0].axis", "non-zero");
  bad = arm;
  bad.coordinates = {{"a", {1, 0, 0}}, {"b", {1, 0, 0}}, {"c", {1, 0, 0}}, {"d", {1, 0, 0}}};
  ExpectError({root, bad}, 1, "joint.coordinates", "0 to 3");
  bad = arm;
  bad.R_PJ0 = 2 * Eigen::Matrix3d::Identity();
  ExpectError({root, bad}, 1, "joint.rotation", "rotation");
}

TEST(BodyModel, AcceptsBodiesOnTheTriangleBoundary) {
  auto rod = Seg("rod", "");
  rod.I_Scm_S = Eigen::Vector3d(0.5, 0.5, 1.0).asDiagonal();  // a flat disc: 0.5 + 0.5 = 1
  EXPECT_NO_THROW(BodyModel::Build({rod}));
}

TEST(BodyModel, AcceptsPointMassesButNotABodyWithoutInertia) {
  auto root = Seg("trunk", "");
  auto eye = Seg("eye", "trunk");
  eye.I_Scm_S.setZero();  // a point mass, as .bioMod models have
  eye.p_PoSo_P = {0.1, 0, 0.5};
  EXPECT_NO_THROW(BodyModel::Build({root, eye}));
  // two point masses on one line: no moment about that line through the centre of mass
  auto a = Seg("a", "");
  a.I_Scm_S.setZero();
  auto b = Seg("b", "a");
  b.I_Scm_S.setZero();
  b.p_PoSo_P = {0, 0, 1};
  ExpectError({a, b}, -1, "inertia", "no moment of inertia");
  ExpectError({a}, -1, "inertia", "no moment of inertia");
}

TEST(BodyModel, RejectsBrokenTrees) {
  auto root = Seg("trunk", "");
  ExpectError({root, Seg("arm", "nobody")}, 1, "parent", "not a segment");
  ExpectError({root, Seg("trunk", "trunk")}, 1, "name", "twice");
  ExpectError({Seg("a", "b"), Seg("b", "a")}, 0, "parent", "root");
  ExpectError({root, Seg("a", "b"), Seg("b", "a")}, 1, "parent", "cycle");
  ExpectError({root, Seg("x", "")}, 1, "parent", "no parent");
  auto a = Seg("a", "trunk"), b = Seg("b", "trunk");
  a.coordinates = {{"q", {1, 0, 0}}};
  b.coordinates = {{"q", {0, 1, 0}}};
  ExpectError({root, a, b}, 2, "joint.coordinates[0].name", "twice");
  EXPECT_THROW(BodyModel::Build({}), ModelError);
}

}  // namespace
}  // namespace salto
