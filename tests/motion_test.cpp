#include "salto/motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include "salto/simulate.hpp"

namespace salto {
namespace {

// Central differences with step h have error h^2 f'''/6; with h = 1e-6 and rates of order 10
// rad/s that is ~1e-11, and rounding adds ~eps/h ~ 1e-10.
constexpr double kFdStep = 1e-6;
constexpr double kFdTolerance = 1e-8;

BodyModel TwoSegments() {
  SegmentSpec root, arm;
  root.name = "trunk";
  root.mass = 60;
  root.I_Scm_S = Eigen::Vector3d(10, 9, 1).asDiagonal();
  arm.name = "arm";
  arm.parent = "trunk";
  arm.mass = 4;
  arm.I_Scm_S = Eigen::Vector3d(0.1, 0.1, 0.01).asDiagonal();
  arm.coordinates = {{"a", {1, 0, 0}}, {"b", {0, 1, 0}}};
  return BodyModel::Build({root, arm});
}

CoordinateMotionSpec Moves(const std::string& c, double start, std::vector<Move> moves) {
  CoordinateMotionSpec s;
  s.coordinate = c;
  s.start = start;
  s.moves = std::move(moves);
  return s;
}

TEST(Motion, ProfilesHitTheirClosedForms) {
  const BodyModel body = TwoSegments();
  const Motion m = Motion::Build(
      body,
      {Moves("a", 1.0, {{0.1, 0.4, 3.0, Profile::kCosine}, {0.6, 0.2, 2.0, Profile::kQuintic}}),
       Moves("b", 0.0, {{0.0, 0.5, 1.0, Profile::kLinear}})});
  double q[2], v[2];
  m.Evaluate(0.05, q, v);
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  EXPECT_DOUBLE_EQ(v[0], 0.0);
  m.Evaluate(0.3, q, v);  // half way through the cosine: half the span, peak rate pi/2 span/T
  EXPECT_NEAR(q[0], 2.0, 1e-15);
  EXPECT_NEAR(v[0], std::numbers::pi / 2 * 2.0 / 0.4, 1e-13);
  EXPECT_NEAR(q[1], 0.6, 1e-15);
  EXPECT_NEAR(v[1], 2.0, 1e-15);
  m.Evaluate(0.7, q, v);  // half way through the quintic: rate 15/8 span/T
  EXPECT_NEAR(q[0], 2.5, 1e-15);
  EXPECT_NEAR(v[0], 15.0 / 8 * -1.0 / 0.2, 1e-13);
  m.Evaluate(0.9, q, v);
  EXPECT_DOUBLE_EQ(q[0], 2.0);
  EXPECT_DOUBLE_EQ(v[0], 0.0);
}

// A move evaluated at many times at once gives the bits of one time at a time, for every
// profile, before, inside and after the move.
TEST(Motion, MoveAtManyTimesIsTheMoveAtEach) {
  for (Profile profile : {Profile::kCosine, Profile::kQuintic, Profile::kLinear}) {
    const MovePiece piece{0.3, 0.25, 0.5, -1.2, profile};
    std::vector<double> t;
    for (int i = 0; i <= 16; ++i) t.push_back(0.25 + 0.35 * i / 16);
    std::vector<double> q(t.size()), qdot(t.size()), f(t.size()), df(t.size());
    piece.Evaluate(t.data(), static_cast<int>(t.size()), q.data(), qdot.data());
    piece.Progress(t.data(), static_cast<int>(t.size()), f.data(), df.data());
    for (size_t i = 0; i < t.size(); ++i) {
      double q1, qdot1, f1, df1;
      piece.Evaluate(t[i], &q1, &qdot1);
      piece.Progress(t[i], &f1, &df1);
      EXPECT_EQ(q[i], q1) << t[i];
      EXPECT_EQ(qdot[i], qdot1) << t[i];
      EXPECT_EQ(f[i], f1) << t[i];
      EXPECT_EQ(df[i], df1) << t[i];
    }
  }
}

TEST(Motion, RateIsTheDerivativeOfTheAngle) {
  const BodyModel body = TwoSegments();
  const Motion m = Motion::Build(
      body,
      {Moves("a", 1.0, {{0.1, 0.4, 3.0, Profile::kCosine}, {0.6, 0.2, -2.0, Profile::kQuintic}}),
       Moves("b", 0.5, {{0.0, 0.5, 1.0, Profile::kLinear}})});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    const double t = u(rng);
    double qp[2], qm[2], q[2], v[2], dummy[2];
    m.Evaluate(t, q, v);
    m.Evaluate(t + kFdStep, qp, dummy);
    m.Evaluate(t - kFdStep, qm, dummy);
    for (int i = 0; i < 2; ++i) {
      if (std::abs(t - 0.5) < 2 * kFdStep) continue;  // the linear move's corner
      EXPECT_NEAR(v[i], (qp[i] - qm[i]) / (2 * kFdStep), kFdTolerance) << "t = " << t;
    }
  }
}

TEST(Motion, OneSidedLimitsAtTheCornersOfALinearMove) {
  const BodyModel body = TwoSegments();
  const Motion m = Motion::Build(body, {Moves("a", 0.0, {{0.2, 0.5, 1.0, Profile::kLinear}})});
  double q[2], v[2];
  m.Evaluate(0.2, q, v, Motion::Side::kLeft);
  EXPECT_EQ(v[0], 0.0);
  m.Evaluate(0.2, q, v, Motion::Side::kRight);
  EXPECT_DOUBLE_EQ(v[0], 2.0);
  m.Evaluate(0.7, q, v, Motion::Side::kLeft);
  EXPECT_DOUBLE_EQ(v[0], 2.0);
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  m.Evaluate(0.7, q, v, Motion::Side::kRight);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(m.Breakpoints(0, 1), (std::vector<double>{0.2, 0.7}));
  EXPECT_TRUE(m.MovesDuring(0, 0.6, 0.8));
  EXPECT_FALSE(m.MovesDuring(0, 0.7, 0.8));
  EXPECT_FALSE(m.MovesDuring(1, 0.0, 1.0));
}

TEST(Motion, RejectsBadMoves) {
  const BodyModel body = TwoSegments();
  auto expect = [&](std::vector<CoordinateMotionSpec> specs, int entry, int move,
                    const std::string& field) {
    try {
      Motion::Build(body, specs);
      FAIL() << "accepted; expected an error on " << field;
    } catch (const MotionError& e) {
      EXPECT_EQ(e.entry(), entry);
      EXPECT_EQ(e.move(), move);
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  expect({Moves("a", 0, {{0.0, 0.5, 1}, {0.4, 0.2, 0}})}, 0, 1, "at");  // overlap
  expect({Moves("a", 0, {{0.0, -0.5, 1}})}, 0, 0, "duration");          // negative
  expect({Moves("a", 0, {{0.0, 0.0, 1}})}, 0, 0, "duration");           // zero
  expect({Moves("a", 0, {{0.0, 0.5, NAN}})}, 0, 0, "to");               // NaN
  expect({Moves("zz", 0, {})}, 0, -1, "coordinate");                    // unknown
  expect({Moves("a", 0, {}), Moves("a", 1, {})}, 1, -1, "coordinate");  // twice
  expect({Moves("b", INFINITY, {})}, 0, -1, "start");
  CoordinateMotionSpec s;
  s.coordinate = "a";
  s.sampled = true;
  s.samples = {{0.0, 0.2, 0.1}, {0, 1, 2}};
  expect({s}, 0, -1, "samples");  // not increasing
  s.samples = {{0.0}, {0}};
  expect({s}, 0, -1, "samples");  // too few
}

// A not-a-knot cubic spline reproduces any cubic polynomial exactly, so measured angles taken
// from a cubic must come back with their exact value and derivative (to rounding).
// Between consecutive breakpoints, the move spanning the interval evaluates exactly as the
// motion does there, one-sided rates at the ends included; not moving or measured: no piece.
TEST(Motion, TheMoveDuringAnIntervalIsTheMotionThere) {
  const BodyModel body = TwoSegments();
  CoordinateMotionSpec measured;
  measured.coordinate = "b";
  measured.sampled = true;
  measured.samples = {{0.2, 0.5, 0.9}, {0.0, 0.4, 0.1}};
  const Motion m = Motion::Build(body, {Moves("a", 0.3,
                                              {{0.1, 0.3, 1.0, Profile::kCosine},
                                               {0.4, 0.2, -0.5, Profile::kLinear},
                                               {0.8, 0.4, 0.2, Profile::kQuintic}}),
                                        measured});
  std::vector<double> b = m.Breakpoints(0, 1.5);
  b.insert(b.begin(), 0.0);
  b.push_back(1.5);
  int pieces = 0;
  for (size_t k = 0; k + 1 < b.size(); ++k) {
    const double t0 = b[k], t1 = b[k + 1];
    const std::optional<MovePiece> piece = m.MoveDuring(0, t0, t1);
    EXPECT_EQ(piece.has_value(), m.MovesDuring(0, t0, t1)) << t0;
    EXPECT_FALSE(m.MoveDuring(1, t0, t1));  // measured angles
    if (!piece) continue;
    ++pieces;
    for (double f : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const double t = t0 + f * (t1 - t0);
      double q[2], v[2], pq, pv;
      m.Evaluate(t, q, v, f == 1.0 ? Motion::Side::kLeft : Motion::Side::kRight);
      piece->Evaluate(t, &pq, &pv);
      EXPECT_EQ(pq, q[0]) << t;
      EXPECT_EQ(pv, v[0]) << t;
    }
  }
  EXPECT_EQ(pieces, 5);  // three moves, two of them split by the ends of the table
}

TEST(Motion, MeasuredAnglesReproduceACubicExactly) {
  const BodyModel body = TwoSegments();
  auto f = [](double t) { return 0.3 - 1.2 * t + 2.5 * t * t - 0.7 * t * t * t; };
  auto df = [](double t) { return -1.2 + 5.0 * t - 2.1 * t * t; };
  CoordinateMotionSpec s;
  s.coordinate = "b";
  s.sampled = true;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> gap(0.02, 0.1);
  for (double t = 0.1; t < 1.5; t += gap(rng)) {
    s.samples.t.push_back(t);
    s.samples.angle.push_back(f(t));
  }
  const Motion m = Motion::Build(body, {s});
  const double t0 = s.samples.t.front(), t1 = s.samples.t.back();
  for (double t = t0; t <= t1; t += 0.0137) {
    double q[2], v[2];
    m.Evaluate(t, q, v);
    EXPECT_NEAR(q[1], f(t), 1e-12) << t;
    EXPECT_NEAR(v[1], df(t), 1e-11) << t;
  }
  double q[2], v[2];
  m.Evaluate(t0 - 0.05, q, v);  // holds outside the table
  EXPECT_NEAR(q[1], f(t0), 1e-15);
  EXPECT_EQ(v[1], 0.0);
  m.Evaluate(t1, q, v, Motion::Side::kLeft);
  EXPECT_NEAR(v[1], df(t1), 1e-11);
  EXPECT_EQ(m.Breakpoints(0, 2), (std::vector<double>{t0, t1}));
}

// Between two knots a measured coordinate follows one cubic: the piece of each span between
// knots and breakpoints is the table's spline there, to rounding (the piece is the Hermite cubic
// in powers of the time from its knot: kPieceTolerance, a few ulps of angles and rates of order
// one), and a constant outside the table; a coordinate with moves has no piece.
constexpr double kPieceTolerance = 1e-14;
TEST(Motion, TheSampledPieceOfASpanIsTheSplineThere) {
  const BodyModel body = TwoSegments();
  CoordinateMotionSpec s;
  s.coordinate = "b";
  s.sampled = true;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> gap(0.02, 0.1), angle(-1, 1);
  for (double t = 0.1; t < 1.2; t += gap(rng)) {
    s.samples.t.push_back(t);
    s.samples.angle.push_back(angle(rng));
  }
  const Motion m = Motion::Build(body, {Moves("a", 0.0, {{0.3, 0.4, 1.0, Profile::kCosine}}), s});
  EXPECT_FALSE(m.SampledPieceDuring(0, 0.3, 0.4));
  std::vector<double> b = m.Knots(0, 1.5), stops = m.Breakpoints(0, 1.5);
  b.insert(b.end(), stops.begin(), stops.end());
  b.push_back(0.0);
  b.push_back(1.5);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());  // the tables' ends are both
  ASSERT_GT(b.size(), 12u);
  for (size_t k = 0; k + 1 < b.size(); ++k) {
    const std::optional<CubicPiece> piece = m.SampledPieceDuring(1, b[k], b[k + 1]);
    ASSERT_TRUE(piece);
    for (double f : {0.0, 0.3, 0.8, 1.0}) {
      const double t = b[k] + f * (b[k + 1] - b[k]);
      double q[2], v[2], pq, pv;
      m.Evaluate(t, q, v, f == 1.0 ? Motion::Side::kLeft : Motion::Side::kRight);
      piece->Evaluate(t, &pq, &pv);
      EXPECT_NEAR(pq, q[1], kPieceTolerance) << t;
      // the rate outside the table is zero; the piece there is the constant end value
      EXPECT_NEAR(pv, v[1], kPieceTolerance * 100) << t;
    }
  }
}

// A spline through samples of a smooth function converges at fourth order in the spacing.
TEST(Motion, MeasuredAnglesConvergeAtFourthOrder) {
  const BodyModel body = TwoSegments();
  auto error = [&](int n) {
    CoordinateMotionSpec s;
    s.coordinate = "a";
    s.sampled = true;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      s.samples.t.push_back(t);
      s.samples.angle.push_back(std::sin(3 * t));
    }
    const Motion m = Motion::Build(body, {s});
    double worst = 0;
    for (double t = 0; t <= 1; t += 1e-3) {
      double q[2], v[2];
      m.Evaluate(t, q, v);
      worst = std::max(worst, std::abs(q[0] - std::sin(3 * t)));
    }
    return worst;
  };
  const double order = std::log2(error(20) / error(40));
  EXPECT_GT(order, 3.7);
  EXPECT_LT(order, 4.5);
}

// The shortest gap between consecutive times of {t0, stops..., t1}.
double ShortestGap(double t0, const std::vector<double>& stops, double t1) {
  double gap = INFINITY, last = t0;
  for (double t : stops) {
    gap = std::min(gap, t - last);
    last = t;
  }
  return std::min(gap, t1 - last);
}

// Decimal times are not exact in binary; stops a few ulps apart are one stop. 1e-12 s is far
// above the merge tolerance (8 ulps, 1.8e-15 s near 1 s) and far below any real stage.
constexpr double kShortestStage = 1e-12;

TEST(Motion, StopsAFewUlpsApartAreOne) {
  ASSERT_NE(0.1 + 0.2, 0.3);    // 0.30000000000000004
  ASSERT_LT(0.3 + 0.58, 0.88);  // 0.8799999999999999
  const BodyModel body = TwoSegments();
  // a ends one ulp before a flight of 0.88 s; b's first move ends one ulp after 0.3 s, where a
  // and b's second move start (moves of one coordinate may meet within the tolerance)
  const Motion m = Motion::Build(
      body,
      {Moves("a", 0, {{0.3, 0.58, 1.0}}),
       Moves("b", 0, {{0.1, 0.2, 0.5, Profile::kLinear}, {0.3, 0.2, 0.0, Profile::kLinear}})});
  const std::vector<double> stops = m.Breakpoints(0, 0.88);
  EXPECT_EQ(stops, (std::vector<double>{0.1, 0.3, 0.5}));
  EXPECT_GT(ShortestGap(0, stops, 0.88), kShortestStage);
  // within one stage nothing is merged away, and the ends are never stops
  EXPECT_EQ(m.Breakpoints(0.1, 0.5), (std::vector<double>{0.3}));
  EXPECT_EQ(m.Breakpoints(0.3, 0.5), (std::vector<double>{}));
  EXPECT_EQ(m.Breakpoints(0.3000000001, 0.88), (std::vector<double>{0.5}));
  // b is continuous where its moves meet, and the one-sided rates at the merged stop are those
  // of the moves before and after it, whichever of the two times is asked
  for (double t : {0.3, 0.1 + 0.2}) {
    double q_left[2], v_left[2], q_right[2], v_right[2];
    m.Evaluate(t, q_left, v_left, Motion::Side::kLeft);
    m.Evaluate(t, q_right, v_right, Motion::Side::kRight);
    EXPECT_NEAR(q_left[1], 0.5, 1e-15) << t;
    EXPECT_NEAR(q_right[1], 0.5, 1e-15) << t;
    EXPECT_NEAR(v_left[1], 2.5, 1e-14) << t;
    EXPECT_NEAR(v_right[1], -2.5, 1e-14) << t;
  }
  // a move that ends one ulp into an interval does not move during it
  const Motion first = Motion::Build(body, {Moves("b", 0, {{0.1, 0.2, 0.5, Profile::kLinear}})});
  EXPECT_TRUE(first.MovesDuring(1, 0.0, 0.3));
  EXPECT_FALSE(first.MovesDuring(1, 0.3, 0.5));
  double q[2], v[2];
  first.Evaluate(0.3, q, v, Motion::Side::kRight);
  EXPECT_EQ(q[1], 0.5);
  EXPECT_EQ(v[1], 0.0);
  // moves a little more than the tolerance apart still overlap
  EXPECT_THROW(Motion::Build(body, {Moves("b", 0, {{0.1, 0.2, 0.5}, {0.3 - 1e-14, 0.2, 0.0}})}),
               MotionError);
}

TEST(Motion, KnotsAFewUlpsFromTheEndsAreNotKnots) {
  const BodyModel body = TwoSegments();
  CoordinateMotionSpec s;
  s.coordinate = "b";
  s.sampled = true;
  double t = 0;
  for (int i = 0; i <= 10; ++i, t += 0.1) {  // 0.30000000000000004, ..., 0.9999999999999999
    s.samples.t.push_back(t);
    s.samples.angle.push_back(std::sin(t));
  }
  ASSERT_NE(s.samples.t[3], 0.3);
  ASSERT_NE(s.samples.t[10], 1.0);
  const Motion m = Motion::Build(body, {s});
  EXPECT_EQ(m.Breakpoints(0, 1.0), (std::vector<double>{}));  // the table ends at 1 - 1 ulp
  const std::vector<double> knots = m.Knots(0.3, 0.7);
  EXPECT_EQ(knots, (std::vector<double>{s.samples.t[4], s.samples.t[5], s.samples.t[6]}));
  EXPECT_GT(ShortestGap(0.3, knots, 0.7), kShortestStage);
  EXPECT_GT(ShortestGap(0, m.Knots(0, 1.0), 1.0), kShortestStage);
}

// The same dive with the decimal times nudged so that they meet exactly: the merged stops give
// the same stages, and the same result to rounding.
TEST(Motion, MergedStopsLeaveTheSimulationUnchanged) {
  constexpr double kSameResult = 1e-12;  // the dives differ by one-ulp shifts of move times
  auto dive = [](double a_at, double b_second_at) {
    BodyModel body = TwoSegments();
    Motion motion = Motion::Build(
        body,
        {Moves("a", 0, {{a_at, 0.58, 1.2}}),
         Moves("b", 0,
               {{0.1, 0.2, 0.5, Profile::kLinear}, {b_second_at, 0.2, -0.3, Profile::kLinear}})});
    return Dive{"decimal", std::move(body), std::move(motion), Eigen::Vector3d(2, 40, 5), 0.88, {}};
  };
  ASSERT_EQ(0.88 - 0.58 + 0.58, 0.88);
  const SimulationResult decimal = Simulate(dive(0.3, 0.3));
  const SimulationResult exact = Simulate(dive(0.88 - 0.58, 0.1 + 0.2));
  ASSERT_EQ(decimal.intervals.size(), 4u);
  ASSERT_EQ(exact.intervals.size(), 4u);
  for (size_t k = 0; k < decimal.intervals.size(); ++k) {
    const IntervalSummary &a = decimal.intervals[k], &b = exact.intervals[k];
    EXPECT_GT(a.end - a.start, kShortestStage) << k;
    EXPECT_NEAR(a.end, b.end, kSameResult) << k;
    EXPECT_EQ(a.moving, b.moving) << k;
    EXPECT_NEAR(a.mean_energy, b.mean_energy, kSameResult * std::abs(b.mean_energy)) << k;
  }
  EXPECT_EQ(decimal.intervals.back().end, 0.88);
  EXPECT_NEAR((decimal.L_B - exact.L_B).norm(), 0, kSameResult * exact.L_B.norm());
  EXPECT_NEAR(decimal.q_WB.angularDistance(exact.q_WB), 0, kSameResult);
  EXPECT_NEAR(decimal.angles.twist, exact.angles.twist, kSameResult);
  EXPECT_NEAR(decimal.angles.somersault, exact.angles.somersault, kSameResult);
}

}  // namespace
}  // namespace salto

