// Mass properties of Yeadon's (1990) solids in closed form: the stadium solid and the head's
// semi-ellipsoid (the types of salto/solid.hpp). Each is a polynomial in the solid's dimensions,
// derived in docs/bodies-yeadon.md ("Closed forms") and checked against numerical quadrature of
// the solid's own volume in tests/yeadon_solids_test.cpp.
#pragma once

#include <Eigen/Core>
#include <variant>

#include "salto/solid.hpp"

namespace salto::yeadon {

/// Volume, centroid and inertia per unit density of one solid in its own frame F (the frame of
/// salto/solid.hpp: z along the solid's axis, a stadium's width along x). Multiplying volume
/// and the inertia by a density (kg/m^3) gives the mass (kg) and the inertia (kg m^2).
struct SolidInertia {
  double volume = 0;                                   ///< m^3, > 0
  Eigen::Vector3d p_FoCm_F = Eigen::Vector3d::Zero();  ///< centroid Cm from F's origin, in F, m
  /// Inertia about the centroid Cm, in F, for density 1 kg/m^3: kg m^2 per (kg/m^3), i.e. m^5.
  /// Diagonal: both solids are symmetric about F's xz and yz planes.
  Eigen::Matrix3d I_Cm_F_per_density = Eigen::Matrix3d::Zero();
};

/// The stadium solid's volume, centroid and inertia per unit density. Requires finite r, t >= 0
/// at both ends, height > 0 and some volume (r > 0 at one end at least): a disc end (t = 0), a
/// point or a ridge at one end (r = 0) and tapering either way are all allowed. Throws
/// std::invalid_argument otherwise.
SolidInertia StadiumSolidInertia(const StadiumSolid& solid);

/// The semi-ellipsoid's volume, centroid and inertia per unit density. Requires finite
/// r > 0 and height > 0; throws std::invalid_argument otherwise.
SolidInertia SemiEllipsoidInertia(const SemiEllipsoid& solid);

/// Either of the two, by the shape's kind.
SolidInertia ShapeInertia(const std::variant<StadiumSolid, SemiEllipsoid>& shape);

/// Mass properties of one placed solid in its segment's frame S.
struct SolidMassProperties {
  double mass = 0;                                     ///< kg: density times volume
  Eigen::Vector3d p_SoCm_S = Eigen::Vector3d::Zero();  ///< centre of mass Cm from So, in S, m
  Eigen::Matrix3d I_Cm_S = Eigen::Matrix3d::Zero();    ///< inertia about Cm, in S, kg m^2
};

/// The solid's mass (density times volume), centre of mass p_SoFo_S + R_SF p_FoCm_F and inertia
/// R_SF I_Cm_F R_SF^T, all in its segment's frame S. Requires a finite density >= 0 and an
/// orientation R_SF that is a rotation (not checked beyond finiteness); throws
/// std::invalid_argument for a bad shape or density.
SolidMassProperties MassPropertiesInSegment(const PlacedSolid& solid);

}  // namespace salto::yeadon
