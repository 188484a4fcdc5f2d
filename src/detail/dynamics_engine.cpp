#include "detail/dynamics_engine.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace salto::detail {

DynamicsEngine::DynamicsEngine(const BodyModel& model, const Motion& motion, double l_ref)
    : model_(model), motion_(motion), l_ref_(l_ref), ws_(model) {
  posed_bodies_.Reserve(model);
  // the point about which the segments are summed: the whole body's CoM at take-off, near the
  // CoM at every other time too, which keeps the parallel-axis shifts free of cancellation
  segment_sums_.resize(model.num_segments());
  PoseAt(0);
  p_BoP_B_.setZero();
  for (int i = 0; i < model.num_segments(); ++i)
    p_BoP_B_ += model.segment(i).mass * ws_.p_BoScm_B[i];
  p_BoP_B_ /= model.total_mass();
  posed_known_ = false;
}

void DynamicsEngine::PoseAt(double t) {
  motion_.Evaluate(t, ws_.q.data(), ws_.qdot.data());
  // a segment keeps its pose and its sums while its own angles and its parent's pose stay
  // (most of the body, from one interval to the next)
  std::vector<char>& changed = scratch_.changed;
  changed.assign(model_.num_segments(), !posed_known_);
  for (int i = 0; i < model_.num_segments(); ++i) {
    const Segment& s = model_.segment(i);
    char& c = changed[i];
    if (s.parent >= 0 && changed[s.parent]) c = true;
    for (size_t k = 0; k < s.axes.size() && !c; ++k) {
      const int q = s.first_coordinate + static_cast<int>(k);
      c = ws_.q[q] != q_posed_[q];
    }
    if (!c) continue;
    UpdateSegmentPose(model_, i, ws_.q.data(), &ws_);
    MassSums& sums = segment_sums_[i];
    sums = MassSums();
    sums.p_BoP_B = p_BoP_B_;
    sums.Add(model_, ws_, i);
  }
  q_posed_.assign(ws_.q.data(), ws_.q.data() + ws_.q.size());
  posed_known_ = true;
}

void DynamicsEngine::SetInterval(double t0, double t1) {
  const double t1_before = t1_;
  t1_ = t1;
  cache_.Clear();
  banks_[0].n = banks_[1].n = 0;  // no stage of another interval is reused
  // which coordinates move, once; a segment is driven when a coordinate of its own joint
  // moves, and moves relative to B when it or an ancestor is driven
  const int n = model_.num_segments();
  std::vector<char>& moving = scratch_.moving;
  moving.resize(model_.num_coordinates());
  moving_coordinates_.swap(scratch_.measured_before);
  moves_.swap(scratch_.moves_before);
  moving_coordinates_.clear();
  pieces_.clear();
  moves_.clear();
  for (int c = 0; c < model_.num_coordinates(); ++c) {
    moving[c] = motion_.MovesDuring(c, t0, t1);
    if (!moving[c]) continue;
    // a move spans the interval: its formula directly; measured angles through the motion
    if (const std::optional<MovePiece> piece = motion_.MoveDuring(c, t0, t1))
      moves_.emplace_back(c, *piece);
    else {
      moving_coordinates_.push_back(c);
      pieces_.push_back(*motion_.SampledPieceDuring(c, t0, t1));
    }
  }
  // A span between knots of measured tables within one stage (the driver steps onto every
  // knot): the same coordinates move, those with moves by the same moves, so the bodies and
  // sums of the interval before stand and only the measured angles' cubics change.
  auto same = [](const std::pair<int, MovePiece>& a, const std::pair<int, MovePiece>& b) {
    return a.first == b.first && a.second.SameTiming(b.second) && a.second.from == b.second.from &&
           a.second.to == b.second.to;
  };
  if (planned_ && t0 == t1_before && !moving_coordinates_.empty() &&
      moving_coordinates_ == scratch_.measured_before &&
      std::equal(moves_.begin(), moves_.end(), scratch_.moves_before.begin(),
                 scratch_.moves_before.end(), same)) {
    posed_bodies_.SetPieces(pieces_);
    return;
  }
  planned_ = false;
  std::vector<char>& driven = scratch_.driven;
  std::vector<char>& moves = scratch_.moves;
  driven.assign(n, false);
  moves.assign(n, false);
  for (int i = 0; i < n; ++i) {
    const Segment& s = model_.segment(i);
    for (size_t k = 0; k < s.axes.size() && !driven[i]; ++k)
      driven[i] = moving[s.first_coordinate + static_cast<int>(k)];
    moves[i] = driven[i] || (s.parent >= 0 && moves[s.parent]);
  }
  rigid_ = moving_coordinates_.empty() && moves_.empty();
  common_.reset();
  composites_.clear();
  swung_.Clear();
  swung_moves_.clear();
  posed_.clear();
  // the whole pose at t0; the segments' velocities in ws_ stay zero (those of the fixed part;
  // the moving bodies' terms are summed at each evaluation)
  PoseAt(t0);
  if (rigid_) {
    MassSums all;
    all.p_BoP_B = p_BoP_B_;
    for (int i = 0; i < n; ++i) all.Add(segment_sums_[i]);
    I_rigid_ = all.Finish().I_Cm_B;
    J_rigid_ = (0.5 * l_ref_) * I_rigid_.inverse();
    return;
  }
  static_sums_ = MassSums();
  static_sums_.p_BoP_B = p_BoP_B_;
  for (int i = 0; i < n; ++i)
    if (!moves[i]) static_sums_.Add(segment_sums_[i]);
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
  // A driven segment whose parent is fixed in B, swung by one coordinate with no posed segment
  // below it, is a limb. When every moving coordinate swings a limb with moves alike (one
  // timing and profile, spans equal up to sign), the whole body is fitted as a polynomial in
  // one common angle (CommonAngle); otherwise every driven segment is posed at each evaluation
  // (PosedBodies), which costs about as little per evaluation as a limb's fitted polynomial
  // and nothing to fit.
  std::vector<int>& swinging = scratch_.swinging;  // per segment: its one moving coordinate
  swinging.assign(n, -1);
  bool one_angle = moving_coordinates_.empty();
  for (const auto& [c, piece] : moves_)
    one_angle = one_angle && CommonAngle::Alike(moves_.front().second, piece);
  for (int r = 0; r < n && one_angle; ++r) {
    if (!driven[r]) continue;
    const Segment& s = model_.segment(r);
    int count = 0;
    for (size_t k = 0; k < s.axes.size(); ++k) {
      const int q = s.first_coordinate + static_cast<int>(k);
      if (moving[q]) {
        swinging[r] = q;
        ++count;
      }
    }
    one_angle = count == 1 && !moves[s.parent] && !carries_posed[r];
  }
  for (int r = 0; r < n; ++r) {
    if (!driven[r]) continue;
    MassSums welded;
    welded.p_BoP_B = p_BoP_B_;
    for (int j = r; j < n; ++j)
      if (carrier[j] == r) welded.Add(segment_sums_[j]);
    const MassProperties body = welded.Finish();
    const Eigen::Matrix3d R_SB = ws_.R_BS[r].transpose();
    Composite c;
    c.segment = r;
    c.mass = body.mass;
    c.p_SoCm_S = R_SB * (body.p_BoCm_B - ws_.p_BoSo_B[r]);
    c.I_Cm_S = R_SB * body.I_Cm_B * R_SB.transpose();
    if (one_angle) {
      swung_.Add(Swing(model_, c, swinging[r], static_sums_, &ws_));
      posed[r] = false;
    } else {
      composites_.push_back(c);
    }
  }
  for (int i = 0; i < n; ++i)
    if (posed[i]) posed_.push_back(i);
  if (!one_angle) {
    posed_bodies_.Plan(model_, ws_, posed_, composites_, moves_, moving_coordinates_, pieces_);
    planned_ = true;
    return;
  }
  // each swung body's move
  for (const SwungBody& b : swung_.bodies)
    for (const auto& [c, piece] : moves_)
      if (c == b.coordinate) swung_moves_.push_back(&piece);
  assert(swung_moves_.size() == swung_.bodies.size());
  common_ = CommonAngle::Fit(swung_, swung_moves_, static_sums_, &scratch_.from_sign);
  assert(common_);
}

