#include "salto/yeadon/body.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "detail/edit_distance.hpp"
#include "salto/yeadon/solids.hpp"

// The construction follows the yeadon package (chrisdembia/yeadon, human.py and solid.py): the
// same levels, heights, solids, densities and joint centres, so that a subject and a posture give
// the same body in both. Where the package is wrong this is right instead, and says so where it
// happens; docs/bodies-yeadon.md lists the differences.

namespace salto::yeadon {
namespace {

constexpr double kPi = std::numbers::pi;
// Bounds on every measurement, m: far beyond any body, and they keep every product of a few
// measurements (volumes, moments) finite and away from underflow.
constexpr double kMaxMetres = 1000;
constexpr double kMinPositiveMetres = 1e-6;
constexpr double kMaxMassKg = 1e4;  // Options::mass_kg and Measurements::total_mass_kg
// The acromion stadium Ls5 cannot be measured: its radius is this fraction of the Ls4 stadium's
// and it is as wide as Ls4, the values of Yeadon's ISEG program that the package uses.
constexpr double kAcromionRadiusRatio = 0.57;

constexpr std::array<std::string_view, 95> kMeasurementNames = {
    "Ls1L", "Ls2L", "Ls3L", "Ls4L", "Ls5L", "Ls6L", "Ls7L", "Ls8L", "Ls0p", "Ls1p", "Ls2p", "Ls3p",
    "Ls5p", "Ls6p", "Ls7p", "Ls0w", "Ls1w", "Ls2w", "Ls3w", "Ls4w", "Ls4d", "La2L", "La3L", "La4L",
    "La5L", "La6L", "La7L", "La0p", "La1p", "La2p", "La3p", "La4p", "La5p", "La6p", "La7p", "La4w",
    "La5w", "La6w", "La7w", "Lb2L", "Lb3L", "Lb4L", "Lb5L", "Lb6L", "Lb7L", "Lb0p", "Lb1p", "Lb2p",
    "Lb3p", "Lb4p", "Lb5p", "Lb6p", "Lb7p", "Lb4w", "Lb5w", "Lb6w", "Lb7w", "Lj1L", "Lj3L", "Lj4L",
    "Lj5L", "Lj6L", "Lj8L", "Lj9L", "Lj1p", "Lj2p", "Lj3p", "Lj4p", "Lj5p", "Lj6p", "Lj7p", "Lj8p",
    "Lj9p", "Lj8w", "Lj9w", "Lj6d", "Lk1L", "Lk3L", "Lk4L", "Lk5L", "Lk6L", "Lk8L", "Lk9L", "Lk1p",
    "Lk2p", "Lk3p", "Lk4p", "Lk5p", "Lk6p", "Lk7p", "Lk8p", "Lk9p", "Lk8w", "Lk9w", "Lk6d"};

constexpr std::array<std::string_view, 21> kConfigurationNames = {"somersault",
                                                                  "tilt",
                                                                  "twist",
                                                                  "PTsagittalFlexion",
                                                                  "PTbending",
                                                                  "TCspinalTorsion",
                                                                  "TCsagittalSpinalFlexion",
                                                                  "CA1extension",
                                                                  "CA1adduction",
                                                                  "CA1rotation",
                                                                  "CB1extension",
                                                                  "CB1abduction",
                                                                  "CB1rotation",
                                                                  "A1A2extension",
                                                                  "B1B2extension",
                                                                  "PJ1extension",
                                                                  "PJ1adduction",
                                                                  "PK1extension",
                                                                  "PK1abduction",
                                                                  "J1J2flexion",
                                                                  "K1K2flexion"};

// The tissues of Yeadon (1990-ii)'s density table, in its column order.
enum Tissue {
  kHeadNeck,
  kShoulders,
  kThorax,
  kAbdomenPelvis,
  kUpperArm,
  kForearm,
  kHand,
  kThigh,
  kLowerLeg,
  kFoot,
  kTissues
};

// kg/m^3, rows in DensitySet order (Dempster, Chandler, Clauser), as the package quotes them.
constexpr double kDensity[3][kTissues] = {
    {1110, 1040, 920, 1010, 1070, 1130, 1160, 1050, 1090, 1100},
    {1056, 853, 853, 853, 1005, 1052, 1080, 1020, 1078, 1091},
    {1070, 1019, 1019, 1019, 1056, 1089, 1109, 1044, 1085, 1084},
};

// The segments, parents first, and their parents.
enum SegmentIndex { kP, kT, kC, kA1, kA2, kB1, kB2, kJ1, kJ2, kK1, kK2, kSegments };
constexpr std::array<const char*, kSegments> kSegmentNames = {"P",  "T",  "C",  "A1", "A2", "B1",
                                                              "B2", "J1", "J2", "K1", "K2"};
constexpr std::array<int, kSegments> kParent = {-1, kP, kT, kC, kA1, kC, kB1, kP, kJ1, kP, kK1};

// p_salto = M p_Yeadon: salto's x (forward) is Yeadon's -y (he points y backward), salto's y
// (left) is Yeadon's x, z is z. M is the rotation by +90 degrees about z.
Eigen::Matrix3d YeadonToSalto() {
  Eigen::Matrix3d M;
  M << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return M;
}
Eigen::Vector3d ToSalto(const Eigen::Vector3d& p_yeadon) {
  return {-p_yeadon.y(), p_yeadon.x(), p_yeadon.z()};
}

std::string Metres(double x) { return fmt::format("{:.4g} m", x); }

// The measurement name closest to `name` (case ignored first: "ls1l" is Ls1L), or "".
std::string Closest(const std::string& name) {
  if (name.size() > 64) return "";  // no measurement name is that long; spare the search
  std::string best;
  size_t best_d = 3;  // suggest only close matches
  for (std::string_view candidate : kMeasurementNames) {
    std::string lower_a = name, lower_b(candidate);
    for (auto& c : lower_a) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (auto& c : lower_b) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const size_t d = lower_a == lower_b ? 0 : detail::EditDistance(name, candidate);
    if (d < best_d) best_d = d, best = std::string(candidate);
  }
  return best;
}

// A limb measurement's counterpart on the other side ("La3L" <-> "Lb3L", "Lj6d" <-> "Lk6d"), or
// "" for a torso measurement.
std::string OtherSide(std::string_view name) {
  std::string other(name);
  switch (name[1]) {
    case 'a':
      other[1] = 'b';
      return other;
    case 'b':
      other[1] = 'a';
      return other;
    case 'j':
      other[1] = 'k';
      return other;
    case 'k':
      other[1] = 'j';
      return other;
    default:
      return "";
  }
}

// The validated measurements, m, after symmetric averaging when asked for.
class Subject {
 public:
  Subject(const Measurements& m, bool symmetric) : raw_(m.values_m), symmetric_(symmetric) {
    for (const auto& entry : m.values_m) {
      const std::string& name = entry.first;
      if (std::find(kMeasurementNames.begin(), kMeasurementNames.end(), name) ==
          kMeasurementNames.end()) {
        const std::string best = Closest(name);
        throw MeasurementError(
            name, "not one of Yeadon's 95 measurements" +
                      (best.empty() ? std::string() : "; did you mean '" + best + "'?"));
      }
    }
    for (std::string_view name : kMeasurementNames)
      if (!m.values_m.count(std::string(name)))
        throw MeasurementError(std::string(name), "missing; all 95 measurements are needed");
    for (std::string_view name : kMeasurementNames) {
      const std::string key(name);
      const double x = m.values_m.at(key);
      if (!std::isfinite(x)) throw MeasurementError(key, "not a finite number");
      if (x < 0)
        throw MeasurementError(
            key, "negative (" + Metres(x) + "); a length, perimeter, width or depth is >= 0");
      if (x > kMaxMetres)
        throw MeasurementError(key, Metres(x) +
                                        ", more than 1000 m: no body measures that "
                                        "(are the values in the unit assumed?)");
      if (x > 0 && x < kMinPositiveMetres)
        throw MeasurementError(key, Metres(x) +
                                        ", below 1e-6 m: no body measures that "
                                        "(are the values in the unit assumed?)");
    }
    for (std::string_view name : kMeasurementNames) {
      const std::string key(name), other = OtherSide(name);
      double x = m.values_m.at(key);
      if (symmetric && !other.empty()) x = 0.5 * (x + m.values_m.at(other));
      values_[key] = x;
    }
  }

