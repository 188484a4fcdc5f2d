#include "salto/simulate.hpp"

#include <algorithm>
#include <array>
#include <type_traits>
// GCC 12 reports odeint's stepper copy as maybe-uninitialized (its scratch buffers are resized
// before first use); silence that one false positive for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>

#include "detail/atan2.hpp"
#include "detail/rkf78.hpp"
#include "salto/dynamics.hpp"
#include "salto/free_rotation.hpp"

namespace salto {
namespace {

namespace odeint = boost::numeric::odeint;

Eigen::Quaterniond QuaternionOf(const DiveState& x) {
  return Eigen::Quaterniond(x[3], x[4], x[5], x[6]);
}
Eigen::Vector3d MomentumOf(const DiveState& x, double l_ref) {
  return l_ref * Eigen::Vector3d(x[0], x[1], x[2]);
}
// |L_B| / l_ref of the state
double ScaledMomentumNorm(const DiveState& x) {
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

constexpr IntegratorInfo kIntegrators[] = {
    {Integrator::kRungeKuttaFehlberg78, "rkf78", "Runge-Kutta-Fehlberg 7(8)"},
    {Integrator::kCashKarp54, "cash_karp54", "Cash-Karp 4(5)"},
    {Integrator::kDormandPrince5, "dopri5", "Dormand-Prince 5(4)"},
    {Integrator::kBulirschStoer, "bulirsch_stoer", "Bulirsch-Stoer extrapolation"},
};

// salto's own Fehlberg 7(8) stepper (detail/rkf78.hpp); the other methods are odeint's.
using Rkf78 = detail::Rkf78<std::tuple_size_v<DiveState>>;

// Whether controlled stepper C steps with rkf78.
template <class C>
constexpr bool IsRkf78() {
  return std::is_same_v<C, Rkf78>;
}

// The driver of one simulation: steps interval by interval, observes accepted steps, and takes
// extra steps off the trajectory for the samples. Controlled is an odeint controlled stepper.
template <class Controlled>
class Driver {
 public:
  Driver(const Dive& dive, const SimulateOptions& options, ReducedDynamics* system,
         Controlled controlled)
      : dive_(dive),
        options_(options),
        system_(*system),
        controlled_(std::move(controlled)),
        l0_(dive.L0_B.norm()),
        l_W0_(dive.L0_B),
        R_WpW_(MomentumFrame(dive.L0_B)) {}

  SimulationResult Run() {
    const double T = dive_.duration;
    // sample times, evenly spaced, both ends included
    if (options_.samples > 0) {
      const int n = options_.samples;
      for (int k = 0; k < n; ++k) sample_times_.push_back(k == n - 1 ? T : T * k / (n - 1));
    }
    // state at take-off
    DiveState x{};
    const double l_ref = system_.l_ref();
    for (int i = 0; i < 3; ++i) x[i] = dive_.L0_B[i] / l_ref;
    x[3] = 1;
    l_hat_ = ScaledMomentumNorm(x);
    angles_ = SomersaultTiltTwist(R_WpW_, QuaternionOf(x));
    EmitSamplesAt(0.0, x);

    // the breakpoints, then T (indexed, not appended: a dive allocates little)
    const std::vector<double> stops = dive_.motion.Breakpoints(0, T);
    double t = 0, dt = -1;  // the first integrated interval estimates it
    for (size_t s = 0; s <= stops.size(); ++s) {
      const double b = s < stops.size() ? stops[s] : T;
      IntervalSummary interval;
      interval.start = t;
      interval.end = b;
      for (int c = 0; c < dive_.body.num_coordinates(); ++c)
        if (dive_.motion.MovesDuring(c, t, b))
          interval.moving.push_back(dive_.body.coordinate(c).name);
      interval.angles_start = angles_;
      const double phase_start = x[7];
      // step exactly onto the knots of measured tables inside the interval
      const std::vector<double> knots = dive_.motion.Knots(t, b);
      double a = t;
      for (size_t k = 0; k <= knots.size(); ++k) {
        const double p = k < knots.size() ? knots[k] : b;
        system_.SetInterval(a, p);
        rate_ = -1;
        std::optional<FreeRotation> exact;
        if (options_.closed_form_rigid && system_.interval_is_rigid())
          exact = FreeRotation::Make(system_.rigid_inertia(), MomentumOf(x, l_ref));
        if (exact)
          Propagate(*exact, x, a, p);
        else
          Integrate(x, a, p, dt);
        a = p;
      }
      t = b;
      interval.angles_end = angles_;
      interval.dynamic_phase = l0_ > 0 ? x[7] - phase_start : 0;
      interval.mean_energy = l_ref * (x[7] - phase_start) / (2 * (b - interval.start));
      result_.intervals.push_back(std::move(interval));
    }

    result_.time = T;
    result_.L_B = MomentumOf(x, l_ref);
    result_.q_WB = QuaternionOf(x).normalized();
    if (result_.q_WB.w() < 0) result_.q_WB.coeffs() *= -1;
    result_.angles = angles_;
    // tilt = asin(-R_W'B(1, 2)), increasing in it: the largest followed sine is the largest tilt
    result_.max_tilt = std::max(result_.max_tilt, std::asin(std::min(1.0, max_sin_tilt_)));
    result_.dynamic_phase = l0_ > 0 ? x[7] : 0;
    if (l_hat_ > 0) result_.diagnostics.norm_defect = defect_ / l_hat_;
    if (l0_ > 0) result_.diagnostics.momentum_drift = std::sqrt(drift2_) / l0_;
    result_.diagnostics.rhs_evaluations = system_.evaluations();
    return std::move(result_);
  }

 private:
  // Steps from t0 to t1 exactly; dt carries the step-size suggestion across intervals.
  void Integrate(DiveState& x, double t0, double t1, double& dt) {
    if (dt < 0) dt = StartingStep(x, t0, t1);
    double t = t0;
    while (t < t1) {
      if (result_.diagnostics.steps + result_.diagnostics.rejected_steps >= options_.max_steps)
        throw SimulationError("more than " + std::to_string(options_.max_steps) +
                              " integration steps; loosen rtol or shorten the flight");
      // cap the step so the body turns at most max_step_angle, at the rate of the last step
      // (|Omega| at the start of the flight and of each interval, whose shape may jump)
      if (rate_ < 0) rate_ = system_.Omega(x, t).norm();
      double h = dt;
      if (rate_ > 0) h = std::min(h, options_.max_step_angle / rate_);
      bool to_end = false;
      if (t + h >= t1 - 1e-14 * std::max(1.0, std::abs(t1))) {
        h = t1 - t;
        to_end = true;
      }
      const DiveState x_old = x;
      const double t_old = t;
      double h_try = h;
      PrepareStep(t, h_try);
      if (!TryStep(x, t, h_try)) {
        ++result_.diagnostics.rejected_steps;
        dt = h_try;
        if (!(dt > 1e-14 * std::max(1.0, t1)))
          throw SimulationError("step size underflow at t = " + std::to_string(t) + " s");
        continue;
      }
      if (to_end) t = t1;
      // keep the suggestion of a full step, not of one shortened to land on t1
      dt = to_end ? std::max(dt, h_try) : h_try;
      Accept(x_old, t_old, x, t);
      rate_ = StepAngle(QuaternionOf(x_old), QuaternionOf(x)) / (t - t_old);
    }
    // the angles at the end of the interval exactly, unwrapped against the followed ones
    angles_ = Follow(angles_, QuaternionOf(x).normalized());
    result_.max_tilt = std::max(result_.max_tilt, std::abs(angles_.tilt));
  }

  // One controlled step from (x, t) of size h: true and x, t advanced when accepted; h becomes
  // the size suggested for the next step, or for the retry.
  bool TryStep(DiveState& x, double& t, double& h) {
    if constexpr (IsRkf78<Controlled>())
      return controlled_.TryStep(staged_, x, t, h) == detail::StepResult::kAccepted;
    else
      return controlled_.try_step(std::ref(system_), x, t, h) == odeint::success;
  }

  // The shape terms at the stage times of a step of rkf78 from t with size h, computed together
  // ahead of the stages, which then read them without a lookup: they depend on time alone
  // (ReducedDynamics::PrepareStages). odeint's methods evaluate as they go.
  void PrepareStep(double t, double h) {
    if constexpr (IsRkf78<Controlled>()) system_.PrepareStages(t, h, Rkf78::Tableau::c);
  }

  // A first step size from the sizes of x, x' and x'' in the error norm (Hairer, Norsett &
  // Wanner, Solving Ordinary Differential Equations I, section II.4), with the order of the
  // stepper's error estimate (7 for an extrapolation method, which has none fixed): two
  // evaluations instead of the several tiny steps of a fixed guess.
  double StartingStep(const DiveState& x, double t0, double t1) {
    double order = 7;
    if constexpr (IsRkf78<Controlled>())
      order = Rkf78::Tableau::kErrorOrder;
    else if constexpr (requires { Controlled::stepper_type::error_order_value; })
      order = Controlled::stepper_type::error_order_value;
    const double tol = options_.rtol;
    auto norm = [&](const DiveState& v) {
      double sum = 0;
      for (size_t i = 0; i < v.size(); ++i) {
        const double e = v[i] / (tol + tol * std::abs(x[i]));
        sum += e * e;
      }
      return std::sqrt(sum / v.size());
    };
    DiveState f0, f1, x1;
    system_(x, f0, t0);
    const double d0 = norm(x), d1 = norm(f0);
    const double h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
    for (size_t i = 0; i < x.size(); ++i) x1[i] = x[i] + h0 * f0[i];
    system_(x1, f1, t0 + h0);
    for (size_t i = 0; i < x.size(); ++i) f1[i] = (f1[i] - f0[i]) / h0;
    const double d = std::max(d1, norm(f1));
    const double h1 = d <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / d, 1 / (order + 1));
    return std::min({100 * h0, h1, t1 - t0});
  }

  // Advances x over the rigid interval [t0, t1] in closed form. The angles are followed through
  // evenly spaced sub-samples of L_B, where tilt and twist and the somersault less the turn
  // about l_W depend on L_B alone: R_W'B(t) = R_y(Turn(t)) R_W'B(t0) Lift(L_B(t)). Sub-samples
  // are 8 or more per period of L_B and, like the integrator's steps, close enough that the body
  // turns at most max_step_angle between them.
  void Propagate(const FreeRotation& f, DiveState& x, double t0, double t1) {
    const double T = t1 - t0;
    const double want =
        std::max({1.0, 8 * T / f.period(), T * f.max_rate() / options_.max_step_angle});
    if (want > static_cast<double>(options_.max_steps))
      throw SimulationError("more than " + std::to_string(options_.max_steps) +
                            " integration steps; loosen rtol or shorten the flight");
    const long n = static_cast<long>(std::ceil(want));
    const double dt = T / n, l_ref = system_.l_ref();
    const Eigen::Quaterniond q0 = QuaternionOf(x).normalized();
    const Eigen::Matrix3d R_WpB0 = R_WpW_ * q0.toRotationMatrix();
    BodyAngles lift = angles_;  // of R_W'B0 Lift(L_B(t)), unwrapped; Lift(L_B(t0)) = 1
    FreeRotation::Stepper sub = f.Steps(0, dt, R_WpB0);
    // the angles at a time in the sub-sample after `lift`, given the turn there, for unwrapping
    // the exact ones there
    auto near = [&](double turn) {
      BodyAngles a = lift;
      a.somersault += turn;
      return a;
    };
    for (long k = 1; k <= n; ++k) {
      const double tk = k == n ? t1 : t0 + k * dt;
      while (next_sample_ < sample_times_.size() && sample_times_[next_sample_] <= tk) {
        const double ts = sample_times_[next_sample_];
        Eigen::Vector3d L;
        Eigen::Quaterniond q;
        double turn;
        f.At(ts - t0, &L, &q, &turn);
        const BodyAngles a = near(turn);
        EmitSamplesAt(ts, StateOf(L, q0 * q, x[7] + 2 * f.energy() * (ts - t0) / l_ref), &a);
      }
      if (k == n) break;
      sub.Next();
      Track(sub.lifted(), &lift);
    }
    Eigen::Vector3d L;
    Eigen::Quaterniond q;
    double turn;
    f.At(T, &L, &q, &turn);
    const BodyAngles a = near(turn);
    x = StateOf(L, q0 * q, x[7] + 2 * f.energy() * T / l_ref);
    for (double v : x)
      if (!std::isfinite(v))
        throw SimulationError("the state is not finite at t = " + std::to_string(t1) + " s");
    const Eigen::Quaterniond q1 = QuaternionOf(x);
    if (l0_ > 0) drift2_ = std::max(drift2_, (q1 * L - l_W0_).squaredNorm());
    angles_ = Follow(a, q1);
    result_.max_tilt = std::max(result_.max_tilt, std::abs(angles_.tilt));
    ++result_.diagnostics.closed_form_intervals;
  }

  DiveState StateOf(const Eigen::Vector3d& L_B, const Eigen::Quaterniond& q_WB,
                    double phase) const {
    const Eigen::Quaterniond q = q_WB.normalized();
    const double l_ref = system_.l_ref();
    return {L_B.x() / l_ref, L_B.y() / l_ref, L_B.z() / l_ref, q.w(), q.x(), q.y(), q.z(), phase};
  }

  void Accept(const DiveState& x_old, double t_old, DiveState& x, double t) {
    ++result_.diagnostics.steps;
    for (double v : x)
      if (!std::isfinite(v))
        throw SimulationError("the state is not finite at t = " + std::to_string(t) + " s");
    const double l_now = ScaledMomentumNorm(x);
    defect_ = std::max(defect_, std::abs(l_now - l_hat_));
    // projected, q is unit to rounding already
    if (options_.project_invariants) Project(x, l_now);
    const Eigen::Quaterniond q =
        options_.project_invariants ? QuaternionOf(x) : QuaternionOf(x).normalized();
    if (l0_ > 0)
      drift2_ = std::max(drift2_, (q * MomentumOf(x, system_.l_ref()) - l_W0_).squaredNorm());
    // samples inside this step, from extra steps off the trajectory
    while (next_sample_ < sample_times_.size() && sample_times_[next_sample_] <= t) {
      const double ts = sample_times_[next_sample_];
      if (ts >= t) {
        EmitSamplesAt(ts, x, &angles_);
      } else {
        DiveState xs = x_old;
        StepOff(xs, t_old, ts);
        EmitSamplesAt(ts, xs, &angles_);
      }
    }
    Track(R_WpW_ * q.toRotationMatrix(), &angles_);
  }

  // Advances x from t0 to t1 < t0 + (the accepted step from t0), off the trajectory.
  void StepOff(DiveState& x, double t0, double t1) {
    // a shorter step than an accepted one of the same method: one step is accurate enough
    if constexpr (IsRkf78<Controlled>()) {
      PrepareStep(t0, t1 - t0);
      controlled_.DoStep(staged_, x, t0, t1 - t0);
    } else if constexpr (requires { controlled_.stepper(); }) {
      controlled_.stepper().do_step(std::ref(system_), x, t0, t1 - t0);
    } else {
      // extrapolation methods have no single step: a copy of the controller goes there
      Controlled controlled = controlled_;
      double t = t0, h = t1 - t0;
      while (t1 - t > 1e-15 * std::max(1.0, std::abs(t1))) {
        h = std::min(h, t1 - t);
        controlled.try_step(std::ref(system_), x, t, h);  // advances t on success
      }
    }
  }

  // Restores |L_B| = l and |q_WB| = 1 by scaling, given |L_B| = l_now.
  void Project(DiveState& x, double l_now) const {
    const double sL = l_now > 0 ? l_hat_ / l_now : 1.0;
    for (int i = 0; i < 3; ++i) x[i] *= sL;
    const double qn = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]);
    for (int i = 3; i < 7; ++i) x[i] /= qn;
  }

