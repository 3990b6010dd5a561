// C++17 translation unit: Simbody's Visualizer on a SimulationBackend (see ../bridge.hpp for why C++17).
//
// Simbody 3.7's visualizer is a child process (fork + exec of simbody-visualizer) fed through a
// pipe. What this file does about its habits:
//  - the executable is looked for as simbody-visualizer_d by Debian's library (built without
//    NDEBUG): SIMBODY_VISUALIZER_NAME is set to the shipped name when unset;
//  - when every exec fails, the forked child returns into the caller's code with an exception:
//    that copy leaves at once (_exit) instead of running on as a second caller;
//  - a write to a dead visualizer raises SIGPIPE: it is ignored, and the write's exception (or
//    the child's exit, seen by waitpid) marks the viewer dead; no frame is sent after that (an
//    exception inside a scene leaves the protocol's scene mutex locked);
//  - its Shutdown message is never read (shutdownGUI stops the GUI's listener first), so the
//    process would outlive the caller holding the caller's inherited descriptors: it is ended
//    here, by its pid, before the Visualizer is destroyed;
//  - a frame that the GUI does not take within stall_timeout (a hung window blocks the pipe)
//    makes a watchdog end the process, which turns the blocked write into an error.
#include <dirent.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "world_backend.hpp"

namespace wbgrasp::simbody::bridge {
namespace {
using namespace SimTK;
using detail::to_simtk;

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

/// The pids of this process's children now (from /proc).
std::set<pid_t> child_pids() {
  std::set<pid_t> out;
  const pid_t self = getpid();
  DIR* d = opendir("/proc");
  if (d == nullptr) return out;
  while (const dirent* e = readdir(d)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream f(std::string("/proc/") + e->d_name + "/stat");
    std::string stat;
    if (!std::getline(f, stat)) continue;
    const std::size_t close = stat.rfind(')');  // the command name may hold spaces and parentheses
    if (close == std::string::npos) continue;
    char state = 0;
    long ppid = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %ld", &state, &ppid) == 2 && ppid == self)
      out.insert(static_cast<pid_t>(std::atol(e->d_name)));
  }
  closedir(d);
  return out;
}

Vec3 color(const Eigen::Vector3d& c) { return {c.x(), c.y(), c.z()}; }

/// The decorations of a set of primitives (an object or a fixture) on one body.
void add_primitives(Visualizer& viz, MobilizedBodyIndex body, const ObjectSpec& shape, const Vec3& rgb) {
  for (const PrimitiveSpec& p : shape.primitives) {
    const Transform X_BP = to_simtk(p.X_OP);
    switch (p.kind) {
      case PrimitiveKind::sphere:
        viz.addDecoration(body, X_BP, DecorativeSphere(p.radius).setColor(rgb));
        break;
      case PrimitiveKind::box:
        viz.addDecoration(body, X_BP, DecorativeBrick(to_simtk(p.half_extents)).setColor(rgb));
        break;
      case PrimitiveKind::cylinder:  // Simbody's cylinder runs along its y axis; ours along z
        viz.addDecoration(body, X_BP * Transform(Rotation(Pi / 2, XAxis)),
                          DecorativeCylinder(p.radius, p.half_length).setColor(rgb));
        break;
    }
  }
}

/// Draws the markers and the screen text, from the caller's thread (Sampling mode draws there).
class Overlay : public DecorationGenerator {
 public:
  std::vector<MarkerSpec> markers;
  std::vector<std::string> text;
  void generateDecorations(const State&, Array_<DecorativeGeometry>& geometry) override {
    for (const MarkerSpec& m : markers) {
      Mat33 R;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = m.R_W(i, j);
      const Transform X(Rotation(R, true), to_simtk(m.p_W));
      if (m.kind == MarkerSpec::Kind::frame) {
        geometry.push_back(DecorativeFrame(m.size).setTransform(X).setLineThickness(3));
      } else {
        geometry.push_back(DecorativeSphere(m.size).setTransform(X).setColor(color(m.rgb)).setOpacity(m.opacity));
      }
    }
    for (const std::string& line : text) geometry.push_back(DecorativeText(line).setIsScreenText(true));
  }
};

long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

struct Viewer::Impl {
  detail::SceneHandles scene;
  ViewerSettings settings;
  std::unique_ptr<Visualizer> viz;
  Visualizer::InputSilo* silo = nullptr;  // owned by viz
  Overlay* overlay = nullptr;             // owned by viz
  std::atomic<pid_t> gui{-1};             // the simbody-visualizer process, -1 if unknown or reaped
  bool dead = false;
  std::string why;

