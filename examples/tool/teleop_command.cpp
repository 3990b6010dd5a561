// wbgrasp demo teleop: a person demonstrates a grasp by teleoperating the simulated robot (thesis
// 4.1), and the tool writes what they did as a demonstration stream.
//
//   wbgrasp demo teleop --object OBJECT.json --out STREAM.json [--robot R.json|R.urdf] [--robot-sidecar FILE]
//                       [--max-seconds T] [--name NAME] [--template N]
//
// The thesis's demonstrator moved trackers on their palms and elbows and pressed switches per
// hand; here the keyboard moves the palm and elbow targets of one arm at a time in a window on
// the simulated world (Simbody's visualizer), and keys switch the hands' preshape and grasp.
// The world runs as `demo record` replays a stream: every tick (0.01 s simulated) each arm's
// targets become arm angles by inverse kinematics from the previous solution, the arm servos
// move there, the hands follow their commands. The simulation runs as fast as it can, never
// faster than real time; the stream's times are simulated seconds.
//
// The stream: a sample at t = 0 with both arms' start targets (forward kinematics of the robot's
// neutral configuration) and hands (flat, open, high force); then, for every key that changes a
// target, a sample at that simulated time with the side's palm, palm orientation and elbow
// targets (after a sample at the same time holding the previous ones, so that a replay, which
// interpolates between samples, steps the targets when the person did), or the one hand field
// changed. end_time is the simulated time at the end. The file is written atomically when the
// person quits (q, Esc), when --max-seconds of simulated time have passed, and when the window
// dies (then exit 1: the demonstration was cut short).
#include <CLI/CLI.hpp>

#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "contact_option.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/demonstration/teleoperation.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/stream_json.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/inverse_kinematics.hpp"
#include "wbgrasp/robot/placement_check.hpp"
#include "wbgrasp/simbody/robot_world.hpp"
#include "wbgrasp/simbody/visualizer.hpp"

namespace wbgrasp::tool {
namespace {

namespace key = simbody::viewer_key;

constexpr int ticks_per_second = 100;  ///< loops per second of simulated time (the recorder's sample period, 0.01 s)

/// The key map, for --help and the README.
constexpr const char* key_help =
    "Keys (in the window):\n"
    "  Tab, 1, 2          select the other arm, the left arm, the right arm (right at the start)\n"
    "  Left/Right arrow   palm target -x/+x (1 cm; x points to the robot's right)\n"
    "  Up/Down arrow      palm target +y/-y (1 cm; +y is away from the robot, over the table)\n"
    "  PageUp/PageDown    palm target +z/-z (1 cm; w and s too)\n"
    "  j/l, i/k, u/o      elbow target -x/+x, +y/-y, +z/-z (1 cm)\n"
    "  r/f, t/g, y/h      palm orientation target: roll, pitch, yaw +/- 10 degrees (about world x, y, z)\n"
    "  p                  the selected hand's preshape: flat -> l -> c -> flat\n"
    "  space              the selected hand grasps / lets go\n"
    "  x                  the selected hand's grasp force: high <-> low\n"
    "  v                  camera: behind the robot, in front, from the left, from above\n"
    "  q, Esc             end the demonstration and write the stream\n"
    "Shift is not needed. The mouse turns (left drag), pans (right drag) and zooms (wheel) the view.";

struct TeleopArgs {
  std::string object, out, robot, robot_sidecar, name;
  double max_seconds = 120;
  int template_id = 0;
  std::string contact = "analytic";
};

struct CameraView {
  const char* name;
  Vec3<double> position, target;
};
const std::array<CameraView, 4> camera_views{{
    {"behind", {0.6, -0.95, 1.2}, {0, 0.15, -0.05}},
    {"front", {0.3, 1.35, 0.75}, {0, 0.1, 0.1}},
    {"left", {-1.3, 0.25, 0.55}, {0, 0.2, 0.1}},
    {"above", {0.0, -0.05, 1.6}, {0, 0.3, 0}},
}};

/// The keyboard in front of the teleoperation controller (demonstration/teleoperation.hpp): each
/// key becomes a target move or a switch press of the selected arm, and the camera keys turn
/// the view.
class Session {
 public:
  Session(const RobotModel& robot, const Eigen::VectorXd& q0) : teleop_(robot, q0) {}

  enum class Effect { none, quit, camera };

