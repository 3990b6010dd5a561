// wbgrasp: the randomly generated test objects of thesis 5.6.2.
//
// "Each object has one to three primitives, each with minimum bounding dimensions of 1 inch and
// maximum bounding dimensions of 12 inches, [...] in a line with their axes of symmetry lined up.
// Each object starts with the line through its primitives lined up with the global x, y, or
// z-axes; they are then rotated by a random angle between -45 and +45 degrees around the global
// z-axis. Objects are allowed to tip over due to gravity [...]. Also, objects that are more than
// usually liable to tip over despite being perfectly balanced [...] are eliminated": vertical
// objects whose bottom primitive is a sphere, or whose bottom primitive's bottom face has less
// than 1/4 of the area of the object's bounding box.
//
// One draw, in this order (every number from std::mt19937_64 through the mappings in
// detail::uniform01 / detail::uniform_int, which are ours, so a seed gives the same objects with
// every standard library; std::uniform_*_distribution are implementation-defined):
//   1. primitive count, uniform in [min_primitives, max_primitives];
//   2. per primitive, bottom first: shape uniform among sphere, cylinder, box; then its bounding
//      dimensions, each uniform in [min_dimension, max_dimension]: a sphere's diameter; a
//      cylinder's diameter, then length; a box's three edges (x, y, then z along the line);
//   3. the line: uniform among world x, y, z (model +z onto world +x, +y or +z); a horizontal
//      line also turns about itself by 0 or 90 degrees (uniform), so a box can lie on either of
//      its side faces;
//   4. yaw, uniform in [-max_yaw, max_yaw], about the world z axis;
//   5. a vertical object that breaks an elimination rule is thrown away and steps 1-4 are redrawn
//      (so vertical objects end up rarer than 1 in 3);
//   6. the object is settled with rest_on_table (it tips if it would);
//   7. our rolling rule: an object whose resting pose is not statically stable is thrown away and
//      steps 1-6 are redrawn. Stable means rest_on_table converged and the centre of mass projects
//      into the support polygon at least min_support_margin (5 mm) inside its boundary, which needs a
//      support polygon of positive area. So a lone sphere (point contact), a cylinder lying on its
//      side with nothing flat beneath (line contact: it would roll), any object on a curved surface
//      only, and any object balanced on an edge or nearly so, are redrawn, never re-rested: redrawing
//      keeps the drawn shape, line and yaw rules exactly the thesis's for the objects kept, needs no
//      search for another stable pose, and is as deterministic as the rest of the stream;
//   8. our table rule: the object's whole footprint, its world axis-aligned bounding box at rest
//      projected on the table (it contains the convex hull of its projection and so the support
//      region; it is also what the placement check of world settle tests), must fit on the table
//      top `table` with table_margin (2 cm) to every edge. The centre of mass's x and y are drawn
//      (one uniform number each) in the intersection of the region of rule 9 with the
//      positions that keep the footprint so on the table, i.e. the placement is shifted as little
//      as the object needs; where that intersection is empty but the footprint fits elsewhere on
//      the table, the placement is the fitting position nearest the region; an object whose
//      footprint cannot fit on the table at all (it is longer than the table top less the margins)
//      is thrown away and steps 1-7 are redrawn. Objects are never shrunk: the size rules stay the
//      thesis's;
//   9. our reach rule, the region of step 8: the centre of mass's x in com_x (10 cm either side of
//      the robot's mid-line), and the footprint's near edge 5 to 10 cm from the table's front edge
//      (near_edge_y), whatever the object's depth, as one sets an object down in front of someone
//      seated at a table. The region used to be the centre of mass's, y in [0.25, 0.40] m: a 28 cm
//      box then reached 14 cm further from the table edge than its centre, and 67 of the 100 objects
//      of seed 1 had a mapped hand contact the arms could not bring within 5 cm (adjustment's
//      `unreachable`); with this rule, 30 (one-off scans, `adjust` to the end of its minimisation).
//      tests/tool/tool_test.cpp checks the rule on seed 1.
// Object i of a seed depends only on (seed, i): its engine is seeded from both. A draw thrown away
// by any rule is counted (RandomObjectDraw::eliminated, unstable, too_large); after max_draws the
// last draw is kept whatever it broke (only with settings that eliminate everything).
//
// Choices the thesis leaves open: the bounding box of rule 2 is the object's own, in its model
// axes (yaw does not change it); which end of the line is the bottom follows the primitive order;
// the x, y region is ours (rule 9: in front of the robot, within both hands' reach), and so are the
// tipping model (rest_on_table, a geometric approximation of the simulator's physics) and rules 7
// to 9 (the thesis's simulated objects could roll away or overhang; ours must rest where the
// file puts them, on the table top).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "wbgrasp/detail/splitmix.hpp"
#include "wbgrasp/geometry/resting_pose.hpp"
#include "wbgrasp/geometry/table.hpp"

