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

constexpr int ticks_per_second = 100;   ///< loops per second of simulated time (the recorder's sample period, 0.01 s)
constexpr double position_step = 0.01;  ///< m per key press
constexpr double angle_step = 10 * M_PI / 180;  ///< rad per key press
constexpr double max_target_reach = 2.0;        ///< m from the world origin: farther moves are refused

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

/// What one arm's trackers and switch say now.
struct ArmState {
  Vec3<double> palm = Vec3<double>::Zero();
  Mat3<double> orientation = Mat3<double>::Identity();
  Vec3<double> elbow = Vec3<double>::Zero();
  HandCommand hand{Preshape::flat, false, GraspForce::high};
  double palm_error = 0;  ///< m, of the last inverse-kinematics solve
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

/// A target position rounded to the micrometre, so that the file says 0.23, not 0.22999999999999998
/// (what the robot does is the same; the file holds exactly the targets the session used).
Vec3<double> snap_position(const Vec3<double>& p) {
  return p.unaryExpr([](double v) { return std::round(v * 1e6) / 1e6 + 0.0; });  // + 0.0: no -0
}

/// An orientation target whose roll, pitch and yaw (as the file writes them) are rounded to 1e-6
/// degrees: 10 degree turns stay 10, 20, 30 instead of gathering rounding noise.
Mat3<double> snap_orientation(const Mat3<double>& R) {
  const Vec3<double> deg = rpy_from_rotation(R).unaryExpr([](double r) { return rad_to_deg(r); });
  const Vec3<double> rpy = deg.unaryExpr([](double d) { return deg_to_rad(std::round(d * 1e6) / 1e6 + 0.0); });
  return rotation_from_rpy(rpy);
}

Preshape next(Preshape p) {
  switch (p) {
    case Preshape::flat:
      return Preshape::l_shape;
    case Preshape::l_shape:
      return Preshape::c_shape;
    case Preshape::c_shape:
      break;
  }
  return Preshape::flat;
}

/// The teleoperation: the arms' targets, the stream being written, the key handling.
class Session {
 public:
  Session(const RobotModel& robot, const Eigen::VectorXd& q0) : robot_(robot), data_(robot) {
    forward_kinematics(robot_, data_, q0);
    for (Side s : both_sides) {
      ArmState& a = arms_[index_of(s)];
      a.palm = snap_position(palm_point(robot_, data_, s));
      a.orientation = snap_orientation(link_pose(data_, robot_.hand(s).palm).R);
      a.elbow = snap_position(elbow_point(robot_, data_, s));
    }
    StreamSample first;
    first.time = 0;
    for (Side s : both_sides) {
      StreamArm& f = first.arm[index_of(s)];
      const ArmState& a = arms_[index_of(s)];
      f.palm = a.palm;
      f.palm_orientation = a.orientation;
      f.elbow = a.elbow;
      f.preshape = a.hand.preshape;
      f.grasp = a.hand.grasp;
      f.force = a.hand.force;
      last_arm_sample_[index_of(s)] = 0;
    }
    stream_.samples.push_back(first);
  }

  enum class Effect { none, quit, camera };

  /// Applies one key at simulated time t.
  Effect handle(const simbody::ViewerKey& k, double t) {
    int c = k.code;
    if (c < key::special && c >= 'A' && c <= 'Z') c = std::tolower(c);
    const Vec3<double> ex = Vec3<double>::UnitX(), ey = Vec3<double>::UnitY(), ez = Vec3<double>::UnitZ();
    switch (c) {
      case 'q':
      case key::escape:
        return Effect::quit;
      case key::tab:
        selected_ = other(selected_);
        return Effect::none;
      case '1':
        selected_ = Side::left;
        return Effect::none;
      case '2':
        selected_ = Side::right;
        return Effect::none;
      case key::left:
        return move_palm(-ex, t);
      case key::right:
        return move_palm(ex, t);
      case key::up:
        return move_palm(ey, t);
      case key::down:
        return move_palm(-ey, t);
      case key::page_up:
      case 'w':
        return move_palm(ez, t);
      case key::page_down:
      case 's':
        return move_palm(-ez, t);
      case 'j':
        return move_elbow(-ex, t);
      case 'l':
        return move_elbow(ex, t);
      case 'i':
        return move_elbow(ey, t);
      case 'k':
        return move_elbow(-ey, t);
      case 'u':
        return move_elbow(ez, t);
      case 'o':
        return move_elbow(-ez, t);
      case 'r':
        return turn(ex, angle_step, t);
      case 'f':
        return turn(ex, -angle_step, t);
      case 't':
        return turn(ey, angle_step, t);
      case 'g':
        return turn(ey, -angle_step, t);
      case 'y':
        return turn(ez, angle_step, t);
      case 'h':
        return turn(ez, -angle_step, t);
      case 'p': {
        ArmState& a = arm();
        a.hand.preshape = next(a.hand.preshape);
        StreamArm f;
        f.preshape = a.hand.preshape;
        append(t, f);
        return Effect::none;
      }
      case key::space: {
        ArmState& a = arm();
        a.hand.grasp = !a.hand.grasp;
        StreamArm f;
        f.grasp = a.hand.grasp;
        append(t, f);
        return Effect::none;
      }
      case 'x': {
        ArmState& a = arm();
        a.hand.force = a.hand.force == GraspForce::high ? GraspForce::low : GraspForce::high;
        StreamArm f;
        f.force = a.hand.force;
        append(t, f);
        return Effect::none;
      }
      case 'v':
        view_ = (view_ + 1) % camera_views.size();
        return Effect::camera;
      default:
        return Effect::none;
    }
  }