inline const InertiaTerms& DynamicsEngine::InertiaAt(double t) {
  if (const InertiaTerms* known = cache_.Find(t)) return *known;
  return NewInertiaAt(t);
}

const InertiaTerms& DynamicsEngine::NewInertiaAt(double t) {
  InertiaTerms& entry = *cache_.Claim(t);
  ++inertia_evaluations_;
  InertiaTerms* const out = &entry;
  BatchInertia(&t, 1, &out);
  return entry;
}

void DynamicsEngine::PrepareStages(double t, double h, std::span<const double> c) {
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
  double todo[kInertiaBatch];
  InertiaTerms* out[kInertiaBatch];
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
      // or asked for already (the span's start, for its rate)
      if (const InertiaTerms* known = cache_.Find(tk)) {
        bank.terms[k] = *known;
        continue;
      }
    }
    todo[m] = tk;
    out[m++] = &bank.terms[k];
    ++inertia_evaluations_;
  }
  if (m > 0) BatchInertia(todo, m, out);
}

void DynamicsEngine::StageDerivative(int k, const DiveState& x, DiveState& dxdt) {
  ++evaluations_;
  const Eigen::Vector3d l(x[0], x[1], x[2]);
  if (rigid_) return Derivative(x, HalfOmega(J_rigid_, Eigen::Vector3d::Zero(), l), dxdt);
  const InertiaTerms& terms = *banks_[bank_].of[k];
  Derivative(x, HalfOmega(terms.J_B, terms.b_B, l), dxdt);
}

inline Eigen::Vector3d DynamicsEngine::HalfOmegaOf(const DiveState& x, double t) {
  // the inertia terms before the state is loaded, so that no register need survive the lookup
  const InertiaTerms* terms = rigid_ ? nullptr : &InertiaAt(t);
  const Eigen::Vector3d l(x[0], x[1], x[2]);
  return terms ? HalfOmega(terms->J_B, terms->b_B, l)
               : HalfOmega(J_rigid_, Eigen::Vector3d::Zero(), l);
}

Eigen::Vector3d DynamicsEngine::Omega(const DiveState& x, double t) {
  return 2 * HalfOmegaOf(x, t);
}

void DynamicsEngine::operator()(const DiveState& x, DiveState& dxdt, double t) {
  ++evaluations_;
  Derivative(x, HalfOmegaOf(x, t), dxdt);
}

inline void DynamicsEngine::Derivative(const DiveState& x, const Eigen::Vector3d& W,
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

}  // namespace salto::detail