namespace wbgrasp {

/// Settings of the random object generator; the defaults are the thesis's (5.6.2).
struct RandomObjectSettings {
  int min_primitives = 1;
  int max_primitives = 3;
  /// Bounding dimensions of each primitive, m: the thesis's 1 to 12 inches (1 in = 0.0254 m).
  double min_dimension = 0.0254;
  double max_dimension = 0.3048;
  double density = default_density;       ///< kg/m^3 (3.2.1)
  double max_yaw = std::numbers::pi / 4;  ///< rad: yaw uniform in [-45 deg, +45 deg]
  /// Where an object is put, m (ours, not the thesis's; see "our reach rule" at the top): its centre
  /// of mass's x (to the robot's right) is drawn in com_x, and the near edge of its footprint (its
  /// world bounding box at rest, the side toward the robot) in near_edge_y, from the table's front edge.
  Eigen::Vector2d com_x{-0.10, 0.10};
  Eigen::Vector2d near_edge_y{0.05, 0.10};
  bool eliminate_unstable = true;          ///< apply the two elimination rules to vertical objects
  double min_bottom_area_fraction = 0.25;  ///< rule 2: bottom face area over bounding-box footprint
  /// Our rolling rule (step 7 at the top): redraw objects whose centre of mass projects less than
  /// min_support_margin, m, inside their support polygon at rest. Ours, not the thesis's.
  bool eliminate_rolling = true;
  double min_support_margin = 0.005;
  /// Our table rule (step 8 at the top): keep the footprint (the world bounding box at rest) on
  /// `table`, table_margin, m, inside each edge. Ours, not the thesis's.
  bool fit_table = true;
  Table table;
  double table_margin = 0.02;
  int max_draws = 100000;  ///< per object, before giving up on the rules
  RestRequest rest;        ///< how objects tip (rest_on_table)
};

/// The world axis the line through an object's primitives starts along.
enum class LineAxis { x, y, z };

/// One generated object with the choices that made it.
struct RandomObjectDraw {
  ObjectModel model;                              ///< at rest, centre of mass at the drawn x, y
  LineAxis line = LineAxis::z;                    ///< the world axis the line started along
  double roll = 0;                                ///< rad, turn of a horizontal line about itself: 0 or pi/2
  double yaw = 0;                                 ///< rad, about world z
  Vec3<double> start_rpy = Vec3<double>::Zero();  ///< rad, the orientation before settling
  int eliminated = 0;  ///< draws thrown away by the thesis's elimination rules before this one
  int unstable = 0;    ///< draws thrown away by the rolling rule (step 7) before this one
  int too_large = 0;   ///< draws thrown away by the table rule (step 8) before this one
  RestResult rest;     ///< how it settled
};

namespace detail {

/// Uniform double in [0, 1) from the top 53 bits of one draw; the same on every platform.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform double in [lo, hi).
inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

/// Uniform integer in [lo, hi] (lo <= hi), unbiased by rejection; the same on every platform.
inline int uniform_int(std::mt19937_64& rng, int lo, int hi) {
  const std::uint64_t n = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - max % n;  // a multiple of n
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return lo + static_cast<int>(x % n);
}

/// Area of the face a primitive stands on when its axis is vertical; 0 for a sphere (a point).
inline double bottom_face_area(const Primitive& p) {
  if (const auto* c = std::get_if<Cylinder>(&p)) return std::numbers::pi * c->radius * c->radius;
  if (const auto* b = std::get_if<Box>(&p)) return 4.0 * b->half_extents.x() * b->half_extents.y();
  return 0.0;
}

inline const char* line_name(LineAxis a) { return a == LineAxis::x ? "x" : (a == LineAxis::y ? "y" : "z"); }

}  // namespace detail

/// Whether a vertical object (line along world z, primitive 0 at the bottom) passes the
/// elimination rules of 5.6.2: its bottom primitive is not a sphere, and its bottom face has at
/// least min_bottom_area_fraction of the area of the object's bounding-box footprint (model axes).
inline bool passes_elimination_rules(const ObjectModel& m, double min_bottom_area_fraction = 0.25) {
  if (m.primitives.empty() || std::holds_alternative<Sphere>(m.primitives.front())) return false;
  const Eigen::Vector3d e = bounding_box(m, RigidTransform<double>{}).sizes();
  return detail::bottom_face_area(m.primitives.front()) >= min_bottom_area_fraction * e.x() * e.y();
}

/// R_WM of a random object before it settles: model z onto world `line` (+x, +y or +z), turned
/// by `roll` about that line, then by `yaw` about world z.
inline Mat3<double> start_rotation(LineAxis line, double roll, double yaw) {
  using AA = Eigen::AngleAxis<double>;
  Mat3<double> R_line = Mat3<double>::Identity();
  if (line == LineAxis::x) R_line = AA(roll, Vec3<double>::UnitX()) * AA(std::numbers::pi / 2, Vec3<double>::UnitY());
  if (line == LineAxis::y) R_line = AA(roll, Vec3<double>::UnitY()) * AA(-std::numbers::pi / 2, Vec3<double>::UnitX());
  return AA(yaw, Vec3<double>::UnitZ()).toRotationMatrix() * R_line;
}

/// Whether a resting pose is statically stable by our rolling rule (step 7 at the top of this
/// header): rest_on_table converged on a support polygon of positive area (at least three contact
/// points) with the centre of mass's projection at least `min_margin`, m, inside its boundary. A
/// point (a sphere) or a line (a lying cylinder) of contact never is.
inline bool rests_stably(const RestResult& r, double min_margin = 0.005) {
  return r.converged && r.support_polygon.size() >= 3 && r.support_margin >= min_margin;
}

/// The centre-of-mass positions, world x and y, that keep a footprint on the table top with
/// `margin` to every edge: for a footprint reaching from com + lo to com + hi (lo <= 0 <= hi, the
/// world bounding box at rest relative to the centre of mass), the box [min, max]; empty (some
/// min > max) when the footprint is too large for the table.
struct FootprintRange {
  Eigen::Vector2d min, max;
  [[nodiscard]] bool empty() const { return min.x() > max.x() || min.y() > max.y(); }
};

inline FootprintRange footprint_range(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Table& table,
                                      double margin) {
  return {Eigen::Vector2d(-table.half_width + margin, margin) - lo,
          Eigen::Vector2d(table.half_width - margin, table.depth - margin) - hi};
}

namespace detail {

/// One coordinate of the placement (step 8): u in [0, 1) mapped onto the intersection of the
/// region [r_lo, r_hi] with the fitting range [f_lo, f_hi]; where they do not meet, the end of the
/// fitting range nearest the region.
inline double place_in(double u, double r_lo, double r_hi, double f_lo, double f_hi) {
  const double lo = std::max(r_lo, f_lo), hi = std::min(r_hi, f_hi);
  if (lo <= hi) return std::min(hi, lo + (hi - lo) * u);
  return f_hi < r_lo ? f_hi : f_lo;
}

/// Steps 1 and 2: the primitives, bottom first.
inline std::vector<Primitive> draw_primitives(std::mt19937_64& rng, const RandomObjectSettings& s) {
  std::vector<Primitive> out;
  const int count = uniform_int(rng, s.min_primitives, s.max_primitives);
  auto dim = [&] { return uniform(rng, s.min_dimension, s.max_dimension); };
  for (int i = 0; i < count; ++i) {
    switch (uniform_int(rng, 0, 2)) {
      case 0:
        out.emplace_back(Sphere{0.5 * dim()});
        break;
      case 1: {
        const double diameter = dim();
        out.emplace_back(Cylinder{0.5 * diameter, 0.5 * dim()});
        break;
      }
      default: {
        const double ex = dim(), ey = dim(), ez = dim();
        out.emplace_back(Box{0.5 * Vec3<double>(ex, ey, ez)});
        break;
      }
    }
  }
  return out;
}

/// Steps 8 and 9: the centre of mass's x and y for the uniform numbers u. The region is com_x and
/// the y that puts the footprint's near edge (near_y below the centre of mass) in near_edge_y;
/// with `fit` (the positions that keep the footprint on the table) the region is intersected with it.
inline Eigen::Vector2d placement_xy(const RandomObjectSettings& s, double near_y, const FootprintRange* fit,
                                    const Eigen::Vector2d& u) {
  const Eigen::Vector2d lo(s.com_x.x(), s.near_edge_y.x() - near_y);
  const Eigen::Vector2d hi(s.com_x.y(), s.near_edge_y.y() - near_y);
  if (!fit) return lo + (hi - lo).cwiseProduct(u);
  return {place_in(u.x(), lo.x(), hi.x(), fit->min.x(), fit->max.x()),
          place_in(u.y(), lo.y(), hi.y(), fit->min.y(), fit->max.y())};
}

}  // namespace detail

/// Object `index` (0-based) of the random set of `seed`: drawn, checked, settled and placed as in
/// the top of this header. Named "random-NNN" with NNN = index + 1.
/// Complexity: a few draws, each with one rest_on_table.
/// Thesis 5.6.2.
inline RandomObjectDraw random_object(const RandomObjectSettings& s, std::uint64_t seed, int index) {
  std::mt19937_64 rng(detail::splitmix64(detail::splitmix64(seed) + static_cast<std::uint64_t>(index)));
  RandomObjectDraw d;
  ObjectModel& m = d.model;
  m.density = s.density;
  for (int draw = 0;; ++draw) {
    const bool last = draw + 1 >= s.max_draws;  // settings that eliminate everything: keep the last draw
    m.primitives = detail::draw_primitives(rng, s);
    d.line = static_cast<LineAxis>(detail::uniform_int(rng, 0, 2));
    d.roll = d.line == LineAxis::z ? 0.0 : detail::uniform_int(rng, 0, 1) * (std::numbers::pi / 2);
    d.yaw = detail::uniform(rng, -s.max_yaw, s.max_yaw);
    if (d.line == LineAxis::z && s.eliminate_unstable && !passes_elimination_rules(m, s.min_bottom_area_fraction) &&
        !last) {
      ++d.eliminated;
      continue;
    }

    d.start_rpy = rpy_from_rotation(start_rotation(d.line, d.roll, d.yaw));
    m.placement = TablePlacement{};  // every draw tips from the same place
    m.placement.rpy = d.start_rpy;
    d.rest = rest_on_table(m, s.rest);
    if (s.eliminate_rolling && !rests_stably(d.rest, s.min_support_margin) && !last) {
      ++d.unstable;
      continue;
    }
    m.placement = d.rest.placement;

    // the footprint at rest, relative to the centre of mass (at rest.placement.position_xy)
    const AlignedBox3<double> box = bounding_box(m, d.rest.X_WM);
    const Eigen::Vector2d com = d.rest.placement.position_xy;
    const FootprintRange fit =
        footprint_range(box.min().head<2>() - com, box.max().head<2>() - com, s.table, s.table_margin);
    const bool fits = !s.fit_table || !fit.empty();
    if (!fits && !last) {
      ++d.too_large;
      continue;
    }
    const double ux = detail::uniform01(rng);
    const double uy = detail::uniform01(rng);
    m.placement.position_xy = detail::placement_xy(s, box.min().y() - com.y(), fits && s.fit_table ? &fit : nullptr,
                                                   Eigen::Vector2d(ux, uy));
    break;
  }
  d.rest.placement.position_xy = m.placement.position_xy;
  d.rest.X_WM = table_pose(m);

  char name[32];
  std::snprintf(name, sizeof name, "random-%03d", index + 1);
  m.name = name;
  char turn[40] = "";
  if (d.line != LineAxis::z) std::snprintf(turn, sizeof turn, ", turned %.0f deg about itself", rad_to_deg(d.roll));
  char text[512];
  std::snprintf(text, sizeof text,
                "Random test object (thesis 5.6.2), seed %llu, object %d: %zu primitive(s) in a line along world "
                "%s%s, yaw %.1f deg; %s; draws thrown away before it: %d by the elimination rules, %d that would "
                "roll, %d too large for the table.",
                static_cast<unsigned long long>(seed), index + 1, m.primitives.size(), detail::line_name(d.line), turn,
                rad_to_deg(d.yaw),
                d.rest.tipped ? (d.rest.converged ? "tipped over to rest" : "tipping stopped at the step cap")
                              : "stands as placed",
                d.eliminated, d.unstable, d.too_large);
  m.description = text;
  return d;
}

/// The first `count` objects of the random set of `seed` (thesis 5.6.2): random_object(s, seed, i)
/// for i = 0 .. count-1, so a longer set extends a shorter one. Complexity O(count) draws.
inline std::vector<ObjectModel> random_objects(const RandomObjectSettings& s, std::uint64_t seed, int count) {
  std::vector<ObjectModel> out;
  out.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int i = 0; i < count; ++i) out.push_back(random_object(s, seed, i).model);
  return out;
}

}  // namespace wbgrasp
