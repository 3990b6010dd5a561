#include "wbgrasp/adaptation/volume_ratios.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/io/object_json.hpp"

namespace adaptation_volume_ratios_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

using Pair = std::pair<PrimitiveRun, PrimitiveRun>;

ObjectModel object_of(std::vector<Primitive> prims) {
  ObjectModel m;
  m.name = "test";
  m.primitives = std::move(prims);
  return m;
}

Box box(double x, double y, double z) { return Box{Vec3<double>(x / 2, y / 2, z / 2)}; }

/// A model placed on the table at its default placement, with its samples.
struct Placed {
  PlacedObject o;
  VolumeSamples samples;
  explicit Placed(ObjectModel m, const VolumeSampleOptions& opt = {})
      : o(place_on_table(std::move(m))), samples(make_volume_samples(o.model, o.X_MO, opt)) {}
  /// The model with a given object frame instead of the 3.4.2 one.
  Placed(ObjectModel m, const RigidTransform<double>& X_MO, const VolumeSampleOptions& opt = {})
      : o(place_on_table(std::move(m))) {
    o.X_MO = X_MO;
    samples = make_volume_samples(o.model, o.X_MO, opt);
  }
};

VolumeRatios ratios(const Placed& T, const Placed& N, const std::vector<Pair>& pairs, const Mat3<double>& R_NT,
                    std::size_t salient) {
  return mismatched_volume_ratios(T.o.model, T.o.X_MO, T.samples, N.o.model, N.o.X_MO, N.samples,
                                  std::span<const Pair>(pairs), R_NT, salient);
}

std::string describe(const VolumeRatios& r) {
  std::ostringstream s;
  s << "unscaled T " << r.unscaled_template << " N " << r.unscaled_object << ", scaled T " << r.scaled_template << " N "
    << r.scaled_object << ", part-scaled T " << r.part_scaled_template << " N " << r.part_scaled_object;
  return s.str();
}

/// The rotation with the largest |entry| of each row and column of R kept (greedily, largest
/// first) at its sign: the nearest signed permutation for a frame a few tens of degrees off.
Mat3<double> snap_to_signed_permutation(const Mat3<double>& R) {
  Mat3<double> P = Mat3<double>::Zero();
  std::array<bool, 3> row_used{}, col_used{};
  for (int k = 0; k < 3; ++k) {
    int bi = -1, bj = -1;
    double best = -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!row_used[i] && !col_used[j] && std::abs(R(i, j)) > best) {
          best = std::abs(R(i, j));
          bi = i;
          bj = j;
        }
    P(bi, bj) = R(bi, bj) < 0 ? -1.0 : 1.0;
    row_used[bi] = col_used[bj] = true;
  }
  return P;
}

/// The 24 proper signed permutation matrices.
std::vector<Mat3<double>> signed_permutations() {
  std::vector<Mat3<double>> out;
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      Mat3<double> R = Mat3<double>::Zero();
      for (int c = 0; c < 3; ++c) R(p[c], c) = (s >> c) & 1 ? -1.0 : 1.0;
      if (R.determinant() > 0) out.push_back(R);
    }
  return out;
}

/// Brute-force oracle for one group per object holding every primitive: the fraction of `from`'s
/// points that, mapped by x -> A (x - c_from) + c_to into the other object's object frame, lie
/// outside the other model (contains() on the whole model, through its own X_MO).
double whole_object_ratio(const Placed& from, const Placed& to, const Mat3<double>& A, const Vec3<double>& c_from,
                          const Vec3<double>& c_to) {
  std::size_t out = 0;
  for (const Vec3<double>& x : from.samples.points) {
    const Vec3<double> p_M = to.o.X_MO * Vec3<double>(A * (x - c_from) + c_to);
    if (!contains(to.o.model, p_M)) ++out;
  }
  return from.samples.points.empty() ? 1.0 : double(out) / double(from.samples.points.size());
}

const std::filesystem::path data_dir = std::filesystem::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "objects";

}  // namespace