  // Follows the somersault and twist of R_W'B from *a to within 1.3e-5 rad (detail::Atan2: enough
  // to unwrap the exact angles against, which Follow evaluates at the ends of the stages and at
  // the samples), and notes the tilt's sine for max_tilt; a->tilt is left as it was.
  void Track(const Eigen::Matrix3d& R_WpB, BodyAngles* a) {
    a->somersault = Unwrap(a->somersault, detail::Atan2(R_WpB(0, 2), R_WpB(2, 2)));
    a->twist = Unwrap(a->twist, detail::Atan2(R_WpB(1, 0), R_WpB(1, 1)));
    max_sin_tilt_ = std::max(max_sin_tilt_, std::abs(R_WpB(1, 2)));
  }

  // The angle (rad) between orientations q0 and q1, as Eigen's angularDistance, to 3e-5 rad:
  // it only caps the next step.
  static double StepAngle(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1) {
    const Eigen::Quaterniond d = q0.conjugate() * q1;
    return 2 * detail::Atan2(d.vec().norm(), std::abs(d.w()));
  }

  // Angles of orientation q, unwrapped relative to `previous`.
  BodyAngles Follow(const BodyAngles& previous, const Eigen::Quaterniond& q) const {
    BodyAngles raw = SomersaultTiltTwist(R_WpW_, q);
    raw.somersault = Unwrap(previous.somersault, raw.somersault);
    raw.twist = Unwrap(previous.twist, raw.twist);
    return raw;
  }

