// The value rules of the non-object formats (issue 13 item 1): each shipped file of a format,
// mutated one field at a time to a number out of the double range (1e999), a value out of range,
// an index or id that does not exist or a vector of the wrong length, is refused with one line
// naming the file, the field and the value. The unmutated file reads, so each refusal is the
// mutation's. Also the stream writer's fixed point (palm_rpy_deg written back as read).
#include <doctest/doctest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/learning_set.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/io/stream_json.hpp"

namespace io_format_bounds_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";

std::string text_of(const fs::path& file) { return io::read_text_file(file).value(); }

/// One mutation: the value at `pointer` (a JSON pointer) replaced by the JSON text `value`, or
/// removed when `value` is empty (an array element or a key); `field` and `expected` are what the
/// message must say after "<source>: ".
struct Mutation {
  std::string pointer;
  std::string value;
  std::string field;     ///< the JSON path the message names
  std::string expected;  ///< a part of the message after the field
};

/// The text of `doc` with one mutation applied. The value goes in as text, so that 1e999 (which
/// no double holds) reaches the reader as written.
std::string mutated(const io::Json& doc, const Mutation& m) {
  io::Json d = doc;
  const io::Json::json_pointer p(m.pointer);
  if (m.value.empty()) {
    io::Json& parent = d.at(p.parent_pointer());
    if (parent.is_array())
      parent.erase(static_cast<std::size_t>(std::stoul(p.back())));
    else
      parent.erase(p.back());
    return d.dump(1);
  }
  const std::string marker = "\"@@mutated@@\"";
  d.at(p) = "@@mutated@@";
  std::string text = d.dump(1);
  const auto at = text.find(marker);
  REQUIRE(at != std::string::npos);
  return text.replace(at, marker.size(), m.value);
}

