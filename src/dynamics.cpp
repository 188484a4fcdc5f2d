#include "salto/dynamics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "detail/sincos.hpp"

namespace salto {

Eigen::Vector3d AngularVelocity(const MassProperties& mp, const Eigen::Vector3d& L_B) {
  // I is symmetric positive definite; a 3x3 closed-form inverse is the fastest stable solve
  return mp.I_Cm_B.inverse() * (L_B - mp.A_B);
}

namespace {

// 1, cos q, sin q, cos 2q, sin 2q from cos q and sin q: the basis of the fitted polynomials.
Eigen::Matrix<double, 5, 1> TrigBasis(double c, double s) {
  return {1, c, s, c * c - s * s, 2 * s * c};
}

// Five equally spaced angles determine a trigonometric polynomial of degree 2 exactly: its
// coefficients are the sum over the angles of the values there times these weights (the
// discrete Fourier transform), given cos and sin of the angle.
Eigen::Matrix<double, 1, 5> FitWeights(double c, double s) {
  return (TrigBasis(c, s).array() * Eigen::Array<double, 5, 1>(0.2, 0.4, 0.4, 0.4, 0.4))
      .transpose();
}

// The cosines and sines of the five angles 2 pi j / 5 (exact values rounded: cos 72 deg =
// (sqrt 5 - 1) / 4, sin 72 deg = sqrt(10 + 2 sqrt 5) / 4, cos 144 deg = -(sqrt 5 + 1) / 4,
// sin 144 deg = sqrt(10 - 2 sqrt 5) / 4), so that no fit calls sin and cos; the fits need
// nothing of the angles but these.
struct FitAngle {
  double c, s;
};
constexpr double kCos72 = 0.30901699437494745, kSin72 = 0.9510565162951535;
constexpr double kCos144 = -0.8090169943749475, kSin144 = 0.5877852522924731;
constexpr FitAngle kFitAngles[5] = {
    {1, 0}, {kCos72, kSin72}, {kCos144, kSin144}, {kCos144, -kSin144}, {kCos72, -kSin72}};

// TrigBasis at up to kMax angles, a structure of arrays whose loops vectorise.
template <int kMax>
struct TrigBasisBatch {
  double c[kMax], s[kMax], c2[kMax], s2[kMax];
  // of the n angles u[i], rad
  TrigBasisBatch(const double* u, int n) {
    detail::SinCos(u, n, s, c);
    for (int i = 0; i < n; ++i) {
      c2[i] = c[i] * c[i] - s[i] * s[i];
      s2[i] = 2 * s[i] * c[i];
    }
  }
  // row r of the fitted polynomials T (columns as TrigBasis) at angle i
  template <class Fit>
  double At(const Fit& T, int r, int i) const {
    return T(r, 0) + T(r, 1) * c[i] + T(r, 2) * s[i] + T(r, 3) * c2[i] + T(r, 4) * s2[i];
  }
};

}  // namespace

ReducedDynamics::ReducedDynamics(const BodyModel& model, const Motion& motion, double l_ref)
    : model_(model), motion_(motion), l_ref_(l_ref), ws_(model) {
  cache_t_.fill(NAN);
}

namespace {

// The first slot to probe for time t: the top bits of its bits times 2^64 / the golden ratio
// (Fibonacci hashing), which spreads the nearby times of a step over the table.
int FirstSlot(double t, int bits) {
  return static_cast<int>((std::bit_cast<std::uint64_t>(t) * 0x9E3779B97F4A7C15ull) >> (64 - bits));
}

}  // namespace

void ReducedDynamics::ForgetShapes() {
  if (cache_used_ == 0) return;  // rigid intervals remember nothing
  cache_t_.fill(NAN);
  cache_used_ = 0;
}

inline const ReducedDynamics::ShapeTerms* ReducedDynamics::Remembered(double t) const {
  // the table is at most half full, so a free entry (NaN) ends every probe
  for (int k = FirstSlot(t, kShapeCacheBits);; k = (k + 1) % kShapeCache) {
    if (cache_t_[k] == t) return &cache_[k];
    if (std::isnan(cache_t_[k])) return nullptr;
  }
}

ReducedDynamics::ShapeTerms* ReducedDynamics::Claim(double t) {
  if (cache_used_ >= kShapeCache / 2) ForgetShapes();
  int k = FirstSlot(t, kShapeCacheBits);
  while (!std::isnan(cache_t_[k])) k = (k + 1) % kShapeCache;
  cache_t_[k] = t;
  ++cache_used_;
  ++shape_evaluations_;
  return &cache_[k];
}

void ReducedDynamics::SetInterval(double t0, double t1) {
  t1_ = t1;
  ForgetShapes();
  banks_[0].n = banks_[1].n = 0;  // no stage of another interval is reused
  // a segment is driven when a coordinate of its own joint moves, and moves relative to B when
  // it or an ancestor is driven
  const int n = model_.num_segments();
  std::vector<char>& driven = scratch_.driven;
  std::vector<char>& moves = scratch_.moves;
  driven.assign(n, false);
  moves.assign(n, false);
  for (int i = 0; i < n; ++i) {
    const Segment& s = model_.segment(i);
    for (size_t k = 0; k < s.axes.size() && !driven[i]; ++k)
      driven[i] = motion_.MovesDuring(s.first_coordinate + static_cast<int>(k), t0, t1);
    moves[i] = driven[i] || (s.parent >= 0 && moves[s.parent]);
  }
  moving_coordinates_.clear();
  moves_.clear();
  for (int c = 0; c < model_.num_coordinates(); ++c) {
    if (!motion_.MovesDuring(c, t0, t1)) continue;
    // a move spans the interval: its formula directly; measured angles through the motion
    if (const std::optional<MovePiece> piece = motion_.MoveDuring(c, t0, t1))
      moves_.emplace_back(c, *piece);
    else
      moving_coordinates_.push_back(c);
  }
  rigid_ = moving_coordinates_.empty() && moves_.empty();
  common_.reset();
  // the whole pose at t0, and the sums of the fixed part about the CoM there
  motion_.Evaluate(t0, ws_.q.data(), ws_.qdot.data());
  if (rigid_) ws_.qdot.setZero();
  ComputeSegmentKinematics(model_, ws_.q.data(), ws_.qdot.data(), &ws_);
  const MassProperties mp0 = SumMassProperties(model_, ws_);
  if (rigid_) {
    I_rigid_ = mp0.I_Cm_B;
    J_rigid_ = (0.5 * l_ref_) * mp0.I_Cm_B.inverse();
    return;
  }
  static_sums_ = MassSums();
  static_sums_.p_BoP_B = mp0.p_BoCm_B;
  for (int i = 0; i < n; ++i)
    if (!moves[i]) static_sums_.Add(model_, ws_, i);
  // A moving segment that is not driven is welded to its parent for the interval: each driven
  // segment carries the welded subtree below it as one composite rigid body (the pike's legs
  // and arms are four bodies, not twelve segments), summed once here in its own frame.
  std::vector<int>& carrier = scratch_.carrier;
  std::vector<char>& posed = scratch_.posed;  // its pose is needed: driven, or one hangs below
  carrier.assign(n, -1);
  posed.assign(n, false);
  for (int i = 0; i < n; ++i)
    if (moves[i]) carrier[i] = driven[i] ? i : carrier[model_.segment(i).parent];
  for (int i = n - 1; i >= 0; --i) {
    if (!moves[i]) continue;
    posed[i] = posed[i] || driven[i];
    const int p = model_.segment(i).parent;
    if (posed[i] && p >= 0 && moves[p]) posed[p] = true;
  }
  // a posed segment needs its kinematics each evaluation unless it is swung (below)
  std::vector<char>& carries_posed = scratch_.carries_posed;
  carries_posed.assign(n, false);
  for (int i = 0; i < n; ++i)
    if (posed[i] && model_.segment(i).parent >= 0) carries_posed[model_.segment(i).parent] = true;
  composites_.clear();
  swung_.clear();
  swung_mass_ = 0;
  for (int r = 0; r < n; ++r) {
    if (!driven[r]) continue;
    MassSums welded;
    welded.p_BoP_B = ws_.p_BoSo_B[r];
    for (int j = r; j < n; ++j)
      if (carrier[j] == r) welded.Add(model_, ws_, j);
    const MassProperties body = welded.Finish();
    const Eigen::Matrix3d R_SB = ws_.R_BS[r].transpose();
    Composite c;
    c.segment = r;
    c.mass = body.mass;
    c.p_SoCm_S = R_SB * (body.p_BoCm_B - ws_.p_BoSo_B[r]);
    c.I_Cm_S = R_SB * body.I_Cm_B * R_SB.transpose();
    const Segment& s = model_.segment(r);
    int swinging = -1, count = 0;
    for (size_t k = 0; k < s.axes.size(); ++k) {
      const int q = s.first_coordinate + static_cast<int>(k);
      if (motion_.MovesDuring(q, t0, t1)) {
        swinging = q;
        ++count;
      }
    }
    if (count == 1 && !moves[s.parent] && !carries_posed[r]) {
      swung_.push_back(Swing(c, swinging));
      swung_mass_ += c.mass;
      posed[r] = false;
    } else {
      composites_.push_back(c);
    }
  }
  posed_.clear();
  for (int i = 0; i < n; ++i)
    if (posed[i]) posed_.push_back(i);
  // each swung body's move, when every moving coordinate swings one body with a move
  swung_moves_.clear();
  if (composites_.empty() && moving_coordinates_.empty() && posed_.empty() &&
      moves_.size() == swung_.size())
    for (const SwungBody& b : swung_)
      for (const auto& [c, piece] : moves_)
        if (c == b.coordinate) swung_moves_.push_back(&piece);
  if (swung_moves_.size() != swung_.size()) swung_moves_.clear();
  common_ = FitCommonAngle();
}

void ReducedDynamics::AddComposite(const Composite& c, MassSums* sums) const {
  const int r = c.segment;
  const Eigen::Vector3d r_SoCm_B = ws_.R_BS[r] * c.p_SoCm_S;
  sums->AddBody(c.mass, ws_.R_BS[r] * c.I_Cm_S * ws_.R_BS[r].transpose(),
                ws_.p_BoSo_B[r] + r_SoCm_B, ws_.v_BoSo_B[r] + ws_.w_BS_B[r].cross(r_SoCm_B),
                ws_.w_BS_B[r]);
}

ReducedDynamics::SwungBody ReducedDynamics::Swing(const Composite& c, int coordinate) {
  // the terms at five equally spaced angles, at unit rate, fitted (FitWeights)
  SwungBody b;
  b.coordinate = coordinate;
  b.mass = c.mass;
  b.terms.setZero();
  // the segment's orientation and angular velocity at each angle, as UpdateSegmentKinematics
  // forms them but with the angle's cosine and sine from the table (its joint centre, and that
  // centre's velocity, do not depend on the segment's own angles)
  const int r = c.segment;
  const Segment& s = model_.segment(r);
  const Eigen::Matrix3d R_BS0 = ws_.R_BS[r];
  const Eigen::Vector3d w_BS0_B = ws_.w_BS_B[r];
  for (const auto& [ct, st] : kFitAngles) {
    Eigen::Matrix3d R = ws_.R_BS[s.parent] * s.R_PJ0;
    Eigen::Vector3d w = ws_.w_BS_B[s.parent];
    for (size_t k = 0; k < s.axes.size(); ++k) {
      const int q = s.first_coordinate + static_cast<int>(k);
      const Eigen::Vector3d& a = s.axes[k];
      if (q != coordinate) {
        w += (R * a) * ws_.qdot[q];
        R = R * Eigen::AngleAxisd(ws_.q[q], a).toRotationMatrix();
        continue;
      }
      w += R * a;  // at unit rate
      // Rodrigues: Rot(a, theta) = cos 1 + sin [a]x + (1 - cos) a a^T
      Eigen::Matrix3d rot = (1 - ct) * a * a.transpose();
      rot.diagonal().array() += ct;
      rot(0, 1) -= st * a.z();
      rot(1, 0) += st * a.z();
      rot(0, 2) += st * a.y();
      rot(2, 0) -= st * a.y();
      rot(1, 2) -= st * a.x();
      rot(2, 1) += st * a.x();
      R = R * rot;
    }
    ws_.R_BS[r] = R;
    ws_.w_BS_B[r] = w;
    MassSums term;
    term.p_BoP_B = static_sums_.p_BoP_B;
    AddComposite(c, &term);
    const Eigen::Matrix3d& S = term.second;
    SwungTerms v;
    v << term.first, S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(0, 2), S(1, 2), term.linear,
        term.angular;
    b.terms += v * FitWeights(ct, st);
  }
  ws_.R_BS[r] = R_BS0;
  ws_.w_BS_B[r] = w_BS0_B;
  return b;
}

void ReducedDynamics::AddSwung(const SwungBody& b, double c, double s, double qdot,
                               SwungTerms* terms) {
  const SwungTerms v = b.terms * TrigBasis(c, s);
  terms->head<9>() += v.head<9>();
  terms->tail<6>() += qdot * v.tail<6>();
}

void ReducedDynamics::AddSwungTerms(const SwungTerms& v, MassSums* sums) const {
  sums->mass += swung_mass_;
  sums->first += v.head<3>();
  Eigen::Matrix3d S;
  S << v[3], v[6], v[7], v[6], v[4], v[8], v[7], v[8], v[5];
  sums->second += S;
  sums->linear += v.segment<3>(9);
  sums->angular += v.segment<3>(12);
}

std::optional<ReducedDynamics::CommonAngle> ReducedDynamics::FitCommonAngle() {
  if (swung_moves_.empty()) return std::nullopt;
  // each swung coordinate's move, and its sign against the first
  std::vector<std::array<double, 3>>& from_sign = scratch_.from_sign;
  from_sign.clear();
  const MovePiece* first = swung_moves_.front();
  for (const MovePiece* piece : swung_moves_) {
    // spans written in degrees differ in the last bits once converted: an angle off by a few
    // rounding errors is a rounding error
    const double span = piece->to - piece->from, span0 = first->to - first->from;
    const double sigma = span * span0 < 0 ? -1.0 : 1.0;
    if (piece->at != first->at || piece->duration != first->duration ||
        piece->profile != first->profile ||
        !(std::abs(span - sigma * span0) <=
          4 * std::numeric_limits<double>::epsilon() * std::abs(span0)))
      return std::nullopt;
    from_sign.push_back({std::cos(piece->from), std::sin(piece->from), sigma});
  }
  CommonAngle fit;
  fit.u = *first;
  fit.u.from = 0;
  fit.u.to = first->to - first->from;
  fit.terms.setZero();
  // five equally spaced u at unit rate, as in Swing; q_i = from_i + sigma_i u by the addition
  // theorems
  for (const auto& [c, s] : kFitAngles) {
    SwungTerms terms = SwungTerms::Zero();
    for (size_t i = 0; i < swung_.size(); ++i) {
      const auto [cos_from, sin_from, sigma] = from_sign[i];
      AddSwung(swung_[i], cos_from * c - sigma * sin_from * s, sin_from * c + sigma * cos_from * s,
               sigma, &terms);
    }
    MassSums sums = static_sums_;
    AddSwungTerms(terms, &sums);
    const MassProperties mp = sums.Finish();
    const Eigen::Matrix3d& I = mp.I_Cm_B;
    Eigen::Matrix<double, 9, 1> v;
    v << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2), mp.A_B;
    fit.terms += v * FitWeights(c, s);
  }
  return fit;
}

