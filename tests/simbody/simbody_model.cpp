#include "simbody_model.hpp"

#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <concepts>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

// Simbody 3.7's index types (SimTK_DEFINE_UNIQUE_INDEX_TYPE) compare only with built-in
// integers, through an implicit conversion to int. Under C++20 rewritten comparisons make every
// `index == index` ambiguous (the member and its reversed form each need one conversion), a hard
// error inside Simbody's own headers. An exact-match comparison for exactly those types, found by
// argument-dependent lookup and declared before the headers, resolves it without changing them.
namespace SimTK {
template <class T>
concept SimbodyIndex = requires(const T& c, T& m) {
  { c.isValid() } -> std::same_as<bool>;
  { c.isValidExtended() } -> std::same_as<bool>;
  m.invalidate();
  static_cast<int>(c);
};
template <SimbodyIndex T>
bool operator==(const T& a, const T& b) {
  return static_cast<int>(a) == static_cast<int>(b);
}
}  // namespace SimTK

// Simbody reaches this file as a SYSTEM include (CMake marks the include directories of its
// imported targets so), which already hides the warnings of its headers. Should it ever come in
// as an ordinary -I path, its headers would warn under -Wall -Wextra against this file (unused
// parameters of inline virtuals, ignored qualifiers, std::iterator, copy constructors without a
// base initialiser); those are Simbody's, so silence them for the include only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wignored-qualifiers"
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#pragma GCC diagnostic ignored "-Wextra"
// clang 14 with libstdc++ 12 in C++20 rejects MultibodyGraphMaker.h (its inline members index
// vectors of classes defined further down); the builder does not use it, so its guard is set
#if defined(__clang__)
#define SimTK_SIMMATH_MULTIBODY_GRAPH_MAKER_H_
#endif
#include <Simbody.h>
#pragma GCC diagnostic pop

