// apps/html_view.hpp: a dive whose segments are made of solids (Yeadon's stadium solids and
// semi-ellipsoid) gives the 3D view's page data those solids, placed in each segment's drawing
// frame so that the page's pose puts them where the body model has them; segments without solids
// keep their data as they were.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "html_view.hpp"
#include "salto/pose.hpp"
#include "salto/simulate.hpp"
#include "support/test_dives.hpp"


namespace salto {
namespace {

using nlohmann::json;

// The page rounds lengths to 1e-5 m and quaternion components to 1e-5; the solids lie within
// about 0.5 m of their segments' centres of mass.
constexpr double kRounding = 4e-5;

// Three numbers of a JSON array from index `at` as a vector.
Eigen::Vector3d Vector(const json& a, int at = 0) {
  return {a[at].get<double>(), a[at + 1].get<double>(), a[at + 2].get<double>()};
}

// A quaternion w, x, y, z of a JSON array from index `at` as a rotation matrix.
Eigen::Matrix3d Rotation(const json& a, int at = 0) {
  return Eigen::Quaterniond(a[at].get<double>(), a[at + 1].get<double>(), a[at + 2].get<double>(),
                            a[at + 3].get<double>())
      .normalized()
      .toRotationMatrix();
}

// A stadium's area, 4 r t + pi r^2, at the fraction s of the way from `b` to `t`.
double StadiumArea(const json& b, const json& t, double s) {
  const double r = double(b["r"]) + (double(t["r"]) - double(b["r"])) * s;
  const double half = double(b["t"]) + (double(t["t"]) - double(b["t"])) * s;
  return 4 * r * half + std::numbers::pi * r * r;
}

// Volume (m^3) and centroid in F (m) of a solid as the page has it. A stadium solid's area is
// quadratic in z, so Simpson's rule integrates A and z A exactly; a semi-ellipsoid's centroid
// is 3/8 of its height up.
struct VolumeAndCentroid {
  double volume;
  Eigen::Vector3d centroid_F;
};
VolumeAndCentroid OfSolid(const json& solid) {
  const double h = solid["height"];
  if (solid["shape"] == "semi_ellipsoid") {
    const double r = solid["r"];
    return {2.0 / 3 * std::numbers::pi * r * r * h, Eigen::Vector3d(0, 0, 3 * h / 8)};
  }
  EXPECT_EQ(solid["shape"], "stadium_solid");
  const json& b = solid["bottom"];
  const json& t = solid["top"];
  const double a0 = StadiumArea(b, t, 0), a1 = StadiumArea(b, t, 0.5), a2 = StadiumArea(b, t, 1);
  const double volume = h / 6 * (a0 + 4 * a1 + a2);
  const double moment = h / 6 * (4 * a1 * h / 2 + a2 * h);
  return {volume, Eigen::Vector3d(0, 0, moment / volume)};
}

StadiumSolid Tapered() { return {.bottom = {0.09, 0.07}, .top = {0.06, 0.1}, .height = 0.24}; }
StadiumSolid Prism() { return {.bottom = {0.05, 0.03}, .top = {0.05, 0.03}, .height = 0.3}; }
SemiEllipsoid Dome() { return {.r = 0.08, .height = 0.11}; }

// The volume and centroid in F of a solid as the test makes it (the same formulas, through the
// page's JSON of the unrounded shape).
VolumeAndCentroid OfShape(const std::variant<StadiumSolid, SemiEllipsoid>& shape) {
  if (const auto* e = std::get_if<SemiEllipsoid>(&shape)) {
    return OfSolid({{"shape", "semi_ellipsoid"}, {"r", e->r}, {"height", e->height}});
  }
  const auto& s = std::get<StadiumSolid>(shape);
  return OfSolid({{"shape", "stadium_solid"},
                  {"bottom", {{"r", s.bottom.r}, {"t", s.bottom.t}}},
                  {"top", {{"r", s.top.r}, {"t", s.top.t}}},
                  {"height", s.height}});
}

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
      .normalized()
      .toRotationMatrix();
}

// A solid of segment `segment` with its frame turned by R_SF; placed (p_SoFo_S) by the caller.
PlacedSolid Solid(std::string name, int segment, const Eigen::Matrix3d& R_SF,
                  std::variant<StadiumSolid, SemiEllipsoid> shape) {
  PlacedSolid solid;
  solid.name = std::move(name);
  solid.segment = segment;
  solid.R_SF = R_SF;
  solid.shape = shape;
  solid.density = 1000;
  return solid;
}

// A random three-segment dive whose root is made of a tapered stadium solid and a prism and
// whose last segment is a semi-ellipsoid, each segment's solids centred (by volume, the
// densities equal) on the segment's centre of mass; the middle segment has no solids.
Dive DiveWithSolids() {
  std::mt19937_64 rng(17);
  Dive dive = testing::RandomDive(rng, {.segments = 3, .duration = 0.6});
  const Segment& root = dive.body.segment(0);
  // the tapered solid anywhere near the CoM, the prism where it balances it
  PlacedSolid tapered = Solid("s0", 0, RandomRotation(rng), Tapered());
  tapered.p_SoFo_S = root.p_SoScm_S + Eigen::Vector3d(0.05, -0.12, 0.2);
  const VolumeAndCentroid a = OfShape(tapered.shape);
  PlacedSolid prism = Solid("s1", 0, RandomRotation(rng), Prism());
  const VolumeAndCentroid b = OfShape(prism.shape);
  const Eigen::Vector3d centroid_a = tapered.p_SoFo_S + tapered.R_SF * a.centroid_F;
  const Eigen::Vector3d centroid_b =
      ((a.volume + b.volume) * root.p_SoScm_S - a.volume * centroid_a) / b.volume;
  prism.p_SoFo_S = centroid_b - prism.R_SF * b.centroid_F;

  const Segment& leaf = dive.body.segment(2);
  PlacedSolid dome = Solid("j8", 2, RandomRotation(rng), Dome());
  dome.p_SoFo_S = leaf.p_SoScm_S - dome.R_SF * OfShape(dome.shape).centroid_F;
  dive.solids = {tapered, prism, dome};
  return dive;
}

SimulationResult SimulateForPage(const Dive& dive) {
  SimulateOptions options;
  options.samples = 7;
  return Simulate(dive, options);
}

TEST(ViewerSolids, EachSegmentGetsItsSolidsAndTheOthersNone) {
  const Dive dive = DiveWithSolids();
  const json data = json::parse(cli::DiveViewJson(dive, SimulateForPage(dive)));
  const json& segments = data["segments"];
  ASSERT_EQ(segments.size(), 3u);
  ASSERT_EQ(segments[0]["solids"].size(), 2u);
  EXPECT_FALSE(segments[1].contains("solids"));
  ASSERT_EQ(segments[2]["solids"].size(), 1u);
  const json& s0 = segments[0]["solids"][0];
  EXPECT_EQ(s0["name"], "s0");
  EXPECT_EQ(s0["shape"], "stadium_solid");
  EXPECT_EQ(s0["bottom"]["r"], 0.09);
  EXPECT_EQ(s0["bottom"]["t"], 0.07);
  EXPECT_EQ(s0["top"]["r"], 0.06);
  EXPECT_EQ(s0["top"]["t"], 0.1);
  EXPECT_EQ(s0["height"], 0.24);
  EXPECT_EQ(segments[0]["solids"][1]["name"], "s1");
  const json& dome = segments[2]["solids"][0];
  EXPECT_EQ(dome["name"], "j8");
  EXPECT_EQ(dome["shape"], "semi_ellipsoid");
  EXPECT_EQ(dome["r"], 0.08);
  EXPECT_EQ(dome["height"], 0.11);
  EXPECT_FALSE(dome.contains("bottom"));
  for (const json* solid : {&s0, &dome}) {
    EXPECT_EQ((*solid)["p"].size(), 3u);
    EXPECT_EQ((*solid)["q"].size(), 4u);
  }
}

// The page's data of a dive without solids, character for character, is that of the same dive
// with solids once each "solids" key is taken out.
TEST(ViewerSolids, SegmentsWithoutSolidsKeepTheirData) {
  Dive dive = DiveWithSolids();
  const std::string with = cli::DiveViewJson(dive, SimulateForPage(dive));
  dive.solids.clear();
  const std::string without = cli::DiveViewJson(dive, SimulateForPage(dive));
  EXPECT_EQ(without.find("solids"), std::string::npos);
  std::string stripped = with;
  for (size_t at; (at = stripped.find(",\"solids\":[")) != std::string::npos;) {
    // to the bracket that closes the array (the names here hold no brackets)
    size_t end = at + 10;
    for (int depth = 0;; ++end) {
      depth += stripped[end] == '[' ? 1 : stripped[end] == ']' ? -1 : 0;
      if (depth == 0) break;
    }
    stripped.erase(at, end + 1 - at);
  }
  EXPECT_EQ(stripped, without);
}

// Through the page's pose of each segment (centre and axes per sample) and each solid's place in
// that frame, every solid's frame lands where the poser puts it in the body, and each segment's
// solids have their centroid (by volume, equal densities) at the segment's centre of mass.
TEST(ViewerSolids, ThePagesPosePutsTheSolidsWhereTheBodyHasThem) {
  const Dive dive = DiveWithSolids();
  const SimulationResult r = SimulateForPage(dive);
  const json data = json::parse(cli::DiveViewJson(dive, r));
  BodyPoser poser(dive.body);
  const std::vector<InertiaEllipsoid> ellipsoids = poser.ellipsoids();
  int checked = 0;
  for (size_t k = 0; k < data["samples"]["t"].size(); ++k) {
    const json& pose = data["samples"]["pose"][k];
    const std::vector<SegmentPose> poses =
        poser.Pose(dive.motion, r.samples.t[k], r.samples.q_WB[k]);
    size_t next = 0;  // the dive's solids are in segment order here
    for (int i = 0; i < dive.body.num_segments(); ++i) {
      const json& segment = data["segments"][i];
      if (!segment.contains("solids")) continue;
      const Eigen::Vector3d centre = Vector(pose, 7 * i);
      const Eigen::Matrix3d R_WE = Rotation(pose, 7 * i + 3);
      const Eigen::Matrix3d R_WS = poses[i].R_WE * ellipsoids[i].R_SE.transpose();
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      double volume = 0;
      for (const json& solid : segment["solids"]) {
        const PlacedSolid& made = dive.solids[next++];
        ASSERT_EQ(solid["name"], made.name);
        const Eigen::Vector3d o_W = centre + R_WE * Vector(solid["p"]);
        const Eigen::Matrix3d R_WF = R_WE * Rotation(solid["q"]);
        EXPECT_LT((o_W - (poses[i].p_CmSo_W + R_WS * made.p_SoFo_S)).norm(), kRounding)
            << made.name << " at t = " << r.samples.t[k];
        EXPECT_LT((R_WF - R_WS * made.R_SF).norm(), kRounding) << made.name;
        const VolumeAndCentroid vc = OfSolid(solid);
        moment += vc.volume * (o_W + R_WF * vc.centroid_F);
        volume += vc.volume;
        ++checked;
      }
      // the segment's centre of mass relative to the whole body's, as the poser has it
      EXPECT_LT((moment / volume - poses[i].p_CmScm_W).norm(), kRounding)
          << segment["name"] << " at t = " << r.samples.t[k];
      EXPECT_LT((centre - poses[i].p_CmScm_W).norm(), kRounding);
    }
  }
  EXPECT_EQ(checked, 3 * 7);
}

// A solid at the segment's centre of mass with the ellipsoid's axes sits at the drawing frame's
// origin, unturned.
TEST(ViewerSolids, ASolidOnTheEllipsoidsAxesIsAtTheOrigin) {
  std::mt19937_64 rng(5);
  const Dive dive = testing::RandomDive(rng, {.segments = 2});
  const Segment& s = dive.body.segment(1);
  const InertiaEllipsoid e = EquivalentEllipsoid(s);
  PlacedSolid solid = Solid("j8", 1, e.R_SE, Dome());
  solid.p_SoFo_S = s.p_SoScm_S;
  const cli::SolidInView view = cli::PlaceSolidInView(solid, s, e);
  EXPECT_LT(view.p_EcmFo_E.norm(), 1e-15);
  EXPECT_LT(view.q_EF.angularDistance(Eigen::Quaterniond::Identity()), 1e-7);
}

TEST(ViewerSolids, ASolidOfNoSegmentIsAnError) {
  Dive dive = DiveWithSolids();
  dive.solids[1].segment = 3;
  EXPECT_THROW(cli::DiveViewJson(dive, SimulateForPage(dive)), std::logic_error);
}

}  // namespace
}  // namespace salto