/// Checks that the unmutated file parses and that each mutation is refused by `parse_error`
/// (the Error message of parsing a text named `source`, or "" if it parsed) with one line naming
/// the source and the field.
void check_refusals(const fs::path& file, const std::string& source,
                    const std::function<std::string(const std::string&)>& parse_error,
                    const std::vector<Mutation>& mutations) {
  const std::string text = text_of(file);
  REQUIRE(parse_error(text) == "");
  const io::Json doc = io::parse_json(text, source).value();
  for (const Mutation& m : mutations) {
    CAPTURE(m.pointer);
    CAPTURE(m.value);
    const std::string message = parse_error(mutated(doc, m));
    CAPTURE(message);
    CHECK(message.starts_with(source + ": " + m.field + ": "));
    CHECK(message.find(m.expected) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

template <class R>
std::string error_of(const R& r) {
  return r ? std::string() : r.error().message;
}

}  // namespace

TEST_CASE("format bounds: a stream file refuses each bad field") {
  const std::string src = "3-palm-top.stream.json";
  check_refusals(data / "templates" / src, src,
                 [&](const std::string& t) { return error_of(io::parse_stream(t, src)); },
                 {
                     {"/samples/1/t", "1e999", "samples[1].t", "must be a finite number, got 1e999"},
                     {"/samples/1/t", "-1", "samples[1].t", "must be from 0 to 600 s, got -1"},
                     {"/samples/1/t", "601", "samples[1].t", "must be from 0 to 600 s, got 601"},
                     {"/samples/2/t", "0.5", "samples[2].t", "must not be before the previous sample (0.8 s), got 0.5"},
                     {"/samples/1/right/palm/0", "1e999", "samples[1].right.palm[0]", "must be a finite number"},
                     {"/samples/1/right/palm/0", "9", "samples[1].right.palm", "within 5 m of the world origin"},
                     {"/samples/1/right/palm/2", "", "samples[1].right.palm", "an array of 3 numbers"},
                     {"/samples/0/right/palm_rpy_deg/2", "1e999", "samples[0].right.palm_rpy_deg[2]", "finite number"},
                     {"/samples/0/right/palm_rpy_deg/1", "1e300", "samples[0].right.palm_rpy_deg[1]",
                      "must be from -360 to 360 deg, got 1e+300"},
                     {"/samples/0/right/palm_rpy_deg/0", "-361", "samples[0].right.palm_rpy_deg[0]",
                      "must be from -360 to 360 deg, got -361"},
                     {"/samples/0/right/palm_rpy_deg/0", "", "samples[0].right.palm_rpy_deg", "an array of 3 numbers"},
                     {"/template", "8", "template", "must be an integer from 1 to 7, got 8"},
                     {"/template", "0", "template", "must be an integer from 1 to 7, got 0"},
                     {"/end_time", "1e999", "end_time", "must be a finite number"},
                     {"/end_time", "1", "end_time", "from the last sample's t (2.4 s)"},
                     {"/end_time", "700", "end_time", "to 600 s, got 700"},
                 });
}

TEST_CASE("format bounds: a sequence file refuses each bad field") {
  const std::string src = "3-palm-top.sequence.json";
  check_refusals(
      data / "templates" / src, src, [&](const std::string& t) { return error_of(io::parse_sequence(t, src)); },
      {
          {"/keyframes/1/time", "1e999", "keyframes[1].time", "must be a finite number, got 1e999"},
          {"/keyframes/1/time", "-0.5", "keyframes[1].time", "must be from 0 to 600 s, got -0.5"},
          {"/keyframes/2/time", "601", "keyframes[2].time", "must be from 0 to 600 s, got 601"},
          {"/keyframes/2/time", "1", "keyframes[2].time", "must not be before the previous keyframe (1.45 s), got 1"},
          {"/keyframes/1/events/0/t", "-1", "keyframes[1].events[0].t", "must be from 0 to 600 s, got -1"},
          {"/keyframes/1/events/0/t", "1e999", "keyframes[1].events[0].t", "must be a finite number"},
          {"/keyframes/1/q/5", "1e999", "keyframes[1].q[5]", "must be a finite number, got 1e999"},
          {"/keyframes/1/q/47", "", "keyframes[1].q", "as many joint angles as the first keyframe's (48), got"},
          {"/keyframes/1/contacts/0/force", "-1", "keyframes[1].contacts[0].force", "must be >= 0, got -1"},
          {"/keyframes/1/contacts/0/distance", "1e999", "keyframes[1].contacts[0].distance", "finite number"},
          {"/keyframes/1/contacts/0/n_O", "[0, 0, 2]", "keyframes[1].contacts[0].n_O", "must be a unit normal"},
          {"/keyframes/1/contacts/0/p_O/1", "1e999", "keyframes[1].contacts[0].p_O[1]", "finite number"},
          {"/keyframes/1/contacts/0/R_PO/0/0", "2", "keyframes[1].contacts[0].R_PO", "a rotation matrix"},
          {"/keyframes/1/object_pose/p/2", "1e999", "keyframes[1].object_pose.p[2]", "finite number"},
          {"/keyframes/1/contacts/0/part", "\"elbow\"", "keyframes[1].contacts[0].part", "a body part name"},
          {"/template", "8", "template", "must be an integer from 1 to 7, got 8"},
      });
}

TEST_CASE("format bounds: a sequence whose joint vectors are not the robot's length is refused where it meets one") {
  const RobotModel robot = io::read_robot(data / "robot" / "humanoid.json").value();
  const GraspSequence s = io::read_sequence(data / "templates" / "3-palm-top.sequence.json").value();
  REQUIRE(io::check_sequence_robot(s, robot.configuration_size(), "s.json"));
  struct Case {
    Eigen::Index size;
    std::string message;
  };
  for (const Case& c : {Case{47, "s.json: keyframes[0].q: must have the robot's 47 joint angles, got 48"},
                        Case{49, "s.json: keyframes[0].q: must have the robot's 49 joint angles, got 48"}}) {
    const io::Result<void> r = io::check_sequence_robot(s, c.size, "s.json");
    REQUIRE_FALSE(r);
    CHECK(r.error().message == c.message);
  }
  // a later keyframe of the wrong length is named by its index (the reader checks that all have the first's)
  GraspSequence t = s;
  for (Keyframe& k : t.keyframes) k.q.conservativeResize(robot.configuration_size() + 1);
  t.keyframes[0].q.conservativeResize(robot.configuration_size());
  const io::Result<void> r = io::check_sequence_robot(t, robot.configuration_size(), "t.json");
  REQUIRE_FALSE(r);
  CHECK(r.error().message == "t.json: keyframes[1].q: must have the robot's 48 joint angles, got 49");
}

TEST_CASE("format bounds: a robot file refuses each bad field") {
  const std::string src = "humanoid.json";
  check_refusals(
      data / "robot" / src, src, [&](const std::string& t) { return error_of(io::parse_robot(t, src)); },
      {
          {"/links/3/inertial/mass", "1e999", "links[3].inertial.mass", "must be a finite number, got 1e999"},
          {"/links/3/inertial/mass", "0", "links[3].inertial.mass", "must be > 0, got 0"},
          {"/links/3/inertial/com/0", "1e999", "links[3].inertial.com[0]", "finite number"},
          {"/links/3/inertial/inertia/ixx", "-1", "links[3].inertial.inertia.ixx", "must be > 0, got -1"},
          {"/joints/5/limit/lower_deg", "1e999", "joints[5].limit.lower_deg", "finite number"},
          {"/joints/5/limit/lower_deg", "400", "joints[5].limit.upper_deg", "must be >= lower_deg"},
          {"/joints/5/limit/effort", "-1", "joints[5].limit.effort", "must be >= 0, got -1"},
          {"/joints/5/axis", "[0, 0, 2]", "joints[5].axis", "must be a unit vector"},
          {"/joints/5/parent", "\"nowhere\"", "joints[5].parent", "no link of that name, got \"nowhere\""},
          {"/wbgrasp/floor_z", "1e999", "wbgrasp.floor_z", "finite number"},
          {"/wbgrasp/floor_z", "0.1", "wbgrasp.floor_z", "must be < 0 (below the table top), got 0.1"},
          {"/wbgrasp/part_links/torso", "\"nowhere\"", "wbgrasp.part_links.torso", "no link of that name"},
          {"/wbgrasp/arms/left/joints/6", "", "wbgrasp.arms.left.joints", "an array of 7 joint names"},
          {"/wbgrasp/arms/left/joints/6", "\"nope\"", "wbgrasp.arms.left.joints[6]", "no joint of that name"},
          {"/wbgrasp/hands/left/joints/16", "", "wbgrasp.hands.left.joints", "an array of 17 joint names"},
          {"/wbgrasp/hands/left/preshapes_deg/flat/open/16", "", "wbgrasp.hands.left.preshapes_deg.flat.open",
           "an array of 17 angles"},
          {"/wbgrasp/hands/left/preshapes_deg/c/closed/3", "1e999", "wbgrasp.hands.left.preshapes_deg.c.closed[3]",
           "finite number"},
          {"/wbgrasp/arms/right/palm/point/0", "1e999", "wbgrasp.arms.right.palm.point[0]", "finite number"},
      });
}

TEST_CASE("format bounds: a database manifest refuses each bad field") {
  const std::string src = "database.json";
  check_refusals(
      data / src, src, [&](const std::string& t) { return error_of(io::parse_database_manifest(t, src)); },
      {
          {"/objects/0/template", "9", "objects[0].template", "must be an integer from 1 to 7, got 9"},
          {"/objects/0/template", "1e999", "objects[0].template", "must be a finite number, got 1e999"},
          {"/objects/0/template", "1.5", "objects[0].template", "must be an integer from 1 to 7, got 1.5"},
          {"/objects/0/source", "\"template\"", "objects[0].source", "must be \"example\" or \"learned\""},
          {"/templates/1", "\"templates/1-precision-top.sequence.json\"", "templates[1]", "file listed twice"},
          {"/objects/1/file", "\"objects/examples/1-cork.json\"", "objects[1].file", "file listed twice"},
          {"/templates", "[]", "templates", "must list at least one grasp sequence file"},
      });
}

TEST_CASE("format bounds: a database whose templates are not the robot's length is refused by its reader") {
  const fs::path file = data / "database.json";
  const RobotModel robot = io::read_robot(data / "robot" / "humanoid.json").value();
  REQUIRE(io::read_database(file, robot.configuration_size()));
  const io::Result<TemplateDatabase> db = io::read_database(file, robot.configuration_size() - 1);
  REQUIRE_FALSE(db);
  const std::string first = (data / "templates" / "1-precision-top.sequence.json").lexically_normal().string();
  CHECK(db.error().message ==
        file.string() + ": templates[0]: " + first + ": keyframes[0].q: must have the robot's 47 joint angles, got 48");
}

TEST_CASE("format bounds: assemble_learning_set refuses a template whose keyframes are not the robot's length") {
  const RobotModel robot = io::read_robot(data / "robot" / "humanoid.json").value();
  const io::LabelsFile labels = io::read_labels(data / "adaptation" / "labels.json").value();
  REQUIRE(labels.objects.front().template_id == 1);
  GraspSequence t = io::read_sequence(data / "templates" / "1-precision-top.sequence.json").value();
  for (Keyframe& k : t.keyframes) k.q.conservativeResize(robot.configuration_size() - 1);
  const TemplateDatabase db = TemplateDatabase::make({t}, {}).value();
  const io::Result<io::LearningSet> set = io::assemble_learning_set(labels, "labels.json", db, robot);
  REQUIRE_FALSE(set);
  CHECK(set.error().message ==
        "labels.json: objects[0].template: template 1: keyframes[0].q: must have the robot's 48 joint angles, got 47");
}

TEST_CASE("format bounds: a labels file refuses each bad field") {
  const std::string src = "labels.json";
  const fs::path base = data / "adaptation";
  check_refusals(
      base / src, src, [&](const std::string& t) { return error_of(io::parse_labels(t, src, base)); },
      {
          {"/objects/0/template", "8", "objects[0].template", "must be an integer from 1 to 7, got 8"},
          {"/objects/0/template", "1e999", "objects[0].template", "must be a finite number, got 1e999"},
          {"/objects/0/optimal/0/rotation", "45", "objects[0].optimal[0].rotation", "0, 90, -90 or \"any\""},
          {"/objects/0/optimal/0/rotation", "180", "objects[0].optimal[0].rotation", "from -90 to 90, got 180"},
          {"/objects/0/optimal/0/template_groups", "\"[x]\"", "objects[0].optimal[0].template_groups",
           "group-set text"},
          {"/objects/0/optimal/0/object_groups", "\"[2-]\"", "objects[0].optimal[0].object_groups", "group-set text"},
          {"/objects/0/optimal", "[]", "objects[0].optimal", "at least one pattern"},
          {"/objects/0/reason", "\"\"", "objects[0].reason", "a one-line reason"},
      });
}

TEST_CASE("format bounds: a coefficients file refuses each bad field") {
  const std::string src = "coefficients.json";
  check_refusals(
      data / "adaptation" / src, src, [&](const std::string& t) { return error_of(io::parse_coefficients(t, src)); },
      {
          {"/coefficients/unscaled_template", "1e999", "coefficients.unscaled_template",
           "must be a finite number, got 1e999"},
          {"/coefficients/unscaled_template", "-0.5", "coefficients.unscaled_template",
           "must be a coefficient >= 0, got -0.5"},
          {"/coefficients/left_out_contacts", "", "coefficients.left_out_contacts", "missing required key"},
          {"/learned/objects", "-1", "learned.objects", "must be an integer from 0 to"},
          {"/learned/best_acceptable", "36", "learned.best_acceptable", "must be an integer from 0 to 35, got 36"},
          {"/learned/best_optimal", "36", "learned.best_optimal", "must be an integer from 0 to 35, got 36"},
          {"/learned/objective", "1e999", "learned.objective", "must be a finite number"},
          {"/learned/iterations", "2.5", "learned.iterations", "must be an integer from 0 to"},
      });
}

TEST_CASE("format bounds: a stream reads and writes back to the same text (palm angles as the file gives them)") {
  for (const auto& entry : fs::recursive_directory_iterator(data / "templates")) {
    if (!entry.path().string().ends_with(".stream.json")) continue;
    CAPTURE(entry.path().string());
    const DemonstrationStream a = io::read_stream(entry.path()).value();
    const std::string once = io::format_stream(a);
    const std::string twice = io::format_stream(io::parse_stream(once, "once.json").value());
    CHECK(twice == once);
    CHECK(io::format_stream(io::parse_stream(twice, "twice.json").value()) == twice);
  }
  // the finding: 105 deg read, turned into a rotation and back, wrote 104.99999999999999
  const std::string text = R"({"format": "wbgrasp-demonstration-stream", "version": 1, "name": "drift",
    "samples": [{"t": 0, "right": {"palm_rpy_deg": [105, -37.3, 12.000000000000002]}}]})";
  const DemonstrationStream s = io::parse_stream(text, "drift.json").value();
  const std::string written = io::format_stream(s);
  CHECK(written.find("\"palm_rpy_deg\": [105, -37.3, 12.000000000000002]") != std::string::npos);
  CHECK(io::format_stream(io::parse_stream(written, "w.json").value()) == written);
  // a rotation changed after reading is written from the rotation, not the stale angles
  DemonstrationStream changed = s;
  changed.samples[0].arm[index_of(Side::right)].palm_orientation = Mat3<double>::Identity();
  CHECK(io::format_stream(changed).find("\"palm_rpy_deg\": [0, 0, 0]") != std::string::npos);
}

}  // namespace io_format_bounds_test