TEST_CASE("volume samples: the spacing rules and the cap") {
  SUBCASE("an explicit spacing with cubic grids: interior_samples of each primitive, posed into O") {
    const ObjectModel m = object_of({Sphere{0.02}, Cylinder{0.015, 0.06}, box(0.2, 0.02, 0.25)});
    const PlacedObject o = place_on_table(m);
    VolumeSampleOptions opt;
    opt.spacing = 0.01;
    opt.cells_across_thin = 0;
    const VolumeSamples s = make_volume_samples(m, o.X_MO, opt);
    CHECK(s.spacing == 0.01);
    REQUIRE(s.primitive_count() == 3);
    const auto X_MP = primitive_poses(m);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(s.count(i) == interior_samples(m.primitives[i], 0.01).size());
      CHECK(s.cells[i] == Vec3<double>::Constant(0.01));
      for (const auto& p : s.of(i)) CHECK(contains(m.primitives[i], X_MP[i].inverse() * (o.X_MO * p)));
    }
  }
  SUBCASE("a cube: cubic cells, at most max_samples points, about volume / h^3 of them") {
    const ObjectModel m = object_of({box(0.1, 0.1, 0.1)});
    const VolumeSamples s = make_volume_samples(m, RigidTransform<double>{});
    CHECK(s.points.size() <= 400);
    CHECK(s.points.size() >= 200);
    CHECK(s.cells[0] == Vec3<double>::Constant(s.spacing));
    const double n = std::ceil(0.1 / s.spacing - 1e-9);
    CHECK(double(s.points.size()) == n * n * n);
  }
  SUBCASE("a thin board: 3 layers across its thickness, the cell volume kept") {
    const ObjectModel m = object_of({box(0.22, 0.015, 0.20)});
    const VolumeSamples s = make_volume_samples(m, RigidTransform<double>{});
    std::vector<double> ys;
    for (const auto& p : s.points)
      if (std::find_if(ys.begin(), ys.end(), [&](double y) { return std::abs(y - p.y()) < 1e-9; }) == ys.end())
        ys.push_back(p.y());
    std::sort(ys.begin(), ys.end());
    REQUIRE(ys.size() == 3);
    CHECK(ys[1] == doctest::Approx(0.0).epsilon(1e-12));  // the middle layer on the mid-plane
    CHECK(ys[2] == doctest::Approx(0.005));
    CHECK(s.cells[0].prod() == doctest::Approx(std::pow(s.spacing, 3)));
    CHECK(s.points.size() <= 400);
    // every point stands for h^3: the count estimates the volume (the grid covers whole cells)
    CHECK(double(s.points.size()) * std::pow(s.spacing, 3) == doctest::Approx(0.22 * 0.015 * 0.20).epsilon(0.2));
    MESSAGE("board 0.22 x 0.015 x 0.20: h " << s.spacing << " m, cells " << s.cells[0].transpose() << ", "
                                            << s.points.size() << " points");
  }
  SUBCASE("a rod: its two radial axes refined together, a disc: its axis") {
    const ObjectModel rod = object_of({Cylinder{0.005, 0.15}});
    const VolumeSamples r = make_volume_samples(rod, RigidTransform<double>{});
    CHECK(r.cells[0].x() == doctest::Approx(0.01 / 3));
    CHECK(r.cells[0].y() == r.cells[0].x());
    CHECK(r.cells[0].prod() == doctest::Approx(std::pow(r.spacing, 3)));
    const ObjectModel disc = object_of({Cylinder{0.1, 0.004}});
    const VolumeSamples d = make_volume_samples(disc, RigidTransform<double>{});
    CHECK(d.cells[0].z() == doctest::Approx(0.008 / 3));
    CHECK(d.cells[0].prod() == doctest::Approx(std::pow(d.spacing, 3)));
    const ObjectModel ball = object_of({Sphere{0.05}});
    const VolumeSamples b = make_volume_samples(ball, RigidTransform<double>{});
    CHECK(b.cells[0] == Vec3<double>::Constant(b.spacing));
  }
}