  // the watchdog: ends the GUI when a frame has been waiting for it longer than stall_timeout
  std::thread watchdog;
  std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;
  std::atomic<long long> busy_since{0};  // ns, steady clock; 0 when no frame is being sent
  std::atomic<bool> stalled{false};

  Impl(const SimulationBackend& world, const ViewerSettings& s) : scene(detail::scene_handles(world)), settings(s) {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == 0)
      throw std::runtime_error("no X display to open the window on (DISPLAY is not set)");
    setenv("SIMBODY_VISUALIZER_NAME", "simbody-visualizer", 0);
    struct sigaction old {};
    if (sigaction(SIGPIPE, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) signal(SIGPIPE, SIG_IGN);

    const std::set<pid_t> before = child_pids();
    const pid_t self = getpid();
    try {
      viz = std::make_unique<Visualizer>(*scene.system);
    } catch (const std::exception& e) {
      if (getpid() != self) _exit(127);  // the forked child whose exec failed: not a second caller
      for (pid_t p : child_pids())       // a visualizer that started and died (no display): reap it
        if (before.count(p) == 0) {
          kill(p, SIGTERM);
          waitpid(p, nullptr, 0);
        }
      std::string what = one_line(e.what());
      if (what == "std::exception")  // the pipe closed during the handshake: the process ended
        what = "it ended as it started (can it open the display " + std::string(display) + "?)";
      throw std::runtime_error("cannot start the Simbody visualizer (simbody-visualizer): " + what);
    }
    for (pid_t p : child_pids())
      if (before.count(p) == 0) gui = p;

    configure();
    add_scene();
    watchdog = std::thread([this] { watch(); });
  }

  /// The window's settings, the camera, the input listener and the overlay.
  void configure() {
    try {
      viz->setMode(Visualizer::Sampling);
      viz->setDesiredFrameRate(settings.frame_rate > 0 ? settings.frame_rate : 30);
      viz->setSystemUpDirection(ZAxis);
      viz->setBackgroundType(Visualizer::SolidColor);
      viz->setBackgroundColor(Vec3(0.93, 0.95, 0.98));
      viz->setShowSimTime(true);
      viz->setShowFrameRate(false);
      viz->setWindowTitle(settings.title);
      viz->setCameraClippingPlanes(0.02, 50);  // the GUI's default near plane, 1 m, cuts a table-top scene
      place_camera(settings.camera_position, settings.camera_target);
    } catch (const std::exception& e) {
      end_gui();
      throw std::runtime_error("the Simbody visualizer failed as it started: " + one_line(e.what()));
    }
    silo = new Visualizer::InputSilo;
    viz->addInputListener(silo);
    overlay = new Overlay;
    viz->addDecorationGenerator(overlay);
  }

  /// The table top (a slab under z = 0 in front of the robot), the robot's spheres, the object, the fixtures.
  void add_scene() {
    viz->addDecoration(scene.table_body, Transform(Vec3(0, 0.45, -0.01)),
                       DecorativeBrick(Vec3(0.8, 0.45, 0.01)).setColor(Vec3(0.78, 0.68, 0.52)));
    for (std::size_t i = 0; i < scene.links.size(); ++i) {
      const LinkSpec& L = scene.robot->links[i];
      Vec3 rgb(0.6, 0.6, 0.65);
      if (L.body_part >= 0 && L.body_part < static_cast<int>(settings.part_colors.size()))
        rgb = color(settings.part_colors[static_cast<std::size_t>(L.body_part)]);
      for (const ContactSphereSpec& sp : L.spheres)
        viz->addDecoration(scene.links[i], Transform(to_simtk(sp.center_L)), DecorativeSphere(sp.radius).setColor(rgb));
    }
    if (scene.has_object) add_primitives(*viz, scene.object_body, *scene.object, color(settings.object_color));
    for (std::size_t f = 0; f < scene.fixtures.size(); ++f)
      add_primitives(*viz, scene.fixtures[f], scene.settings->fixtures[f].shape, Vec3(0.5, 0.5, 0.5));
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    }
    wake.notify_all();
    if (watchdog.joinable()) watchdog.join();
    end_gui();
    viz.reset();  // its listener thread sees the closed pipe and ends; writes to the pipe fail quietly
  }

