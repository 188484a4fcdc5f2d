#include "detail/posed_bodies.hpp"

#include <algorithm>
#include <cassert>

#include "detail/axis_rotation.hpp"
#include "detail/sincos.hpp"

namespace salto::detail {

namespace {

// The skew matrix [a]x, so that [a]x b = a x b.
Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

/// Theorem 2 from sums about the point of `fixed` (MassSums::Finish's formulas, over all times):
/// `fixed` plus the moving bodies' terms sum[row][time] (rows as SwungTerms) of total mass
/// `mass` (kg) at n <= kInertiaBatch times; with d = first / m and c' = linear / m,
/// I = second - m (|d|^2 1 - d d^T), A = angular - m d x c'. The inertia terms into *out[i],
/// for the state's scale l_ref (kg m^2/s).
void FinishInertiaTerms(const MassSums& fixed, double mass, const double (*sum)[kInertiaBatch],
                        int n, double l_ref, InertiaTerms* const* out) {
  const MassSums& f = fixed;
  const double m = f.mass + mass;
  double I[6][kInertiaBatch], A[3][kInertiaBatch];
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
  StoreInertiaTerms(I, A, n, l_ref, out);
}

// M <- M C at every time, for a fixed rotation C: row r of M (rows of 3 entries) times C.
template <int N>
void TimesFixed(const Eigen::Matrix3d& C, double (&M)[9][N]) {
  double T[9][N];
  for (int r = 0; r < 3; ++r)
    for (int e = 0; e < 3; ++e)
      for (int i = 0; i < N; ++i)
        T[3 * r + e][i] =
            M[3 * r][i] * C(0, e) + M[3 * r + 1][i] * C(1, e) + M[3 * r + 2][i] * C(2, e);
  std::copy(&T[0][0], &T[0][0] + 9 * N, &M[0][0]);
}

}  // namespace

void PosedBodies::Reserve(const BodyModel& model) {
  const size_t segments = model.num_segments(), coordinates = model.num_coordinates();
  moves_.reserve(coordinates);
  measured_.reserve(coordinates);
  joints_.reserve(segments);
  factors_.reserve(coordinates);
  carried_.reserve(segments);
  slot_of_.reserve(coordinates);
  pose_of_.reserve(segments);
  angles_.reserve(4 * coordinates);
  poses_.reserve(segments);
}

void PosedBodies::Plan(const BodyModel& model, const Workspace& ws, std::span<const int> posed,
                       std::span<const Composite> composites,
                       std::span<const std::pair<int, MovePiece>> moves,
                       std::span<const int> measured, std::span<const CubicPiece> pieces) {
  assert(measured.size() == pieces.size());
  moves_.assign(moves.begin(), moves.end());
  measured_.assign(pieces.begin(), pieces.end());
  // lane slots of the moving coordinates: the moves', then the measured ones
  std::vector<int>& slot_of = slot_of_;
  slot_of.assign(model.num_coordinates(), -1);
  for (size_t k = 0; k < moves_.size(); ++k) slot_of[moves_[k].first] = static_cast<int>(k);
  for (size_t k = 0; k < measured_.size(); ++k)
    slot_of[measured[k]] = static_cast<int>(moves_.size() + k);
  angles_.resize(4 * (moves_.size() + measured_.size()));

  std::vector<int>& pose_of = pose_of_;
  pose_of.assign(model.num_segments(), -1);
  joints_.clear();
  factors_.clear();
  for (int i : posed) {
    const Segment& s = model.segment(i);
    assert(s.parent >= 0);  // the root is B itself
    Joint j;
    j.parent = pose_of[s.parent];
    if (j.parent >= 0) {
      j.R0 = s.R_PJ0;
      j.p = s.p_PoSo_P;
    } else {
      j.R0 = ws.R_BS[s.parent] * s.R_PJ0;
      j.p = ws.p_BoSo_B[i];
    }
    j.first_factor = static_cast<int>(factors_.size());
    for (size_t k = 0; k < s.axes.size(); ++k) {
      const int c = s.first_coordinate + static_cast<int>(k);
      if (slot_of[c] >= 0) {
        Factor f;
        f.slot = slot_of[c];
        f.a = s.axes[k];
        f.after.setIdentity();
        factors_.push_back(f);
        continue;
      }
      // a fixed axis: into the fixed rotation before the next moving one
      double sin_q, cos_q;
      SinCos(ws.q[c], &sin_q, &cos_q);
      if (static_cast<int>(factors_.size()) == j.first_factor) {
        j.R0 = RotatedAbout(j.R0, s.axes[k], cos_q, sin_q);
      } else {
        factors_.back().after = RotatedAbout(factors_.back().after, s.axes[k], cos_q, sin_q);
        factors_.back().after_is_identity = false;
      }
    }
    j.num_factors = static_cast<int>(factors_.size()) - j.first_factor;
    j.R0_is_identity = j.R0 == Eigen::Matrix3d::Identity();
    if (j.parent < 0 && j.num_factors > 0) {
      const Eigen::Vector3d& a = factors_[j.first_factor].a;
      j.u0 = j.R0 * a;
      j.U0 = j.u0 * a.transpose();
      j.K0 = j.R0 - j.U0;
      j.X0 = j.R0 * Skew(a);
    }
    pose_of[i] = static_cast<int>(joints_.size());
    joints_.push_back(j);
  }
  poses_.resize(joints_.size());

  moving_mass_ = 0;
  carried_.clear();
  for (const Composite& c : composites) {
    assert(pose_of[c.segment] >= 0);
    carried_.push_back({pose_of[c.segment], c});
    moving_mass_ += c.mass;
  }
}

void PosedBodies::Evaluate(const MassSums& fixed, double l_ref, const double* t, int n,
                           InertiaTerms* const* out) {
  assert(n >= 1 && n <= kInertiaBatch);
  // whole vectors of times, the last repeated: no loop has a remainder
  if (n <= 4) return EvaluateLanes<4>(fixed, l_ref, t, n, out);
  if (n <= 8) return EvaluateLanes<8>(fixed, l_ref, t, n, out);
  if (n <= 12) return EvaluateLanes<12>(fixed, l_ref, t, n, out);
  EvaluateLanes<16>(fixed, l_ref, t, n, out);
}

template <int N>
void PosedBodies::EvaluateLanes(const MassSums& fixed, double l_ref, const double* t, int n,
                                InertiaTerms* const* out) {
  static_assert(N <= kInertiaBatch);
  double tt[N];
  for (int i = 0; i < N; ++i) tt[i] = t[std::min(i, n - 1)];

  // the angles, their rates, cosines and sines; moves of the same timing share the profile
  double f[N], df[N];
  const MovePiece* timing = nullptr;
  for (size_t k = 0; k < moves_.size(); ++k) {
    const MovePiece& piece = moves_[k].second;
    if (!timing || !piece.SameTiming(*timing)) {
      piece.Progress(tt, N, f, df);
      timing = &piece;
    }
    double* q = angles_[4 * k].v;
    double* qdot = angles_[4 * k + 1].v;
    for (int i = 0; i < N; ++i) piece.AtProgress(f[i], df[i], &q[i], &qdot[i]);
  }
  for (size_t k = 0; k < measured_.size(); ++k) {
    const CubicPiece& piece = measured_[k];
    const size_t slot = moves_.size() + k;
    double* q = angles_[4 * slot].v;
    double* qdot = angles_[4 * slot + 1].v;
    for (int i = 0; i < N; ++i) piece.Evaluate(tt[i], &q[i], &qdot[i]);
  }
  for (size_t slot = 0; 4 * slot < angles_.size(); ++slot) {
    // through local arrays, which cannot overlap, so that the loop vectorises
    double q[N], c[N], s[N];
    std::copy_n(angles_[4 * slot].v, N, q);
    SinCos(q, N, s, c);
    std::copy_n(c, N, angles_[4 * slot + 2].v);
    std::copy_n(s, N, angles_[4 * slot + 3].v);
  }

  // the poses, parents first
  for (size_t jx = 0; jx < joints_.size(); ++jx) {
    const Joint& J = joints_[jx];
    double M[9][N], w[3][N], p[3][N], v[3][N];
    int first = J.first_factor;
    const int end = J.first_factor + J.num_factors;
    if (J.parent >= 0) {
      const Pose& P = poses_[J.parent];
      // the joint centre rides on the parent
      for (int i = 0; i < N; ++i) {
        double r[3];
        for (int a = 0; a < 3; ++a)
          r[a] =
              P.R[3 * a][i] * J.p.x() + P.R[3 * a + 1][i] * J.p.y() + P.R[3 * a + 2][i] * J.p.z();
        p[0][i] = P.p[0][i] + r[0];
        p[1][i] = P.p[1][i] + r[1];
        p[2][i] = P.p[2][i] + r[2];
        v[0][i] = P.v[0][i] + (P.w[1][i] * r[2] - P.w[2][i] * r[1]);
        v[1][i] = P.v[1][i] + (P.w[2][i] * r[0] - P.w[0][i] * r[2]);
        v[2][i] = P.v[2][i] + (P.w[0][i] * r[1] - P.w[1][i] * r[0]);
        for (int a = 0; a < 3; ++a) w[a][i] = P.w[a][i];
      }
      if (J.R0_is_identity) {
        for (int e = 0; e < 9; ++e)
          for (int i = 0; i < N; ++i) M[e][i] = P.R[e][i];
      } else {
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            for (int i = 0; i < N; ++i)
              M[3 * r + c][i] = P.R[3 * r][i] * J.R0(0, c) + P.R[3 * r + 1][i] * J.R0(1, c) +
                                P.R[3 * r + 2][i] * J.R0(2, c);
      }
    } else {
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < N; ++i) {
          p[a][i] = J.p[a];
          v[a][i] = 0;
        }
      if (J.num_factors > 0) {
        // the first moving axis from fixed M, u and M [a]x
        const Factor& F = factors_[first++];
        const double* c = angles_[4 * F.slot + 2].v;
        const double* s = angles_[4 * F.slot + 3].v;
        const double* qdot = angles_[4 * F.slot + 1].v;
        for (int r = 0; r < 3; ++r)
          for (int e = 0; e < 3; ++e)
            for (int i = 0; i < N; ++i)
              M[3 * r + e][i] = J.U0(r, e) + (c[i] * J.K0(r, e) + s[i] * J.X0(r, e));
        for (int a = 0; a < 3; ++a)
          for (int i = 0; i < N; ++i) w[a][i] = J.u0[a] * qdot[i];
        if (!F.after_is_identity) TimesFixed(F.after, M);
      } else {
        for (int e = 0; e < 9; ++e)
          for (int i = 0; i < N; ++i) M[e][i] = J.R0(e / 3, e % 3);
        for (int a = 0; a < 3; ++a)
          for (int i = 0; i < N; ++i) w[a][i] = 0;
      }
    }
    for (int k = first; k < end; ++k) {
      // M Rot(a, q) = u a^T + cos q (M - u a^T) + sin q M [a]x, u = M a; w += u q'
      const Factor& F = factors_[k];
      const double* c = angles_[4 * F.slot + 2].v;
      const double* s = angles_[4 * F.slot + 3].v;
      const double* qdot = angles_[4 * F.slot + 1].v;
      const double ax = F.a.x(), ay = F.a.y(), az = F.a.z();
      for (int r = 0; r < 3; ++r)
        for (int i = 0; i < N; ++i) {
          const double m0 = M[3 * r][i], m1 = M[3 * r + 1][i], m2 = M[3 * r + 2][i];
          const double u = m0 * ax + m1 * ay + m2 * az;
          w[r][i] += u * qdot[i];
          // row r of M [a]x: (m1 az - m2 ay, m2 ax - m0 az, m0 ay - m1 ax)
          const double x0 = m1 * az - m2 * ay, x1 = m2 * ax - m0 * az, x2 = m0 * ay - m1 * ax;
          const double ua0 = u * ax, ua1 = u * ay, ua2 = u * az;
          M[3 * r][i] = ua0 + (c[i] * (m0 - ua0) + s[i] * x0);
          M[3 * r + 1][i] = ua1 + (c[i] * (m1 - ua1) + s[i] * x1);
          M[3 * r + 2][i] = ua2 + (c[i] * (m2 - ua2) + s[i] * x2);
        }
      if (!F.after_is_identity) TimesFixed(F.after, M);
    }
    Pose& S = poses_[jx];
    for (int e = 0; e < 9; ++e) std::copy_n(M[e], N, S.R[e]);
    for (int a = 0; a < 3; ++a) {
      std::copy_n(p[a], N, S.p[a]);
      std::copy_n(w[a], N, S.w[a]);
      std::copy_n(v[a], N, S.v[a]);
    }
  }