  void EmitSamplesAt(double ts, const DiveState& x_in, const BodyAngles* previous = nullptr) {
    if (next_sample_ >= sample_times_.size() || sample_times_[next_sample_] > ts) return;
    DiveState x = x_in;
    // as on the trajectory itself
    if (options_.project_invariants) Project(x, ScaledMomentumNorm(x));
    const Eigen::Quaterniond q = QuaternionOf(x).normalized();
    Samples& s = result_.samples;
    s.t.push_back(ts);
    s.L_B.push_back(MomentumOf(x, system_.l_ref()));
    s.q_WB.push_back(q);
    s.angles.push_back(previous ? Follow(*previous, q) : angles_);
    ++next_sample_;
  }

  const Dive& dive_;
  const SimulateOptions& options_;
  ReducedDynamics& system_;
  // rkf78's view of the system: the stages of the step PrepareStep prepared
  struct Staged {
    ReducedDynamics& system;
    void Stage(int k, const DiveState& x, DiveState& dxdt) { system.StageDerivative(k, x, dxdt); }
  } staged_{system_};
  Controlled controlled_;
  double l0_;
  Eigen::Vector3d l_W0_;
  Eigen::Matrix3d R_WpW_;
  double l_hat_ = 0;
  double rate_ = -1;  // rad/s: body rotation rate of the last step; < 0 until known
  // at the last accepted step (sub-sample): somersault and twist followed to 1.3e-5 rad between
  // exact evaluations (Track), the tilt of the last exact one
  BodyAngles angles_;
  double max_sin_tilt_ = 0;  // largest |sin tilt| followed
  // largest ||L_B| - l| (scaled state) and |l_W - l_W(0)|^2 ((kg m^2/s)^2) over the accepted steps
  // and stage ends, divided once at the end into the diagnostics
  double defect_ = 0, drift2_ = 0;
  std::vector<double> sample_times_;
  size_t next_sample_ = 0;
  SimulationResult result_;
};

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
  return true;
}

