// One libFuzzer target for all of the tool's file formats; the environment variable
// WBGRASP_FUZZ_FORMAT names the format a run feeds (object, stream, sequence, robot, database,
// labels, coefficients, urdf; scripts/fuzz.sh sets it), so one build serves every format. Arbitrary
// bytes go to the format's parser, which must return a value or an Error, never crash, hang or trip
// a sanitizer. Where the format has a writer, what parses must also write, and the written text
// must parse back and write again to the same text (the writers' round trip).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/robot_urdf.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/io/stream_json.hpp"

namespace {

using namespace wbgrasp;

/// The writer's round trip: written, read back and written again to the same text.
template <class Parse, class Format>
void round_trip(const auto& value, Parse&& parse, Format&& format) {
  const auto text = format(value);
  const std::string written = [&] {
    if constexpr (requires { text.ok(); }) {
      if (!text) std::abort();  // what parses breaks no rule, so it writes
      return text.value();
    } else {
      return std::string(text);
    }
  }();
  const auto again = parse(written);
  if (!again) std::abort();
  const auto rewritten = format(again.value());
  if constexpr (requires { rewritten.ok(); }) {
    if (!rewritten || rewritten.value() != written) std::abort();
  } else {
    if (std::string(rewritten) != written) std::abort();
  }
}

using Target = void (*)(std::string_view);

void fuzz_object(std::string_view text) {
  auto parse = [](std::string_view t) { return io::parse_object(t, "fuzz.json"); };
  if (auto m = parse(text)) round_trip(m.value(), parse, [](const ObjectModel& x) { return io::format_object(x); });
}
// A palm orientation read from a file is written back as the file's angles (StreamArm::palm_rpy_deg),
// so the stream's text is a fixed point like the others' (it was not, when the angles were
// rpy -> R -> rpy: 105 -> 104.99999999999999 -> 104.99999999999997).
void fuzz_stream(std::string_view text) {
  auto parse = [](std::string_view t) { return io::parse_stream(t, "fuzz.stream.json"); };
  if (auto s = parse(text))
    round_trip(s.value(), parse, [](const DemonstrationStream& x) { return io::format_stream(x); });
}
void fuzz_sequence(std::string_view text) {
  auto parse = [](std::string_view t) { return io::parse_sequence(t, "fuzz.sequence.json"); };
  if (auto s = parse(text)) round_trip(s.value(), parse, [](const GraspSequence& x) { return io::format_sequence(x); });
}
void fuzz_robot(std::string_view text) {
  auto parse = [](std::string_view t) { return io::parse_robot(t, "fuzz.robot.json"); };
  if (auto r = parse(text)) round_trip(r.value(), parse, [](const RobotModel& x) { return io::format_robot(x); });
}
void fuzz_database(std::string_view text) {
  auto parse = [](std::string_view t) { return io::parse_database_manifest(t, "fuzz.database.json"); };
  if (auto d = parse(text))
    round_trip(d.value(), parse, [](const io::DatabaseManifest& x) { return io::format_database_manifest(x); });
}
void fuzz_labels(std::string_view text) { (void)io::parse_labels(text, "fuzz.labels.json", "/nonexistent"); }
void fuzz_coefficients(std::string_view text) {
  auto parse = [](std::string_view t) { return io::parse_coefficients(t, "fuzz.coefficients.json"); };
  if (auto c = parse(text))
    round_trip(c.value(), parse, [](const io::CoefficientsFile& x) { return io::format_coefficients(x); });
}
void fuzz_urdf(std::string_view text) { (void)io::parse_xml(text, "fuzz.urdf"); }

Target target = nullptr;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const struct {
    std::string_view name;
    Target run;
  } formats[] = {
      {"object", fuzz_object},     {"stream", fuzz_stream}, {"sequence", fuzz_sequence},         {"robot", fuzz_robot},
      {"database", fuzz_database}, {"labels", fuzz_labels}, {"coefficients", fuzz_coefficients}, {"urdf", fuzz_urdf}};
  const char* name = std::getenv("WBGRASP_FUZZ_FORMAT");
  for (const auto& f : formats)
    if (name && f.name == name) target = f.run;
  if (!target) {
    std::fprintf(stderr,
                 "fuzz_formats: WBGRASP_FUZZ_FORMAT is '%s'; it must name one of object, stream, sequence, "
                 "robot, database, labels, coefficients, urdf\n",
                 name ? name : "");
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  target(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