TEST_CASE("volume ratios: an object matched to itself, identity rotation, one whole-object group: all 0") {
  // Same samples, same solids, identity maps: every point maps onto itself (up to one rounding of
  // x - c + c and of the primitive pose), and a grid point lies strictly inside its primitive, so
  // every ratio is exactly 0; the tolerance allows one point per object lost to rounding on a
  // curved boundary.
  for (const std::string file : {"paddle.json", "templates/7-under-arm.json"}) {
    CAPTURE(file);
    const Placed A(io::read_object(data_dir / file).value());
    const int last = static_cast<int>(A.o.model.primitives.size()) - 1;
    const std::vector<Pair> pairs{{{0, last}, {0, last}}};
    const VolumeRatios r = ratios(A, A, pairs, Mat3<double>::Identity(), 0);
    MESSAGE(file << ": " << A.samples.points.size() << " points, " << describe(r));
    const double tol = 1.0 / double(A.samples.points.size());
    CHECK(r.unscaled_template <= tol);
    CHECK(r.unscaled_object <= tol);
    CHECK(r.scaled_template <= tol);
    CHECK(r.scaled_object <= tol);
    CHECK(r.part_scaled_template <= tol);
    CHECK(r.part_scaled_object <= tol);
  }
}

TEST_CASE("volume ratios: cube 0.1 against a box 0.2 x 0.1 x 0.1, one group each, identity rotation") {
  // Both boxes get the 3.4.2 frame; the long box's object z is its long edge, so in object frames
  // the new box is 0.1 x 0.1 x 0.2 and the cube is centred in it.
  const Placed T(object_of({box(0.1, 0.1, 0.1)}));
  const Placed N(object_of({box(0.2, 0.1, 0.1)}));
  const std::vector<Pair> pairs{{{0, 0}, {0, 0}}};
  const VolumeRatios r = ratios(T, N, pairs, Mat3<double>::Identity(), 0);
  MESSAGE("points T " << T.samples.points.size() << " (h " << T.samples.spacing << "), N " << N.samples.points.size()
                      << " (h " << N.samples.spacing << "): " << describe(r));
  // The new box's points along its 0.2 m edge: those with |z_O| <= 0.05 lie in the cube.
  std::size_t in_cube = 0;
  for (const auto& p : N.samples.points) in_cube += std::abs(p.z()) <= 0.05 ? 1 : 0;
  const double direct = 1.0 - double(in_cube) / double(N.samples.points.size());
  // analytic 1/2. Grid tolerance: of n = ceil(0.2 / h) layers along the edge, the cube's 0.1 m
  // holds 0.1 / h +- 1, so the fraction is off by at most 1.5 / n; we allow two layers, 2 h / 0.2.
  const double grid_tol = 2 * N.samples.spacing / 0.2;
  CHECK(r.unscaled_template == 0.0);  // the cube lies inside the long box
  CHECK(r.unscaled_object == doctest::Approx(direct).epsilon(1e-12));
  CHECK(std::abs(r.unscaled_object - 0.5) <= grid_tol);
  CHECK(r.scaled_template == 0.0);  // Sc = (1, 1, 2): the cube fills the long box exactly
  CHECK(r.scaled_object == 0.0);
  // part-scaled: s = min(1, 1, 2) = 1, so as unscaled (the centres of the single boxes coincide)
  CHECK(r.part_scaled_template == 0.0);
  CHECK(r.part_scaled_object == doctest::Approx(direct).epsilon(1e-12));
  CHECK(std::abs(r.part_scaled_object - 0.5) <= grid_tol);

  SUBCASE("the other way round: the long box as template, the cube as new object") {
    const VolumeRatios q = ratios(N, T, pairs, Mat3<double>::Identity(), 0);
    MESSAGE("reversed: " << describe(q));
    CHECK(std::abs(q.unscaled_template - 0.5) <= grid_tol);
    CHECK(q.unscaled_object == 0.0);
    CHECK(q.scaled_template == 0.0);
    CHECK(q.scaled_object == 0.0);
    // part-scaled: s = min(1, 1, 1/2) = 1/2, the long box becomes 0.05 x 0.05 x 0.1 in the cube:
    // template 0, new object 1 - 1/4 (analytic). Grid tolerance: along each of two axes the
    // fraction 1/2 is off by at most 2 h / 0.1, so the product 1/4 by about 2 (1/2) (2 h / 0.1).
    CHECK(q.part_scaled_template == 0.0);
    CHECK(std::abs(q.part_scaled_object - 0.75) <= 2 * T.samples.spacing / 0.1);
  }
  SUBCASE("on a fine grid (h = 2.5 mm) the ratios converge to the analytic values") {
    VolumeSampleOptions fine;
    fine.spacing = 0.0025;
    const Placed Tf(object_of({box(0.1, 0.1, 0.1)}), fine);
    const Placed Nf(object_of({box(0.2, 0.1, 0.1)}), fine);
    const VolumeRatios f = ratios(Tf, Nf, pairs, Mat3<double>::Identity(), 0);
    const VolumeRatios g = ratios(Nf, Tf, pairs, Mat3<double>::Identity(), 0);
    MESSAGE("fine: " << Tf.samples.points.size() << " and " << Nf.samples.points.size() << " points; " << describe(f)
                     << "; reversed " << describe(g));
    CHECK(f.unscaled_template == 0.0);
    CHECK(std::abs(f.unscaled_object - 0.5) <= 2 * 0.0025 / 0.2);
    CHECK(f.scaled_template == 0.0);
    CHECK(f.scaled_object == 0.0);
    CHECK(std::abs(f.part_scaled_object - 0.5) <= 2 * 0.0025 / 0.2);
    CHECK(std::abs(g.part_scaled_object - 0.75) <= 2 * 0.0025 / 0.1);
  }
}

