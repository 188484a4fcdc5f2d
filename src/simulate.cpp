#include "salto/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "detail/angle_follower.hpp"
#include "detail/dive_state.hpp"
#include "detail/dynamics_engine.hpp"
#include "detail/invariant_monitor.hpp"
#include "detail/name_table.hpp"
#include "detail/sample_schedule.hpp"
#include "detail/starting_step.hpp"
#include "detail/steppers.hpp"
#include "salto/dynamics.hpp"
#include "salto/free_rotation.hpp"

namespace salto {
namespace {

using detail::AngleFollower;
using detail::MomentumOf;
using detail::QuaternionOf;

constexpr IntegratorInfo kIntegrators[] = {
    {Integrator::kRungeKuttaFehlberg78, "rkf78", "Runge-Kutta-Fehlberg 7(8)"},
    {Integrator::kCashKarp54, "cash_karp54", "Cash-Karp 4(5)"},
    {Integrator::kDormandPrince5, "dopri5", "Dormand-Prince 5(4)"},
    {Integrator::kBulirschStoer, "bulirsch_stoer", "Bulirsch-Stoer extrapolation"},
};

// The state at take-off: L_B(0) at the scale l_ref (kg m^2/s), q_WB = 1, no phase yet.
DiveState TakeOffState(const Eigen::Vector3d& L0_B, double l_ref) {
  DiveState x{};
  for (int i = 0; i < 3; ++i) x[i] = L0_B[i] / l_ref;
  x[3] = 1;
  return x;
}

// One simulation: the flight stage by stage (the motion's breakpoints), each stage span by span
// (the knots of measured angles), each span integrated by Stepper (detail/steppers.hpp) or, when
// rigid, solved in closed form; samples are emitted on the way (detail/sample_schedule.hpp),
// the angles followed (detail/angle_follower.hpp) and the invariants watched
// (detail/invariant_monitor.hpp).
template <class Stepper>
class Driver {
 public:
  Driver(const Dive& dive, const SimulateOptions& options, detail::DynamicsEngine* system,
         Stepper stepper)
      : dive_(dive),
        options_(options),
        system_(*system),
        stepper_(std::move(stepper)),
        l_ref_(system->l_ref()),
        has_momentum_(dive.L0_B.norm() > 0),
        x_(TakeOffState(dive.L0_B, l_ref_)),
        monitor_(dive.L0_B, x_, l_ref_, options.project_invariants),
        follower_(MomentumFrame(dive.L0_B), QuaternionOf(x_)),
        schedule_(options.samples, dive.duration) {}

  SimulationResult Run() {
    EmitSample(0.0, x_);
    const double T = dive_.duration;
    // the breakpoints, then T (indexed, not appended: a dive allocates little)
    const std::vector<double> stops = dive_.motion.Breakpoints(0, T);
    result_.intervals.reserve(stops.size() + 1);
    double t = 0;
    for (size_t s = 0; s <= stops.size(); ++s) {
      const double b = s < stops.size() ? stops[s] : T;
      result_.intervals.push_back(Stage(t, b));
      t = b;
    }
    result_.time = T;
    result_.L_B = MomentumOf(x_, l_ref_);
    result_.q_WB = QuaternionOf(x_).normalized();
    if (result_.q_WB.w() < 0) result_.q_WB.coeffs() *= -1;
    result_.angles = follower_.angles();
    result_.max_tilt = follower_.max_tilt();
    result_.dynamic_phase = has_momentum_ ? x_[7] : 0;
    monitor_.Report(&result_.diagnostics);
    result_.diagnostics.rhs_evaluations = system_.evaluations();
    return std::move(result_);
  }

 private:
  // The stage [t0, t1] between two breakpoints, span by span, summarised.
  IntervalSummary Stage(double t0, double t1) {
    IntervalSummary interval;
    interval.start = t0;
    interval.end = t1;
    for (int c = 0; c < dive_.body.num_coordinates(); ++c)
      if (dive_.motion.MovesDuring(c, t0, t1))
        interval.moving.push_back(dive_.body.coordinate(c).name);
    interval.angles_start = follower_.angles();
    const double phase_start = x_[7];
    // step exactly onto the knots of measured tables inside the stage
    const std::vector<double> knots = dive_.motion.Knots(t0, t1);
    double a = t0;
    for (size_t k = 0; k <= knots.size(); ++k) {
      const double p = k < knots.size() ? knots[k] : t1;
      Span(a, p);
      a = p;
    }
    interval.angles_end = follower_.angles();
    interval.dynamic_phase = has_momentum_ ? x_[7] - phase_start : 0;
    interval.mean_energy = l_ref_ * (x_[7] - phase_start) / (2 * (t1 - t0));
    return interval;
  }

