#include "detail/swung_bodies.hpp"

#include <Eigen/Geometry>  // cross

#include "detail/axis_rotation.hpp"
#include "detail/sincos.hpp"

namespace salto::detail {

SwungBody Swing(const BodyModel& model, const Composite& c, int coordinate, const MassSums& fixed,
                Workspace* ws) {
  // the terms at five equally spaced angles, at unit rate, fitted (FitWeights)
  SwungBody b;
  b.coordinate = coordinate;
  b.mass = c.mass;
  b.terms.setZero();
  // the segment's orientation and angular velocity at each angle, as UpdateSegmentKinematics
  // forms them but with the angle's cosine and sine from the table (its joint centre, and that
  // centre's velocity, do not depend on the segment's own angles)
  const int r = c.segment;
  const Segment& s = model.segment(r);
  const Eigen::Matrix3d R_BS0 = ws->R_BS[r];
  const Eigen::Vector3d w_BS0_B = ws->w_BS_B[r];
  for (const auto& [ct, st] : kFitAngles) {
    Eigen::Matrix3d R = ws->R_BS[s.parent] * s.R_PJ0;
    Eigen::Vector3d w = ws->w_BS_B[s.parent];
    for (size_t k = 0; k < s.axes.size(); ++k) {
      const int q = s.first_coordinate + static_cast<int>(k);
      const Eigen::Vector3d& a = s.axes[k];
      Eigen::Vector3d u;      // the axis in B
      if (q != coordinate) {  // fixed during the interval
        double sin_q, cos_q;
        SinCos(ws->q[q], &sin_q, &cos_q);
        R = RotatedAbout(R, a, cos_q, sin_q);
        continue;
      }
      R = RotatedAbout(R, a, ct, st, &u);
      w += u;  // at unit rate
    }
    ws->R_BS[r] = R;
    ws->w_BS_B[r] = w;
    MassSums term;
    term.p_BoP_B = fixed.p_BoP_B;
    AddComposite(*ws, c, &term);
    const Eigen::Matrix3d& S = term.second;
    SwungTerms v;
    v << term.first, S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(0, 2), S(1, 2), term.linear,
        term.angular;
    b.terms += v * FitWeights(ct, st);
  }
  ws->R_BS[r] = R_BS0;
  ws->w_BS_B[r] = w_BS0_B;
  return b;
}

}  // namespace salto::detail
