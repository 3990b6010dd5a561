// wbgrasp demo: demonstrations (thesis ch. 4): replay a teleoperation stream in the simulated
// world and keep its grasp sequence; show a recorded sequence.
//
//   wbgrasp demo record STREAM.json --object OBJECT.json --out SEQUENCE.json
//                       [--robot R.json|R.urdf] [--robot-sidecar FILE]
//                       [--contact analytic|mesh] [--mesh-edge M] [--merge-window S]
//                       [--bump-window S] [--loss-window S] [--json]
//   wbgrasp demo show SEQUENCE.json [--json]
//   wbgrasp demo teleop --object OBJECT.json --out STREAM.json ...   (teleop_command.cpp)
//
// record replays the stream through inverse kinematics and the arm servos (the robot is placed
// once, at the start; the object moves only by physics), reduces the contact events to keyframes
// (4.2.1) and writes the sequence (atomically). Exit 0 when the object is held off the table at
// the end, 1 when it is not (the sequence is still written, for inspection), 2 for bad input.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "contact_option.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/io/stream_json.hpp"
#include "wbgrasp/robot/placement_check.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace wbgrasp::tool {
namespace {

using io::Json;

struct RecordArgs {
  std::string stream, object, out, robot, robot_sidecar;
  double mesh_edge = simbody::WorldOptions{}.max_mesh_edge;
  std::string contact = "analytic";
  ReductionOptions reduction;
  bool json = false;
};

struct ShowArgs {
  std::string sequence;
  bool json = false;
};

std::string parts_text(const std::vector<BodyPart>& parts) {
  std::string s;
  for (BodyPart p : parts) s += (s.empty() ? "" : ", ") + std::string(name_of(p));
  return s.empty() ? "(nothing)" : s;
}

std::string event_text(const PartChange& e) {
  return std::string(e.gained ? "+" : "-") + std::string(name_of(e.part)) + "@" + num(e.time);
}

Json keyframe_json(const Keyframe& k, std::size_t index) {
  Json j;
  j["index"] = index;
  j["kind"] = std::string(name_of(k.kind));
  j["time"] = k.time;
  Json events = Json::array();
  for (const PartChange& e : k.events)
    events.push_back({{"t", e.time}, {"part", std::string(name_of(e.part))}, {"gained", e.gained}});
  j["events"] = events;
  Json touching = Json::array();
  for (BodyPart p : k.touching) touching.push_back(std::string(name_of(p)));
  j["touching"] = touching;
  j["object_position"] = json_vec(k.X_WO.p);
  j["contacts"] = k.contacts.size();
  Json hands;
  for (Side s : both_sides) {
    const HandState& h = k.hands[index_of(s)];
    Json hj{{"grasping", h.grasping}, {"preshape", std::string(name_of(h.preshape))}};
    if (h.contact) hj["knuckle_distance"] = h.contact->distance;
    hands[std::string(name_of(s))] = hj;
  }
  j["hands"] = hands;
  return j;
}

Json sequence_json(const GraspSequence& s) {
  Json j;
  j["name"] = s.name;
  if (s.template_id) j["template"] = *s.template_id;
  j["object"] = s.object.name;
  j["robot"] = s.robot;
  if (s.provenance)
    j["provenance"] = {{"tool", s.provenance->tool},
                       {"source", s.provenance->source},
                       {"object", s.provenance->object},
                       {"robot", s.provenance->robot},
                       {"settings", s.provenance->settings}};
  j["keyframe_count"] = s.keyframes.size();
  j["keyframes_besides_start"] = s.keyframes.empty() ? 0 : s.keyframes.size() - 1;
  Json list = Json::array();
  for (std::size_t i = 0; i < s.keyframes.size(); ++i) list.push_back(keyframe_json(s.keyframes[i], i));
  j["keyframes"] = list;
  return j;
}

void print_sequence(const GraspSequence& s) {
  std::cout << s.name;
  if (s.template_id) std::cout << "  (template " << *s.template_id << ")";
  std::cout << "  object " << s.object.name << ", robot " << s.robot << "\n"
            << "  " << s.keyframes.size() << " keyframes (" << (s.keyframes.empty() ? 0 : s.keyframes.size() - 1)
            << " besides the start)\n";
  if (s.provenance)
    std::cout << "  written by     " << s.provenance->tool << " from " << s.provenance->source << ", object "
              << s.provenance->object << ", robot " << s.provenance->robot << "\n"
              << "  settings       " << s.provenance->settings << "\n";
  for (std::size_t i = 0; i < s.keyframes.size(); ++i) {
    const Keyframe& k = s.keyframes[i];
    std::cout << "  " << i << "  " << name_of(k.kind) << "  t " << num(k.time) << " s  touching "
              << parts_text(k.touching);
    for (Side side : both_sides) {
      const HandState& h = k.hands[index_of(side)];
      if (h.grasping) std::cout << "  [" << name_of(side) << " grasps, " << name_of(h.preshape) << "]";
    }
    std::cout << "\n";
    if (!k.events.empty()) {
      std::cout << "     events";
      for (const PartChange& e : k.events) std::cout << " " << event_text(e);
      std::cout << "\n";
    }
  }
}

/// The numeric options' ranges; false after reporting the first one out of range.
bool record_args_ok(const RecordArgs& a) {
  if (!(a.mesh_edge >= 0.0005 && a.mesh_edge <= 0.02)) {
    report("--mesh-edge: must be from 0.0005 to 0.02 m, got " + num(a.mesh_edge));
    return false;
  }
  for (auto [name, v] :
       {std::pair{"--merge-window", a.reduction.merge_window}, std::pair{"--bump-window", a.reduction.bump_window},
        std::pair{"--loss-window", a.reduction.loss_window}})
    if (!(v >= 0 && v <= 60)) {
      report(std::string(name) + ": must be from 0 to 60 s, got " + num(v));
      return false;
    }
  return true;
}

/// What the recorded sequence file says of where it came from (inputs by file name).
SequenceProvenance record_provenance(const RecordArgs& a, const std::string& robot_file, const RecordOptions& ro) {
  namespace fs = std::filesystem;
  SequenceProvenance p;
  p.tool = "wbgrasp " WBGRASP_VERSION " demo record";
  p.source = fs::path(a.stream).filename().string();
  p.object = fs::path(a.object).filename().string();
  p.robot = fs::path(robot_file).filename().string();
  p.settings = "contact " + a.contact + (a.contact == "mesh" ? ", mesh edge " + num(a.mesh_edge) + " m" : "") +
               ", sample period " + num(ro.sample_period) + " s, merge window " + num(ro.reduction.merge_window) +
               " s, bump window " + num(ro.reduction.bump_window) + " s, loss window " + num(ro.reduction.loss_window) +
               " s";
  return p;
}

void print_record_json(const RecordArgs& a, const Recording& rec, const simbody::RobotWorld& world, double wall) {
  const RecordReport& r = rec.report;
  const double simulated = world.time();
  Json j = sequence_json(rec.sequence);
  j["stream"] = a.stream;
  j["out"] = a.out;
  j["held"] = r.held;
  if (!r.held) j["reason"] = r.why_not_held;
  j["end_lift_m"] = r.end_lift;
  j["end_speed_m_s"] = r.end_speed;
  j["candidates"] = r.candidates.size();
  j["bumps_dropped"] = r.bumps.size();
  j["momentary_losses_dropped"] = r.momentary_losses.size();
  Json cands = Json::array();
  for (const PartChange& e : r.candidates) cands.push_back(event_text(e));
  j["candidate_events"] = cands;
  Json held = Json::array();  // what holds the object at the end: link, force, point, normal
  for (const simbody::PartContact& c : world.contacts())
    held.push_back({{"link", c.link < 0 ? std::string("table") : world.robot().link(c.link).name},
                    {"force_n", c.force},
                    {"p_O", Json::array({c.p_O.x(), c.p_O.y(), c.p_O.z()})},
                    {"n_W", Json::array({c.n_W.x(), c.n_W.y(), c.n_W.z()})}});
  j["end_contacts"] = std::move(held);
  j["worst_palm_ik_error_m"] = r.worst_palm_error;
  j["worst_elbow_ik_error_m"] = r.worst_elbow_error;
  j["simulated_seconds"] = simulated;
  j["wall_seconds"] = wall;
  j["real_time_factor"] = wall > 0 ? simulated / wall : 0;
  const simbody::SimulationStatistics st = world.simulation().statistics();
  j["integrator"] = {{"steps", st.steps},
                     {"realizations", st.realizations},
                     {"error_test_failures", st.error_test_failures},
                     {"convergence_failures", st.convergence_failures},
                     {"jacobians", st.jacobians},
                     {"restarts", st.restarts}};
  std::cout << j.dump(2) << "\n";
}

void print_record_text(const RecordArgs& a, const Recording& rec, const simbody::RobotWorld& world, double wall) {
  const RecordReport& r = rec.report;
  const double simulated = world.time();
  const simbody::SimulationStatistics st = world.simulation().statistics();
  print_sequence(rec.sequence);
  std::cout << "  candidates     " << r.candidates.size() << " events, " << r.bumps.size() << " bumps and "
            << r.momentary_losses.size() << " momentary losses dropped\n"
            << "  end            " << (r.held ? "held off the table" : "NOT held: " + r.why_not_held) << ", lifted "
            << num(r.end_lift) << " m\n"
            << "  IK             worst palm error " << num(r.worst_palm_error) << " m, elbow "
            << num(r.worst_elbow_error) << " m\n"
            << "  real time      x" << num(wall > 0 ? simulated / wall : 0) << " (" << num(simulated) << " s in "
            << num(wall) << " s)\n"
            << "  integrator     " << st.steps << " steps, " << st.realizations << " evaluations, " << st.restarts
            << " restarts\n"
            << "  written        " << a.out << "\n";
}

int run_record(const RecordArgs& a) {
  const std::optional<DemonstrationStream> stream = read_or_report(io::read_stream(a.stream));
  if (!stream) return exit_bad_input;
  std::optional<ObjectModel> model = read_or_report(io::read_object(a.object));
  if (!model) return exit_bad_input;
  const std::optional<RobotModel> robot = read_robot_option(a.robot, a.robot_sidecar);
  if (!robot) return exit_bad_input;
  if (!record_args_ok(a)) return exit_bad_input;
  const PlacedObject placed = place_on_table(std::move(*model));
  if (!placeable_or_report(robot.value(), robot->neutral_configuration(), placed, a.object)) return exit_bad_input;
  // the output's directory must exist before minutes of simulation are spent
  if (!output_directory_or_report(a.out)) return exit_bad_input;

  simbody::WorldOptions wo;
  wo.max_mesh_edge = a.mesh_edge;
  wo.contact = contact_model(a.contact);
  const auto wall0 = std::chrono::steady_clock::now();
  simbody::RobotWorld world(robot.value(), placed, wo);
  RecordOptions ro;
  ro.reduction = a.reduction;
  std::optional<Recording> recorded;
  try {
    recorded = record_demonstration(robot.value(), world, placed, stream.value(), ro);
  } catch (const simbody::SimulationFailure& e) {  // the run's outcome, not an internal error; nothing written
    report(a.stream + ": " + e.what());
    return exit_failed;
  }
  Recording& rec = *recorded;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rec.sequence.provenance = record_provenance(a, robot_file_of(a.robot), ro);
  if (io::Result<void> w = io::write_sequence(a.out, rec.sequence); !w) {
    report(w.error().message);
    return exit_failed;
  }
  if (a.json)
    print_record_json(a, rec, world, wall);
  else
    print_record_text(a, rec, world, wall);
  const RecordReport& r = rec.report;
  if (!r.held) report(a.stream + ": the object is not held off the table at the end: " + r.why_not_held);
  const int out = finish_output();
  return out != exit_ok ? out : (r.held ? exit_ok : exit_failed);
}

int run_show(const ShowArgs& a) {
  const std::optional<GraspSequence> s = read_or_report(io::read_sequence(a.sequence));
  if (!s) return exit_bad_input;
  if (a.json)
    std::cout << sequence_json(*s).dump(2) << "\n";
  else
    print_sequence(*s);
  return finish_output();
}

}  // namespace