  double operator()(const std::string& name) const { return values_.at(name); }

  // "0.335 m" or, for an averaged limb measurement, "0.335 m (the mean of La3L 0.33 m and
  // Lb3L 0.34 m)".
  std::string Shown(const std::string& name) const {
    const std::string other = OtherSide(name);
    if (!symmetric_ || other.empty()) return Metres(values_.at(name));
    return Metres(values_.at(name)) + " (the mean of " + name + " " + Metres(raw_.at(name)) +
           " and " + other + " " + Metres(raw_.at(other)) + ")";
  }

 private:
  const std::map<std::string, double>& raw_;
  bool symmetric_;
  std::map<std::string, double> values_;
};

// Builds the stadia of the levels and the heights of the solids, noting replaced levels.
class Levels {
 public:
  Levels(const Subject& m, bool symmetric, std::vector<std::string>* warnings)
      : m_(m), symmetric_(symmetric), warnings_(warnings) {}

  // A level measured by its perimeter only: a circle of radius p / (2 pi).
  Stadium Circle(const std::string& perimeter) const {
    const double p = m_(perimeter);
    if (!(p > 0))
      throw MeasurementError(perimeter, "0; a level's perimeter must be positive to form a solid");
    return {p / (2 * kPi), 0};
  }

  // A level measured by its perimeter p and its width w (for the heel: its antero-posterior
  // extent, named a depth), p = 4t + 2 pi r and w = 2t + 2r. With r < 0 (p < 2w) or t < 0
  // (p > pi w) no stadium has them, and the package replaces the level by the circle of the same
  // perimeter; r = 0 exactly (p = 2w), a flat stadium, it rejects.
  Stadium PerimeterWidth(const std::string& level, const std::string& perimeter,
                         const std::string& width, const std::string& width_word = "width") const {
    const double p = m_(perimeter), w = m_(width);
    if (!(p > 0))
      throw MeasurementError(perimeter, "0; a level's perimeter must be positive to form a solid");
    const double r = (p - 2 * w) / (2 * kPi - 4);
    const double t = (kPi * w - p) / (2 * kPi - 4);
    if (r == 0)
      throw MeasurementError(
          width, fmt::format("perimeter {} {} and {} {} make level {} a flat stadium (radius 0: "
                             "the perimeter is exactly twice the {}), which has no volume and "
                             "which the yeadon package rejects too",
                             perimeter, m_.Shown(perimeter), width_word, m_.Shown(width), level,
                             width_word));
    if (r < 0 || t < 0) {
      const double radius = p / (2 * kPi);
      warnings_->push_back(fmt::format(
          "{}: perimeter {} ({}) and {} {} ({}) form no stadium (perimeter / {} = {:.4g}, "
          "outside (2, pi]); replaced by the circle of that perimeter (radius {}), as the yeadon "
          "package does{}",
          level, Metres(p), perimeter, width_word, Metres(w), width, width_word,
          w > 0 ? p / w : std::numeric_limits<double>::infinity(), Metres(radius),
          Averaged(level)));
      return {radius, 0};
    }
    return {r, t};
  }