namespace salto {
namespace {

// The name tables of profiles and integrators: every entry's name gives it back, names are
// distinct, unknown names give nothing, and the defaults come first.
TEST(NameTables, ProfilesAndIntegratorsRoundTripTheirNames) {
  std::set<std::string> names;
  for (const ProfileInfo& p : Profiles()) {
    EXPECT_EQ(ProfileNamed(p.name), p.profile);
    EXPECT_STREQ(ProfileName(p.profile), p.name);
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_GT(std::string(p.description).size(), 0u);
  }
  EXPECT_EQ(Profiles().size(), 3u);
  EXPECT_EQ(Profiles().front().profile, Move{}.profile);
  EXPECT_EQ(ProfileNamed("Cosine"), std::nullopt);
  EXPECT_EQ(ProfileNamed(""), std::nullopt);
  for (const IntegratorInfo& i : Integrators()) {
    EXPECT_EQ(IntegratorNamed(i.name), i.integrator);
    EXPECT_STREQ(IntegratorName(i.integrator), i.name);
    EXPECT_TRUE(names.insert(i.name).second) << i.name;
  }
  EXPECT_EQ(Integrators().front().integrator, SimulateOptions{}.integrator);
  EXPECT_EQ(IntegratorNamed("rk4"), std::nullopt);
}

}  // namespace
}  // namespace salto
