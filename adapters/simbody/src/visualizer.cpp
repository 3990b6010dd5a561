#include "wbgrasp/simbody/visualizer.hpp"

#include <chrono>
#include <utility>

#include "bridge.hpp"

namespace wbgrasp::simbody {

Vec3<double> viewer_color(BodyPart part) {
  switch (part) {
    case BodyPart::left_hand:
    case BodyPart::right_hand:
      return {0.95, 0.75, 0.6};  // skin
    case BodyPart::left_lower_arm:
    case BodyPart::right_lower_arm:
    case BodyPart::left_upper_arm:
    case BodyPart::right_upper_arm:
    case BodyPart::left_shoulder:
    case BodyPart::right_shoulder:
      return {0.45, 0.6, 0.85};  // sleeves
    case BodyPart::torso:
      return {0.3, 0.45, 0.7};
    case BodyPart::head:
      return {0.95, 0.75, 0.6};
    default:
      return {0.55, 0.55, 0.6};  // buttocks, legs, feet: the obstacles
  }
}

Viewer::Viewer(const Simulation& world, const ViewerOptions& options) {
  bridge::ViewerSettings s;
  s.title = options.title;
  s.camera_position = options.camera_position;
  s.camera_target = options.camera_target;
  s.frame_rate = options.frame_rate;
  s.stall_timeout = options.stall_timeout;
  for (BodyPart p : all_body_parts) s.part_colors.push_back(viewer_color(p));
  try {
    viewer_ = std::make_unique<bridge::Viewer>(*world.world_, s);
  } catch (const std::exception& e) {
    throw ViewerError(e.what());
  }
}

Viewer::~Viewer() = default;

bool Viewer::draw() { return viewer_->draw(); }

std::optional<ViewerKey> Viewer::poll_key() {
  using Clock = std::chrono::steady_clock;
  constexpr auto shift_hold = std::chrono::seconds(1);  // longer than a key's autorepeat delay (0.5-0.66 s)
  bridge::KeyHit hit;
  while (viewer_->take_key(hit)) {
    const Clock::time_point now = Clock::now();
    ViewerKey k;
    k.code = static_cast<int>(hit.key);
    k.shift = (hit.modifiers & 0x01U) != 0;
    k.control = (hit.modifiers & 0x02U) != 0;
    k.alt = (hit.modifiers & 0x04U) != 0;
    if (viewer_key::is_modifier(k.code)) {
      if (k.code == viewer_key::special + 0x70 || k.code == viewer_key::special + 0x71) shift_until_ = now + shift_hold;
      continue;
    }
    // Simbody 3.7's visualizer clears the special-key flag of a key pressed with Shift (it ands
    // the modifiers into the flag), so Shift+Down arrives as 'g' with no modifiers. A lowercase
    // letter cannot come while Shift is held (it would be uppercase), so such a letter within a
    // second of Shift (or of the last such key: autorepeat) is the special key. Key releases are
    // not reported: any other key without Shift ends the spell at once.
    if (now < shift_until_ && hit.modifiers == 0 && k.code >= 'd' && k.code <= 'k') {
      k.code += viewer_key::special;
      k.shift = true;
      shift_until_ = now + shift_hold;
    } else if (k.shift) {
      shift_until_ = now + shift_hold;
    } else {
      shift_until_ = {};
    }
    return k;
  }
  return std::nullopt;
}

void Viewer::set_markers(std::vector<ViewerMarker> markers) {
  std::vector<bridge::MarkerSpec> specs;
  specs.reserve(markers.size());
  for (const ViewerMarker& m : markers) {
    bridge::MarkerSpec b;
    b.kind = m.kind == ViewerMarker::Kind::frame ? bridge::MarkerSpec::Kind::frame : bridge::MarkerSpec::Kind::sphere;
    b.p_W = m.p_W;
    b.R_W = m.R_W;
    b.size = m.size;
    b.rgb = m.rgb;
    b.opacity = m.opacity;
    specs.push_back(b);
  }
  viewer_->set_markers(specs);
}

void Viewer::set_text(std::vector<std::string> lines) { viewer_->set_text(lines); }

void Viewer::set_camera(const Vec3<double>& position, const Vec3<double>& target) {
  viewer_->set_camera(position, target);
}

bool Viewer::alive() const { return viewer_->alive(); }
std::string Viewer::failure() const { return viewer_->failure(); }

}  // namespace wbgrasp::simbody