  // The level Ls4, measured by its depth d = 2r and width w = 2t + 2r. With d > w (t < 0) no
  // stadium has them, and the package replaces the level by the circle of diameter w.
  Stadium DepthWidth(const std::string& level, const std::string& depth,
                     const std::string& width) const {
    const double d = m_(depth), w = m_(width);
    if (!(d > 0))
      throw MeasurementError(depth, "0; the depth of level " + level +
                                        " is its stadium's diameter and must be positive");
    if (!(w > 0))
      throw MeasurementError(width, "0; the width of level " + level + " must be positive");
    const double r = d / 2, t = (w - d) / 2;
    if (t < 0) {
      warnings_->push_back(fmt::format(
          "{}: depth {} ({}) exceeds width {} ({}), so no stadium has them; replaced by the "
          "circle of diameter the width (radius {}), as the yeadon package does",
          level, Metres(d), depth, Metres(w), width, Metres(w / 2)));
      return {w / 2, 0};
    }
    return {r, t};
  }

  // The height of `solid` between the levels at lengths `upper` and `lower` (measured from the
  // same level), > 0; the upper length is the measurement blamed.
  double Rise(const std::string& solid, const std::string& upper, const std::string& lower) const {
    const double h = m_(upper) - m_(lower);
    if (!(h > 0))
      throw MeasurementError(
          upper, fmt::format("{} is not above {} {}: solid {} between the two levels would have "
                             "height {}; the lengths to successive levels must increase",
                             m_.Shown(upper), lower, m_.Shown(lower), solid, Metres(h)));
    return h;
  }
  // The height of `solid`, a length measured from the level where it starts, > 0.
  double Length(const std::string& solid, const std::string& length) const {
    const double h = m_(length);
    if (!(h > 0))
      throw MeasurementError(length, "0; it is the height of solid " + solid + " and must be > 0");
    return h;
  }
  // The heights of the two solids between the levels at lengths `lower` and `upper` with the
  // level `middle` midway between them: (upper + lower) / 2 - lower and upper - (upper + lower)
  // / 2, as the package computes them, both > 0.
  std::array<double, 2> Halves(const std::string& solid_below, const std::string& solid_above,
                               const std::string& upper, const std::string& lower,
                               const std::string& middle) const {
    Rise(solid_below + " and " + solid_above, upper, lower);
    const double mid = (m_(upper) + m_(lower)) * 0.5;
    const std::array<double, 2> h = {mid - m_(lower), m_(upper) - mid};
    if (!(h[0] > 0 && h[1] > 0))
      throw MeasurementError(upper, fmt::format("{} is so close to {} {} that the level {} midway "
                                                "between them coincides with one of them",
                                                m_.Shown(upper), lower, m_.Shown(lower), middle));
    return h;
  }