  /// One tick's arm angles: each arm's targets by inverse kinematics from q_cmd (the previous
  /// command), the step limited to RecordOptions::max_joint_step per joint, as
  /// record_demonstration does.
  void solve(Eigen::VectorXd& q_cmd) {
    const RecordOptions o;
    for (Side s : both_sides) {
      ArmState& a = arms_[index_of(s)];
      ArmTargets targets;
      targets.palm = a.palm;
      targets.palm_orientation = a.orientation;
      targets.elbow = a.elbow;
      const ArmIkResult r = solve_arm_ik(robot_, data_, q_cmd, tracking_ik_request(s, targets, o));
      robot_.set_arm(s, limit_joint_step(robot_.arm_angles(s, q_cmd), r.angles, o.max_joint_step), q_cmd);
      a.palm_error = r.palm_error;
    }
  }

  [[nodiscard]] const ArmState& arm(Side s) const { return arms_[index_of(s)]; }
  [[nodiscard]] Side selected() const { return selected_; }
  [[nodiscard]] const CameraView& view() const { return camera_views[view_]; }
  [[nodiscard]] DemonstrationStream& stream() { return stream_; }
  [[nodiscard]] std::size_t changes() const { return changes_; }

 private:
  ArmState& arm() { return arms_[index_of(selected_)]; }

  void append(double t, const StreamArm& f) {
    StreamSample s;
    s.time = t;
    s.arm[index_of(selected_)] = f;
    stream_.samples.push_back(s);
    ++changes_;
  }

  static StreamArm arm_targets(const ArmState& a) {
    StreamArm f;
    f.palm = a.palm;
    f.palm_orientation = a.orientation;
    f.elbow = a.elbow;
    return f;
  }

  /// The selected arm's targets change at t: a sample holding the old ones at t (unless the last
  /// was at t), then the new ones.
  Effect change_arm(double t, const ArmState& before) {
    double& last = last_arm_sample_[index_of(selected_)];
    if (last < t) {
      StreamSample hold;
      hold.time = t;
      hold.arm[index_of(selected_)] = arm_targets(before);
      stream_.samples.push_back(hold);
    }
    last = t;
    append(t, arm_targets(arm()));
    return Effect::none;
  }

  Effect move_palm(const Vec3<double>& d, double t) {
    const ArmState before = arm();
    const Vec3<double> p = snap_position(before.palm + position_step * d);
    if (p.norm() > max_target_reach) return Effect::none;
    arm().palm = p;
    return change_arm(t, before);
  }
  Effect move_elbow(const Vec3<double>& d, double t) {
    const ArmState before = arm();
    const Vec3<double> p = snap_position(before.elbow + position_step * d);
    if (p.norm() > max_target_reach) return Effect::none;
    arm().elbow = p;
    return change_arm(t, before);
  }
  Effect turn(const Vec3<double>& axis, double angle, double t) {
    const ArmState before = arm();
    arm().orientation = snap_orientation(Eigen::AngleAxisd(angle, axis).toRotationMatrix() * before.orientation);
    return change_arm(t, before);
  }