double SimulationResult::somersaults() const { return angles.somersault / (2 * std::numbers::pi); }
double SimulationResult::twists() const { return angles.twist / (2 * std::numbers::pi); }

std::span<const IntegratorInfo> Integrators() { return kIntegrators; }

const char* IntegratorName(Integrator integrator) {
  for (const IntegratorInfo& i : kIntegrators)
    if (i.integrator == integrator) return i.name;
  assert(false);
  return "";
}

std::optional<Integrator> IntegratorNamed(std::string_view name) {
  for (const IntegratorInfo& i : kIntegrators)
    if (name == i.name) return i.integrator;
  return std::nullopt;
}

SimulationResult Simulate(const Dive& dive, const SimulateOptions& options) {
  assert(options.IsValid(nullptr));
  assert(dive.duration > 0);
  const double l0 = dive.L0_B.norm();
  ReducedDynamics system(dive.body, dive.motion, l0 > 0 ? l0 : 1.0);
  const double tol = options.rtol;
  // each method runs with the same absolute and relative tolerance on the order-one state
  auto run = [&](auto controlled) {
    return Driver<decltype(controlled)>(dive, options, &system, std::move(controlled)).Run();
  };
  switch (options.integrator) {
    case Integrator::kCashKarp54:
      return run(odeint::make_controlled(tol, tol, odeint::runge_kutta_cash_karp54<DiveState>()));
    case Integrator::kDormandPrince5:
      return run(odeint::make_controlled(tol, tol, odeint::runge_kutta_dopri5<DiveState>()));
    case Integrator::kBulirschStoer:
      return run(odeint::bulirsch_stoer<DiveState>(tol, tol));
    case Integrator::kRungeKuttaFehlberg78:
      break;
  }
  return run(Rkf78(tol, tol));
}

}  // namespace salto