  // The span [t0, t1], in closed form where the body is rigid and the closed form applies.
  void Span(double t0, double t1) {
    system_.SetInterval(t0, t1);
    std::optional<FreeRotation> exact;
    if (options_.closed_form_rigid && system_.interval_is_rigid())
      exact = FreeRotation::Make(system_.rigid_inertia(), MomentumOf(x_, l_ref_));
    if (exact) {
      ClosedFormSpan(*exact, t0, t1);
      rate_ = -1;  // the next span measures its own
    } else {
      IntegrateSpan(t0, t1);
    }
  }

  // Integrates from t0 to t1 exactly; dt_ carries the step-size suggestion across spans.
  void IntegrateSpan(double t0, double t1) {
    DiveState& x = x_;
    Diagnostics& d = result_.diagnostics;
    if (dt_ < 0)
      dt_ = detail::StartingStep(system_, x, t0, t1, options_.rtol, Stepper::kErrorOrder);
    double t = t0;
    while (t < t1) {
      if (d.steps + d.rejected_steps >= options_.max_steps)
        detail::ThrowTooManySteps(options_.max_steps);
      // cap the step so the body turns at most max_step_angle, at the rate of the last step
      // (|Omega| at the start of the flight and after a span in closed form; the angles
      // are continuous at the breakpoints, so the last step's rate carries over to the next span)
      if (rate_ < 0) rate_ = system_.Omega(x, t).norm();
      double h = dt_;
      if (rate_ > 0) h = std::min(h, options_.max_step_angle / rate_);
      bool to_end = false;
      if (t + h >= t1 - 1e-14 * std::max(1.0, std::abs(t1))) {
        h = t1 - t;
        to_end = true;
      }
      const DiveState x_old = x;
      const double t_old = t;
      if (!stepper_.TryStep(x, t, h)) {
        ++d.rejected_steps;
        dt_ = h;
        if (!(dt_ > 1e-14 * std::max(1.0, t1)))
          throw SimulationError("step size underflow at t = " + std::to_string(t) + " s");
        continue;
      }
      if (to_end) t = t1;
      // keep the suggestion of a full step, not of one shortened to land on t1
      dt_ = to_end ? std::max(dt_, h) : h;
      Accept(x_old, t_old, t);
      rate_ = AngleFollower::StepAngle(QuaternionOf(x_old), QuaternionOf(x)) / (t - t_old);
    }
    // the angles at the end of the span exactly, unwrapped against the followed ones
    follower_.Settle(follower_.angles(), QuaternionOf(x).normalized());
  }

  // An accepted step from (x_old, t_old) to (x_, t): diagnostics, projection, the samples
  // inside the step, the angles.
  void Accept(const DiveState& x_old, double t_old, double t) {
    ++result_.diagnostics.steps;
    detail::RequireFinite(x_, t);
    const Eigen::Quaterniond q = monitor_.Accept(x_);
    // samples inside this step, from extra steps off the trajectory
    while (schedule_.DueBy(t)) {
      const double ts = schedule_.next();
      if (ts >= t) {
        EmitSample(ts, x_, &follower_.angles());
      } else {
        DiveState xs = x_old;
        stepper_.StepOff(xs, t_old, ts);
        EmitSample(ts, xs, &follower_.angles());
      }
    }
    follower_.Track(q);
  }