  std::string Shown(const std::string& name) const { return m_.Shown(name); }
  double operator()(const std::string& name) const { return m_(name); }

 private:
  std::string Averaged(const std::string& level) const {
    return symmetric_ && !OtherSide(level).empty()
               ? " (both measurements are means of the left and right sides)"
               : "";
  }
  const Subject& m_;
  bool symmetric_;
  std::vector<std::string>* warnings_;
};

// One solid before it is placed in salto's axes: in its Yeadon segment frame, its frame F is
// translated along z by `z_F` and turned by 90 degrees about z when `antero_posterior` (the
// heel's stadium, whose long axis points forward).
struct SolidPlan {
  std::string name;
  int segment;
  Tissue tissue;
  std::variant<StadiumSolid, SemiEllipsoid> shape;
  double z_F;
  bool antero_posterior = false;
};

// Solids stacked along a segment's z from its origin: upward (torso) or downward (limbs, which
// hang at zero posture; the package builds them toward -z, so a solid's F origin is at its distal
// end and its bottom stadium is the distal level). length() is the distance from the segment's
// origin to its far end.
class Stack {
 public:
  Stack(std::vector<SolidPlan>* plans, int segment, bool upward)
      : plans_(plans), segment_(segment), upward_(upward) {}
  void Add(std::string name, Tissue tissue, const Stadium& proximal, const Stadium& distal,
           double height, bool antero_posterior = false) {
    SolidPlan plan{std::move(name), segment_, tissue, StadiumSolid{}, 0, antero_posterior};
    if (upward_) {
      plan.shape = StadiumSolid{proximal, distal, height};
      plan.z_F = length_;
      length_ += height;
    } else {
      plan.shape = StadiumSolid{distal, proximal, height};
      length_ += height;
      plan.z_F = -length_;
    }
    plans_->push_back(std::move(plan));
  }
  void AddHeadTop(std::string name, Tissue tissue, const SemiEllipsoid& shape) {
    assert(upward_);
    plans_->push_back({std::move(name), segment_, tissue, shape, length_});
    length_ += shape.height;
  }
  double length() const { return length_; }

