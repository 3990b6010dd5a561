// C++17 translation unit (see ../bridge.hpp): the analytic contact element (analytic_contact.hpp).
#include "analytic_contact.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "world_backend.hpp"

namespace wbgrasp::simbody::bridge::detail {
using namespace SimTK;

namespace {
/// A pair's key: what touches what, four 16-bit fields, so that an anchor finds its contact again.
std::uint64_t pair_key(unsigned type, unsigned a, unsigned b, unsigned c) {
  return (std::uint64_t(type) << 48) | (std::uint64_t(a & 0xffff) << 32) | (std::uint64_t(b & 0xffff) << 16) |
         std::uint64_t(c & 0xffff);
}
enum : unsigned { kSphereSolid = 1, kSupport = 2, kSphereSphere = 3, kObjectSphereFixture = 4 };
/// Point numbers of a cylinder's exact lowest rim points (beyond any rim polygon's).
constexpr unsigned kLowestRimPoint = 60000;
/// A cylinder whose axis is within asin(kUprightLow) of vertical (1.7 degrees) stands on its rim
/// polygons; beyond asin(kUprightHigh) (3.4 degrees) it meets the table at its rims' lowest points;
/// between, both carry it, their stiffness blended by a smooth step so that the force stays
/// continuous (a hard switch made CPodes fail its error test at the boundary). There the
/// polygon's lowest vertex is within rim_bump of the true lowest point.
constexpr double kUprightLow = 0.03, kUprightHigh = 0.06;

/// 0 below 0, 1 above 1, 3 x^2 - 2 x^3 between (continuous with its slope).
double smooth_step(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x); }

Vec3 to_vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const Vec3& v) { return {v[0], v[1], v[2]}; }
}  // namespace

/// One contact found in a pass: body A plays the object's role, B the part's (B may be the table).
struct AnalyticContact::Touch {
  ContactKind kind = ContactKind::other;
  const MobilizedBody* A = nullptr;
  const MobilizedBody* B = nullptr;
  bool b_is_table = false;
  Vec3 pA{0}, pB{0};  ///< the two undeformed surfaces' points, ground
  Vec3 n{0, 0, 1};    ///< unit, from A toward B
  double depth = 0;   ///< > 0
  double k = 0, c = 0;
  std::uint64_t key = 0;
  int link = -1, link2 = -1, sphere = -1, primitive = -1, fixture = -1, body_part = -1;
};

ContactSolid make_contact_solid(const MobilizedBody& body, const ObjectSpec& shape, double rim_bump) {
  ContactSolid solid;
  solid.body = body;
  solid.primitives = shape.primitives;
  for (const PrimitiveSpec& p : shape.primitives) {
    std::vector<Vec3> points;
    const Transform X_OP = to_simtk(p.X_OP);
    double bound = p.radius;
    if (p.kind == PrimitiveKind::box) {
      const Vec3 h = to_vec3(p.half_extents);
      bound = h.norm();
      for (int corner = 0; corner < 8; ++corner)
        points.push_back(X_OP *
                         Vec3((corner & 1) ? h[0] : -h[0], (corner & 2) ? h[1] : -h[1], (corner & 4) ? h[2] : -h[2]));
    } else if (p.kind == PrimitiveKind::cylinder) {
      bound = std::hypot(p.radius, p.half_length);
      // m points per rim: the polygon departs from the circle by R (1 - cos(pi / m)) ~ R pi^2 / (2 m^2) <= rim_bump
      const int m = std::max(24, static_cast<int>(std::ceil(Pi * std::sqrt(p.radius / (2 * rim_bump)))));
      for (int end = -1; end <= 1; end += 2)
        for (int i = 0; i < m; ++i) {
          const double a = 2 * Pi * i / m;
          points.push_back(X_OP * Vec3(p.radius * std::cos(a), p.radius * std::sin(a), end * p.half_length));
        }
    }
    solid.bound_radius.push_back(bound);
    solid.X_BP.push_back(X_OP);
    solid.supports.push_back(std::move(points));
  }
  return solid;
}

