// wbgrasp::simbody: watch_settle (settle.hpp).
#include "wbgrasp/simbody/settle.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/geometry/table.hpp"

namespace wbgrasp::simbody {

namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

/// 6 significant digits, rounding noise below 1e-12 shown as 0 (as the tool prints numbers).
std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// The reason in words: the object left the table, keeps moving, or something else holds it.
std::string why_not(const SettleReport& r, const SettleCriteria& c) {
  std::string reason;
  const Vec3<double>& p = r.end.p;
  if (!r.over_table)
    reason = "left the table top: its centre of mass is at (" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) +
             ") m (the simulation launched it)";
  else if (r.moved_in_window >= c.max_motion)
    reason = "still moving: " + num(r.moved_in_window * 1e3) + " mm in the last " +
             (c.window == 1.0 ? std::string("second") : num(c.window) + " s") + ", turning at up to " +
             num(r.max_angular) + " rad/s (rolling or sliding on the table)";
  if (!r.touching.empty()) {
    std::string parts;
    for (const std::string& o : r.touching) parts += (parts.empty() ? "" : ", ") + o;
    reason += (reason.empty() ? "" : "; ") + std::string("touches ") + parts + " besides the table";
  }
  return reason;
}

}  // namespace

SettleReport watch_settle(Simulation& world, double seconds, const SettleCriteria& criteria) {
  if (!positive_finite(seconds)) throw std::invalid_argument("watch_settle: seconds must be positive and finite");
  if (!positive_finite(criteria.sample_period) || !positive_finite(criteria.window) ||
      !positive_finite(criteria.max_motion))
    throw std::invalid_argument("watch_settle: every criterion must be positive and finite");
  SettleReport r;
  const double t0 = world.time();
  r.start = world.object_pose();
  const double window_from = t0 + std::max(0.0, seconds - criteria.window);
  Vec3<double> p_window_from = r.start.p;
  const auto wall_start = std::chrono::steady_clock::now();
  for (long k = 1; k * criteria.sample_period <= seconds + 1e-9; ++k) {
    world.step_to(t0 + static_cast<double>(k) * criteria.sample_period);
    if (world.time() <= window_from + 1e-9) {
      p_window_from = world.object_pose().p;
    } else {
      r.max_speed = std::max(r.max_speed, world.object_velocity().norm());
      r.max_angular = std::max(r.max_angular, world.object_angular_velocity().norm());
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.simulated = world.time() - t0;
  r.end = world.object_pose();
  r.moved_in_window = (r.end.p - p_window_from).norm();
  r.displacement = (r.end.p - r.start.p).norm();
  r.rotation = Eigen::AngleAxisd(r.end.R * r.start.R.transpose()).angle();
  std::set<std::string> others;
  for (const ContactRecord& c : world.contacts())
    if (c.kind == ContactKind::object_link || c.kind == ContactKind::object_fixture)
      others.insert(c.body_part >= 0 ? std::string(name_of(static_cast<BodyPart>(c.body_part))) : "a fixture");
  r.touching.assign(others.begin(), others.end());
  const Table table;
  const Vec3<double>& p = r.end.p;
  r.over_table = p.z() > 0 && std::abs(p.x()) <= table.half_width && p.y() >= 0 && p.y() <= table.depth;
  r.settled = r.moved_in_window < criteria.max_motion && r.touching.empty() && r.over_table;
  if (!r.settled) r.reason = why_not(r, criteria);
  return r;
}

}  // namespace wbgrasp::simbody
