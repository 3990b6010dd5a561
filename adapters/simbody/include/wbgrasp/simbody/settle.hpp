// wbgrasp::simbody: watching an object come to rest (thesis 3.4: an object placed on the table
// must settle there before a demonstration or an execution starts; 7 and 9 step a scene "until
// it settles").
//
// watch_settle steps a Simulation for a given time, sampling the object every sample_period,
// and judges it settled when, over the last `window` seconds, its origin moved less than
// max_motion, it touches nothing but the table (no body part, no fixture) and its centre is
// still over the table top (an object the simulation launched off the table is at rest on
// nothing the world models). The report says why not, in words.
#pragma once

#include <string>
#include <vector>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace wbgrasp::simbody {

/// What settled means. Defaults: the tool's `world settle` (1 mm over the last second).
struct SettleCriteria {
  double sample_period = 0.01;  ///< s between samples of the object's motion
  double window = 1.0;          ///< s: the motion is judged over the last this much of the run
  double max_motion = 1e-3;     ///< m: the most the object's origin may move within the window
};

/// What a watch found.
struct SettleReport {
  bool settled = false;
  std::string reason;  ///< when not settled: why, in words
  RigidTransform<double> start, end;
  double displacement = 0;            ///< m, the object origin's from start to end
  double rotation = 0;                ///< rad, from start to end
  double moved_in_window = 0;         ///< m, the object origin's over the window
  double max_speed = 0;               ///< m/s, the largest sampled speed within the window
  double max_angular = 0;             ///< rad/s, the largest sampled angular speed within the window
  std::vector<std::string> touching;  ///< what the object touches besides the table at the end, sorted
  bool over_table = true;             ///< the object's origin is over the table top at the end
  double simulated = 0;               ///< s stepped
  double wall_seconds = 0;            ///< s of wall time the stepping took
  [[nodiscard]] double real_time_factor() const { return wall_seconds > 0 ? simulated / wall_seconds : 0; }
};

/// Steps `world` `seconds` from its present time and reports whether its object settled.
/// Throws std::invalid_argument for seconds or criteria that are not positive and finite.
[[nodiscard]] SettleReport watch_settle(Simulation& world, double seconds, const SettleCriteria& criteria = {});

}  // namespace wbgrasp::simbody
