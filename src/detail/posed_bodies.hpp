// The general path of a move: the moving bodies posed segment by segment, at all of a
// Runge-Kutta step's stage times at once.
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <span>
#include <utility>
#include <vector>

#include "detail/inertia_terms.hpp"
#include "detail/swung_bodies.hpp"
#include "salto/body.hpp"
#include "salto/mass_properties.hpp"
#include "salto/motion.hpp"

namespace salto::detail {

/// The part of the body that moves relative to B on one interval where the common angle does not
/// apply (CommonAngle): coordinates with moves of their own timings, joints of two and three axes
/// moving together, chains of moving joints (an elbow on a moving shoulder), measured angles. Each
/// evaluation poses the segments that carry moving bodies (UpdateSegmentKinematics' formulas) and
/// sums the composites they carry (MassSums' formulas), then Theorem 2.
///
/// Evaluated at up to kInertiaBatch times at once as a structure of arrays (one array over the
/// times per quantity), one step of the kinematics at a time over all times, so that the
/// compiler vectorises every step: the times of a step's stages are independent. A joint's
/// rotation about a moving axis is Rodrigues' formula applied to the frame before it,
/// M Rot(a, q) = u a^T + cos q (M - u a^T) + sin q M [a]x with u = M a, which also gives the
/// joint's angular velocity u q'; fixed rotations next to it are multiplied in once per interval,
/// and a joint on a parent fixed in B has M, u and M [a]x fixed, so that its first moving axis
/// costs three multiply-adds per entry.
class PosedBodies {
 public:
  /// Sizes the scratch for intervals of `model`, so that planning allocates nothing.
  void Reserve(const BodyModel& model);

  /// Plans an interval. `ws` holds the pose at the interval's start, from which come the fixed
  /// parents' poses and the fixed coordinates' angles; `posed` lists the segments whose pose
  /// each evaluation needs, parents first; `composites` the rigid bodies that driven ones carry;
  /// `moves` the coordinates that move by a move (each with it) and `measured` those that follow
  /// measured angles, pieces[k] the cubic of measured[k] on the interval.
  void Plan(const BodyModel& model, const Workspace& ws, std::span<const int> posed,
            std::span<const Composite> composites, std::span<const std::pair<int, MovePiece>> moves,
            std::span<const int> measured, std::span<const CubicPiece> pieces);

  /// Replaces the measured angles' cubics (as `pieces` of Plan, the same coordinates): the
  /// next interval between knots of the same stage.
  void SetPieces(std::span<const CubicPiece> pieces) {
    assert(pieces.size() == measured_.size());
    measured_.assign(pieces.begin(), pieces.end());
  }

  /// The inertia terms at the n (1 <= n <= kInertiaBatch) times t[i] (s) of the planned
  /// interval into *out[i]: `fixed` sums the segments fixed in B, l_ref is the state's scale
  /// (kg m^2/s). The values at a time do not depend on the other times asked for.
  void Evaluate(const MassSums& fixed, double l_ref, const double* t, int n,
                InertiaTerms* const* out);

 private:
  // Rotation about a moving axis a by the coordinate of lane slot `slot`, then the fixed
  // rotation `after` (the joint's fixed axes up to its next moving one)
  struct Factor {
    int slot = 0;
    Eigen::Vector3d a;
    Eigen::Matrix3d after;
    bool after_is_identity = true;
  };
  // How one posed segment's pose follows from its parent's and its joint's moving axes
  struct Joint {
    int parent = -1;  // index in poses_ of a posed parent, or -1 for a parent fixed in B
    // posed parent: R_PJ0 times the fixed axes before the first moving one, and p_PoSo_P;
    // fixed parent: R_BP times that, and the joint centre p_BoSo_B
    Eigen::Matrix3d R0;
    bool R0_is_identity = false;
    Eigen::Vector3d p;
    int first_factor = 0, num_factors = 0;
    // fixed parent: the first factor's u = R0 a, R0 - u a^T, R0 [a]x and u a^T
    Eigen::Vector3d u0;
    Eigen::Matrix3d K0, X0, U0;
  };
  struct Carried {
    int pose = 0;  // index in poses_ of the segment that carries it
    Composite body;
  };

  template <int N>
  void EvaluateLanes(const MassSums& fixed, double l_ref, const double* t, int n,
                     InertiaTerms* const* out);

  // the plan
  std::vector<std::pair<int, MovePiece>> moves_;  // slot k is moves_[k]'s coordinate
  std::vector<CubicPiece> measured_;              // then these, in order
  std::vector<Joint> joints_;                     // one per posed segment, parents first
  std::vector<Factor> factors_;
  std::vector<Carried> carried_;
  double moving_mass_ = 0;  // kg, of the composites
  // scratch
  std::vector<int> slot_of_, pose_of_;  // per coordinate and per segment, for Plan
  struct alignas(64) Lanes {
    double v[kInertiaBatch];
  };
  std::vector<Lanes> angles_;  // per slot: q, q', cos q, sin q
  struct alignas(64) Pose {
    double R[9][kInertiaBatch];  // R_BS, row-major
    double p[3][kInertiaBatch];  // p_BoSo_B, m
    double w[3][kInertiaBatch];  // w_BS_B, rad/s
    double v[3][kInertiaBatch];  // v_BoSo_B, m/s
  };
  std::vector<Pose> poses_;
};

}  // namespace salto::detail