  const RobotModel& robot_;
  RobotData data_;
  std::array<ArmState, 2> arms_{};
  std::array<double, 2> last_arm_sample_{};
  Side selected_ = Side::right;
  std::size_t view_ = 0;
  std::size_t changes_ = 0;
  DemonstrationStream stream_;
};

std::string hand_text(const HandCommand& h) {
  return std::string(name_of(h.preshape)) + (h.grasp ? " GRASPING " : " open ") + std::string(io::name_of(h.force));
}

std::string cm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", m * 100);
  return buf;
}
std::string point_cm(const Vec3<double>& p) { return "(" + cm(p.x()) + ", " + cm(p.y()) + ", " + cm(p.z()) + ")"; }

std::vector<std::string> status_lines(const Session& s, double max_seconds) {
  const Side sel = s.selected();
  const ArmState& a = s.arm(sel);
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
    const ArmState& a = s.arm(side);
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

int run_teleop(const TeleopArgs& a) {
  std::optional<ObjectModel> model = read_or_report(io::read_object(a.object));
  if (!model) return exit_bad_input;
  const std::optional<RobotModel> robot = read_robot_option(a.robot, a.robot_sidecar);
  if (!robot) return exit_bad_input;
  if (!(a.max_seconds > 0 && a.max_seconds <= io::max_stream_seconds)) {
    report("--max-seconds: must be more than 0 and at most " + num(io::max_stream_seconds) + " s, got " +
           num(a.max_seconds));
    return exit_bad_input;
  }
  if (a.template_id != 0 && (a.template_id < io::min_template_id || a.template_id > io::max_template_id)) {
    report("--template: must be from " + std::to_string(io::min_template_id) + " to " +
           std::to_string(io::max_template_id) + ", got " + std::to_string(a.template_id));
    return exit_bad_input;
  }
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

  enum class End { quit, time_limit, window, error } end = End::quit;
  std::string error;
  std::array<HandCommand, 2> commanded{session.arm(Side::left).hand, session.arm(Side::right).hand};
  const auto wall0 = std::chrono::steady_clock::now();
  long ticks = 0;
  try {
    for (;;) {
      bool quit = false;
      while (const std::optional<simbody::ViewerKey> k = viewer->poll_key()) {
        const Session::Effect e = session.handle(*k, world.time());
        if (e == Session::Effect::quit) {
          quit = true;
          break;
        }
        if (e == Session::Effect::camera) viewer->set_camera(session.view().position, session.view().target);
      }
      if (quit) break;
      for (Side s : both_sides)
        if (!(session.arm(s).hand == commanded[index_of(s)])) {
          commanded[index_of(s)] = session.arm(s).hand;
          world.command_hand(s, commanded[index_of(s)]);
        }
      session.solve(q_cmd);
      const double t1 = std::min(a.max_seconds, static_cast<double>(++ticks) / ticks_per_second);  // no summed rounding
      world.move_joints_to(q_cmd, t1 - world.time());
      world.step_to(t1);
      if (world.time() >= a.max_seconds - 1e-9) {
        end = End::time_limit;
        break;
      }
      // never faster than real time
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (world.time() > wall) std::this_thread::sleep_for(std::chrono::duration<double>(world.time() - wall));
      viewer->set_text(status_lines(session, a.max_seconds));
      viewer->set_markers(markers(session));
      if (!viewer->draw()) {
        end = End::window;
        break;
      }
    }
  } catch (const std::exception& e) {  // the simulation failed: keep what the person did
    end = End::error;
    error = e.what();
  }
  const double t_end = world.time();
  const std::string why = viewer->failure();
  viewer.reset();  // closes the window

  stream.end_time = std::max(t_end, stream.samples.back().time);
  if (io::Result<void> w = io::write_stream(a.out, stream); !w) {
    report(w.error().message);
    return exit_failed;
  }
  const char* how = end == End::quit         ? "ended by the person"
                    : end == End::time_limit ? "the time limit"
                    : end == End::window     ? "the window ended"
                                             : "the simulation failed";
  std::cout << "  written        " << a.out << ": " << stream.samples.size() << " samples (" << session.changes()
            << " changes) over " << num(stream.end_time) << " s simulated (" << how << ")\n";
  if (end == End::window) {
    report("the teleoperation window ended at t = " + num(t_end) + " s (" + why + "); the demonstration so far is in " +
           a.out);
    const int out = finish_output();
    return out != exit_ok ? out : exit_failed;
  }
  if (end == End::error) {
    report("internal error: the simulation failed at t = " + num(t_end) + " s: " + error +
           "; the demonstration so far is in " + a.out);
    finish_output();
    return exit_internal;
  }
  return finish_output();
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