TEST_CASE("volume ratios: the relative rotation matters") {
  // A long box 0.3 x 0.05 x 0.05 along its model x, and the same box turned 90 degrees about z
  // (long along model y); both object frames are the model frames, so R_NT must take x to y.
  const Placed T(object_of({box(0.3, 0.05, 0.05)}), RigidTransform<double>{});
  const Placed N(object_of({box(0.05, 0.3, 0.05)}), RigidTransform<double>{});
  const std::vector<Pair> pairs{{{0, 0}, {0, 0}}};
  Mat3<double> Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;

  const VolumeRatios right = ratios(T, N, pairs, Rz90, 0);
  MESSAGE("R_NT = Rz(90): " << describe(right));
  CHECK(right.unscaled_template == 0.0);
  CHECK(right.unscaled_object == 0.0);
  CHECK(right.scaled_template == 0.0);
  CHECK(right.scaled_object == 0.0);
  CHECK(right.part_scaled_template == 0.0);
  CHECK(right.part_scaled_object == 0.0);

  const VolumeRatios wrong = ratios(T, N, pairs, Mat3<double>::Identity(), 0);
  MESSAGE("R_NT = I: " << describe(wrong));
  // crossed at their centres the boxes share the central 0.05 cube: 5/6 of each is outside
  // (grid tolerance as above: two layers of spacing h over the 0.3 m edge)
  CHECK(std::abs(wrong.unscaled_template - 5.0 / 6.0) <= 2 * T.samples.spacing / 0.3);
  CHECK(std::abs(wrong.unscaled_object - 5.0 / 6.0) <= 2 * N.samples.spacing / 0.3);
  // a single box scaled per axis fills any box: the scaled ratios cannot see the rotation
  CHECK(wrong.scaled_template == 0.0);
  CHECK(wrong.scaled_object == 0.0);
  // part-scaled: s = 1/6, the template shrinks to 1/216 of the new box's volume
  CHECK(wrong.part_scaled_template == 0.0);
  CHECK(wrong.part_scaled_object >= 1.0 - 1.0 / 216.0 - 0.02);
}