inline const ReducedDynamics::ShapeTerms& ReducedDynamics::ShapeAt(double t) {
  if (const ShapeTerms* known = Remembered(t)) return *known;
  return NewShapeAt(t);
}

const ReducedDynamics::ShapeTerms& ReducedDynamics::NewShapeAt(double t) {
  ShapeTerms& entry = *Claim(t);
  ShapeTerms* const out = &entry;
  if (common_) {
    CommonShapes(&t, 1, &out);
    return entry;
  }
  if (!swung_moves_.empty()) {
    SwungShapes(&t, 1, &out);
    return entry;
  }
  // only the moving coordinates and the posed segments: the others keep the values of
  // SetInterval
  // limbs often move together: moves of the same timing share the profile's value
  const MovePiece* timing = nullptr;
  double f = 0, df = 0;
  for (const auto& [c, piece] : moves_) {
    if (!timing || !piece.SameTiming(*timing)) {
      piece.Progress(t, &f, &df);
      timing = &piece;
    }
    piece.AtProgress(f, df, &ws_.q[c], &ws_.qdot[c]);
  }
  if (!moving_coordinates_.empty())
    motion_.Evaluate(t, moving_coordinates_, ws_.q.data(), ws_.qdot.data(),
                     t >= t1_ ? Motion::Side::kLeft : Motion::Side::kRight);
  for (int i : posed_) UpdateSegmentKinematics(model_, i, ws_.q.data(), ws_.qdot.data(), &ws_);
  MassSums sums = static_sums_;
  for (const Composite& c : composites_) AddComposite(c, &sums);
  // and limbs at the same angle (both arms, both legs) one sine and cosine
  double q_last = NAN, c = 1, s = 0;
  SwungTerms terms = SwungTerms::Zero();
  for (const SwungBody& b : swung_) {
    const double q = ws_.q[b.coordinate];
    if (q != q_last) {
      detail::SinCos(q, &s, &c);
      q_last = q;
    }
    AddSwung(b, c, s, ws_.qdot[b.coordinate], &terms);
  }
  if (!swung_.empty()) AddSwungTerms(terms, &sums);
  const MassProperties mp = sums.Finish();
  const Eigen::Matrix3d I_inv = mp.I_Cm_B.inverse();
  entry.J_B = (0.5 * l_ref_) * I_inv;
  entry.b_B = 0.5 * (I_inv * mp.A_B);
  return entry;
}

