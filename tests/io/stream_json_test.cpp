// The demonstration stream file (io/stream_json.hpp) and the grasp sequence file
// (io/sequence_json.hpp): round trips, and the message for each kind of bad input.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/io/stream_json.hpp"

namespace io_stream_json_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

const char* const stream_text = R"json({
  "format": "wbgrasp-demonstration-stream", "version": 1,
  "name": "palm-top", "template": 3, "description": "from above",
  "end_time": 4.5,
  "samples": [
    {"t": 0.0, "right": {"palm": [0.14, 0.305, 0.14], "palm_rpy_deg": [90, -90, 0], "preshape": "c", "grasp": false},
               "left": {"palm": [-0.2, 0.1, 0.1], "elbow": [-0.3, -0.05, 0.05]}},
    {"t": 1.0, "right": {"palm": [0.14, 0.305, 0.0955]}},
    {"t": 1.3, "right": {"grasp": true, "force": "low"}}
  ]
})json";

std::string stream_error(const std::string& text) {
  const io::Result<DemonstrationStream> r = io::parse_stream(text, "s.json");
  return r ? std::string("(parsed)") : r.error().message;
}

/// stream_text with one substring replaced.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = stream_text;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("read_stream: the documented example reads as written") {
  const io::Result<DemonstrationStream> r = io::parse_stream(stream_text, "s.json");
  REQUIRE_MESSAGE(r, (r ? "" : r.error().message));
  const DemonstrationStream& s = r.value();
  CHECK(s.name == "palm-top");
  CHECK(s.template_id == 3);
  CHECK(s.end_time == 4.5);
  REQUIRE(s.samples.size() == 3);
  const StreamArm& right = s.samples[0].arm[index_of(Side::right)];
  CHECK(right.preshape == Preshape::c_shape);
  CHECK(right.grasp == false);
  Mat3<double> expected;
  expected << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // palm down, fingers +y
  CHECK((*right.palm_orientation - expected).norm() < 1e-12);
  CHECK(s.samples[0].arm[index_of(Side::left)].elbow);
  CHECK(s.samples[2].arm[index_of(Side::right)].force == GraspForce::low);
  CHECK(s.samples[1].arm[index_of(Side::left)].empty());
}

TEST_CASE("read_stream: write and read again gives the same stream") {
  const DemonstrationStream a = io::parse_stream(stream_text, "s.json").value();
  const std::string text = io::format_stream(a);
  const io::Result<DemonstrationStream> b = io::parse_stream(text, "again.json");
  REQUIRE_MESSAGE(b, (b ? "" : b.error().message));
  CHECK(io::format_stream(b.value()) == text);
  CHECK(b.value().samples.size() == a.samples.size());
  CHECK((*b.value().samples[0].arm[1].palm_orientation - *a.samples[0].arm[1].palm_orientation).norm() < 1e-12);
}

TEST_CASE("read_stream: end_time defaults to half a second after the last sample") {
  const std::string s = edited("\"end_time\": 4.5,", "");
  CHECK(io::parse_stream(s, "s.json").value().end_time == doctest::Approx(1.8));
}

TEST_CASE("read_stream: each bad input names the file the field and the value") {
  CHECK(stream_error(edited("\"version\": 1", "\"version\": 2")) ==
        "s.json: version: must be an integer from 1 to 1, got 2");
  CHECK(stream_error(edited("wbgrasp-demonstration-stream", "wbgrasp-grasp-sequence")) ==
        "s.json: format: must be \"wbgrasp-demonstration-stream\", got \"wbgrasp-grasp-sequence\"");
  CHECK(stream_error(edited("{\"t\": 1.3", "{\"t\": 0.5")) ==
        "s.json: samples[2].t: must not be before the previous sample (1 s), got 0.5");
  CHECK(stream_error(edited("\"preshape\": \"c\"", "\"preshape\": \"fist\"")) ==
        "s.json: samples[0].right.preshape: must be \"flat\", \"l\" or \"c\", got \"fist\"");
  CHECK(stream_error(edited("\"grasp\": true", "\"grasp\": 1")) ==
        "s.json: samples[2].right.grasp: must be true or false, got 1");
  CHECK(stream_error(edited("[0.14, 0.305, 0.0955]", "[14, 0.305, 0.0955]")) ==
        "s.json: samples[1].right.palm: must be within 5 m of the world origin, got [14,0.305,0.0955]");
  CHECK(stream_error(edited("\"end_time\": 4.5", "\"end_time\": 1.0")) ==
        "s.json: end_time: must be from the last sample's t (1.3 s) to 600 s, got 1.0");
  CHECK(stream_error(edited("\"right\": {\"grasp\"", "\"rigth\": {\"grasp\""))
            .find("samples[2].rigth: unknown key for a sample") != std::string::npos);
  CHECK(stream_error(edited("\"palm_rpy_deg\"", "\"palm_rpy\"")).find("samples[0].right.palm_rpy: unknown key") !=
        std::string::npos);
  CHECK(stream_error(R"({"format": "wbgrasp-demonstration-stream", "version": 1, "name": "x", "samples": []})") ==
        "s.json: samples: must be a non-empty array of samples, got []");
  CHECK(stream_error(edited("{\"t\": 1.0,", "{\"t\": 700,")) ==
        "s.json: samples[1].t: must be from 0 to 600 s, got 700");
  CHECK(stream_error("{").find("s.json") == 0);
}

