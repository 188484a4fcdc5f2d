// Yeadon's inertia model as a salto body (salto/yeadon/body.hpp): the shipped sample subjects
// build, weigh what their solids weigh (or what was measured), have the documented tree, frames,
// coordinates and senses, and in any posture have the mass properties of the solids placed as
// Yeadon's own Euler angles place them; and they agree with the yeadon package's documented
// numbers wherever the package's errors do not reach, and everywhere once those errors are put
// back (here, in the test only).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "salto/io/yeadon_file.hpp"
#include "salto/mass_properties.hpp"
#include "salto/yeadon/body.hpp"
#include "salto/yeadon/solids.hpp"
#include "support/run_command.hpp"

namespace salto::yeadon {
namespace {

constexpr double kPi = std::numbers::pi;
// Sums of ~40 positive terms, or the same sums composed another way: only rounding separates
// the two sides.
constexpr double kSumTolerance = 1e-12;  // relative
// The whole-body mass properties through salto's joints against the solids placed directly by
// Yeadon's Euler angles in his own frame: two routes through the same rotations and sums.
constexpr double kPostureTolerance = 1e-12;  // relative to |I| and to the body's size
// A mirror-symmetric body: the products that mirror symmetry makes 0 are rounding only.
constexpr double kMirrorTolerance = 1e-13;  // relative to the trace
// The yeadon package's regression values (tests/test_human.py) are printed with 8-9 significant
// digits (its masses with 17): they are met to their last printed digit.
constexpr double kPrintedTolerance = 6e-9;  // relative: half a unit in the 9th digit
// Its test of a posture with every angle non-zero compares inertia to atol 1e-6 and the centre
// of mass to rtol 1e-7 (numpy's assert_allclose default): the same here.
constexpr double kPackageInertiaAtol = 1e-6;  // kg m^2
constexpr double kPackageComRtol = 1e-7;

const std::string kData = SALTO_SOURCE_DIR "/../shared/data/yeadon/";
const std::vector<std::string> kSubjects = {"male1", "male2", "male3", "male4", "female1", "jason"};
const std::vector<std::string> kSegments = {"P",  "T",  "C",  "A1", "A2", "B1",
                                            "B2", "J1", "J2", "K1", "K2"};
constexpr int kJ1 = 7, kK1 = 9;  // their indices

Measurements Load(const std::string& subject) {
  const std::string path = kData + subject + ".txt";
  return io::ParseYeadonMeasurements(salto::testing::ReadFile(path), path);
}

// p_salto = M p_Yeadon
Eigen::Matrix3d M() {
  Eigen::Matrix3d m;
  m << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return m;
}

// Yeadon's (the package's inertia.euler_123) body-fixed x-y-z rotation Rx(a) Ry(b) Rz(c).
Eigen::Matrix3d Euler123(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

using Posture = std::map<std::string, double>;  // Yeadon's configuration variables, rad

double At(const Posture& q, const std::string& name) {
  const auto it = q.find(name);
  return it == q.end() ? 0 : it->second;
}

// The posture as salto's shape vector of `model`.
Eigen::VectorXd Shape(const BodyModel& model, const Posture& q) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.num_coordinates());
  for (const auto& [name, angle] : q) {
    const int c = model.FindCoordinate(name);
    if (c >= 0) v(c) = angle;
  }
  return v;
}

MassProperties SaltoMassProperties(const BodyModel& model, const Posture& q) {
  Workspace ws(model);
  const Eigen::VectorXd shape = Shape(model, q);
  const Eigen::VectorXd rate = Eigen::VectorXd::Zero(model.num_coordinates());
  return ComputeMassProperties(model, shape.data(), rate.data(), &ws);
}

struct Whole {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// What to put back of the yeadon package's errors (docs/bodies-yeadon.md) when composing the
// body as the package does.
struct PackageErrors {
  bool stadium_ml_moment = false;  // 4 r t^3 / 3 for the rectangle's moment about x
  bool cone_centroid = false;      // a solid with t = 0 at both ends: centroid at h - z
  bool inverse_rotation = false;   // a segment's inertia turned by R^T I R instead of R I R^T
};

// The whole body in Yeadon's own global frame (x left, y back, z up), composed as the package
// composes it: segment orientations by his Euler angles from the pelvis out, joint centres where
// the package's code places them, computed here from the measurements themselves, and each
// segment's solids (shapes and their places along the segment, mapped back to Yeadon's segment
// axes by M^T) summed about the segment's centre of mass and then into the whole body.
Whole ComposeInYeadonFrame(const Measurements& raw, const Body& body, const Posture& q,
                           const PackageErrors& errors = {}) {
  // the measurements averaged over the sides, as the default (symmetric) body has them
  auto m = [&](const std::string& name) {
    std::string other = name;
    if (name[1] == 'a' || name[1] == 'b') other[1] = name[1] == 'a' ? 'b' : 'a';
    if (name[1] == 'j' || name[1] == 'k') other[1] = name[1] == 'j' ? 'k' : 'j';
    return 0.5 * (raw.values_m.at(name) + raw.values_m.at(other));
  };
  const double Ls4w = raw.values_m.at("Ls4w"), Ls0w = raw.values_m.at("Ls0w");
  struct Joint {
    std::string parent;
    Eigen::Vector3d origin;
    Eigen::Matrix3d R;
  };
  const double shoulder_z = raw.values_m.at("Ls4L") - raw.values_m.at("Ls3L");
  const std::map<std::string, Joint> joints = {
      {"P",
       {"", Eigen::Vector3d::Zero(), Euler123(At(q, "somersault"), At(q, "tilt"), At(q, "twist"))}},
      {"T",
       {"P",
        {0, 0, raw.values_m.at("Ls2L")},
        Euler123(At(q, "PTsagittalFlexion"), At(q, "PTbending"), 0)}},
      {"C",
       {"T",
        {0, 0, raw.values_m.at("Ls3L") - raw.values_m.at("Ls2L")},
        Euler123(At(q, "TCsagittalSpinalFlexion"), 0, At(q, "TCspinalTorsion"))}},
      {"A1",
       {"C",
        {Ls4w / 2, 0, shoulder_z},
        Euler123(At(q, "CA1extension"), At(q, "CA1adduction"), At(q, "CA1rotation"))}},
      {"A2", {"A1", {0, 0, -m("La2L")}, Euler123(At(q, "A1A2extension"), 0, 0)}},
      {"B1",
       {"C",
        {-Ls4w / 2, 0, shoulder_z},
        Euler123(At(q, "CB1extension"), At(q, "CB1abduction"), At(q, "CB1rotation"))}},
      {"B2", {"B1", {0, 0, -m("Lb2L")}, Euler123(At(q, "B1B2extension"), 0, 0)}},
      {"J1", {"P", {Ls0w / 4, 0, 0}, Euler123(At(q, "PJ1extension"), At(q, "PJ1adduction"), 0)}},
      {"J2", {"J1", {0, 0, -m("Lj3L")}, Euler123(At(q, "J1J2flexion"), 0, 0)}},
      {"K1", {"P", {-Ls0w / 4, 0, 0}, Euler123(At(q, "PK1extension"), At(q, "PK1abduction"), 0)}},
      {"K2", {"K1", {0, 0, -m("Lk3L")}, Euler123(At(q, "K1K2flexion"), 0, 0)}},
  };
  std::map<std::string, Eigen::Matrix3d> R;
  std::map<std::string, Eigen::Vector3d> origin;
  for (const std::string& name : kSegments) {  // parents first
    const Joint& j = joints.at(name);
    if (j.parent.empty()) {
      R[name] = j.R;
      origin[name] = j.origin;
    } else {
      R[name] = R.at(j.parent) * j.R;
      origin[name] = origin.at(j.parent) + R.at(j.parent) * j.origin;
    }
  }
  // each segment about its own centre of mass in its own (Yeadon) axes
  struct Part {
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;
  };
  std::map<std::string, std::vector<Part>> solids_of;
  for (const PlacedSolid& s : body.solids) {
    SolidInertia own = ShapeInertia(s.shape);
    if (const auto* st = std::get_if<StadiumSolid>(&s.shape)) {
      if (errors.stadium_ml_moment) {
        // h int 4/3 (r t^3 - t r^3) du, a quartic in u: 3-point Gauss-Legendre is exact
        const double node[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
        const double weight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
        double extra = 0;
        for (int k = 0; k < 3; ++k) {
          const double u = node[k];
          const double r = st->bottom.r + (st->top.r - st->bottom.r) * u;
          const double t = st->bottom.t + (st->top.t - st->bottom.t) * u;
          extra += weight[k] * 4.0 / 3 * (r * t * t * t - t * r * r * r);
        }
        own.I_Cm_F_per_density(0, 0) += st->height * extra;
      }
      if (errors.cone_centroid && st->bottom.t == 0 && st->top.t == 0)
        own.p_FoCm_F.z() = st->height - own.p_FoCm_F.z();
    }
    const Eigen::Matrix3d R_YF = M().transpose() * s.R_SF;
    const Eigen::Vector3d p_YF = M().transpose() * s.p_SoFo_S;
    solids_of[kSegments.at(s.segment)].push_back(
        {s.density * own.volume, p_YF + R_YF * own.p_FoCm_F,
         R_YF * (s.density * own.I_Cm_F_per_density) * R_YF.transpose()});
  }
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass *
                           (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  std::vector<Part> segments;
  Whole w;
  for (const std::string& name : kSegments) {
    Part seg{0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
    for (const Part& p : solids_of[name]) {
      seg.mass += p.mass;
      seg.com += p.mass * p.com;
    }
    seg.com /= seg.mass;
    for (const Part& p : solids_of[name]) seg.inertia += p.inertia + shift(p.mass, p.com - seg.com);
    const Eigen::Matrix3d& Rs = R.at(name);
    segments.push_back({seg.mass, origin.at(name) + Rs * seg.com,
                        errors.inverse_rotation
                            ? Eigen::Matrix3d(Rs.transpose() * seg.inertia * Rs)
                            : Eigen::Matrix3d(Rs * seg.inertia * Rs.transpose())});
    w.mass += seg.mass;
    w.com += seg.mass * segments.back().com;
  }
  w.com /= w.mass;
  for (const Part& p : segments) w.inertia += p.inertia + shift(p.mass, p.com - w.com);
  return w;
}

// ---------------------------------------------------------------------------------------------
// the sample subjects

TEST(YeadonBody, EverySampleSubjectBuildsElevenSegmentsOfFortySolids) {
  for (const std::string& subject : kSubjects) {
    SCOPED_TRACE(subject);
    const Body body = Build(Load(subject), {});
    ASSERT_EQ(body.segments.size(), 11u);
    for (size_t i = 0; i < kSegments.size(); ++i) EXPECT_EQ(body.segments[i].name, kSegments[i]);
    EXPECT_EQ(body.solids.size(), 40u);
    const BodyModel model = BodyModel::Build(body.segments);
    EXPECT_EQ(model.num_segments(), 11);
    EXPECT_EQ(model.num_coordinates(), 18);
    if (subject != "female1") {
      EXPECT_TRUE(body.warnings.empty()) << body.warnings.front();
    }
  }
}

// female1's perimeters and widths at these levels admit no stadium (perimeter / width outside
// (2, pi]); each such level becomes the circle of its perimeter, with one warning naming it.
std::set<std::string> WarnedLevels(const Body& body) {
  std::set<std::string> levels;
  for (const std::string& w : body.warnings) {
    const std::string level = w.substr(0, w.find(':'));
    EXPECT_TRUE(levels.insert(level).second) << "two warnings for " << level;
    EXPECT_NE(w.find("form no stadium"), std::string::npos) << w;
    EXPECT_NE(w.find("replaced by the circle of that perimeter"), std::string::npos) << w;
  }
  return levels;
}

TEST(YeadonBody, Female1BuildsWithOneWarningPerLevelThatFormsNoStadium) {
  const Measurements m = Load("female1");
  // averaged sides: the right wrist (Lb4: 14.6 cm round, 14.1 cm wide) and fingernails (Lb7)
  // spoil both sides' means; the toes (Lj9, Lk9: 17.5 / 5.2 > pi) fail on both sides anyway
  const Body averaged = Build(m, {});
  EXPECT_EQ(WarnedLevels(averaged),
            (std::set<std::string>{"Ls2", "Ls3", "La4", "Lb4", "La7", "Lb7", "Lj9", "Lk9"}));
  Options apart;
  apart.symmetric = false;
  EXPECT_EQ(WarnedLevels(Build(m, apart)),
            (std::set<std::string>{"Ls2", "Ls3", "Lb4", "Lb7", "Lj9", "Lk9"}));
  // Ls2 (86.6 cm round, 22.5 cm wide): the circle of perimeter 0.866 m ends s1 and starts s2
  const double r = 0.866 / (2 * kPi);
  for (const PlacedSolid& s : averaged.solids) {
    if (s.name == "s1") {
      EXPECT_NEAR(std::get<StadiumSolid>(s.shape).top.r, r, 1e-15);
      EXPECT_EQ(std::get<StadiumSolid>(s.shape).top.t, 0);
    }
    if (s.name == "s2") {
      EXPECT_NEAR(std::get<StadiumSolid>(s.shape).bottom.r, r, 1e-15);
      EXPECT_EQ(std::get<StadiumSolid>(s.shape).bottom.t, 0);
    }
  }
  EXPECT_NO_THROW(BodyModel::Build(averaged.segments));
}

TEST(YeadonBody, MassIsTheSumOfDensityTimesVolumeOverTheSolids) {
  for (const std::string& subject : kSubjects) {
    SCOPED_TRACE(subject);
    const Body body = Build(Load(subject), {});
    std::vector<double> per_segment(11, 0);
    double total = 0;
    for (const PlacedSolid& s : body.solids) {
      const double m = s.density * ShapeInertia(s.shape).volume;
      per_segment[s.segment] += m;
      total += m;
    }
    const BodyModel model = BodyModel::Build(body.segments);
    EXPECT_NEAR(model.total_mass(), total, kSumTolerance * total);
    for (int k = 0; k < 11; ++k)
      EXPECT_NEAR(body.segments[k].mass, per_segment[k], kSumTolerance * per_segment[k]);
  }
}

TEST(YeadonBody, MeasuredMassScalesEveryDensityAlike) {
  // the files' totalmass
  EXPECT_NEAR(BodyModel::Build(Build(Load("male4"), {}).segments).total_mass(), 78.745,
              kSumTolerance * 78.745);
  EXPECT_NEAR(BodyModel::Build(Build(Load("jason"), {}).segments).total_mass(), 83.5,
              kSumTolerance * 83.5);
  // Options::mass_kg overrides it
  Options sixty;
  sixty.mass_kg = 60;
  EXPECT_NEAR(BodyModel::Build(Build(Load("male4"), sixty).segments).total_mass(), 60,
              kSumTolerance * 60);
  // every density by the same factor: the inertia in any posture scales by it too, and a body
  // built afterwards without a mass has the set's own densities again (no shared table)
  const Measurements male1 = Load("male1");
  const Body plain = Build(male1, {});
  const Body scaled = Build(male1, sixty);
  const Body again = Build(male1, {});
  const BodyModel a = BodyModel::Build(plain.segments), b = BodyModel::Build(scaled.segments);
  const double factor = 60 / a.total_mass();
  for (size_t i = 0; i < plain.solids.size(); ++i) {
    EXPECT_NEAR(scaled.solids[i].density, factor * plain.solids[i].density,
                kSumTolerance * scaled.solids[i].density);
    EXPECT_EQ(again.solids[i].density, plain.solids[i].density);
  }
  const Posture q = {{"CA1extension", -1.0}, {"PJ1extension", -0.8}, {"K1K2flexion", 1.2}};
  const Eigen::Matrix3d Ia = SaltoMassProperties(a, q).I_Cm_B;
  const Eigen::Matrix3d Ib = SaltoMassProperties(b, q).I_Cm_B;
  EXPECT_LT((Ib - factor * Ia).norm(), kSumTolerance * Ib.norm());
}

TEST(YeadonBody, DensitySetsAreYeadonsTable) {
  const Measurements m = Load("male1");
  // the upper arm's density, kg/m^3, in each set (Yeadon 1990-ii as the package quotes it)
  const std::map<DensitySet, double> upper_arm = {
      {DensitySet::kDempster, 1070}, {DensitySet::kChandler, 1005}, {DensitySet::kClauser, 1056}};
  for (const auto& [set, density] : upper_arm) {
    Options o;
    o.density = set;
    for (const PlacedSolid& s : Build(m, o).solids)
      if (s.name == "a0" || s.name == "b1") {
        EXPECT_EQ(s.density, density);
      }
  }
}

// ---------------------------------------------------------------------------------------------
// tree, frames and coordinates

TEST(YeadonBody, SegmentTreeAndCoordinatesAreYeadons) {
  const Body body = Build(Load("male1"), {});
  const std::map<std::string, std::string> parent = {
      {"P", ""},    {"T", "P"},  {"C", "T"},   {"A1", "C"}, {"A2", "A1"}, {"B1", "C"},
      {"B2", "B1"}, {"J1", "P"}, {"J2", "J1"}, {"K1", "P"}, {"K2", "K1"}};
  const Eigen::Vector3d X(0, 1, 0), Y(-1, 0, 0), Z(0, 0, 1);  // Yeadon's x, y, z in salto axes
  const std::map<std::string, std::vector<std::pair<std::string, Eigen::Vector3d>>> coordinates = {
      {"P", {}},
      {"T", {{"PTsagittalFlexion", X}, {"PTbending", Y}}},
      {"C", {{"TCsagittalSpinalFlexion", X}, {"TCspinalTorsion", Z}}},
      {"A1", {{"CA1extension", X}, {"CA1adduction", Y}, {"CA1rotation", Z}}},
      {"A2", {{"A1A2extension", X}}},
      {"B1", {{"CB1extension", X}, {"CB1abduction", Y}, {"CB1rotation", Z}}},
      {"B2", {{"B1B2extension", X}}},
      {"J1", {{"PJ1extension", X}, {"PJ1adduction", Y}}},
      {"J2", {{"J1J2flexion", X}}},
      {"K1", {{"PK1extension", X}, {"PK1abduction", Y}}},
      {"K2", {{"K1K2flexion", X}}}};
  for (const SegmentSpec& s : body.segments) {
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.parent, parent.at(s.name));
    EXPECT_EQ(s.R_PJ0, Eigen::Matrix3d::Identity());
    const auto& expected = coordinates.at(s.name);
    ASSERT_EQ(s.coordinates.size(), expected.size());
    for (size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(s.coordinates[k].name, expected[k].first);
      EXPECT_EQ(s.coordinates[k].axis, expected[k].second);
    }
  }
  // the 18 coordinates are the configuration variables less somersault, tilt and twist
  const BodyModel model = BodyModel::Build(body.segments);
  std::set<std::string> names;
  for (const Coordinate& c : model.coordinates()) names.insert(c.name);
  std::set<std::string> expected(ConfigurationNames().begin() + 3, ConfigurationNames().end());
  EXPECT_EQ(names, expected);
  // each solid's segment is its index in Body::segments: s.. in P T C, a.. in A1 A2, ...
  const std::map<char, std::set<std::string>> segments_of = {{'s', {"P", "T", "C"}},
                                                             {'a', {"A1", "A2"}},
                                                             {'b', {"B1", "B2"}},
                                                             {'j', {"J1", "J2"}},
                                                             {'k', {"K1", "K2"}}};
  for (const PlacedSolid& s : body.solids)
    EXPECT_TRUE(segments_of.at(s.name[0]).count(body.segments.at(s.segment).name)) << s.name;
}

// Frames are Yeadon's mapped by M: the solids' widths lie along salto's y (left), the heel's
// along x (forward); at zero posture the limbs hang along -z from joints where the package puts
// them (its test_segment_pos and the README's male1 numbers).
TEST(YeadonBody, JointCentresAndSolidAxesAreWhereThePackagePutsThem) {
  const Body body = Build(Load("male1"), {});
  const BodyModel model = BodyModel::Build(body.segments);
  Workspace ws(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.num_coordinates());
  ComputeSegmentKinematics(model, zero.data(), zero.data(), &ws);
  auto origin = [&](const std::string& name) { return ws.p_BoSo_B[model.FindSegment(name)]; };
  constexpr double kCm = 1e-14;  // the file's centimetres times 0.01, summed: rounding only
  EXPECT_NEAR(origin("A1").z(), 0.472, kCm);   // A1.pos: Ls4L above Ls0
  EXPECT_NEAR(origin("A2").z(), 0.2085, kCm);  // A1.end_pos: less the mean La2L
  EXPECT_NEAR(origin("J2").z(), -0.424, kCm);  // J2.pos: the mean Lj3L below the hip
  EXPECT_NEAR(origin("A1").y(), 0.1515, kCm);  // w(Ls4) / 2 to the left
  EXPECT_NEAR(origin("B1").y(), -0.1515, kCm);
  EXPECT_NEAR(origin("J1").y(), 0.081, kCm);  // w(Ls0) / 4
  EXPECT_NEAR(origin("K1").y(), -0.081, kCm);
  for (const char* name : {"A1", "B1", "J1", "K1", "T", "C"}) EXPECT_EQ(origin(name).x(), 0);
  Eigen::Matrix3d Rz180 = Eigen::Matrix3d::Identity();
  Rz180(0, 0) = Rz180(1, 1) = -1;
  for (const PlacedSolid& s : body.solids) {
    const bool heel = s.name == "j5" || s.name == "j6" || s.name == "k5" || s.name == "k6";
    EXPECT_EQ(s.R_SF, heel ? Rz180 : M()) << s.name;
  }
}

// A solid's frame F starts at its bottom: up the torso from each segment's origin, and for the
// hanging limbs at the distal end (bottom = the distal level), the package's construction.
TEST(YeadonBody, SolidsStackAlongTheirSegments) {
  const Measurements raw = Load("male1");
  const Body body = Build(raw, {});
  auto mean = [&](const std::string& a, const std::string& b) {
    return 0.5 * (raw.values_m.at(a) + raw.values_m.at(b));
  };
  std::map<std::string, const PlacedSolid*> by_name;
  for (const PlacedSolid& s : body.solids) by_name[s.name] = &s;
  EXPECT_EQ(by_name["s0"]->p_SoFo_S.z(), 0);
  EXPECT_NEAR(by_name["s1"]->p_SoFo_S.z(), raw.values_m.at("Ls1L"), 1e-15);
  EXPECT_NEAR(by_name["s5"]->p_SoFo_S.z(), raw.values_m.at("Ls5L") - raw.values_m.at("Ls3L"),
              1e-15);
  const auto& head = std::get<SemiEllipsoid>(by_name["s7"]->shape);
  EXPECT_NEAR(head.r, raw.values_m.at("Ls7p") / (2 * kPi), 1e-15);
  EXPECT_NEAR(head.height, raw.values_m.at("Ls8L") - raw.values_m.at("Ls7L"), 1e-15);
  EXPECT_NEAR(by_name["a0"]->p_SoFo_S.z(), -mean("La2L", "Lb2L") / 2, 1e-15);
  EXPECT_NEAR(by_name["j2"]->p_SoFo_S.z(), -mean("Lj3L", "Lk3L"), 1e-15);
  const auto& a0 = std::get<StadiumSolid>(by_name["a0"]->shape);
  EXPECT_NEAR(a0.bottom.r, mean("La1p", "Lb1p") / (2 * kPi), 1e-15);  // mid-arm at the bottom
  EXPECT_NEAR(a0.top.r, mean("La0p", "Lb0p") / (2 * kPi), 1e-15);     // shoulder at the top
  // Lj0 is the circle of perimeter pi sqrt(r w) of the Ls0 stadium
  const double p = raw.values_m.at("Ls0p"), w = raw.values_m.at("Ls0w");
  const double r = (p - 2 * w) / (2 * kPi - 4);
  EXPECT_NEAR(std::get<StadiumSolid>(by_name["j0"]->shape).top.r, std::sqrt(r * w) / 2, 1e-15);
  // Ls5, the acromion, from Ls4 (depth 2r, width w): r 0.57 r(Ls4), as wide as Ls4
  const auto& s4 = std::get<StadiumSolid>(by_name["s4"]->shape);
  EXPECT_NEAR(s4.top.r, 0.57 * raw.values_m.at("Ls4d") / 2, 1e-15);
  EXPECT_NEAR(s4.top.r + s4.top.t, raw.values_m.at("Ls4w") / 2, 1e-15);
}

// Without averaging, each side is built from its own measurements (the package builds the right
// arm from the left arm's stadia).
TEST(YeadonBody, SidesApartEachUseTheirOwnMeasurements) {
  const Measurements raw = Load("male1");
  Options apart;
  apart.symmetric = false;
  const Body body = Build(raw, apart);
  for (const PlacedSolid& s : body.solids) {
    if (s.name != "a0" && s.name != "b0") continue;
    const std::string side = s.name == "a0" ? "La" : "Lb";
    // a truncated cone from the mid-arm (half of L2L down) up to the shoulder
    const double r0 = raw.values_m.at(side + "1p") / (2 * kPi);
    const double r1 = raw.values_m.at(side + "0p") / (2 * kPi);
    const double h = raw.values_m.at(side + "2L") / 2;
    const double volume = kPi * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3;
    EXPECT_NEAR(ShapeInertia(s.shape).volume, volume, kSumTolerance * volume) << s.name;
  }
  EXPECT_NE(body.segments[kK1].mass, body.segments[kJ1].mass);
}

// ---------------------------------------------------------------------------------------------
// senses (the README's list, checked against yeadon itself)

// Centre of mass of segment `name` in B at posture q.
Eigen::Vector3d SegmentCom(const BodyModel& model, const Posture& q, const std::string& name) {
  Workspace ws(model);
  const Eigen::VectorXd shape = Shape(model, q);
  const Eigen::VectorXd rate = Eigen::VectorXd::Zero(model.num_coordinates());
  ComputeSegmentKinematics(model, shape.data(), rate.data(), &ws);
  return ws.p_BoScm_B[model.FindSegment(name)];
}

TEST(YeadonBody, JointVariablesKeepYeadonsSenses) {
  const BodyModel model = BodyModel::Build(Build(Load("male1"), {}).segments);
  auto moves = [&](const std::string& coordinate, double angle, const std::string& segment) {
    return Eigen::Vector3d(SegmentCom(model, {{coordinate, angle}}, segment) -
                           SegmentCom(model, {}, segment));
  };
  const double a = 0.5;
  EXPECT_GT(moves("PJ1extension", -a, "J2").x(), 0);     // hip flexion: the left foot forward
  EXPECT_GT(moves("PK1extension", -a, "K2").x(), 0);     // and the right
  EXPECT_LT(moves("J1J2flexion", a, "J2").x(), 0);       // knee flexion: the foot backward
  EXPECT_GT(moves("CA1adduction", -a, "A2").y(), 0);     // the left hand out to the left
  EXPECT_LT(moves("CB1abduction", a, "B2").y(), 0);      // the right hand out to the right
  EXPECT_LT(moves("CA1extension", a, "A2").x(), 0);      // the left arm backward
  EXPECT_GT(moves("A1A2extension", -a, "A2").x(), 0);    // elbow flexion: the hand forward
  EXPECT_GT(moves("PTsagittalFlexion", a, "C").x(), 0);  // the trunk bends forward
  // arms up: CA1extension = -pi puts the left hand above the shoulder
  EXPECT_GT(SegmentCom(model, {{"CA1extension", -kPi}}, "A2").z(), SegmentCom(model, {}, "C").z());
}

// ---------------------------------------------------------------------------------------------
// postures

const std::vector<std::pair<std::string, Posture>> kPostures = {
    {"zero", {}},
    {"arms up", {{"CA1extension", -kPi}, {"CB1extension", -kPi}}},
    {"pike, knees bent",
     {{"PJ1extension", -1.9}, {"PK1extension", -1.9}, {"J1J2flexion", 1.2}, {"K1K2flexion", 1.2}}},
    {"asymmetric arm",
     {{"CA1extension", -0.6},
      {"CA1adduction", -1.3},
      {"CA1rotation", 0.7},
      {"A1A2extension", -1.1},
      {"CB1abduction", 0.4}}},
    // the package's test_crazy_CFG_regression less somersault, tilt and twist
    {"every joint",
     {{"PTsagittalFlexion", 0.35 * kPi},
      {"PTbending", -0.18 * kPi},
      {"TCspinalTorsion", -0.08 * kPi},
      {"TCsagittalSpinalFlexion", 0.13 * kPi},
      {"CA1extension", -0.42 * kPi},
      {"CA1adduction", 0.19 * kPi},
      {"CA1rotation", 0.38 * kPi},
      {"CB1extension", -0.13 * kPi},
      {"CB1abduction", 0.32 * kPi},
      {"CB1rotation", 0.48 * kPi},
      {"A1A2extension", -0.45 * kPi},
      {"B1B2extension", -0.31 * kPi},
      {"PJ1extension", 0.26 * kPi},
      {"PJ1adduction", 0.37 * kPi},
      {"PK1extension", -0.21 * kPi},
      {"PK1abduction", 0.29 * kPi},
      {"J1J2flexion", 0.23 * kPi},
      {"K1K2flexion", 0.41 * kPi}}},
};

TEST(YeadonBody, PosturesThroughSaltosJointsEqualTheSolidsPlacedByYeadonsAngles) {
  for (const std::string subject : {"male1", "female1"}) {
    const Measurements raw = Load(subject);
    const Body body = Build(raw, {});
    const BodyModel model = BodyModel::Build(body.segments);
    for (const auto& [label, q] : kPostures) {
      SCOPED_TRACE(subject + ", " + label);
      const MassProperties s = SaltoMassProperties(model, q);
      const Whole y = ComposeInYeadonFrame(raw, body, q);
      EXPECT_NEAR(s.mass, y.mass, kSumTolerance * y.mass);
      const double size = 1;  // m: a body's size
      EXPECT_LT((s.p_BoCm_B - M() * y.com).norm(), kPostureTolerance * size);
      const Eigen::Matrix3d I = M() * y.inertia * M().transpose();
      EXPECT_LT((s.I_Cm_B - I).norm(), kPostureTolerance * I.norm());
    }
  }
}

TEST(YeadonBody, SymmetricBodyIsAMirrorImageAtZeroPosture) {
  for (const std::string& subject : kSubjects) {
    SCOPED_TRACE(subject);
    const BodyModel model = BodyModel::Build(Build(Load(subject), {}).segments);
    for (const Posture& q : {Posture{}, kPostures[1].second, kPostures[2].second}) {
      const MassProperties p = SaltoMassProperties(model, q);
      const double scale = p.I_Cm_B.trace();
      EXPECT_NEAR(p.I_Cm_B(0, 1), 0, kMirrorTolerance * scale);
      EXPECT_NEAR(p.I_Cm_B(1, 2), 0, kMirrorTolerance * scale);
      EXPECT_NEAR(p.p_BoCm_B.y(), 0, kMirrorTolerance);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// the yeadon package's own numbers (yeadon/tests/test_human.py, chrisdembia/yeadon)

// Its errors touch the moments about the medio-lateral axis (the stadium formula) and, through
// the truncated cones' centroids, the centre of mass's height and the moments about horizontal
// axes; the mass, and the moment about the vertical axis at zero posture (every centroid moves
// along z only), they leave alone. test_init_default_cfg and test_density_set.
TEST(YeadonBody, MassAndTwistMomentAreThePackagesRegressionValues) {
  struct Expected {
    DensitySet set;
    double mass, Izz;
  };
  for (const Expected& e : {Expected{DensitySet::kDempster, 58.200488588422544, 5.45117742e-01},
                            Expected{DensitySet::kChandler, 54.639701113740323, 0.512454528},
                            Expected{DensitySet::kClauser, 59.061501074879487, 0.550455953}}) {
    Options o;
    o.density = e.set;
    const BodyModel model = BodyModel::Build(Build(Load("male1"), o).segments);
    const MassProperties p = SaltoMassProperties(model, {});
    EXPECT_NEAR(p.mass, e.mass, kSumTolerance * e.mass);
    EXPECT_NEAR(p.I_Cm_B(2, 2), e.Izz, kPrintedTolerance * e.Izz);
    EXPECT_EQ(p.p_BoCm_B.x(), 0);
  }
}

// With the package's three errors put back, the composition gives its printed numbers exactly:
// everything else about the body (levels, solids, heights, joint centres, the Euler angles) is
// the package's. The errors, for the record (male1, zero posture): the cones' centroids move
// the centre of mass 5.0 mm up, the two errors together add 0.17 kg m^2 to the somersault moment
// (9.46 -> 9.63) and 0.19 to the cartwheel moment (9.81 -> 9.99).
TEST(YeadonBody, PackageErrorsPutBackGiveItsPrintedNumbers) {
  const Measurements raw = Load("male1");
  const Body body = Build(raw, {});
  // test_init_default_cfg: zero posture; the rotation error does not show there
  const Whole zero = ComposeInYeadonFrame(raw, body, {}, {true, true, false});
  EXPECT_NEAR(zero.inertia(0, 0), 9.63093850, kPrintedTolerance * 9.63);
  EXPECT_NEAR(zero.inertia(1, 1), 9.99497872, kPrintedTolerance * 9.99);
  EXPECT_NEAR(zero.inertia(2, 2), 5.45117742e-01, kPrintedTolerance * 0.545);
  EXPECT_NEAR(zero.com.z(), 1.19967938e-02, kPrintedTolerance * 0.012);
  // test_crazy_CFG_regression: every angle, somersault, tilt and twist included
  Posture crazy = kPostures[4].second;
  crazy["somersault"] = 0.20 * kPi;
  crazy["tilt"] = 0.10 * kPi;
  crazy["twist"] = 0.30 * kPi;
  const Whole w = ComposeInYeadonFrame(raw, body, crazy, {true, true, true});
  EXPECT_NEAR(w.mass, 58.2004885884, 1e-10);
  const Eigen::Vector3d com(-0.04602766, -0.17716871, -0.05332974);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w.com(i), com(i), kPackageComRtol * std::abs(com(i)));
  Eigen::Matrix3d I;
  I << 2.89276755, 0.43049026, -0.80508996, 0.43049026, 4.37335248, 0.17229662, -0.80508996,
      0.17229662, 4.13153827;
  EXPECT_LT((w.inertia - I).cwiseAbs().maxCoeff(), kPackageInertiaAtol);
  // and the body itself is the composition without them, turned into B by P's orientation
  const MassProperties s = SaltoMassProperties(BodyModel::Build(body.segments), crazy);
  const Whole right = ComposeInYeadonFrame(raw, body, crazy);
  const Eigen::Matrix3d R_P = Euler123(0.20 * kPi, 0.10 * kPi, 0.30 * kPi);
  // a vector v_B of P's frame is R_P M^T v_B in Yeadon's global frame
  EXPECT_LT((R_P * M().transpose() * s.p_BoCm_B - right.com).norm(), kPostureTolerance);
  const Eigen::Matrix3d I_B = M() * R_P.transpose() * right.inertia * R_P * M().transpose();
  EXPECT_LT((s.I_Cm_B - I_B).norm(), kPostureTolerance * I_B.norm());
}

// ---------------------------------------------------------------------------------------------
// measurements that make no body

Measurements Male1With(const std::string& name, double value) {
  Measurements m = Load("male1");
  m.values_m[name] = value;
  return m;
}

void ExpectMeasurementError(const Measurements& m, const std::string& name,
                            const std::string& phrase, const Options& o = {}) {
  try {
    Build(m, o);
    ADD_FAILURE() << "built despite " << name;
  } catch (const MeasurementError& e) {
    EXPECT_EQ(e.measurement(), name) << e.what();
    EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), name + ": " + e.problem());
  }
}

TEST(YeadonBody, RejectsMeasurementsThatMakeNoBody) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Measurements missing = Load("male1");
  missing.values_m.erase("Lj6d");
  ExpectMeasurementError(missing, "Lj6d", "missing");
  Measurements unknown = Load("male1");
  unknown.values_m["Ls1l"] = 0.1;
  ExpectMeasurementError(unknown, "Ls1l", "did you mean 'Ls1L'?");
  ExpectMeasurementError(Male1With("La3p", -0.2), "La3p", "negative");
  ExpectMeasurementError(Male1With("La3p", nan), "La3p", "not a finite number");
  ExpectMeasurementError(Male1With("Ls0p", 1e4), "Ls0p", "more than 1000 m");
  ExpectMeasurementError(Male1With("Ls0p", 1e-9), "Ls0p", "below 1e-6 m");
  ExpectMeasurementError(Male1With("Ls3L", 0.18), "Ls3L", "is not above Ls2L");
  ExpectMeasurementError(Male1With("Ls6L", 0), "Ls6L", "height of solid s5");
  Measurements short_thighs = Male1With("Lj3L", 0.05);
  short_thighs.values_m["Lk3L"] = 0.05;
  ExpectMeasurementError(short_thighs, "Lj3L", "is not above Lj1L");
  ExpectMeasurementError(Male1With("Ls5p", 0), "Ls5p", "perimeter must be positive");
  ExpectMeasurementError(Male1With("Ls4d", 0), "Ls4d", "must be positive");
  ExpectMeasurementError(Male1With("Ls4w", 0), "Ls4w", "must be positive");
  // a flat stadium (perimeter exactly twice the width) the package rejects too
  Measurements flat = Male1With("Ls2p", 0.5);
  flat.values_m["Ls2w"] = 0.25;
  ExpectMeasurementError(flat, "Ls2w", "flat stadium");
  // with averaging, the mean is what must form the solid: the message names both sides
  Measurements short_arm = Male1With("La3L", 0.10);
  ExpectMeasurementError(short_arm, "La3L", "the mean of La3L");
  Measurements no_mass = Load("male1");
  no_mass.total_mass_kg = -3;
  ExpectMeasurementError(no_mass, "totalmass", "(0, 1e4]");
  Options no_set;
  no_set.density = static_cast<DensitySet>(3);
  EXPECT_THROW(Build(Load("male1"), no_set), std::invalid_argument);
  Options bad;
  bad.mass_kg = 0;
  EXPECT_THROW(Build(Load("male1"), bad), std::invalid_argument);
  try {
    Build(Load("male1"), bad);
  } catch (const MeasurementError&) {
    ADD_FAILURE() << "an option is no measurement";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass_kg"), std::string::npos);
  }
}

TEST(YeadonBody, ImpossibleShoulderAndHeelLevelsAreReplacedWithAWarning) {
  // Ls4 deeper than wide: the circle of diameter the width
  const Body deep = Build(Male1With("Ls4d", 0.35), {});
  ASSERT_EQ(deep.warnings.size(), 1u);
  EXPECT_EQ(deep.warnings[0].rfind("Ls4: depth", 0), 0u) << deep.warnings[0];
  for (const PlacedSolid& s : deep.solids)
    if (s.name == "s3") {
      EXPECT_NEAR(std::get<StadiumSolid>(s.shape).top.r, 0.303 / 2, 1e-15);
      EXPECT_EQ(std::get<StadiumSolid>(s.shape).top.t, 0);
    }
  // a heel (Lj6) longer than its perimeter allows: the circle of its perimeter, on both sides
  Measurements heel = Male1With("Lj6d", 0.2);
  heel.values_m["Lk6d"] = 0.2;
  const Body b = Build(heel, {});
  EXPECT_EQ(WarnedLevels(b), (std::set<std::string>{"Lj6", "Lk6"}));
  EXPECT_NO_THROW(BodyModel::Build(b.segments));
}

}  // namespace
}  // namespace salto::yeadon
