#include "salto/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "detail/cubic_spline.hpp"
#include "detail/name_table.hpp"
#include "detail/sincos.hpp"

namespace salto {
namespace {

constexpr ProfileInfo kProfiles[] = {
    {Profile::kCosine, "cosine", "(1 - cos(pi s)) / 2: zero rate at both ends"},
    {Profile::kQuintic, "quintic", "minimum jerk: zero rate and acceleration at both ends"},
    {Profile::kLinear, "linear", "constant rate: the rate jumps at both ends"},
};

// Two times within the stop tolerance of each other are one time (Motion::kStopTolerance).
bool Same(double a, double b) {
  return std::abs(a - b) <= Motion::kStopTolerance * std::max(std::abs(a), std::abs(b));
}

// a is before b by more than the stop tolerance.
bool Before(double a, double b) { return a < b && !Same(a, b); }

// Sorts `times` and keeps the first of every group of the same time, none the same as t0 or t1.
std::vector<double> MergedStops(std::vector<double> times, double t0, double t1) {
  std::sort(times.begin(), times.end());
  std::vector<double> kept;
  for (double t : times)
    if (Before(t0, t) && Before(t, t1) && (kept.empty() || Before(kept.back(), t)))
      kept.push_back(t);
  return kept;
}

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

std::span<const ProfileInfo> Profiles() { return kProfiles; }

const char* ProfileName(Profile profile) {
  return detail::NameIn(Profiles(), &ProfileInfo::profile, profile);
}

std::optional<Profile> ProfileNamed(std::string_view name) {
  return detail::ValueNamed(Profiles(), &ProfileInfo::profile, name);
}

void MovePiece::Progress(double t, double* f, double* df) const { Progress(&t, 1, f, df); }

void MovePiece::Evaluate(double t, double* q, double* qdot) const {
  double f, df;
  Progress(t, &f, &df);
  AtProgress(f, df, q, qdot);
}

void MovePiece::Progress(const double* t, int n, double* f, double* df) const {
  // the fraction of the move done f(s) and df/ds at s = (t - at) / duration in [0, 1], one step
  // at a time over a chunk of times in local arrays, which cannot overlap, so that the loops
  // vectorise
  constexpr int kChunk = 16;
  for (int i0 = 0; i0 < n; i0 += kChunk) {
    const int m = std::min(kChunk, n - i0);
    double s[kChunk], value[kChunk], rate[kChunk];
    for (int i = 0; i < m; ++i) s[i] = std::clamp((t[i0 + i] - at) / duration, 0.0, 1.0);
    switch (profile) {
      case Profile::kCosine: {
        double x[kChunk], sin_x[kChunk], cos_x[kChunk];
        for (int i = 0; i < m; ++i) x[i] = std::numbers::pi * s[i];
        detail::SinCos(x, m, sin_x, cos_x);
        for (int i = 0; i < m; ++i) {
          value[i] = 0.5 * (1 - cos_x[i]);
          rate[i] = 0.5 * std::numbers::pi * sin_x[i];
        }
        break;
      }
      case Profile::kQuintic:
        for (int i = 0; i < m; ++i) {
          value[i] = s[i] * s[i] * s[i] * (10 - 15 * s[i] + 6 * s[i] * s[i]);
          rate[i] = 30 * s[i] * s[i] * (1 - s[i]) * (1 - s[i]);
        }
        break;
      case Profile::kLinear:
        for (int i = 0; i < m; ++i) {
          value[i] = s[i];
          rate[i] = 1;
        }
        break;
    }
    std::copy_n(value, m, f + i0);
    std::copy_n(rate, m, df + i0);
  }
}

void MovePiece::Evaluate(const double* t, int n, double* q, double* qdot) const {
  Progress(t, n, q, qdot);
  for (int i = 0; i < n; ++i) AtProgress(q[i], qdot[i], &q[i], &qdot[i]);
}

Motion::~Motion() = default;

Motion Motion::Build(const BodyModel& model, const std::vector<CoordinateMotionSpec>& specs) {
  Motion motion;
  motion.per_coordinate_.resize(model.num_coordinates());
  std::vector<int>& seen = motion.spec_of_;
  seen.assign(model.num_coordinates(), -1);
  for (int e = 0; e < static_cast<int>(specs.size()); ++e) {
    const auto& spec = specs[e];
    const int c = model.FindCoordinate(spec.coordinate);
    if (c < 0)
      throw MotionError(e, -1, "coordinate",
                        "'" + spec.coordinate + "' is not a coordinate of this body");
    if (seen[c] >= 0)
      throw MotionError(e, -1, "coordinate",
                        "coordinate '" + spec.coordinate + "' has two motions");
    seen[c] = e;
    Track& track = motion.per_coordinate_[c];
    if (spec.sampled) {
      const auto& t = spec.samples.t;
      const auto& a = spec.samples.angle;
      if (t.size() != a.size())
        throw MotionError(e, -1, "samples", "sample times and angles differ in number");
      if (t.size() < 2)
        throw MotionError(e, -1, "samples", "a measured motion needs at least 2 samples");
      for (size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]) || !std::isfinite(a[i]))
          throw MotionError(e, -1, "samples", "sample " + std::to_string(i) + " is not finite");
        if (i > 0 && !(t[i] > t[i - 1]))
          throw MotionError(e, -1, "samples",
                            "sample times must increase strictly; row " + std::to_string(i) +
                                " has t = " + Num(t[i]) + " s after " + Num(t[i - 1]) + " s");
      }
      track.spline = std::make_shared<CubicSpline>(t, a);
      track.start = a.front();
    } else {
      if (!std::isfinite(spec.start))
        throw MotionError(e, -1, "start", "start angle is not finite");
      track.start = spec.start;
      double angle = spec.start, free_from = -INFINITY;
      for (int k = 0; k < static_cast<int>(spec.moves.size()); ++k) {
        const Move& m = spec.moves[k];
        if (!std::isfinite(m.at)) throw MotionError(e, k, "at", "move time is not finite");
        if (!std::isfinite(m.to)) throw MotionError(e, k, "to", "move target is not finite");
        if (!std::isfinite(m.duration) || !(m.duration > 0))
          throw MotionError(e, k, "duration",
                            "move duration is " + Num(m.duration) + " s; it must be positive");
        // moves may meet within the stop tolerance: a move at 0.1 s lasting 0.2 s ends at
        // 0.30000000000000004 s, and the next may start at 0.3 s
        if (Before(m.at, free_from))
          throw MotionError(e, k, "at",
                            "move starts at " + Num(m.at) +
                                " s, before the previous move ends at " + Num(free_from) +
                                " s: moves of one coordinate must not overlap");
        track.moves.push_back(m);
        track.move_start_angle.push_back(angle);
        angle = m.to;
        free_from = m.at + m.duration;
      }
    }
  }
  motion.specs_ = specs;
  return motion;
}

