// wbgrasp::simbody: a window on a simulated world (Simbody's Visualizer), with keyboard input.
//
// A Viewer shows a Simulation as Simbody's simbody-visualizer process draws it: the robot's contact
// spheres, the object's primitives, the fixtures and the table top, plus markers (targets) and
// lines of text the caller sets; it hands back the keys pressed in its window. Drawing is on
// demand (draw(), at most ViewerOptions::frame_rate frames per second of wall time; the world's
// time does not wait for the window), so a caller steps its world and draws in turn.
//
// The visualizer is a separate process talking through pipes. The Viewer:
//  - sets SIMBODY_VISUALIZER_NAME=simbody-visualizer when unset (Debian's Simbody 3.7 otherwise
//    looks for simbody-visualizer_d, which it does not ship);
//  - ignores SIGPIPE process-wide, so that a visualizer that died (its window closed, a crash)
//    ends in alive() == false instead of killing the process on the next frame;
//  - ends the visualizer process when it is destroyed (Simbody 3.7's shutdown does not);
//  - ends it too when it takes more than stall_timeout to accept a frame, so a hung window never
//    hangs the caller.
// Needs an X display (DISPLAY); under none, construction throws ViewerError.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/robot/body_part.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace wbgrasp::simbody {

namespace bridge {
class Viewer;
}

/// The visualizer could not be started.
class ViewerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ViewerOptions {
  std::string title = "wbgrasp";                                 ///< the window's title
  Vec3<double> camera_position = Vec3<double>(0.6, -0.95, 1.2);  ///< behind the robot's right shoulder, above
  Vec3<double> camera_target = Vec3<double>(0, 0.15, -0.05);     ///< the table's front half and the hands
  double frame_rate = 30;                                        ///< frames per second of wall time at most
  double stall_timeout = 10;  ///< s of wall time a frame may wait for the visualizer before it is ended
};

/// A key pressed in the window. Codes are Simbody's (Visualizer::InputListener::KeyCode): ASCII
/// for ordinary keys, special_key + GLUT's code for the others (viewer_key holds the ones named).
struct ViewerKey {
  int code = 0;
  bool shift = false, control = false, alt = false;
  friend bool operator==(const ViewerKey&, const ViewerKey&) = default;
};

namespace viewer_key {
inline constexpr int special = 0x100;
inline constexpr int tab = 9, enter = 13, escape = 27, space = 32, backspace = 8, del = 127;
inline constexpr int left = special + 100, up = special + 101, right = special + 102, down = special + 103;
inline constexpr int page_up = special + 104, page_down = special + 105, home = special + 106, end = special + 107;
inline constexpr int insert = special + 108;
inline constexpr int f1 = special + 1;  ///< f1 + k - 1 is F<k>, k = 1..12
/// Shift, Control, Alt, Super, Num Lock and the like: GLUT reports them as keys of their own.
[[nodiscard]] constexpr bool is_modifier(int code) { return code >= special + 0x6D && code <= special + 0x77; }
}  // namespace viewer_key

/// Something drawn at a place in the world besides the world's bodies.
struct ViewerMarker {
  enum class Kind { sphere, frame };  ///< a ball; three axes (x red, y green, z blue)
  Kind kind = Kind::sphere;
  Vec3<double> p_W = Vec3<double>::Zero();
  Mat3<double> R_W = Mat3<double>::Identity();  ///< frame: its orientation
  double size = 0.01;                           ///< m: the ball's radius, the axes' length
  Vec3<double> rgb = Vec3<double>(1, 0, 0);     ///< sphere colour, 0..1
  double opacity = 1;
};

/// A window on `world` (which must outlive the Viewer). Not copyable.
class Viewer {
 public:
  /// Opens the window. Throws ViewerError if the visualizer cannot be started (no display, no
  /// simbody-visualizer executable).
  explicit Viewer(const Simulation& world, const ViewerOptions& options = {});
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Shows the world as it is now (a frame is dropped if the last was less than 1/frame_rate s
  /// of wall time ago). Returns false, and does nothing, once the visualizer is gone.
  bool draw();
  /// The oldest key pressed in the window and not yet taken; modifier keys pressed alone are
  /// skipped (their state comes with the next key). Simbody 3.7 sends an arrow, page, Home
  /// or End key pressed with Shift as the lowercase letter of the same code ('d' left, 'e' up,
  /// 'f' right, 'g' down, 'h' page up, 'i' page down, 'j' home, 'k' end): such a letter within
  /// a second of Shift (or of the last such key), with no key without Shift between, is taken
  /// as that key with shift set. A plain letter typed that soon after letting Shift go is misread.
  std::optional<ViewerKey> poll_key();
  /// Markers and screen text drawn with every frame from now on.
  void set_markers(std::vector<ViewerMarker> markers);
  void set_text(std::vector<std::string> lines);
  void set_camera(const Vec3<double>& position, const Vec3<double>& target);
  [[nodiscard]] bool alive() const;
  /// Why the visualizer is gone; empty while alive().
  [[nodiscard]] std::string failure() const;

 private:
  std::unique_ptr<bridge::Viewer> viewer_;
  std::chrono::steady_clock::time_point shift_until_{};  ///< see poll_key
};

/// The colour the Viewer gives a robot body part's spheres.
[[nodiscard]] Vec3<double> viewer_color(BodyPart part);

}  // namespace wbgrasp::simbody