TEST_CASE("volume ratios: the unscaled and scaled overlays agree with a brute-force whole-object oracle") {
  // One group per object holding every primitive: the unscaled overlay is x -> R (x - com_T) +
  // com_N with the objects' centres of mass (uniform density: the centres of volume), the scaled
  // one x -> c_N + Sc R (x - c_T) with the centres and sizes of the objects' object-frame boxes;
  // the oracle tests containment in the whole model through contains(ObjectModel, p_M).
  const std::vector<ObjectModel> set = random_objects(RandomObjectSettings{}, 7, 6);
  std::vector<Placed> placed;
  for (const auto& m : set) placed.emplace_back(m);
  const auto rotations = signed_permutations();
  REQUIRE(rotations.size() == 24);
  int compared = 0;
  for (std::size_t a = 0; a < placed.size(); ++a)
    for (std::size_t b = 0; b < placed.size(); ++b) {
      const Placed& T = placed[a];
      const Placed& N = placed[b];
      const int lt = static_cast<int>(T.o.model.primitives.size()) - 1;
      const int ln = static_cast<int>(N.o.model.primitives.size()) - 1;
      const std::vector<Pair> pairs{{{0, lt}, {0, ln}}};
      const Vec3<double> com_T = T.o.X_MO.inverse() * T.o.mass_M.com;  // the object frame's origin
      const Vec3<double> com_N = N.o.X_MO.inverse() * N.o.mass_M.com;
      const AlignedBox3<double> box_T = bounding_box(T.o.model, T.o.X_MO.inverse());
      const AlignedBox3<double> box_N = bounding_box(N.o.model, N.o.X_MO.inverse());
      const bool single_T = lt == 0, single_N = ln == 0;
      // GroupShape::centre(): a single primitive's centre, else the box's (the same for a lone primitive)
      const Vec3<double> c_T = single_T ? com_T : Vec3<double>(box_T.center());
      const Vec3<double> c_N = single_N ? com_N : Vec3<double>(box_N.center());
      for (std::size_t k = 0; k < rotations.size(); k += 5) {
        const Mat3<double>& R = rotations[k];
        const VolumeRatios r = ratios(T, N, pairs, R, 0);
        CHECK(r.unscaled_template == doctest::Approx(whole_object_ratio(T, N, R, com_T, com_N)).epsilon(1e-12));
        CHECK(r.unscaled_object ==
              doctest::Approx(whole_object_ratio(N, T, R.transpose(), com_N, com_T)).epsilon(1e-12));
        const Vec3<double> rotated = R.cwiseAbs() * box_T.sizes();
        const Mat3<double> A = box_N.sizes().cwiseQuotient(rotated).asDiagonal() * R;
        CHECK(r.scaled_template == doctest::Approx(whole_object_ratio(T, N, A, c_T, c_N)).epsilon(1e-9));
        CHECK(r.scaled_object == doctest::Approx(whole_object_ratio(N, T, A.inverse(), c_N, c_T)).epsilon(1e-9));
        const Mat3<double> B = box_N.sizes().cwiseQuotient(rotated).minCoeff() * R;
        CHECK(r.part_scaled_template == doctest::Approx(whole_object_ratio(T, N, B, c_T, c_N)).epsilon(1e-9));
        CHECK(r.part_scaled_object == doctest::Approx(whole_object_ratio(N, T, B.inverse(), c_N, c_T)).epsilon(1e-9));
        ++compared;
      }
    }
  CHECK(compared == 6 * 6 * 5);
}