AnalyticContact::AnalyticContact(const GeneralForceSubsystem& forces, const AnalyticContactSettings& settings,
                                 std::vector<ContactLink> links, std::vector<std::pair<int, int>> link_pairs,
                                 bool has_object, ContactSolid object, std::vector<ContactSolid> fixtures,
                                 MobilizedBody table)
    : forces_(forces),
      settings_(settings),
      links_(std::move(links)),
      link_pairs_(std::move(link_pairs)),
      has_object_(has_object),
      object_(std::move(object)),
      fixtures_(std::move(fixtures)),
      table_(std::move(table)) {}

void AnalyticContact::realizeTopology(State& s) const {
  anchors_ =
      forces_.allocateAutoUpdateDiscreteVariable(s, Stage::Dynamics, new Value<Anchors>(Anchors{}), Stage::Dynamics);
}

int AnalyticContact::object_support_points() const {
  int n = 0;
  if (has_object_)
    for (const auto& p : object_.supports) n += static_cast<int>(p.size());
  return n;
}

/// Robot spheres against the object's and the fixtures' primitives (`fixture` -1: the object).
template <class Sink>
void AnalyticContact::spheres_against_solid(const State& s, const ContactSolid& solid, int fixture, double min_depth,
                                            Sink& sink) const {
  const double k_sphere = settings_.sphere_stiffness, c_sphere = settings_.sphere_dissipation;
  const Transform& X_WB = solid.body.getBodyTransform(s);
  for (int j = 0; j < static_cast<int>(solid.primitives.size()); ++j) {
    const PrimitiveSpec& prim = solid.primitives[j];
    const Transform X_WP = X_WB * solid.X_BP[j];
    for (std::size_t l = 0; l < links_.size(); ++l) {
      const ContactLink& L = links_[l];
      if (fixture >= 0 && L.immovable) continue;
      if ((link_bounds_[l] - X_WP.p()).norm() > L.bound_radius + solid.bound_radius[j]) continue;
      const Transform& X_WL = link_poses_[l];
      for (int k = 0; k < static_cast<int>(L.spheres.size()); ++k) {
        const double r = L.spheres[k].radius;
        const Vec3 c_W = X_WL * to_vec3(L.spheres[k].center_L);
        const SurfacePoint q = nearest_surface_point(prim, to_eigen(~X_WP * c_W));
        const double depth = r - q.signed_distance;
        if (!(depth > min_depth)) continue;
        const Vec3 n_W = X_WP.R() * to_vec3(q.normal);  // out of the primitive toward the sphere centre
        Touch t;
        t.depth = depth;
        t.k = k_sphere;
        t.c = c_sphere;
        t.link = L.link;
        t.sphere = k;
        t.body_part = L.body_part;
        t.key = pair_key(kSphereSolid, L.first_sphere + k, fixture + 1, j);
        if (fixture < 0) {
          t.kind = ContactKind::object_link;
          t.A = &solid.body;
          t.B = &L.body;
          t.primitive = j;
          t.n = n_W;
          t.pA = X_WP * to_vec3(q.point);
          t.pB = c_W - r * n_W;
        } else {
          t.kind = ContactKind::link_fixture;
          t.A = &L.body;
          t.B = &solid.body;
          t.fixture = fixture;
          t.primitive = j;
          t.n = -n_W;
          t.pA = c_W - r * n_W;
          t.pB = X_WP * to_vec3(q.point);
        }
        sink(t);
      }
    }
  }
}