  /// Applies one key at simulated time t.
  Effect handle(const simbody::ViewerKey& k, double t) {
    int c = k.code;
    if (c < key::special && c >= 'A' && c <= 'Z') c = std::tolower(c);
    if (c == 'q' || c == key::escape) return Effect::quit;
    if (c == 'v') {
      view_ = (view_ + 1) % camera_views.size();
      return Effect::camera;
    }
    if (c == key::tab) teleop_.select(other(teleop_.selected()));
    if (c == '1') teleop_.select(Side::left);
    if (c == '2') teleop_.select(Side::right);
    if (c == 'p') teleop_.cycle_preshape(t);
    if (c == key::space) teleop_.toggle_grasp(t);
    if (c == 'x') teleop_.toggle_force(t);
    move(c, t);
    return Effect::none;
  }

  /// One tick's arm angles (Teleoperation::track).
  void solve(Eigen::VectorXd& q_cmd) { teleop_.track(q_cmd); }

  [[nodiscard]] const TeleopArm& arm(Side s) const { return teleop_.arm(s); }
  [[nodiscard]] Side selected() const { return teleop_.selected(); }
  [[nodiscard]] const CameraView& view() const { return camera_views[view_]; }
  [[nodiscard]] DemonstrationStream& stream() { return teleop_.stream(); }
  [[nodiscard]] std::size_t changes() const { return teleop_.changes(); }

 private:
  /// The target keys: palm (arrows, PageUp/PageDown, w/s), elbow (j/l, i/k, u/o), orientation (r/f, t/g, y/h).
  void move(int c, double t) {
    const Vec3<double> ex = Vec3<double>::UnitX(), ey = Vec3<double>::UnitY(), ez = Vec3<double>::UnitZ();
    const double turn = teleop_.options().angle_step;
    struct Move {
      int key;
      int what;  // 0 palm, 1 elbow, 2 turn
      Vec3<double> d;
      double sign;
    };
    const std::array<Move, 20> moves{{{key::left, 0, -ex, 1},
                                      {key::right, 0, ex, 1},
                                      {key::up, 0, ey, 1},
                                      {key::down, 0, -ey, 1},
                                      {key::page_up, 0, ez, 1},
                                      {'w', 0, ez, 1},
                                      {key::page_down, 0, -ez, 1},
                                      {'s', 0, -ez, 1},
                                      {'j', 1, -ex, 1},
                                      {'l', 1, ex, 1},
                                      {'i', 1, ey, 1},
                                      {'k', 1, -ey, 1},
                                      {'u', 1, ez, 1},
                                      {'o', 1, -ez, 1},
                                      {'r', 2, ex, 1},
                                      {'f', 2, ex, -1},
                                      {'t', 2, ey, 1},
                                      {'g', 2, ey, -1},
                                      {'y', 2, ez, 1},
                                      {'h', 2, ez, -1}}};
    for (const Move& m : moves) {
      if (m.key != c) continue;
      if (m.what == 0) teleop_.move_palm(m.d, t);
      if (m.what == 1) teleop_.move_elbow(m.d, t);
      if (m.what == 2) teleop_.turn(m.d, m.sign * turn, t);
      return;
    }
  }