TEST_CASE("read_stream: a missing file is reported with its name") {
  const io::Result<DemonstrationStream> r = io::read_stream("/nonexistent/dir/s.json");
  REQUIRE_FALSE(r);
  CHECK(r.error().message.find("/nonexistent/dir/s.json") == 0);
}

namespace {

GraspSequence small_sequence() {
  GraspSequence s;
  s.name = "palm-top";
  s.template_id = 3;
  s.robot = "humanoid";
  s.object.name = "jar";
  s.object.primitives = {Cylinder{0.03, 0.04}};
  s.object.intended_templates = {3};
  for (KeyframeKind kind : {KeyframeKind::start, KeyframeKind::contact, KeyframeKind::end}) {
    Keyframe k;
    k.kind = kind;
    k.time = kind == KeyframeKind::start ? 0.0 : kind == KeyframeKind::contact ? 2.43 : 4.5;
    k.q = Eigen::VectorXd::LinSpaced(5, -0.3, 1.1 / 3.0);
    k.X_WO.p = Vec3<double>(0.12, 0.3, 0.04 + 0.1 * k.time);
    k.X_WO.R = Eigen::AngleAxisd(0.1 * k.time, Vec3<double>(1, 2, 3).normalized()).toRotationMatrix();
    KeyframeContact table;
    table.part = BodyPart::table;
    table.p_O = Vec3<double>(0.01, -0.02, -0.04);
    table.p_P = Vec3<double>(0.13, 0.28, 0);
    table.n_O = -Vec3<double>::UnitZ();
    table.R_PO = k.X_WO.R;
    table.distance = -1.5e-5;
    table.force = 0.2513;
    k.contacts = {table};
    k.touching = {BodyPart::table};
    if (kind == KeyframeKind::contact) {
      k.events = {{2.02, true, BodyPart::right_hand}, {2.43, false, BodyPart::table}};
      k.touching = {BodyPart::right_hand, BodyPart::table};
      HandState& h = k.hands[index_of(Side::right)];
      h.grasping = true;
      h.preshape = Preshape::c_shape;
      KeyframeContact c = table;
      c.part = BodyPart::right_hand;
      c.distance = 0.031;
      c.force = 0;
      h.contact = c;
    }
    s.keyframes.push_back(k);
  }
  return s;
}

}  // namespace

TEST_CASE("read_sequence: write and read again gives the same sequence bit for bit") {
  const GraspSequence a = small_sequence();
  const io::Result<std::string> text = io::format_sequence(a);
  REQUIRE(text);
  const io::Result<GraspSequence> b = io::parse_sequence(text.value(), "seq.json");
  REQUIRE_MESSAGE(b, (b ? "" : b.error().message));
  CHECK(io::format_sequence(b.value()).value() == text.value());
  const Keyframe& k = b.value().keyframes[1];
  CHECK(k.q == a.keyframes[1].q);
  CHECK(k.X_WO.R == a.keyframes[1].X_WO.R);
  CHECK(k.events == a.keyframes[1].events);
  REQUIRE(k.hands[1].contact);
  CHECK(k.hands[1].contact->distance == 0.031);
  CHECK(b.value().object.name == "jar");
  CHECK(b.value().template_id == 3);
}