namespace salto::testing {

// ---------------------------------------------------------------------------------------------
// Shape accelerations

ShapeAccelerations::ShapeAccelerations(const BodyModel& body, const Motion& motion)
    : tracks_(body.num_coordinates()) {
  for (const CoordinateMotionSpec& spec : motion.specs()) {
    const int c = body.FindCoordinate(spec.coordinate);
    if (c < 0) throw std::invalid_argument("unknown coordinate '" + spec.coordinate + "'");
    if (spec.sampled)
      throw std::invalid_argument("coordinate '" + spec.coordinate +
                                  "' follows measured angles: no analytic acceleration");
    tracks_[c].start = spec.start;
    tracks_[c].moves = spec.moves;
  }
}

double ShapeAccelerations::operator()(int i, double t, Motion::Side side) const {
  const Track& track = tracks_[i];
  double from = track.start;  // angle at the start of the current move
  for (const Move& m : track.moves) {
    const double end = m.at + m.duration;
    // same one-sided convention as salto::Motion::Evaluate
    const bool before = side == Motion::Side::kRight ? t < m.at : t <= m.at;
    if (before) return 0;
    const bool after = side == Motion::Side::kRight ? t >= end : t > end;
    if (after) {
      from = m.to;
      continue;
    }
    const double s = (t - m.at) / m.duration;
    const double span = m.to - from;
    const double d2 = m.duration * m.duration;
    switch (m.profile) {
      case Profile::kCosine:  // q = q0 + span (1 - cos(pi s)) / 2
        return span * std::numbers::pi * std::numbers::pi / (2 * d2) *
               std::cos(std::numbers::pi * s);
      case Profile::kQuintic:  // q = q0 + span s^3 (10 - 15 s + 6 s^2)
        return span * 60 * s * (1 - s) * (1 - 2 * s) / d2;
      case Profile::kLinear:  // constant rate
        return 0;
    }
    return 0;
  }
  return 0;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Prescribed pins

// State shared by all prescribed pins of one model: the motion, and the end of the interval
// being integrated, which picks the one-sided limit at a breakpoint exactly as salto does (the
// right limit inside the interval, the left one at its end).
struct PrescribedShape {
  PrescribedShape(const BodyModel& body, const Motion& m)
      : motion(m), qddot(body, m), q(m.num_coordinates()), qdot(m.num_coordinates()) {}

  Motion::Side SideAt(double t) const {
    return t >= interval_end ? Motion::Side::kLeft : Motion::Side::kRight;
  }
  void Evaluate(double t) const { motion.Evaluate(t, q.data(), qdot.data(), SideAt(t)); }

  const Motion& motion;
  ShapeAccelerations qddot;
  double interval_end = 0;
  mutable std::vector<double> q, qdot;  // scratch for Motion::Evaluate
};

// One coordinate angle prescribed at the position level: q(t), qdot(t), qddot(t).
class PrescribedAngle : public SimTK::Motion::Custom::Implementation {
 public:
  PrescribedAngle(std::shared_ptr<const PrescribedShape> shape, int coordinate)
      : shape_(std::move(shape)), coordinate_(coordinate) {}

  Implementation* clone() const override { return new PrescribedAngle(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override {
    return SimTK::Motion::Position;
  }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    CheckOne(nq);
    shape_->Evaluate(s.getTime());
    q[0] = shape_->q[coordinate_];
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    CheckOne(nq);
    shape_->Evaluate(s.getTime());
    qdot[0] = shape_->qdot[coordinate_];
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq,
                                    SimTK::Real* qddot) const override {
    CheckOne(nq);
    const double t = s.getTime();
    qddot[0] = shape_->qddot(coordinate_, t, shape_->SideAt(t));
  }

 private:
  static void CheckOne(int nq) {
    if (nq != 1)
      throw std::logic_error("a prescribed pin has one q, Simbody passed " + std::to_string(nq));
  }
  std::shared_ptr<const PrescribedShape> shape_;
  int coordinate_;
};

SimTK::Vec3 ToSimbody(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// salto's rotations are validated orthonormal with det +1: take them as they are.
SimTK::Rotation ToSimbody(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return SimTK::Rotation(m, true);
}

Eigen::Matrix3d ToEigen(const SimTK::Rotation& R) {
  const SimTK::Mat33& M = R.asMat33();
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = M(i, j);
  return m;
}

// Segment mass properties for Simbody, whose inertia is about the body origin (the joint
// centre), not about the CoM: shift by the parallel-axis theorem.
SimTK::MassProperties SegmentMassProperties(const Segment& seg) {
  const Eigen::Matrix3d& I = seg.I_Scm_S;
  // symmetrise: the salto inertia is symmetric only to rounding
  const SimTK::Inertia I_Scm(I(0, 0), I(1, 1), I(2, 2), 0.5 * (I(0, 1) + I(1, 0)),
                             0.5 * (I(0, 2) + I(2, 0)), 0.5 * (I(1, 2) + I(2, 1)));
  const SimTK::Vec3 com = ToSimbody(seg.p_SoScm_S);
  return SimTK::MassProperties(seg.mass, com, I_Scm.shiftFromMassCenter(com, seg.mass));
}

// The model: matter subsystem with one mobilized body per segment, plus a massless body
// between consecutive pins of a multi-coordinate joint.
struct Model {
  explicit Model(const Dive& dive)
      : matter(system), shape(std::make_shared<PrescribedShape>(dive.body, dive.motion)) {
    const BodyModel& body = dive.body;
    std::vector<SimTK::MobilizedBodyIndex> index(body.num_segments());
    for (int i = 0; i < body.num_segments(); ++i) {
      const Segment& seg = body.segment(i);
      const SimTK::Body::Rigid rigid(SegmentMassProperties(seg));
      if (seg.parent < 0) {
        // root: Ground frame = space frame W = root frame at t = 0
        SimTK::MobilizedBody::Free free(matter.Ground(), SimTK::Transform(), rigid,
                                        SimTK::Transform());
        root = free.getMobilizedBodyIndex();
        index[i] = root;
        ++mobilized_bodies;
        continue;
      }
      SimTK::MobilizedBody inboard = matter.getMobilizedBody(index[seg.parent]);
      // joint frame J0 in the parent frame: the fixed offset
      SimTK::Transform X_in(ToSimbody(seg.R_PJ0), ToSimbody(seg.p_PoSo_P));
      if (seg.axes.empty()) {
        SimTK::MobilizedBody::Weld weld(inboard, X_in, rigid, SimTK::Transform());
        index[i] = weld.getMobilizedBodyIndex();
        ++mobilized_bodies;
        continue;
      }
      // coordinate k turns frame J_{k-1} into J_k = J_{k-1} Rot(a_k, q_k). A pin turns about the
      // common z axis of its F and M frames, so both are Z_k, a rotation taking z to a_k:
      // R_{J_{k-1} J_k} = Z_k Rz(q_k) Z_k^T = Rot(a_k, q_k). The last J is the segment frame.
      const int n = static_cast<int>(seg.axes.size());
      for (int k = 0; k < n; ++k) {
        const SimTK::Rotation Z(SimTK::UnitVec3(ToSimbody(seg.axes[k])), SimTK::ZAxis);
        const SimTK::Transform X_F = X_in * SimTK::Transform(Z);
        const SimTK::Transform X_M(Z);
        SimTK::MobilizedBody::Pin pin =
            k + 1 == n ? SimTK::MobilizedBody::Pin(inboard, X_F, rigid, X_M)
                       : SimTK::MobilizedBody::Pin(inboard, X_F, SimTK::Body::Massless(), X_M);
        SimTK::Motion::Custom(pin, new PrescribedAngle(shape, seg.first_coordinate + k));
        ++mobilized_bodies;
        inboard = pin;
        X_in = SimTK::Transform();
      }
      index[i] = inboard.getMobilizedBodyIndex();
    }
    system.realizeTopology();
  }

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  std::shared_ptr<PrescribedShape> shape;
  SimTK::MobilizedBodyIndex root;
  int mobilized_bodies = 0;
};

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Central momentum (angular about the system CoM, linear), both in Ground.
Vector6d CentralMomentum(const Model& model, const SimTK::State& s) {
  model.system.realize(s, SimTK::Stage::Velocity);
  const SimTK::SpatialVec h = model.matter.calcSystemCentralMomentum(s);
  Vector6d out;
  out << ToEigen(h[0]), ToEigen(h[1]);
  return out;
}

// Sets the root's six speeds so that the central momentum is (l_W, 0), from Simbody's own
// momentum map: the momentum is affine in the root speeds at a fixed configuration and fixed
// prescribed speeds, so six unit probes give the map exactly.
void SetInitialVelocity(const Model& model, const Eigen::Vector3d& l_W, SimTK::State* s) {
  const SimTK::MobilizedBody& root = model.matter.getMobilizedBody(model.root);
  for (int k = 0; k < 6; ++k) root.setOneU(*s, k, 0);
  const Vector6d h0 = CentralMomentum(model, *s);
  Eigen::Matrix<double, 6, 6> map;
  for (int k = 0; k < 6; ++k) {
    root.setOneU(*s, k, 1);
    map.col(k) = CentralMomentum(model, *s) - h0;
    root.setOneU(*s, k, 0);
  }
  Vector6d target;
  target << l_W, Eigen::Vector3d::Zero();
  const Vector6d u = map.fullPivLu().solve(target - h0);
  for (int k = 0; k < 6; ++k) root.setOneU(*s, k, u[k]);
}

// Simbody's integrator of the given kind on the system.
std::unique_ptr<SimTK::Integrator> MakeIntegrator(const SimTK::System& system,
                                                  SimbodyIntegrator kind) {
  switch (kind) {
    case SimbodyIntegrator::kRungeKuttaMerson:
      return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
    case SimbodyIntegrator::kRungeKuttaFeldberg:
      return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
    case SimbodyIntegrator::kRungeKutta3:
      return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  }
  throw std::invalid_argument("unknown Simbody integrator");
}

}  // namespace

SimbodyRun SimulateWithSimbody(const Dive& dive, double accuracy) {
  SimbodyOptions options;
  options.accuracy = accuracy;
  return SimulateWithSimbody(dive, options);
}

SimbodyRun SimulateWithSimbody(const Dive& dive, const SimbodyOptions& options) {
  const double accuracy = options.accuracy;
  const auto wall_start = std::chrono::steady_clock::now();
  Model model(dive);
  const auto integration_start = std::chrono::steady_clock::now();
  const SimTK::MobilizedBody& root = model.matter.getMobilizedBody(model.root);
  SimbodyRun run;
  run.mobilized_bodies = model.mobilized_bodies;

  // initial state: identity root pose, prescribed shape at t = 0, root velocity from L0_B
  const std::vector<double> breakpoints = dive.motion.Breakpoints(0, dive.duration);
  model.shape->interval_end = breakpoints.empty() ? dive.duration : breakpoints.front();
  SimTK::State s = model.system.getDefaultState();
  s.setTime(0);
  model.system.prescribe(s);
  SetInitialVelocity(model, dive.L0_B, &s);
  const Vector6d h_start = CentralMomentum(model, s);
  run.l_W0 = h_start.head<3>();
  const double l0 = dive.L0_B.norm();
  run.initial_momentum_error = (run.l_W0 - dive.L0_B).norm() / (l0 > 0 ? l0 : 1.0);
  run.max_com_speed = h_start.tail<3>().norm() / model.matter.calcSystemMass(s);

  auto observe = [&](const SimTK::State& state) {
    const Vector6d h = CentralMomentum(model, state);
    const double scale = run.l_W0.norm() > 0 ? run.l_W0.norm() : 1.0;
    run.momentum_drift = std::max(run.momentum_drift, (h.head<3>() - run.l_W0).norm() / scale);
    run.max_com_speed =
        std::max(run.max_com_speed, h.tail<3>().norm() / model.matter.calcSystemMass(state));
  };

  // one integrator run per interval between breakpoints, so that no step straddles a jump of
  // the shape acceleration and every stage takes the one-sided limit of its own interval
  std::vector<double> stops = breakpoints;
  stops.push_back(dive.duration);
  for (double t1 : stops) {
    model.shape->interval_end = t1;
    s.invalidateAllCacheAtOrAbove(SimTK::Stage::Time);  // the side at s's time may have changed
    const std::unique_ptr<SimTK::Integrator> integrator =
        MakeIntegrator(model.system, options.integrator);
    SimTK::Integrator& integ = *integrator;
    integ.setAccuracy(accuracy);
    integ.setConstraintTolerance(accuracy);
    integ.setFinalTime(t1);
    integ.setReturnEveryInternalStep(options.observe);
    integ.setAllowInterpolation(false);
    integ.initialize(s);
    while (!integ.isSimulationOver()) {
      integ.stepTo(t1);
      if (options.observe) observe(integ.getState());
    }
    if (integ.getTerminationReason() != SimTK::Integrator::ReachedFinalTime)
      throw std::runtime_error(
          "Simbody stopped at t = " + std::to_string(integ.getTime()) + ": " +
          SimTK::Integrator::getTerminationReasonString(integ.getTerminationReason()));
    run.steps += integ.getNumStepsTaken();
    run.realizations += integ.getNumRealizations();
    s = integ.getState();
  }

  model.system.realize(s, SimTK::Stage::Velocity);
  run.time = s.getTime();
  const Eigen::Matrix3d R_WB = ToEigen(root.getBodyRotation(s));
  run.q_WB = Eigen::Quaterniond(R_WB).normalized();
  if (run.q_WB.w() < 0) run.q_WB.coeffs() *= -1;
  run.L_B = R_WB.transpose() * CentralMomentum(model, s).head<3>();
  const auto wall_end = std::chrono::steady_clock::now();
  run.wall_seconds = std::chrono::duration<double>(wall_end - wall_start).count();
  run.integration_seconds = std::chrono::duration<double>(wall_end - integration_start).count();
  return run;
}

}  // namespace salto::testing