void add_demo_command(CLI::App& app, std::function<int()>& action) {
  CLI::App* demo = app.add_subcommand(
      "demo", "Demonstrations: teleoperate to make a stream, record a grasp sequence from a stream, show one");
  demo->require_subcommand(1);

  auto rec = std::make_shared<RecordArgs>();
  CLI::App* r = demo->add_subcommand(
      "record",
      "Replay a demonstration stream in the simulated world and write its grasp sequence (keyframes at contact "
      "events, reduced): exit 0 if the object is held off the table at the end, 1 if not, 2 for bad input");
  r->add_option("stream", rec->stream, "Demonstration stream (.json)")->required()->type_name("STREAM.json");
  r->add_option("--object", rec->object, "Object file (.json)")->required()->type_name("OBJECT.json");
  r->add_option("--out", rec->out, "Grasp sequence file to write")->required()->type_name("SEQUENCE.json");
  add_robot_options(r, rec->robot, rec->robot_sidecar);
  add_contact_option(r, rec->contact);
  r->add_option("--mesh-edge", rec->mesh_edge, "With --contact mesh, the longest edge of the object's contact mesh, m")
      ->capture_default_str();
  r->add_option("--merge-window", rec->reduction.merge_window, "Events within this of a keyframe's first merge, s")
      ->capture_default_str();
  r->add_option("--bump-window", rec->reduction.bump_window, "A gain and loss closer than this is a bump, s")
      ->capture_default_str();
  r->add_option("--loss-window", rec->reduction.loss_window,
                "A loss and regain closer than this is a momentary loss, s")
      ->capture_default_str();
  r->add_flag("--json", rec->json, "Print one JSON record");
  r->callback([rec, &action] { action = [rec] { return run_record(*rec); }; });

  auto show = std::make_shared<ShowArgs>();
  CLI::App* s =
      demo->add_subcommand("show", "Show a grasp sequence: its keyframes, their times and what touches the object");
  s->add_option("sequence", show->sequence, "Grasp sequence file (.json)")->required()->type_name("SEQUENCE.json");
  s->add_flag("--json", show->json, "Print one JSON record");
  s->callback([show, &action] { action = [show] { return run_show(*show); }; });

  add_teleop_command(*demo, action);
}

}  // namespace wbgrasp::tool