TEST_CASE("volume ratios: left-out primitives count 1/2 and never collide (unscaled, part-scaled), go (scaled)") {
  // a box with a cylinder handle on top, matched to itself with only the box in a group
  const Placed A(object_of({box(0.1, 0.1, 0.06), Cylinder{0.015, 0.05}}));
  const std::vector<Pair> pairs{{{0, 0}, {0, 0}}};
  const VolumeRatios r = ratios(A, A, pairs, Mat3<double>::Identity(), 0);
  const double n_box = double(A.samples.count(0)), n_handle = double(A.samples.count(1));
  const double expected = 0.5 * n_handle / (n_box + 0.5 * n_handle);
  MESSAGE("box " << n_box << " points, handle " << n_handle << ": expected " << expected << "; " << describe(r));
  CHECK(r.unscaled_template == doctest::Approx(expected).epsilon(1e-12));
  CHECK(r.unscaled_object == doctest::Approx(expected).epsilon(1e-12));
  CHECK(r.part_scaled_template == doctest::Approx(expected).epsilon(1e-12));
  CHECK(r.part_scaled_object == doctest::Approx(expected).epsilon(1e-12));
  CHECK(r.scaled_template == 0.0);
  CHECK(r.scaled_object == 0.0);

  SUBCASE("a left-out new primitive makes no template point collide") {
    // the template, a tall box, reaches up through the new object's (left-out) handle
    const Placed T(object_of({box(0.1, 0.1, 0.2)}));
    const std::vector<Pair> p{{{0, 0}, {0, 0}}};
    const VolumeRatios q = ratios(T, A, p, Mat3<double>::Identity(), 0);
    // oracle: the template's points, moved so the boxes' centres coincide, outside the new box
    const GroupShape gT = group_shape(T.o.model, T.o.X_MO, {0, 0});
    const GroupShape gN = group_shape(A.o.model, A.o.X_MO, {0, 0});
    const GroupShape handle = group_shape(A.o.model, A.o.X_MO, {1, 1});
    std::size_t out = 0, in_handle = 0;
    for (const auto& x : T.samples.points) {
      const Vec3<double> y = x - gT.com + gN.com;
      if (!contains(gN.primitives[0], gN.X_OP[0].inverse() * y)) ++out;
      if (contains(handle.primitives[0], handle.X_OP[0].inverse() * y)) ++in_handle;
    }
    MESSAGE("tall box in box + handle: " << describe(q) << "; " << in_handle << " template points in the handle");
    CHECK(in_handle > 0);
    CHECK(q.unscaled_template == doctest::Approx(double(out) / double(T.samples.points.size())).epsilon(1e-12));
    CHECK(q.unscaled_template == doctest::Approx(0.7).epsilon(0.1));  // 0.14 m of the 0.2 m stick out
  }
}

TEST_CASE("volume ratios: the sign (template 7) and the paddle, best and mismatched pairings") {
  const Placed T(io::read_object(data_dir / "templates" / "7-under-arm.json").value());  // handle, board
  const Placed N(io::read_object(data_dir / "paddle.json").value());                     // ball, handle, board
  // R_NT from the object frames snapped to the world axes (6.2.1): A_T and A_N the nearest signed
  // permutations of R_WO; rotating the template by Rz(k 90 deg) about the world vertical, a
  // vector v_T of T's object frame is Rz A_T v_T in the world and A_N^T Rz A_T v_T in N's object
  // frame. The thesis tries k = 0, +1, -1; the sign lies with its handle toward the robot's
  // right (world +x), the paddle's handle points away and left (snapped: world +y), so k = +1 is
  // the one that lines the handles up (the template's line axis, object z, onto the paddle's).
  const Mat3<double> A_T = snap_to_signed_permutation(T.o.X_WO().R);
  const Mat3<double> A_N = snap_to_signed_permutation(N.o.X_WO().R);
  Mat3<double> Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const std::array<Mat3<double>, 3> candidates{A_N.transpose() * A_T, A_N.transpose() * Rz90 * A_T,
                                               A_N.transpose() * Rz90.transpose() * A_T};
  int lined_up = -1;
  for (int k = 0; k < 3; ++k)
    if ((candidates[static_cast<std::size_t>(k)] * Vec3<double>::UnitZ()).isApprox(Vec3<double>::UnitZ())) lined_up = k;
  REQUIRE(lined_up == 1);
  const Mat3<double> R_NT = candidates[1];
  // both boards lie flat: the thin axis (object y, world -z) goes onto the thin axis
  CHECK(R_NT.isApprox(Mat3<double>::Identity()));
  // the best match: sign handle <-> paddle ball + handle, sign board <-> paddle board; the
  // salient group is the sign's board (the largest template group with non-table contacts)
  const std::vector<Pair> best{{{0, 0}, {0, 1}}, {{1, 1}, {2, 2}}};
  const std::vector<Pair> crossed{{{0, 0}, {2, 2}}, {{1, 1}, {0, 1}}};
  const VolumeRatios b = ratios(T, N, best, R_NT, 1);
  const VolumeRatios c = ratios(T, N, crossed, R_NT, 1);
  std::ostringstream rot;
  rot << R_NT.format(Eigen::IOFormat(0, 0, " ", "; ", "", "", "[", "]"));
  MESSAGE("sign " << T.samples.points.size() << " points (h " << T.samples.spacing << "), paddle "
                  << N.samples.points.size() << " points (h " << N.samples.spacing << "), R_NT " << rot.str());
  MESSAGE("best    (handle-ball+handle, board-board): " << describe(b));
  MESSAGE("crossed (handle-board, board-ball+handle): " << describe(c));
  for (int k : {0, 2}) {
    const VolumeRatios o = ratios(T, N, best, candidates[static_cast<std::size_t>(k)], 1);
    // (not a valid match with two groups: the lines cross; reported for comparison only)
    MESSAGE("best pairing, template turned " << (k == 0 ? std::string("0") : std::string("-90"))
                                             << " deg instead: " << describe(o));
  }
  CHECK(b.scaled_template < c.scaled_template);
  CHECK(b.scaled_object < c.scaled_object);
  CHECK(b.scaled_template + b.scaled_object < 0.5 * (c.scaled_template + c.scaled_object));
  for (double v : {b.unscaled_template, b.unscaled_object, b.scaled_template, b.scaled_object, b.part_scaled_template,
                   b.part_scaled_object}) {
    CHECK(v >= 0.0);
    CHECK(v <= 1.0);
  }
}