  // Advances over the rigid span [t0, t1] in closed form. The angles are followed through
  // evenly spaced sub-samples of L_B, where tilt and twist and the somersault less the turn
  // about l_W depend on L_B alone: R_W'B(t) = R_y(Turn(t)) R_W'B(t0) Lift(L_B(t)). Sub-samples
  // are 8 or more per period of L_B and, like the integrator's steps, close enough that the body
  // turns at most max_step_angle between them.
  void ClosedFormSpan(const FreeRotation& f, double t0, double t1) {
    const double T = t1 - t0;
    const double want =
        std::max({1.0, 8 * T / f.period(), T * f.max_rate() / options_.max_step_angle});
    if (want > static_cast<double>(options_.max_steps))
      detail::ThrowTooManySteps(options_.max_steps);
    const long n = static_cast<long>(std::ceil(want));
    const double dt = T / n;
    const double phase0 = x_[7];
    const Eigen::Quaterniond q0 = QuaternionOf(x_).normalized();
    const Eigen::Matrix3d R_WpB0 = follower_.R_WpW() * q0.toRotationMatrix();
    BodyAngles lift = follower_.angles();  // of R_W'B0 Lift(L_B(t)), unwrapped; Lift(L_B(t0)) = 1
    FreeRotation::Stepper sub = f.Steps(0, dt, R_WpB0);
    // the state, L_B (kg m^2/s) and the angles near it (for unwrapping the exact ones) at
    // tau = t - t0 in the sub-sample after `lift`
    Eigen::Vector3d L;
    BodyAngles near;
    auto at = [&](double tau) {
      Eigen::Quaterniond q;
      double turn;
      f.At(tau, &L, &q, &turn);
      near = lift;
      near.somersault += turn;
      return detail::StateOf(L, q0 * q, phase0 + 2 * f.energy() * tau / l_ref_, l_ref_);
    };
    for (long k = 1; k <= n; ++k) {
      const double tk = k == n ? t1 : t0 + k * dt;
      while (schedule_.DueBy(tk)) {
        const double ts = schedule_.next();
        const DiveState xs = at(ts - t0);
        EmitSample(ts, xs, &near);
      }
      if (k == n) break;
      sub.Next();
      follower_.Track(sub.lifted(), &lift);
    }
    x_ = at(T);
    detail::RequireFinite(x_, t1);
    const Eigen::Quaterniond q1 = QuaternionOf(x_);
    monitor_.AcceptExact(q1, L);
    follower_.Settle(near, q1);
    ++result_.diagnostics.closed_form_intervals;
  }

  // The sample at ts (s) of state x, when one is due, its angles unwrapped against *near (the
  // followed angles if null).
  void EmitSample(double ts, const DiveState& x_in, const BodyAngles* near = nullptr) {
    if (!schedule_.DueBy(ts)) return;
    DiveState x = x_in;
    monitor_.Restore(x);  // as on the trajectory itself
    const Eigen::Quaterniond q = QuaternionOf(x).normalized();
    Samples& s = result_.samples;
    s.t.push_back(ts);
    s.L_B.push_back(MomentumOf(x, l_ref_));
    s.q_WB.push_back(q);
    s.angles.push_back(near ? follower_.Follow(*near, q) : follower_.angles());
    schedule_.Pop();
  }

