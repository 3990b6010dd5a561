// wbgrasp: the table top the robot sits at (thesis 3.2): the world plane z = 0, its front edge
// on the world x axis (y = 0), the robot behind it at y < 0.
#pragma once

#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// The table top, a rectangle of the plane z = 0: x in [-half_width, half_width], y in [0, depth].
/// The simulator's table is an infinite half-space (adapters/simbody), so the edges are checked
/// geometrically, before anything is simulated.
template <Scalar S>
struct TableTpl {
  S half_width = S(0.6);  ///< m, to either side of the robot's mid-line
  S depth = S(0.8);       ///< m, from the front edge away from the robot
};
using Table = TableTpl<double>;

}  // namespace wbgrasp