TEST_CASE("volume ratios: bad input throws, no groups gives 1") {
  const Placed A(object_of({box(0.1, 0.1, 0.1)}));
  const std::vector<Pair> none;
  const VolumeRatios r = ratios(A, A, none, Mat3<double>::Identity(), 0);
  CHECK(r.unscaled_template == 1.0);
  CHECK(r.scaled_object == 1.0);
  CHECK(r.part_scaled_object == 1.0);
  const std::vector<Pair> one{{{0, 0}, {0, 0}}};
  CHECK_THROWS_AS((void)ratios(A, A, one, Mat3<double>::Identity(), 1), std::invalid_argument);
}

TEST_CASE("volume ratios: the part-scaled maps and the group a left-out primitive follows") {
  const std::array<PrimitiveRun, 2> runs{PrimitiveRun{1, 1}, PrimitiveRun{3, 4}};
  CHECK(nearest_group(runs, 0) == 0);
  CHECK(nearest_group(runs, 1) == 0);
  CHECK(nearest_group(runs, 2) == 0);  // tie: the lower group
  CHECK(nearest_group(runs, 5) == 1);
  const Placed T(object_of({box(0.1, 0.1, 0.1)}), RigidTransform<double>{});
  const Placed N(object_of({box(0.2, 0.1, 0.4)}), RigidTransform<double>{});
  const std::vector<GroupShape> gT{group_shape(T.o.model, T.o.X_MO, {0, 0})};
  const std::vector<GroupShape> gN{group_shape(N.o.model, N.o.X_MO, {0, 0})};
  const VolumeMaps m = volume_maps<double>(gT, gN, Mat3<double>::Identity(), 0, 1);
  CHECK(m.scaled[0].A.diagonal().isApprox(Vec3<double>(2, 1, 4)));
  CHECK(m.part_scaled[0].A.diagonal().isApprox(Vec3<double>(1, 1, 1)));
  CHECK(m.part_scaled_group == std::vector<int>{0});
  CHECK(m.unscaled(Vec3<double>(0.01, 0, 0)).isApprox(Vec3<double>(0.01, 0, 0)));
}

TEST_CASE("volume ratios: float instantiation") {
  ObjectModelTpl<float> m;
  m.primitives = {BoxTpl<float>{Vec3<float>(0.05f, 0.05f, 0.05f)}, CylinderTpl<float>{0.02f, 0.05f}};
  const RigidTransform<float> X_MO;
  const VolumeSamplesTpl<float> s = make_volume_samples(m, X_MO);
  const std::array<std::pair<PrimitiveRun, PrimitiveRun>, 1> pairs{{{{0, 1}, {0, 1}}}};
  const VolumeRatiosTpl<float> r =
      mismatched_volume_ratios<float>(m, X_MO, s, m, X_MO, s, pairs, Mat3<float>::Identity(), 0);
  CHECK(s.points.size() > 0);
  CHECK(r.unscaled_template <= 1.0f / float(s.points.size()));
  CHECK(r.scaled_object <= 1.0f / float(s.points.size()));
}

}  // namespace adaptation_volume_ratios_test
