// A dive: a body, its shape motion, the take-off momentum and the flight time.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "salto/body.hpp"
#include "salto/motion.hpp"
#include "salto/solid.hpp"

namespace salto {

/// Everything a simulation needs. Built by the dive-file loader (io/dive_file.hpp) or in code.
struct Dive {
  std::string name;                                ///< free text
  BodyModel body;                                  ///< validated tree of segments
  Motion motion;                                   ///< validated against `body`
  Eigen::Vector3d L0_B = Eigen::Vector3d::Zero();  ///< angular momentum at t = 0 in B, kg m^2/s
  double duration = 0;                             ///< flight time, s, > 0
  std::vector<PlacedSolid> solids;  ///< the solids the segments are made of, where known (drawing)
};

}  // namespace salto