TEST_CASE("read_sequence: an adjusted sequence's desired distances, controlling parts and table flag read back") {
  GraspSequence a = small_sequence();
  Keyframe& k = a.keyframes[1];
  k.hands[1].contact->desired_distance = 0.025;
  k.contacts[0].desired_distance = -0.002;
  k.controlling = {BodyPart::right_hand};
  k.avoid_table = false;
  a.keyframes[2].avoid_table = true;
  const std::string text = io::format_sequence(a).value();
  const io::Result<GraspSequence> b = io::parse_sequence(text, "seq.json");
  REQUIRE_MESSAGE(b, (b ? "" : b.error().message));
  CHECK(io::format_sequence(b.value()).value() == text);
  const Keyframe& r = b.value().keyframes[1];
  CHECK(r.hands[1].contact->desired_distance == 0.025);
  CHECK(r.hands[1].contact->desired() == 0.025);
  CHECK(r.contacts[0].desired() == -0.002);
  CHECK(r.controlling == std::vector<BodyPart>{BodyPart::right_hand});
  CHECK(r.avoid_table == false);
  CHECK(b.value().keyframes[2].avoid_table == true);
  // absent keys: a recorded sequence's
  const Keyframe& s0 = b.value().keyframes[0];
  CHECK_FALSE(s0.avoid_table);
  CHECK(s0.controlling.empty());
  CHECK_FALSE(s0.contacts[0].desired_distance);
  CHECK(s0.contacts[0].desired() == s0.contacts[0].distance);
  // a desired distance out of range is refused with its field
  std::string bad = text;
  bad.replace(bad.find("\"desired_distance\": -0.002"), 26, "\"desired_distance\": -0.7");
  const io::Result<GraspSequence> e = io::parse_sequence(bad, "seq.json");
  REQUIRE_FALSE(e);
  CHECK(e.error().message ==
        "seq.json: keyframes[1].contacts[0].desired_distance: must be from -0.5 to 0.5 m, got -0.7");
}

TEST_CASE("read_sequence: a sequence file is written atomically and read back") {
  const fs::path dir = fs::temp_directory_path() / "wbgrasp_sequence_json_test";
  fs::create_directories(dir);
  const fs::path file = dir / "palm-top.sequence.json";
  REQUIRE(io::write_sequence(file, small_sequence()));
  const io::Result<GraspSequence> r = io::read_sequence(file);
  REQUIRE(r);
  CHECK(r.value().keyframes.size() == 3);
  CHECK_FALSE(io::write_sequence(dir / "missing" / "x.json", small_sequence()));
  CHECK_FALSE(fs::exists(dir / "missing"));
  fs::remove_all(dir);
}

TEST_CASE("read_sequence: each bad input names the file the field and the value") {
  const std::string good = io::format_sequence(small_sequence()).value();
  auto error = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    s.replace(at, from.size(), to);
    const io::Result<GraspSequence> r = io::parse_sequence(s, "seq.json");
    return r ? std::string("(parsed)") : r.error().message;
  };
  CHECK(error("\"kind\": \"start\"", "\"kind\": \"contact\"") ==
        "seq.json: keyframes[0].kind: must be \"start\" (the first keyframe is the start state), got \"contact\"");
  CHECK(error("\"kind\": \"end\"", "\"kind\": \"finish\"") ==
        "seq.json: keyframes[2].kind: must be \"start\", \"contact\", \"end\" or \"table_depart\", got \"finish\"");
  CHECK(error("\"part\": \"right_hand\"", "\"part\": \"right_paw\"")
            .find("seq.json: keyframes[1].events[0].part: must be a body part name") == 0);
  CHECK(error("\"R\": [[", "\"R\": [[2, 0, 0], [").find("object_pose.R: must be a 3x3 rotation matrix") !=
        std::string::npos);
  CHECK(error("\"name\": \"jar\"", "\"name\": 7").find("seq.json: object.name: must be a string") == 0);
}

TEST_CASE("read_sequence: the provenance reads back, is optional, and refuses unknown keys and non-strings") {
  GraspSequence a = small_sequence();
  a.provenance = SequenceProvenance{"wbgrasp 0.1.0 demo record", "3-palm-top.stream.json", "jar.json", "humanoid.json",
                                    "contact analytic, merge window 0.05 s"};
  const std::string text = io::format_sequence(a).value();
  CHECK(text.find("\"provenance\": {\"tool\": \"wbgrasp 0.1.0 demo record\"") != std::string::npos);
  const io::Result<GraspSequence> b = io::parse_sequence(text, "seq.json");
  REQUIRE_MESSAGE(b, (b ? "" : b.error().message));
  REQUIRE(b.value().provenance);
  CHECK(*b.value().provenance == *a.provenance);
  CHECK(io::format_sequence(b.value()).value() == text);
  // without one, none is written or read
  CHECK(io::format_sequence(small_sequence()).value().find("provenance") == std::string::npos);
  CHECK_FALSE(io::parse_sequence(io::format_sequence(small_sequence()).value(), "s.json").value().provenance);
  auto error = [&](const std::string& from, const std::string& to) {
    std::string s = text;
    s.replace(s.find(from), from.size(), to);
    const io::Result<GraspSequence> r = io::parse_sequence(s, "seq.json");
    return r ? std::string("(parsed)") : r.error().message;
  };
  CHECK(error("\"tool\":", "\"tol\":").find("seq.json: provenance.tol: unknown key for the provenance") == 0);
  CHECK(error("\"jar.json\"", "7") == "seq.json: provenance.object: must be a string, got 7");
}

}  // namespace io_stream_json_test