void ReducedDynamics::CommonShapes(const double* t, int n, ShapeTerms* const* out) const {
  assert(common_ && n <= kShapeBatch);
  // a structure of arrays, one loop per step of the formula, so that the loops vectorise
  double u[kShapeBatch], udot[kShapeBatch];
  common_->u.Evaluate(t, n, u, udot);
  const TrigBasisBatch<kShapeBatch> basis(u, n);
  // rows of CommonAngle::terms at each time: I_Cm_B xx, yy, zz, xy, xz, yz, A_B / u'
  double v[9][kShapeBatch];
  for (int r = 0; r < 9; ++r)
    for (int i = 0; i < n; ++i) v[r][i] = basis.At(common_->terms, r, i);
  double A[3][kShapeBatch];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < n; ++i) A[k][i] = udot[i] * v[6 + k][i];
  StoreShapes(v, A, n, out);
}

void ReducedDynamics::StoreShapes(const double (*I)[kShapeBatch], const double (*A)[kShapeBatch],
                                  int n, ShapeTerms* const* out) const {
  // the symmetric inverse by cofactors (as Eigen's 3x3 inverse), times l_ref / 2 into J, and
  // b = I^-1 A / 2
  double J[6][kShapeBatch], b[3][kShapeBatch];
  for (int i = 0; i < n; ++i) {
    const double xx = I[0][i], yy = I[1][i], zz = I[2][i], xy = I[3][i], xz = I[4][i], yz = I[5][i];
    const double cxx = yy * zz - yz * yz, cxy = xz * yz - xy * zz, cxz = xy * yz - xz * yy;
    const double cyy = xx * zz - xz * xz, cyz = xy * xz - xx * yz, czz = xx * yy - xy * xy;
    const double inv_det = 1 / (xx * cxx + xy * cxy + xz * cxz), half = 0.5 * inv_det;
    const double ax = A[0][i], ay = A[1][i], az = A[2][i];
    b[0][i] = half * (cxx * ax + cxy * ay + cxz * az);
    b[1][i] = half * (cxy * ax + cyy * ay + cyz * az);
    b[2][i] = half * (cxz * ax + cyz * ay + czz * az);
    const double scale = l_ref_ * half;
    J[0][i] = scale * cxx;
    J[1][i] = scale * cyy;
    J[2][i] = scale * czz;
    J[3][i] = scale * cxy;
    J[4][i] = scale * cxz;
    J[5][i] = scale * cyz;
  }
  for (int i = 0; i < n; ++i) {
    out[i]->J_B << J[0][i], J[3][i], J[4][i], J[3][i], J[1][i], J[5][i], J[4][i], J[5][i], J[2][i];
    out[i]->b_B = Eigen::Vector3d(b[0][i], b[1][i], b[2][i]);
  }
}