/// Robot spheres against each other, for the link pairs that may collide.
template <class Sink>
void AnalyticContact::spheres_against_spheres(double min_depth, Sink& sink) const {
  const double k_sphere = settings_.sphere_stiffness, c_sphere = settings_.sphere_dissipation;
  for (const auto& [a, b] : link_pairs_) {
    const ContactLink& La = links_[a];
    const ContactLink& Lb = links_[b];
    if ((link_bounds_[a] - link_bounds_[b]).norm() > La.bound_radius + Lb.bound_radius) continue;
    const Transform& X_WA = link_poses_[a];
    const Transform& X_WB = link_poses_[b];
    for (int i = 0; i < static_cast<int>(La.spheres.size()); ++i) {
      const Vec3 cA = X_WA * to_vec3(La.spheres[i].center_L);
      for (int k = 0; k < static_cast<int>(Lb.spheres.size()); ++k) {
        const Vec3 cB = X_WB * to_vec3(Lb.spheres[k].center_L);
        const Vec3 d = cB - cA;
        const double dist = d.norm();
        const double depth = La.spheres[i].radius + Lb.spheres[k].radius - dist;
        if (!(depth > min_depth)) continue;
        Touch t;
        t.kind = ContactKind::link_link;
        t.A = &La.body;
        t.B = &Lb.body;
        t.n = dist > 0 ? d / dist : Vec3(0, 0, 1);
        t.pA = cA + La.spheres[i].radius * t.n;
        t.pB = cB - Lb.spheres[k].radius * t.n;
        t.depth = depth;
        t.k = k_sphere;
        t.c = c_sphere;
        t.key = pair_key(kSphereSphere, La.first_sphere + i, Lb.first_sphere + k, 0);
        t.link2 = La.link;
        t.primitive = i;
        t.link = Lb.link;
        t.sphere = k;
        t.body_part = Lb.body_part;
        sink(t);
      }
    }
  }
}

/// The object's support points against the table top (the plane z = table height).
template <class Sink>
void AnalyticContact::object_against_table(const State& s, double min_depth, Sink& sink) const {
  const double k_support = settings_.support_stiffness, c_support = settings_.support_dissipation;
  const Transform& X_WO = object_.body.getBodyTransform(s);
  const double table_z = table_.getBodyTransform(s).p()[2];
  const Vec3 up(0, 0, 1);
  for (int j = 0; j < static_cast<int>(object_.primitives.size()); ++j) {
    const PrimitiveSpec& prim = object_.primitives[j];
    const Vec3 c_W = X_WO * to_vec3(prim.X_OP.p);
    if (c_W[2] - object_.bound_radius[j] >= table_z) continue;
    auto touch_table = [&](const Vec3& p_W, unsigned point, double weight) {
      const double depth = table_z - p_W[2];
      if (!(depth > min_depth)) return;
      Touch t;
      t.kind = ContactKind::object_table;
      t.A = &object_.body;
      t.B = &table_;
      t.b_is_table = true;
      t.n = -up;
      t.pA = p_W;
      t.pB = Vec3(p_W[0], p_W[1], table_z);
      t.depth = depth;
      t.k = weight * k_support;
      t.c = c_support;
      t.key = pair_key(kSupport, j, point, 0);
      t.primitive = j;
      sink(t);
    };
    if (prim.kind == PrimitiveKind::sphere) {
      touch_table(c_W - prim.radius * up, 0, 1.0);
      continue;
    }
    double polygon_weight = 1;
    if (prim.kind == PrimitiveKind::cylinder) {
      // A tilted cylinder meets the plane at the lowest point of a rim, exactly: the rim point in
      // the direction of "down" projected on the cap plane. Standing (nearly) upright, where that
      // direction is undefined and would spin, it stands on its rim polygons (supports).
      const Vec3 axis = X_WO.R() * object_.X_BP[j].R().getAxisUnitVec(ZAxis);
      const Vec3 down_in_cap = -up + axis[2] * axis;  // -z minus its axial part
      const double tilt = down_in_cap.norm();         // sine of the axis's angle from vertical
      const double w = smooth_step((tilt - kUprightLow) / (kUprightHigh - kUprightLow));
      if (w > 0) {
        const Vec3 e = down_in_cap / tilt;
        for (int end = 0; end < 2; ++end)
          touch_table(c_W + (end == 0 ? -prim.half_length : prim.half_length) * axis + prim.radius * e,
                      kLowestRimPoint + end, w);
      }
      polygon_weight = 1 - w;
      if (!(polygon_weight > 0)) continue;
    }
    const std::vector<Vec3>& points = object_.supports[j];
    for (int i = 0; i < static_cast<int>(points.size()); ++i) touch_table(X_WO * points[i], i, polygon_weight);
  }
}