  /// The camera at p looking at target, world z up on the screen. One transform: the GUI defers
  /// setCameraTransform to its next redraw but turns pointCameraAt at once, from the old place.
  void place_camera(const Eigen::Vector3d& p, const Eigen::Vector3d& target) {
    Eigen::Vector3d z = p - target;  // the camera looks along its -z
    if (z.norm() < 1e-9) z = Eigen::Vector3d::UnitZ();
    z.normalize();
    Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z);
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();  // looking straight down or up
    x.normalize();
    const Eigen::Vector3d y = z.cross(x);
    Pose X;
    X.R.col(0) = x;
    X.R.col(1) = y;
    X.R.col(2) = z;
    X.p = p;
    viz->setCameraTransform(to_simtk(X));
  }

  /// Ends the GUI process (politely, then not) and reaps it.
  void end_gui() {
    const pid_t pid = gui.load();
    if (pid <= 0 || reaped()) return;
    kill(pid, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      if (reaped()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    gui = -1;
  }

  /// True once the GUI process has ended (and is reaped); notes why.
  bool reaped() {
    if (gui <= 0) return true;
    int status = 0;
    const pid_t pid = gui.load();
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == 0) return false;
    if (r == pid && why.empty()) {
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        why = "the window was closed: the visualizer process exited";
      else if (WIFEXITED(status))
        why = "the visualizer process exited with status " + std::to_string(WEXITSTATUS(status));
      else if (WIFSIGNALED(status))
        why = "the visualizer process was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
              strsignal(WTERMSIG(status)) + ")";
    }
    gui = -1;
    return true;
  }

  void watch() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stopping) {
      wake.wait_for(lock, std::chrono::milliseconds(100));
      const long long since = busy_since.load();
      const pid_t pid = gui.load();  // once: never kill(-1)
      if (since != 0 && !stalled && pid > 0 &&
          now_ns() - since > static_cast<long long>(settings.stall_timeout * 1e9)) {
        stalled = true;
        kill(pid, SIGKILL);
      }
    }
  }

  /// No more frames: the reason is the process's own end if it ended by itself, else `message`.
  void fail(const std::string& message) {
    dead = true;
    if (!reaped()) {  // still running: end it, and `message` says why
      end_gui();
      why = message;
    }
    if (stalled)
      why = "the visualizer took no frame for " + std::to_string(static_cast<int>(settings.stall_timeout)) +
            " s and was ended";
    else if (why.empty())
      why = message;
  }

  bool draw() {
    if (dead) return false;
    if (reaped()) {
      fail("the visualizer process ended");
      return false;
    }
    busy_since = now_ns();
    try {
      viz->report(scene.stepper->state());
    } catch (const std::exception& e) {
      busy_since = 0;
      fail("the visualizer stopped taking frames: " + one_line(e.what()));
      return false;
    }
    busy_since = 0;
    return true;
  }
};

Viewer::Viewer(const SimulationBackend& world, const ViewerSettings& settings)
    : impl_(std::make_unique<Impl>(world, settings)) {}
Viewer::~Viewer() = default;

bool Viewer::draw() { return impl_->draw(); }

bool Viewer::take_key(KeyHit& hit) {
  unsigned key = 0, modifiers = 0;
  if (!impl_->silo->takeKeyHit(key, modifiers)) return false;
  hit.key = key;
  hit.modifiers = modifiers;
  return true;
}

void Viewer::set_markers(const std::vector<MarkerSpec>& markers) { impl_->overlay->markers = markers; }
void Viewer::set_text(const std::vector<std::string>& lines) { impl_->overlay->text = lines; }

void Viewer::set_camera(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  Impl& w = *impl_;
  if (w.dead) return;
  try {
    w.place_camera(position, target);
  } catch (const std::exception& e) {
    w.fail("the visualizer stopped taking commands: " + one_line(e.what()));
  }
}

bool Viewer::alive() const { return !impl_->dead; }
std::string Viewer::failure() const { return impl_->dead ? impl_->why : std::string(); }

}  // namespace wbgrasp::simbody::bridge
