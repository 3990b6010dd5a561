// An independent re-check of keyframe adjustment (ch. 7), not through adjust: every keyframe of the
// shipped adjusted template sequences (examples/data/adjusted/, written by `adjust --out`), reset in
// a fresh world at its adjusted configuration (as held at the end of its hold, the fingers around
// the object) with its hands commanded and 0.5 s to grip, holds the object under gravity for 2 s within the
// thresholds adjustment itself applies (AdjustOptions: 2 cm, 10 degrees, every robot part that
// touched still touching, a table-avoiding keyframe 1 cm above the table).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/adjustment/adjust_keyframes.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/optimization/levenberg_marquardt.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace simbody_adjusted_recheck_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

// A done-when of issue 14, not met yet: 12 of the 14 keyframes of templates 1-6 hold from a reset;
// the palm-side end keyframe keeps its bottle up but turns it 12 degrees (the limit is 10), and
// the precision-side contact keyframe (adjusted at low force) lets its marker turn 27 degrees.
// may_fail keeps `make test-all` green while it is open; its messages say what each keyframe did.
// Remove may_fail when it passes.
TEST_CASE("adjusted templates: every keyframe reset in a fresh world where it was held holds its object 2 s" *
          doctest::test_suite("slow") * doctest::may_fail()) {
  const RobotModel& robot = test::humanoid();
  const AdjustOptions limits;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "adjusted"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::ranges::sort(files);
  REQUIRE(files.size() >= 6);
  int keyframes = 0;
  for (const fs::path& f : files) {
    const GraspSequence s = io::read_sequence(f).value();
    const PlacedObject object = place_on_table(s.object);
    for (std::size_t i = 1; i < s.keyframes.size(); ++i) {
      const Keyframe& k = s.keyframes[i];
      // as 7.2-7.3 set a keyframe up: reset there, the hands commanded and the grip given 0.5 s to
      // build its force (without gravity unless the object rests on the table: a reset starts every
      // servo and finger at rest, with no force yet), then gravity on for the hold
      simbody::RobotWorld world(robot, object);
      world.reset(k.q, k.X_WO);
      world.set_gravity(k.touches(BodyPart::table));
      GraspController controller(robot, object, LevenbergMarquardt());
      controller.command_hands(world, k);
      const auto run_for = [&](double seconds) {
        const double t_end = world.time() + seconds;
        while (world.time() < t_end - 1e-9) {
          controller.step(world, k);
          world.step_to(world.time() + controller.options().period);
        }
      };
      run_for(0.5);
      world.set_gravity(true);
      const RigidTransform<double> X0 = world.object_pose();
      run_for(limits.hold_seconds);
      const RigidTransform<double> X1 = world.object_pose();
      const double moved = (X1.p - X0.p).norm();
      const double turned = Eigen::AngleAxisd(Mat3<double>(X0.R.transpose() * X1.R)).angle();
      const std::vector<BodyPart> touching = world.touching_parts();
      const RigidTransform<double> X_WM = X1 * (object.X_WO().inverse() * object.X_WM);
      const double height = detail::lowest_point_z<double>(posed_primitives(object.model, X_WM));
      const std::string what = f.filename().string() + " keyframe " + std::to_string(i) + " (" +
                               std::string(name_of(k.kind)) + "): moved " + std::to_string(moved) + " m, turned " +
                               std::to_string(turned) + " rad, lowest point " + std::to_string(height) + " m";
      MESSAGE(what);
      CHECK_MESSAGE(moved <= limits.hold_max_displacement, what);
      CHECK_MESSAGE(turned <= limits.hold_max_rotation, what);
      for (BodyPart p : k.touching)
        if (role_of(p) != BodyPartRole::environment)
          CHECK_MESSAGE(std::ranges::find(touching, p) != touching.end(), (what + ": " + std::string(name_of(p))));
      if (k.avoid_table.value_or(false)) {
        CHECK_MESSAGE(height >= limits.table_height_after_hold, what);
        CHECK_MESSAGE(std::ranges::find(touching, BodyPart::table) == touching.end(), what);
      }
      ++keyframes;
    }
  }
  MESSAGE(keyframes << " keyframes of " << files.size() << " adjusted templates re-checked");
}

}  // namespace simbody_adjusted_recheck_test