void ReducedDynamics::SwungShapes(const double* t, int n, ShapeTerms* const* out) const {
  assert(!swung_moves_.empty() && n <= kShapeBatch);
  // the swung bodies' summed terms (rows as SwungTerms) at each time, body by body, one step of
  // the formula at a time over all times, so that the loops vectorise
  double sum[15][kShapeBatch];
  for (int r = 0; r < 15; ++r) std::fill_n(sum[r], n, 0.0);
  // limbs often move together: moves of the same timing share the profile's values
  double p[kShapeBatch], dp[kShapeBatch];
  for (size_t k = 0; k < swung_.size(); ++k) {
    const MovePiece& piece = *swung_moves_[k];
    if (k == 0 || !piece.SameTiming(*swung_moves_[k - 1])) piece.Progress(t, n, p, dp);
    double q[kShapeBatch], qdot[kShapeBatch];
    for (int i = 0; i < n; ++i) piece.AtProgress(p[i], dp[i], &q[i], &qdot[i]);
    const TrigBasisBatch<kShapeBatch> basis(q, n);
    const Eigen::Matrix<double, 15, 5>& T = swung_[k].terms;
    for (int r = 0; r < 9; ++r)
      for (int i = 0; i < n; ++i) sum[r][i] += basis.At(T, r, i);
    // the momenta's rows, per unit rate
    for (int r = 9; r < 15; ++r)
      for (int i = 0; i < n; ++i) sum[r][i] += qdot[i] * basis.At(T, r, i);
  }
  // Theorem 2 from the sums about P (MassSums::Finish's formulas, over all times): with
  // d = first / m and c' = linear / m, I = second - m (|d|^2 1 - d d^T), A = angular - m d x c'
  const MassSums& f = static_sums_;
  const double m = f.mass + swung_mass_;
  double I[6][kShapeBatch], A[3][kShapeBatch];
  for (int i = 0; i < n; ++i) {
    const double dx = (f.first.x() + sum[0][i]) / m, dy = (f.first.y() + sum[1][i]) / m,
                 dz = (f.first.z() + sum[2][i]) / m;
    const double vx = (f.linear.x() + sum[9][i]) / m, vy = (f.linear.y() + sum[10][i]) / m,
                 vz = (f.linear.z() + sum[11][i]) / m;
    const double d2 = dx * dx + dy * dy + dz * dz;
    I[0][i] = (f.second(0, 0) + sum[3][i]) - m * (d2 - dx * dx);
    I[1][i] = (f.second(1, 1) + sum[4][i]) - m * (d2 - dy * dy);
    I[2][i] = (f.second(2, 2) + sum[5][i]) - m * (d2 - dz * dz);
    I[3][i] = (f.second(0, 1) + sum[6][i]) + m * dx * dy;
    I[4][i] = (f.second(0, 2) + sum[7][i]) + m * dx * dz;
    I[5][i] = (f.second(1, 2) + sum[8][i]) + m * dy * dz;
    A[0][i] = (f.angular.x() + sum[12][i]) - m * (dy * vz - dz * vy);
    A[1][i] = (f.angular.y() + sum[13][i]) - m * (dz * vx - dx * vz);
    A[2][i] = (f.angular.z() + sum[14][i]) - m * (dx * vy - dy * vx);
  }
  StoreShapes(I, A, n, out);
}