/// The object against the fixtures: its spheres exactly, its boxes and cylinders at their
/// support points (exact where a corner or rim meets a fixture's face or edge; an edge of a
/// fixture pressing into the middle of an object's face is not seen: an approximation)
template <class Sink>
void AnalyticContact::object_against_fixtures(const State& s, double min_depth, Sink& sink) const {
  const double k_sphere = settings_.sphere_stiffness, c_sphere = settings_.sphere_dissipation;
  const double k_support = settings_.support_stiffness, c_support = settings_.support_dissipation;
  const Transform& X_WO = object_.body.getBodyTransform(s);
  for (int f = 0; f < static_cast<int>(fixtures_.size()); ++f) {
    const ContactSolid& F = fixtures_[f];
    const Transform& X_WF = F.body.getBodyTransform(s);
    for (int m = 0; m < static_cast<int>(F.primitives.size()); ++m) {
      const Transform X_WP = X_WF * F.X_BP[m];
      for (int j = 0; j < static_cast<int>(object_.primitives.size()); ++j) {
        const PrimitiveSpec& prim = object_.primitives[j];
        const Vec3 c_W = X_WO * to_vec3(prim.X_OP.p);
        if ((c_W - X_WP.p()).norm() > object_.bound_radius[j] + F.bound_radius[m]) continue;
        auto touch_fixture = [&](const Vec3& p_W, double r, std::uint64_t key, double k, double c) {
          const SurfacePoint q = nearest_surface_point(F.primitives[m], to_eigen(~X_WP * p_W));
          const double depth = r - q.signed_distance;
          if (!(depth > min_depth)) return;
          const Vec3 n_W = X_WP.R() * to_vec3(q.normal);  // out of the fixture
          Touch t;
          t.kind = ContactKind::object_fixture;
          t.A = &object_.body;
          t.B = &F.body;
          t.n = -n_W;
          t.pA = p_W - r * n_W;
          t.pB = X_WP * to_vec3(q.point);
          t.depth = depth;
          t.k = k;
          t.c = c;
          t.key = key;
          t.primitive = j;
          t.fixture = f;
          sink(t);
        };
        if (prim.kind == PrimitiveKind::sphere)
          touch_fixture(c_W, prim.radius, pair_key(kObjectSphereFixture, j, f, m), k_sphere, c_sphere);
        const std::vector<Vec3>& points = object_.supports[j];
        for (int i = 0; i < static_cast<int>(points.size()); ++i)
          touch_fixture(X_WO * points[i], 0, pair_key(kSupport, j, i, 1 + 64 * f + m), k_support, c_support);
      }
    }
  }
}

template <class Sink>
void AnalyticContact::for_each_touch(const State& s, double min_depth, Sink&& sink) const {
  // every link's pose and bounding-sphere centre, once per pass (each pose lookup is a cache access)
  link_poses_.resize(links_.size());
  link_bounds_.resize(links_.size());
  for (std::size_t l = 0; l < links_.size(); ++l) {
    link_poses_[l] = links_[l].body.getBodyTransform(s);
    link_bounds_[l] = link_poses_[l] * links_[l].bound_center;
  }

  if (has_object_) spheres_against_solid(s, object_, -1, min_depth, sink);
  for (int f = 0; f < static_cast<int>(fixtures_.size()); ++f)
    spheres_against_solid(s, fixtures_[f], f, min_depth, sink);
  spheres_against_spheres(min_depth, sink);
  if (!has_object_) return;
  object_against_table(s, min_depth, sink);
  object_against_fixtures(s, min_depth, sink);
}