  const Dive& dive_;
  const SimulateOptions& options_;
  detail::DynamicsEngine& system_;
  Stepper stepper_;
  const double l_ref_;  // kg m^2/s, the state's scale
  const bool has_momentum_;
  DiveState x_;       // at the last accepted step
  double dt_ = -1;    // s, the next step's suggested size; < 0 until the first span sets it
  double rate_ = -1;  // rad/s, body rotation rate of the last step; < 0 until known
  detail::InvariantMonitor monitor_;
  AngleFollower follower_;
  detail::SampleSchedule schedule_;
  SimulationResult result_;
};

// One solve with valid options: the engine for the dive, the stepper the options name, the
// driver over the stages.
SimulationResult Solve(const Dive& dive, const SimulateOptions& options) {
  const double l0 = dive.L0_B.norm();
  detail::DynamicsEngine system(dive.body, dive.motion, l0 > 0 ? l0 : 1.0);
  // each method runs with the same absolute and relative tolerance on the order-one state
  return detail::WithStepper(options.integrator, &system, options.rtol, [&](auto stepper) {
    return Driver<decltype(stepper)>(dive, options, &system, std::move(stepper)).Run();
  });
}

// The difference of two solves' final states (ErrorEstimate without its tolerances); l > 0 the
// momentum's magnitude (1 for a dive without momentum).
ErrorEstimate CompareFinal(const SimulationResult& r, const SimulationResult& reference, double l) {
  ErrorEstimate e;
  e.orientation = r.q_WB.angularDistance(reference.q_WB);
  e.momentum = (r.L_B - reference.L_B).norm() / (l > 0 ? l : 1.0);
  e.somersault = std::abs(r.angles.somersault - reference.angles.somersault);
  e.twist = std::abs(r.angles.twist - reference.angles.twist);
  e.tilt = std::abs(r.angles.tilt - reference.angles.tilt);
  return e;
}

// The tightest tolerance SimulateOptions accepts; the tightest one an error estimate can check
// (its reference solve kErrorEstimateRatio tighter still); the smallest accuracy target: below
// about 1e-12 rad the rounding errors of the steps, not the tolerance, set the final error.
constexpr double kMinRtol = 1e-15;
constexpr double kMinAccuracyRtol = kMinRtol * kErrorEstimateRatio;
constexpr double kMinAccuracy = 1e-12;
// Solves with tighter tolerances that accuracy may take before it gives up.
constexpr int kMaxAccuracyRounds = 6;

}  // namespace

bool SimulateOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(rtol >= 1e-15 && rtol <= 1e-2))
    return fail("rtol must lie in [1e-15, 1e-2]; got " + std::to_string(rtol));
  if (samples < 0 || samples > 10'000'000) return fail("samples must lie in [0, 10000000]");
  if (!(max_step_angle > 0 && max_step_angle <= 3))
    return fail("max_step_angle must lie in (0, 3] rad");
  if (max_steps < 1) return fail("max_steps must be positive");
  if (!(accuracy == 0 || (accuracy >= kMinAccuracy && accuracy <= 1)))
    return fail(
        fmt::format("accuracy must be 0 (none) or lie in [1e-12, 1] rad; got {:g}", accuracy));
  return true;
}

double SimulationResult::somersaults() const { return angles.somersault / (2 * std::numbers::pi); }
double SimulationResult::twists() const { return angles.twist / (2 * std::numbers::pi); }

std::span<const IntegratorInfo> Integrators() { return kIntegrators; }

const char* IntegratorName(Integrator integrator) {
  return detail::NameIn(Integrators(), &IntegratorInfo::integrator, integrator);
}

std::optional<Integrator> IntegratorNamed(std::string_view name) {
  return detail::ValueNamed(Integrators(), &IntegratorInfo::integrator, name);
}

SimulationResult Simulate(const Dive& dive, const SimulateOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("simulate: " + why);
  if (!(dive.duration > 0))
    throw std::invalid_argument("simulate: the dive's duration must be positive; got " +
                                std::to_string(dive.duration) + " s");
  if (!options.estimate_error && options.accuracy == 0) return Solve(dive, options);

  SimulateOptions o = options;
  for (int round = 1;; ++round) {
    SimulationResult r = Solve(dive, o);
    SimulateOptions reference = o;
    reference.samples = 0;
    reference.rtol = std::max(o.rtol / kErrorEstimateRatio, kMinRtol);
    reference.estimate_error = false;
    reference.accuracy = 0;
    ErrorEstimate e = CompareFinal(r, Solve(dive, reference), dive.L0_B.norm());
    e.rtol = o.rtol;
    e.reference_rtol = reference.rtol;
    e.solves = 2 * round;
    if (options.accuracy == 0 || e.orientation <= options.accuracy) {
      r.diagnostics.error_estimate = e;
      return r;
    }
    if (o.rtol <= kMinAccuracyRtol || round == kMaxAccuracyRounds)
      throw SimulationError(fmt::format(
          "the accuracy {:g} rad is out of reach: the final orientation's error estimate is "
          "{:.2g} rad at rtol {:.2g} after {} solves (the tightest rtol an estimate can check is "
          "{:g}; below about 1e-12 rad rounding errors dominate)",
          options.accuracy, e.orientation, o.rtol, e.solves, kMinAccuracyRtol));
    // error ~ rtol: aim at half the target, at most a thousandfold tighter per round
    o.rtol = std::max(kMinAccuracyRtol,
                      o.rtol * std::clamp(0.5 * options.accuracy / e.orientation, 1e-3, 0.5));
  }
}

}  // namespace salto