void Motion::EvaluateTrack(const Track& track, double t, Side side, double* q, double* qdot) {
  // a corner within the stop tolerance of t is at t, as Breakpoints merges them: the one-sided
  // limits are those of the merged stop
  if (track.spline) {
    const double front = track.spline->t_front(), back = track.spline->t_back();
    if (Same(t, front))
      t = front;
    else if (Same(t, back))
      t = back;
    const bool inside = (side == Side::kRight && t == front) || (side == Side::kLeft && t == back);
    track.spline->Evaluate(t, inside, q, qdot);
    return;
  }
  double angle = track.start;
  for (size_t k = 0; k < track.moves.size(); ++k) {
    const Move& m = track.moves[k];
    const double end = m.at + m.duration;
    const bool at_start = Same(t, m.at), at_end = Same(t, end);
    const bool before = side == Side::kRight ? t < m.at && !at_start : t < m.at || at_start;
    if (before) break;
    const bool after = side == Side::kRight ? t > end || at_end : t > end && !at_end;
    if (after) {
      angle = m.to;
      continue;
    }
    MovePiece{m.at, m.duration, track.move_start_angle[k], m.to, m.profile}.Evaluate(t, q, qdot);
    return;
  }
  *q = angle;
  *qdot = 0;
}

void Motion::Evaluate(double t, double* q, double* qdot, Side side) const {
  for (size_t i = 0; i < per_coordinate_.size(); ++i)
    EvaluateTrack(per_coordinate_[i], t, side, &q[i], &qdot[i]);
}

void Motion::Evaluate(double t, std::span<const int> coordinates, double* q, double* qdot,
                      Side side) const {
  for (int i : coordinates) EvaluateTrack(per_coordinate_[i], t, side, &q[i], &qdot[i]);
}

std::optional<MovePiece> Motion::MoveDuring(int i, double t0, double t1) const {
  const Track& track = per_coordinate_[i];
  if (track.spline) return std::nullopt;
  for (size_t k = 0; k < track.moves.size(); ++k) {
    const Move& m = track.moves[k];
    // as MovesDuring; between breakpoints such a move spans the whole interval
    if (Before(m.at, t1) && Before(t0, m.at + m.duration) && m.to != track.move_start_angle[k])
      return MovePiece{m.at, m.duration, track.move_start_angle[k], m.to, m.profile};
  }
  return std::nullopt;
}

std::optional<CubicPiece> Motion::SampledPieceDuring(int i, double t0, double t1) const {
  const Track& track = per_coordinate_[i];
  if (!track.spline) return std::nullopt;
  return track.spline->PieceAt(0.5 * (t0 + t1));
}

bool Motion::MovesDuring(int i, double t0, double t1) const {
  const Track& track = per_coordinate_[i];
  // by more than the stop tolerance, as Evaluate sees it
  if (track.spline)
    return Before(track.spline->t_front(), t1) && Before(t0, track.spline->t_back());
  for (size_t k = 0; k < track.moves.size(); ++k) {
    const Move& m = track.moves[k];
    if (Before(m.at, t1) && Before(t0, m.at + m.duration) && m.to != track.move_start_angle[k])
      return true;
  }
  return false;
}

std::vector<double> Motion::Knots(double t0, double t1) const {
  std::vector<double> times;
  for (size_t i = 0; i < per_coordinate_.size(); ++i)
    if (per_coordinate_[i].spline)
      for (double t : specs_[spec_of_[i]].samples.t)
        if (t > t0 && t < t1) times.push_back(t);
  return MergedStops(std::move(times), t0, t1);
}

std::vector<double> Motion::Breakpoints(double t0, double t1) const {
  std::vector<double> times;
  auto add = [&](double t) {
    if (t > t0 && t < t1) times.push_back(t);
  };
  for (const Track& track : per_coordinate_) {
    if (track.spline) {
      add(track.spline->t_front());
      add(track.spline->t_back());
    }
    for (const Move& m : track.moves) {
      add(m.at);
      add(m.at + m.duration);
    }
  }
  return MergedStops(std::move(times), t0, t1);
}

}  // namespace salto