void ReducedDynamics::PrepareStages(double t, double h, std::span<const double> c) {
  assert(c.size() <= static_cast<size_t>(kMaxStages));
  if (rigid_) return;  // StageDerivative takes J_rigid_
  const int n = static_cast<int>(c.size());
  if (c.data() != nodes_) {
    nodes_ = c.data();
    for (int k = 0; k < n; ++k) {
      first_equal_[k] = k;
      for (int j = 0; j < k && first_equal_[k] == k; ++j)
        if (c[j] == c[k]) first_equal_[k] = j;
    }
  }
  const StageBank& before = banks_[bank_];
  bank_ ^= 1;
  StageBank& bank = banks_[bank_];
  bank.n = n;
  double todo[kShapeBatch];
  ShapeTerms* out[kShapeBatch];
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const double tk = t + c[k] * h;
    bank.t[k] = tk;
    if (first_equal_[k] != k) {
      bank.of[k] = bank.of[first_equal_[k]];
      continue;
    }
    bank.of[k] = &bank.terms[k];
    if (c[k] == 0) {  // the step's start: the end or the start of the step before?
      int j = 0;
      while (j < before.n && before.t[j] != tk) ++j;
      if (j < before.n) {
        bank.terms[k] = *before.of[j];
        continue;
      }
    }
    if (!common_ && swung_moves_.empty()) {
      bank.terms[k] = ShapeAt(tk);
      continue;
    }
    todo[m] = tk;
    out[m++] = &bank.terms[k];
    ++shape_evaluations_;
  }
  if (m > 0) BatchShapes(todo, m, out);
}