  Teleoperation<RobotModel> teleop_;
  std::size_t view_ = 0;
};

std::string hand_text(const HandCommand& h) {
  return std::string(name_of(h.preshape)) + (h.grasp ? " GRASPING " : " open ") + std::string(name_of(h.force));
}

std::string cm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", m * 100);
  return buf;
}
std::string point_cm(const Vec3<double>& p) { return "(" + cm(p.x()) + ", " + cm(p.y()) + ", " + cm(p.z()) + ")"; }

std::vector<std::string> status_lines(const Session& s, double max_seconds) {
  const Side sel = s.selected();
  const TeleopArm& a = s.arm(sel);
  std::vector<std::string> lines;
  lines.push_back(std::string(name_of(sel)) + " arm   palm " + point_cm(a.palm) + "   elbow " + point_cm(a.elbow) +
                  " cm");
  std::string reach = a.palm_error > 0.005 ? "   (palm " + cm(a.palm_error) + " cm short)" : "";
  lines.push_back("hands: left " + hand_text(s.arm(Side::left).hand) + " | right " +
                  hand_text(s.arm(Side::right).hand) + reach);
  lines.push_back("Tab/1/2 arm  arrows w/s palm  j/l i/k u/o elbow  r/f t/g y/h turn");
  lines.push_back("p preshape  space grasp  x force  v view  q end (or at " + num(max_seconds) + " s)");
  return lines;
}

std::vector<simbody::ViewerMarker> markers(const Session& s) {
  std::vector<simbody::ViewerMarker> out;
  for (Side side : both_sides) {
    const TeleopArm& a = s.arm(side);
    const bool sel = side == s.selected();
    simbody::ViewerMarker palm;
    palm.p_W = a.palm;
    palm.size = 0.012;
    palm.rgb = sel ? Vec3<double>(0.9, 0.1, 0.1) : Vec3<double>(0.9, 0.6, 0.6);
    palm.opacity = 0.7;
    out.push_back(palm);
    simbody::ViewerMarker elbow;
    elbow.p_W = a.elbow;
    elbow.size = 0.015;
    elbow.rgb = sel ? Vec3<double>(0.1, 0.3, 0.9) : Vec3<double>(0.6, 0.7, 0.9);
    elbow.opacity = 0.7;
    out.push_back(elbow);
    if (sel) {
      simbody::ViewerMarker frame;
      frame.kind = simbody::ViewerMarker::Kind::frame;
      frame.p_W = a.palm;
      frame.R_W = a.orientation;
      frame.size = 0.06;
      out.push_back(frame);
    }
  }
  return out;
}

/// The numeric options' ranges; false after reporting the first one out of range.
bool teleop_args_ok(const TeleopArgs& a) {
  if (!(a.max_seconds > 0 && a.max_seconds <= io::max_stream_seconds)) {
    report("--max-seconds: must be more than 0 and at most " + num(io::max_stream_seconds) + " s, got " +
           num(a.max_seconds));
    return false;
  }
  if (a.template_id != 0 && (a.template_id < io::min_template_id || a.template_id > io::max_template_id)) {
    report("--template: must be from " + std::to_string(io::min_template_id) + " to " +
           std::to_string(io::max_template_id) + ", got " + std::to_string(a.template_id));
    return false;
  }
  return true;
}

/// How a session ended.
enum class End { quit, time_limit, window, error };
struct SessionEnd {
  End end = End::quit;
  std::string error;  ///< the simulation's failure (End::error)
  std::string why;    ///< the window's failure (End::window)
  double t = 0;       ///< simulated time at the end
};

/// The loop: keys to the session, hand commands and arm servos to the world, one tick of 0.01 s
/// simulated at a time, never faster than real time, until the person quits, the time limit, the
/// window ends, or the simulation fails (what the person did is kept in every case).
SessionEnd run_session(Session& session, simbody::RobotWorld& world, simbody::Viewer& viewer, Eigen::VectorXd q_cmd,
                       double max_seconds) {
  SessionEnd out;
  std::array<HandCommand, 2> commanded{session.arm(Side::left).hand, session.arm(Side::right).hand};
  const auto wall0 = std::chrono::steady_clock::now();
  long ticks = 0;
  try {
    for (;;) {
      while (const std::optional<simbody::ViewerKey> k = viewer.poll_key()) {
        const Session::Effect e = session.handle(*k, world.time());
        if (e == Session::Effect::quit) {
          out.t = world.time();
          return out;
        }
        if (e == Session::Effect::camera) viewer.set_camera(session.view().position, session.view().target);
      }
      for (Side s : both_sides)
        if (!(session.arm(s).hand == commanded[index_of(s)])) {
          commanded[index_of(s)] = session.arm(s).hand;
          world.command_hand(s, commanded[index_of(s)]);
        }
      session.solve(q_cmd);
      const double t1 = std::min(max_seconds, static_cast<double>(++ticks) / ticks_per_second);  // no summed rounding
      world.track_joints_to(q_cmd, t1 - world.time());  // as the replay of the stream does
      world.step_to(t1);
      if (world.time() >= max_seconds - 1e-9) {
        out.end = End::time_limit;
        break;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (world.time() > wall) std::this_thread::sleep_for(std::chrono::duration<double>(world.time() - wall));
      viewer.set_text(status_lines(session, max_seconds));
      viewer.set_markers(markers(session));
      if (!viewer.draw()) {
        out.end = End::window;
        out.why = viewer.failure();
        break;
      }
    }
  } catch (const std::exception& e) {  // the simulation failed: keep what the person did
    out.end = End::error;
    out.error = e.what();
  }
  out.t = world.time();
  return out;
}

/// Writes the stream and says how the session ended; the exit code.
int finish_teleop(const TeleopArgs& a, Session& session, const SessionEnd& e) {
  DemonstrationStream& stream = session.stream();
  stream.end_time = std::max(e.t, stream.samples.back().time);
  if (io::Result<void> w = io::write_stream(a.out, stream); !w) {
    report(w.error().message);
    return exit_failed;
  }
  const char* how = e.end == End::quit         ? "ended by the person"
                    : e.end == End::time_limit ? "the time limit"
                    : e.end == End::window     ? "the window ended"
                                               : "the simulation failed";
  std::cout << "  written        " << a.out << ": " << stream.samples.size() << " samples (" << session.changes()
            << " changes) over " << num(stream.end_time) << " s simulated (" << how << ")\n";
  if (e.end == End::window) {
    report("the teleoperation window ended at t = " + num(e.t) + " s (" + e.why + "); the demonstration so far is in " +
           a.out);
    const int out = finish_output();
    return out != exit_ok ? out : exit_failed;
  }
  if (e.end == End::error) {
    report("internal error: the simulation failed at t = " + num(e.t) + " s: " + e.error +
           "; the demonstration so far is in " + a.out);
    finish_output();
    return exit_internal;
  }
  return finish_output();
}

int run_teleop(const TeleopArgs& a) {
  std::optional<ObjectModel> model = read_or_report(io::read_object(a.object));
  if (!model) return exit_bad_input;
  const std::optional<RobotModel> robot = read_robot_option(a.robot, a.robot_sidecar);
  if (!robot) return exit_bad_input;
  if (!teleop_args_ok(a)) return exit_bad_input;
  const std::string object_name = model->name;
  const PlacedObject placed = place_on_table(std::move(*model));
  const Eigen::VectorXd q0 = robot->neutral_configuration();
  if (!placeable_or_report(robot.value(), q0, placed, a.object)) return exit_bad_input;
  // the output's directory must exist before a person spends minutes demonstrating
  if (!output_directory_or_report(a.out)) return exit_bad_input;

  simbody::WorldOptions world_options;
  world_options.contact = contact_model(a.contact);
  simbody::RobotWorld world(robot.value(), placed, world_options);
  Session session(robot.value(), q0);
  DemonstrationStream& stream = session.stream();
  stream.name = a.name.empty() ? object_name + "-teleop" : a.name;
  stream.description = "teleoperated with wbgrasp demo teleop, object " + object_name;
  if (a.template_id != 0) stream.template_id = a.template_id;

  // the start, as a replay of the stream places it: the arms where the t = 0 targets put them
  // (the neutral configuration), the hands open in the flat preshape
  Eigen::VectorXd q_cmd = q0;
  for (Side s : both_sides) robot->set_hand(s, robot->preshape(s, Preshape::flat).open, q_cmd);
  world.reset(q_cmd, placed.X_WO());
  for (Side s : both_sides) world.command_hand(s, session.arm(s).hand);

  std::optional<simbody::Viewer> viewer;
  try {
    simbody::ViewerOptions vo;
    vo.title = "wbgrasp teleop";
    vo.camera_position = camera_views[0].position;
    vo.camera_target = camera_views[0].target;
    viewer.emplace(world.simulation(), vo);
  } catch (const simbody::ViewerError& e) {
    report("cannot open the teleoperation window: " + std::string(e.what()));
    return exit_failed;
  }
  std::cout << "wbgrasp demo teleop: the window \"wbgrasp teleop\" is open; the stream goes to " << a.out << "\n"
            << key_help << "\n";
  std::cout.flush();
  const SessionEnd e = run_session(session, world, *viewer, q_cmd, a.max_seconds);
  viewer.reset();  // closes the window
  return finish_teleop(a, session, e);
}

}  // namespace

void add_teleop_command(CLI::App& demo, std::function<int()>& action) {
  auto args = std::make_shared<TeleopArgs>();
  CLI::App* t = demo.add_subcommand(
      "teleop",
      "Teleoperate the simulated robot at its table with the object (a window; keys move the palm and elbow "
      "targets and switch the hands) and write what was done as a demonstration stream for `demo record`: "
      "exit 0 when ended by q/Esc or the time limit, 1 if the window could not open or closed or died during "
      "the session (the stream so far is still written), 2 for bad input");
  t->add_option("--object", args->object, "Object file (.json)")->required()->type_name("OBJECT.json");
  t->add_option("--out", args->out, "Demonstration stream file to write")->required()->type_name("STREAM.json");
  add_contact_option(t, args->contact);
  add_robot_options(t, args->robot, args->robot_sidecar);
  t->add_option("--max-seconds", args->max_seconds, "End after this much simulated time, s")->capture_default_str();
  t->add_option("--name", args->name, "The stream's name (default: the object's name + \"-teleop\")");
  t->add_option("--template", args->template_id, "The template grasp (1..7) this demonstrates, written to the stream");
  t->footer(key_help);
  t->callback([args, &action] { action = [args] { return run_teleop(*args); }; });
}

}  // namespace wbgrasp::tool
