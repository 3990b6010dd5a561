// The pipeline's algorithms instantiated on the archetypes of their concepts (archetypes.hpp): a
// toy robot that is no RobotModel and a toy world that is no simulator. They compile, run, and
// give what the toys imply.
#include <doctest/doctest.h>

#include <filesystem>

#include "archetypes.hpp"
#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/control/grasp_controller.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/optimization/levenberg_marquardt.hpp"

namespace concepts_algorithms_on_archetypes_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

// The toy world whose right hand touches the object until `release` s, then nothing does.
struct ReleasingWorld : archetype::ToyWorld {
  explicit ReleasingWorld(double release_at) : ToyWorld(0), release(release_at) {}
  double release;
  [[nodiscard]] std::vector<archetype::Contact> contacts() const {
    if (time() >= release) return {};
    archetype::Contact c;
    c.part = BodyPart::right_hand;
    c.n_W = Vec3<double>::UnitX();
    return {c};
  }
};
static_assert(World<ReleasingWorld>);

std::filesystem::path data_dir() { return std::filesystem::path(WBGRASP_SOURCE_DIR) / "examples" / "data"; }

}  // namespace

TEST_CASE("record_demonstration runs on the toy robot in the toy world") {
  const archetype::ToyRobot robot(0);
  archetype::ToyWorld world(0);
  const PlacedObject box = place_on_table(io::read_object(data_dir() / "objects" / "box.json").value());
  DemonstrationStream stream;
  stream.name = "toy";
  StreamSample s0, s1;
  s0.time = 0;
  s0.arm[index_of(Side::right)].palm = Vec3<double>(0.3, 0.4, 0.1);
  s1.time = 0.1;
  s1.arm[index_of(Side::right)].palm = Vec3<double>(0.3, 0.45, 0.1);
  s1.arm[index_of(Side::right)].grasp = true;
  stream.samples = {s0, s1};
  stream.end_time = 0.1;

  const Recording rec = record_demonstration(robot, world, box, stream);
  CHECK(rec.sequence.robot == "toy");
  CHECK(rec.report.ticks == 10);
  // the toy world's only contact is the table's, from start to end: no events, two keyframes
  CHECK(rec.report.candidates.empty());
  REQUIRE(rec.sequence.keyframes.size() == 2);
  CHECK(rec.sequence.keyframes.front().kind == KeyframeKind::start);
  CHECK(rec.sequence.keyframes.back().hands[index_of(Side::right)].grasping);
  CHECK_FALSE(rec.report.held);
  CHECK(rec.report.why_not_held == "the object still touches the table at the end");
}

TEST_CASE("adapt_candidates and map_sequence run on the toy robot") {
  const archetype::ToyRobot robot(0);
  const GraspSequence templ = io::read_sequence(data_dir() / "templates" / "3-palm-top.sequence.json").value();
  const PlacedObject box = place_on_table(io::read_object(data_dir() / "objects" / "box.json").value());
  QualityCoefficients c;
  c.w.fill(1.0);
  const Adaptation a = adapt_candidates(robot, templ, box, c);
  REQUIRE_FALSE(a.candidates.empty());
  CHECK(a.arm_fits >= 1);  // the toy's inverse kinematics and collision sphere were asked
  for (const AdaptationCandidate& cand : a.candidates) CHECK(std::isfinite(cand.quality));
  const GraspSequence mapped = map_sequence(robot, templ, box, a.best()->match);
  CHECK(mapped.keyframes.size() == templ.keyframes.size());
}

TEST_CASE(
    "GraspController::drive runs on the toy robot: dropped 1 s after the last touch; never touched, not dropped") {
  const archetype::ToyRobot robot(0);
  const PlacedObject box = place_on_table(io::read_object(data_dir() / "objects" / "box.json").value());
  Keyframe target;
  target.q = Eigen::VectorXd::Zero(48);
  target.X_WO = box.X_WO();
  // the toy world stands still, so it would settle after min_samples: too many samples to settle here
  GraspControllerOptions o;
  o.settle.min_samples = 100000;
  GraspController controller(robot, box, LevenbergMarquardt(), o);
  CHECK(controller.options().drop_time == 1.0);

  // a drive in a toy world without table and gravity whose hand lets go at `release` s
  const auto drive_releasing = [&](double release, double timeout) {
    ReleasingWorld w(release);
    w.set_table(false);
    w.set_gravity(false);
    w.reset(target.q, box.X_WO());
    return controller.drive(w, target, timeout);
  };

  const DriveResult d = drive_releasing(0.3, 5.0);
  CHECK(d.dropped);
  CHECK_FALSE(d.settled);
  // the last touch was sampled at 0.28 s (a 20 ms period): given up at the sample 1 s later (1.28 s, or 1.30 s by
  // roundoff)
  CHECK(d.time == doctest::Approx(1.29).epsilon(0.02));

  const DriveResult n = drive_releasing(0.0, 2.0);  // nothing ever touches: no drop, the drive runs to its time-out
  CHECK_FALSE(n.dropped);
  CHECK_FALSE(n.settled);
  CHECK(n.time == doctest::Approx(2.0).epsilon(0.011));
}

}  // namespace concepts_algorithms_on_archetypes_test