  // the mass sums about the fixed part's point P, rows as SwungTerms
  double sum[15][kInertiaBatch];
  for (int r = 0; r < 15; ++r) std::fill_n(sum[r], N, 0.0);
  const Eigen::Vector3d& P0 = fixed.p_BoP_B;
  for (const Carried& carried : carried_) {
    const Pose& S = poses_[carried.pose];
    const Composite& b = carried.body;
    const double m = b.mass;
    for (int i = 0; i < N; ++i) {
      double R[9];
      for (int e = 0; e < 9; ++e) R[e] = S.R[e][i];
      // the body's centre of mass, its velocity and R I R^T
      double r[3], T[9];
      for (int a = 0; a < 3; ++a)
        r[a] = R[3 * a] * b.p_SoCm_S.x() + R[3 * a + 1] * b.p_SoCm_S.y() +
               R[3 * a + 2] * b.p_SoCm_S.z();
      for (int a = 0; a < 3; ++a)
        for (int e = 0; e < 3; ++e)
          T[3 * a + e] = R[3 * a] * b.I_Cm_S(0, e) + R[3 * a + 1] * b.I_Cm_S(1, e) +
                         R[3 * a + 2] * b.I_Cm_S(2, e);
      auto rir = [&](int a, int e) {
        return T[3 * a] * R[3 * e] + T[3 * a + 1] * R[3 * e + 1] + T[3 * a + 2] * R[3 * e + 2];
      };
      const double Ixx = rir(0, 0), Iyy = rir(1, 1), Izz = rir(2, 2), Ixy = rir(0, 1),
                   Ixz = rir(0, 2), Iyz = rir(1, 2);
      const double wx = S.w[0][i], wy = S.w[1][i], wz = S.w[2][i];
      const double px = S.p[0][i] + r[0] - P0.x(), py = S.p[1][i] + r[1] - P0.y(),
                   pz = S.p[2][i] + r[2] - P0.z();
      const double vx = S.v[0][i] + (wy * r[2] - wz * r[1]);
      const double vy = S.v[1][i] + (wz * r[0] - wx * r[2]);
      const double vz = S.v[2][i] + (wx * r[1] - wy * r[0]);
      const double p2 = px * px + py * py + pz * pz;
      sum[0][i] += m * px;
      sum[1][i] += m * py;
      sum[2][i] += m * pz;
      sum[3][i] += Ixx + m * (p2 - px * px);
      sum[4][i] += Iyy + m * (p2 - py * py);
      sum[5][i] += Izz + m * (p2 - pz * pz);
      sum[6][i] += Ixy - m * (px * py);
      sum[7][i] += Ixz - m * (px * pz);
      sum[8][i] += Iyz - m * (py * pz);
      sum[9][i] += m * vx;
      sum[10][i] += m * vy;
      sum[11][i] += m * vz;
      sum[12][i] += m * (py * vz - pz * vy) + (Ixx * wx + Ixy * wy + Ixz * wz);
      sum[13][i] += m * (pz * vx - px * vz) + (Ixy * wx + Iyy * wy + Iyz * wz);
      sum[14][i] += m * (px * vy - py * vx) + (Ixz * wx + Iyz * wy + Izz * wz);
    }
  }
  FinishInertiaTerms(fixed, moving_mass_, sum, n, l_ref, out);
}

}  // namespace salto::detail