void ReducedDynamics::StageDerivative(int k, const DiveState& x, DiveState& dxdt) {
  ++evaluations_;
  const Eigen::Vector3d l(x[0], x[1], x[2]);
  if (rigid_) return Derivative(x, HalfOmega(J_rigid_, Eigen::Vector3d::Zero(), l), dxdt);
  const ShapeTerms& shape = *banks_[bank_].of[k];
  Derivative(x, HalfOmega(shape.J_B, shape.b_B, l), dxdt);
}

inline Eigen::Vector3d ReducedDynamics::HalfOmegaOf(const DiveState& x, double t) {
  // the shape terms before the state is loaded, so that no register need survive the lookup
  const ShapeTerms* shape = rigid_ ? nullptr : &ShapeAt(t);
  const Eigen::Vector3d l(x[0], x[1], x[2]);
  return shape ? HalfOmega(shape->J_B, shape->b_B, l)
               : HalfOmega(J_rigid_, Eigen::Vector3d::Zero(), l);
}

Eigen::Vector3d ReducedDynamics::Omega(const DiveState& x, double t) {
  return 2 * HalfOmegaOf(x, t);
}

void ReducedDynamics::operator()(const DiveState& x, DiveState& dxdt, double t) {
  ++evaluations_;
  Derivative(x, HalfOmegaOf(x, t), dxdt);
}