bool AnalyticContact::force_of(const State& s, const Touch& t, const Anchors& old, Vec3& F_A, Anchor& next) const {
  F_A = Vec3(0);
  const Transform& X_A = t.A->getBodyTransform(s);
  const Transform& X_B = t.B->getBodyTransform(s);
  const SpatialVec& V_A = t.A->getBodyVelocity(s);
  const SpatialVec& V_B = t.B->getBodyVelocity(s);
  const Vec3 p = 0.5 * (t.pA + t.pB);
  const Vec3 v = (V_A[1] + V_A[0] % (p - X_A.p())) - (V_B[1] + V_B[0] % (p - X_B.p()));
  const double rate = dot(v, t.n);  // > 0: A moves into B, the overlap grows
  const double f_el = t.k * t.depth * std::sqrt(t.depth);
  const double f_n = f_el * (1 + 1.5 * t.c * rate);
  if (!(f_n > 0)) return false;  // parting faster than the dissipation allows
  const Vec3 v_t = v - rate * t.n;
  Vec3 stretch(0);
  const auto it =
      std::lower_bound(old.begin(), old.end(), t.key, [](const Anchor& a, std::uint64_t key) { return a.key < key; });
  if (it != old.end() && it->key == t.key) {
    const Vec3 d = X_A * it->a_A - X_B * it->a_B;
    stretch = d - dot(d, t.n) * t.n;
  }
  const double mu = settings_.friction;
  const double k_t = mu * f_el / settings_.stick_stretch;
  const double c_t = settings_.stick_time * k_t;
  Vec3 F_t = -(k_t * stretch + c_t * v_t);
  const double magnitude = F_t.norm(), limit = mu * f_n;
  double scale = 1;  // 1 while sticking; below 1 when the friction limit caps the spring (sliding)
  if (magnitude > settings_.stick_fraction * limit) {
    // linear up to stick_fraction of the limit, then a tanh that meets the limit with a continuous
    // slope (a hard cap's kink made CPodes fail its error test as loaded contacts began to slide)
    const double a = settings_.stick_fraction * limit, b = limit - a;
    const double capped = b > 0 ? a + b * std::tanh((magnitude - a) / b) : limit;
    scale = capped / magnitude;
    F_t *= scale;
  }
  F_A = -f_n * t.n + F_t;
  next.key = t.key;
  next.a_A = ~X_A * p;
  next.a_B = ~X_B * (p - scale * stretch);
  return true;
}

void AnalyticContact::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  ++evaluations_;
  const Anchors& old = Value<Anchors>::downcast(forces_.getDiscreteVariable(s, anchors_));
  Anchors& next = Value<Anchors>::updDowncast(forces_.updDiscreteVarUpdateValue(s, anchors_));
  next.clear();
  for_each_touch(s, 0.0, [&](const Touch& t) {
    Vec3 F;
    Anchor a;
    const bool keep = force_of(s, t, old, F, a);
    if (!keep) return;
    const Vec3 p = 0.5 * (t.pA + t.pB);
    const Vec3 rA = p - t.A->getBodyTransform(s).p();
    const Vec3 rB = p - t.B->getBodyTransform(s).p();
    body_forces[t.A->getMobilizedBodyIndex()] += SpatialVec(rA % F, F);
    body_forces[t.B->getMobilizedBodyIndex()] -= SpatialVec(rB % F, F);
    next.push_back(a);
  });
  std::sort(next.begin(), next.end(), [](const Anchor& a, const Anchor& b) { return a.key < b.key; });
  forces_.markDiscreteVarUpdateValueRealized(s, anchors_);
}

std::vector<ContactRecord> AnalyticContact::records(const State& s) const {
  const Anchors& old = Value<Anchors>::downcast(forces_.getDiscreteVariable(s, anchors_));
  std::vector<ContactRecord> out;
  for_each_touch(s, -settings_.touch_tolerance, [&](const Touch& t) {
    Vec3 F(0);
    Anchor unused;
    if (t.depth > 0) force_of(s, t, old, F, unused);
    ContactRecord r;
    r.kind = t.kind;
    r.link = t.link;
    r.link2 = t.link2;
    r.body_part = t.body_part;
    r.fixture = t.fixture;
    r.primitive = t.primitive;
    r.sphere = t.sphere;
    r.p_O = to_eigen(~t.A->getBodyTransform(s) * t.pA);
    r.p_P = to_eigen(t.b_is_table ? t.pB : ~t.B->getBodyTransform(s) * t.pB);
    r.p_W = to_eigen(0.5 * (t.pA + t.pB));
    r.n_W = to_eigen(t.n);
    r.depth = t.depth;
    r.f_W = to_eigen(F);
    r.force = F.norm();
    out.push_back(r);
  });
  return out;
}

}  // namespace wbgrasp::simbody::bridge::detail