 private:
  std::vector<SolidPlan>* plans_;
  int segment_;
  bool upward_;
  double length_ = 0;
};

// What the joint placement needs from the torso.
struct TorsoGeometry {
  Stadium hip;                 // Ls0
  Stadium shoulder;            // Ls4
  double pelvis_length = 0;    // s0 + s1: where T starts in P
  double thorax_length = 0;    // s2: where C starts in T
  double shoulder_height = 0;  // s3: the shoulders' height in C
};

TorsoGeometry PlanTorso(const Levels& L, std::vector<SolidPlan>* plans) {
  const Stadium Ls0 = L.PerimeterWidth("Ls0", "Ls0p", "Ls0w");
  const Stadium Ls1 = L.PerimeterWidth("Ls1", "Ls1p", "Ls1w");
  const Stadium Ls2 = L.PerimeterWidth("Ls2", "Ls2p", "Ls2w");
  const Stadium Ls3 = L.PerimeterWidth("Ls3", "Ls3p", "Ls3w");
  const Stadium Ls4 = L.DepthWidth("Ls4", "Ls4d", "Ls4w");
  const double Ls4_width = 2 * (Ls4.r + Ls4.t);
  const double acromion_r = kAcromionRadiusRatio * Ls4.r;
  const Stadium Ls5_acromion{acromion_r, Ls4_width / 2 - acromion_r};  // t >= 0.43 r(Ls4) > 0
  const Stadium Ls5_neck = L.Circle("Ls5p");
  const Stadium Ls6 = L.Circle("Ls6p");
  const Stadium Ls7 = L.Circle("Ls7p");

  TorsoGeometry g;
  g.hip = Ls0;
  g.shoulder = Ls4;
  Stack P(plans, kP, true);
  P.Add("s0", kAbdomenPelvis, Ls0, Ls1, L.Length("s0", "Ls1L"));
  P.Add("s1", kAbdomenPelvis, Ls1, Ls2, L.Rise("s1", "Ls2L", "Ls1L"));
  g.pelvis_length = P.length();
  Stack T(plans, kT, true);
  T.Add("s2", kThorax, Ls2, Ls3, L.Rise("s2", "Ls3L", "Ls2L"));
  g.thorax_length = T.length();
  Stack C(plans, kC, true);
  C.Add("s3", kThorax, Ls3, Ls4, L.Rise("s3", "Ls4L", "Ls3L"));
  g.shoulder_height = C.length();
  C.Add("s4", kShoulders, Ls4, Ls5_acromion, L.Rise("s4", "Ls5L", "Ls4L"));
  // levels 6 to 8 are measured from the acromion Ls5; the neck starts there with its own circle
  C.Add("s5", kHeadNeck, Ls5_neck, Ls6, L.Length("s5", "Ls6L"));
  C.Add("s6", kHeadNeck, Ls6, Ls7, L.Rise("s6", "Ls7L", "Ls6L"));
  C.AddHeadTop("s7", kHeadNeck, SemiEllipsoid{Ls7.r, L.Rise("s7", "Ls8L", "Ls7L")});
  return g;
}

// The arm of side 'a' (left) or 'b' (right), from its own measurements. (The package builds its
// right arm's solids from the left arm's stadia, which is right only when the sides are
// averaged; here each arm has its own.) Returns the upper arm's length (shoulder to elbow).
double PlanArm(const Levels& L, char side, std::vector<SolidPlan>* plans) {
  const std::string n = std::string("L") + side;  // "La" or "Lb"
  const std::string s(1, side);
  std::array<Stadium, 8> level;
  for (int i = 0; i <= 3; ++i) level[i] = L.Circle(n + std::to_string(i) + "p");
  for (int i = 4; i <= 7; ++i)
    level[i] = L.PerimeterWidth(n + std::to_string(i), n + std::to_string(i) + "p",
                                n + std::to_string(i) + "w");
  // La1 is at half of La2L; La2L-La4L are measured from the shoulder, La5L-La7L from the wrist
  const double L2 = L.Length(s + "0 and " + s + "1", n + "2L");
  const std::array<double, 7> h = {L2 * 0.5,
                                   L2 - L2 * 0.5,
                                   L.Rise(s + "2", n + "3L", n + "2L"),
                                   L.Rise(s + "3", n + "4L", n + "3L"),
                                   L.Length(s + "4", n + "5L"),
                                   L.Rise(s + "5", n + "6L", n + "5L"),
                                   L.Rise(s + "6", n + "7L", n + "6L")};
  constexpr std::array<Tissue, 7> tissue = {kUpperArm, kUpperArm, kForearm, kForearm,
                                            kHand,     kHand,     kHand};
  Stack upper(plans, side == 'a' ? kA1 : kB1, false);
  Stack lower(plans, side == 'a' ? kA2 : kB2, false);
  for (int i = 0; i < 7; ++i)
    (i < 2 ? upper : lower).Add(s + std::to_string(i), tissue[i], level[i], level[i + 1], h[i]);
  return upper.length();
}

// The leg of side 'j' (left) or 'k' (right). Lj0 is the circle with the perimeter pi sqrt(r w)
// of the Ls0 stadium; Lj6, the heel, is a stadium aligned antero-posteriorly, its "depth" Lj6d
// the stadium's long extent. Returns the thigh's length (hip to knee).
double PlanLeg(const Levels& L, char side, const Stadium& Ls0, std::vector<SolidPlan>* plans) {
  const std::string n = std::string("L") + side;  // "Lj" or "Lk"
  const std::string s(1, side);
  std::array<Stadium, 10> level;
  const double Ls0_width = 2 * (Ls0.r + Ls0.t);
  const double Lj0p = kPi * std::sqrt(Ls0.r * Ls0_width);
  level[0] = Stadium{Lj0p / (2 * kPi), 0};
  for (int i : {1, 2, 3, 4, 5, 7}) level[i] = L.Circle(n + std::to_string(i) + "p");
  level[6] = L.PerimeterWidth(n + "6", n + "6p", n + "6d", "antero-posterior length");
  level[8] = L.PerimeterWidth(n + "8", n + "8p", n + "8w");
  level[9] = L.PerimeterWidth(n + "9", n + "9p", n + "9w");
  // Lj2 is midway between Lj1 and Lj3, Lj7 midway between Lj6 and Lj8; Lj1L-Lj5L are measured
  // from the hip, Lj6L-Lj9L from the ankle
  const auto thigh_halves = L.Halves(s + "1", s + "2", n + "3L", n + "1L", n + "2L");
  const auto foot_halves = L.Halves(s + "6", s + "7", n + "8L", n + "6L", n + "7L");
  const std::array<double, 9> h = {L.Length(s + "0", n + "1L"),
                                   thigh_halves[0],
                                   thigh_halves[1],
                                   L.Rise(s + "3", n + "4L", n + "3L"),
                                   L.Rise(s + "4", n + "5L", n + "4L"),
                                   L.Length(s + "5", n + "6L"),
                                   foot_halves[0],
                                   foot_halves[1],
                                   L.Rise(s + "8", n + "9L", n + "8L")};
  constexpr std::array<Tissue, 9> tissue = {kThigh, kThigh, kThigh, kLowerLeg, kLowerLeg,
                                            kFoot,  kFoot,  kFoot,  kFoot};
  Stack thigh(plans, side == 'j' ? kJ1 : kK1, false);
  Stack shank(plans, side == 'j' ? kJ2 : kK2, false);
  for (int i = 0; i < 9; ++i) {
    const bool heel = i == 5 || i == 6;  // the two solids that end at the heel level
    (i < 3 ? thigh : shank)
        .Add(s + std::to_string(i), tissue[i], level[i], level[i + 1], h[i], heel);
  }
  return thigh.length();
}

// Sums the placed solids of each segment into its mass, centre of mass and inertia.
void SumSegments(const std::vector<PlacedSolid>& solids, std::vector<SegmentSpec>* segments) {
  std::vector<std::vector<SolidMassProperties>> parts(segments->size());
  for (const PlacedSolid& solid : solids)
    parts[solid.segment].push_back(MassPropertiesInSegment(solid));
  for (size_t k = 0; k < segments->size(); ++k) {
    SegmentSpec& seg = (*segments)[k];
    double mass = 0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    for (const auto& p : parts[k]) {
      mass += p.mass;
      first += p.mass * p.p_SoCm_S;
    }
    assert(mass > 0);
    const Eigen::Vector3d com = first / mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const auto& p : parts[k]) {
      const Eigen::Vector3d d = p.p_SoCm_S - com;
      I += p.I_Cm_S + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    seg.mass = mass;
    seg.p_SoScm_S = com;
    seg.I_Scm_S = 0.5 * (I + I.transpose());
  }
}

}  // namespace

const std::array<std::string_view, 95>& MeasurementNames() { return kMeasurementNames; }
const std::array<std::string_view, 21>& ConfigurationNames() { return kConfigurationNames; }

Body Build(const Measurements& measurements, const Options& options) {
  const int set = static_cast<int>(options.density);
  if (set < 0 || set > 2)
    throw std::invalid_argument("yeadon::Options::density is not one of the three DensitySets");
  if (options.mass_kg &&
      !(std::isfinite(*options.mass_kg) && *options.mass_kg > 0 && *options.mass_kg <= kMaxMassKg))
    throw std::invalid_argument(fmt::format(
        "yeadon::Options::mass_kg is {} kg; it must be a number in (0, 1e4]", *options.mass_kg));
  const Subject subject(measurements, options.symmetric);
  if (!options.mass_kg && measurements.total_mass_kg) {
    const double m = *measurements.total_mass_kg;
    if (!(std::isfinite(m) && m > 0 && m <= kMaxMassKg))
      throw MeasurementError("totalmass",
                             fmt::format("{} kg; a measured mass must be a number in (0, 1e4] "
                                         "(leave it out when there is none)",
                                         m));
  }

  Body body;
  const Levels levels(subject, options.symmetric, &body.warnings);
  std::vector<SolidPlan> plans;
  const TorsoGeometry torso = PlanTorso(levels, &plans);
  const double upper_arm_a = PlanArm(levels, 'a', &plans);
  const double upper_arm_b = PlanArm(levels, 'b', &plans);
  const double thigh_j = PlanLeg(levels, 'j', torso.hip, &plans);
  const double thigh_k = PlanLeg(levels, 'k', torso.hip, &plans);

  // densities: the set's, scaled per model (the package multiplies a table shared by every
  // later model in place) by measured / model mass when a mass is given
  const double* density = kDensity[set];
  double scale = 1;
  const std::optional<double> target =
      options.mass_kg ? options.mass_kg : measurements.total_mass_kg;
  if (target) {
    double model_mass = 0;
    for (const SolidPlan& plan : plans)
      model_mass += density[plan.tissue] * ShapeInertia(plan.shape).volume;
    scale = *target / model_mass;
  }

  // the solids in salto's axes: F's orientation in S is M R_YF with R_YF = I, or Rz(90 deg) = M
  // for the heel's solids; F's origin stays on the segment's z axis
  const Eigen::Matrix3d M = YeadonToSalto();
  for (SolidPlan& plan : plans) {
    PlacedSolid solid;
    solid.name = plan.name;
    solid.segment = plan.segment;
    solid.R_SF = plan.antero_posterior ? Eigen::Matrix3d(M * M) : M;
    solid.p_SoFo_S = Eigen::Vector3d(0, 0, plan.z_F);
    solid.shape = std::move(plan.shape);
    solid.density = density[plan.tissue] * scale;
    body.solids.push_back(std::move(solid));
  }

  // the segments and their joints; joint centres where the package's code puts them
  body.segments.resize(kSegments);
  for (int k = 0; k < kSegments; ++k) {
    body.segments[k].name = kSegmentNames[k];
    body.segments[k].parent = kParent[k] < 0 ? "" : kSegmentNames[kParent[k]];
  }
  // Yeadon's body-fixed x, y and z as salto axes: M e_x, M e_y, M e_z
  const Eigen::Vector3d kYeadonX(0, 1, 0), kYeadonY(-1, 0, 0), kYeadonZ(0, 0, 1);
  auto joint = [&](int k, const Eigen::Vector3d& p_yeadon,
                   std::vector<CoordinateSpec> coordinates) {
    body.segments[k].p_PoSo_P = ToSalto(p_yeadon);
    body.segments[k].coordinates = std::move(coordinates);
  };
  const double shoulder_x = (torso.shoulder.r + torso.shoulder.t);  // w(Ls4) / 2
  const double hip_x = (torso.hip.r + torso.hip.t) / 2;             // w(Ls0) / 4
  joint(kT, {0, 0, torso.pelvis_length},
        {{"PTsagittalFlexion", kYeadonX}, {"PTbending", kYeadonY}});
  joint(kC, {0, 0, torso.thorax_length},
        {{"TCsagittalSpinalFlexion", kYeadonX}, {"TCspinalTorsion", kYeadonZ}});
  // the package's right arm turns by the same Euler angles as the left, without extra signs:
  // CB1abduction > 0 takes the right arm out to the right as CA1adduction < 0 takes the left arm
  // out to the left
  joint(kA1, {shoulder_x, 0, torso.shoulder_height},
        {{"CA1extension", kYeadonX}, {"CA1adduction", kYeadonY}, {"CA1rotation", kYeadonZ}});
  joint(kA2, {0, 0, -upper_arm_a}, {{"A1A2extension", kYeadonX}});
  joint(kB1, {-shoulder_x, 0, torso.shoulder_height},
        {{"CB1extension", kYeadonX}, {"CB1abduction", kYeadonY}, {"CB1rotation", kYeadonZ}});
  joint(kB2, {0, 0, -upper_arm_b}, {{"B1B2extension", kYeadonX}});
  joint(kJ1, {hip_x, 0, 0}, {{"PJ1extension", kYeadonX}, {"PJ1adduction", kYeadonY}});
  joint(kJ2, {0, 0, -thigh_j}, {{"J1J2flexion", kYeadonX}});
  joint(kK1, {-hip_x, 0, 0}, {{"PK1extension", kYeadonX}, {"PK1abduction", kYeadonY}});
  joint(kK2, {0, 0, -thigh_k}, {{"K1K2flexion", kYeadonX}});
  SumSegments(body.solids, &body.segments);
  return body;
}

}  // namespace salto::yeadon