inline void ReducedDynamics::Derivative(const DiveState& x, const Eigen::Vector3d& W,
                                        DiveState& dxdt) {
  // W = Omega / 2; L' = L x Omega = 2 L x W and L.Omega = 2 L.W, exactly
  const double lx = 2 * x[0], ly = 2 * x[1], lz = 2 * x[2];
  // q' = q (0, W) with the Hamilton product, q = (w, x, y, z)
  const double qw = x[3], qx = x[4], qy = x[5], qz = x[6];
  // written as two blocks of four, as the stages load them, so that their loads take the
  // values straight from the store buffer (a load spanning several smaller stores waits for
  // them to reach the cache)
  using Four = double __attribute__((vector_size(32)));
  const Four head = {ly * W.z() - lz * W.y(), lz * W.x() - lx * W.z(), lx * W.y() - ly * W.x(),
                     -(qx * W.x() + qy * W.y()) - qz * W.z()};
  const Four tail = {(qy * W.z() - qz * W.y()) + qw * W.x(), (qz * W.x() - qx * W.z()) + qw * W.y(),
                     (qx * W.y() - qy * W.x()) + qw * W.z(),
                     (lx * W.x() + ly * W.y()) + lz * W.z()};
  std::memcpy(dxdt.data(), &head, sizeof head);
  std::memcpy(dxdt.data() + 4, &tail, sizeof tail);
}

}  // namespace salto
