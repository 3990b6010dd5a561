// wbgrasp: keyframes and grasp sequences (thesis 4.2-4.3): the gist of a demonstration.
//
// A grasp sequence is the start state, the end state, and a keyframe at each (reduced) gain or
// loss of contact between the object and a body part or the table. A keyframe records what the
// later stages start from (4.3): the robot's configuration (its arm angles are what adjustment,
// ch. 7, varies), the object's pose, and, for each contact, the point on the object (object
// frame, 3.4.2), the point on the body part (the part's frame), the orientation of the object
// relative to the part, and the distance between the two points. Hands are recorded differently
// (4.3): whether each grasps and its preshape, and one contact, the point on the object nearest
// the middle finger's knuckle, averaged over a short window while the hand grasps.
//
// Values only; the recorder is record_demonstration.hpp, the file format io/sequence_json.hpp.
// Keyframes hold doubles: they come from a simulation in double and go to files.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/world.hpp"
#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp {

/// Why a keyframe is in the sequence.
enum class KeyframeKind : std::uint8_t {
  start,         ///< the start state: the object at rest on the table (4.2)
  contact,       ///< a (merged) gain or loss of contact (4.2, 4.2.1)
  end,           ///< the end state: the goal (4.2)
  table_depart,  ///< added by keyframe adjustment after the table-loss keyframe (7.5); never recorded
};

[[nodiscard]] constexpr std::string_view name_of(KeyframeKind k) {
  switch (k) {
    case KeyframeKind::start:
      return "start";
    case KeyframeKind::contact:
      return "contact";
    case KeyframeKind::end:
      return "end";
    case KeyframeKind::table_depart:
      return "table_depart";
  }
  return "contact";
}
[[nodiscard]] constexpr std::optional<KeyframeKind> keyframe_kind_from_name(std::string_view n) {
  for (KeyframeKind k : {KeyframeKind::start, KeyframeKind::contact, KeyframeKind::end, KeyframeKind::table_depart})
    if (name_of(k) == n) return k;
  return std::nullopt;
}

/// One contact of a keyframe (4.3). For a hand it is the knuckle contact: p_P is the knuckle
/// point, p_O the object point nearest it, `distance` their distance (usually > 0: the point
/// need not touch the hand).
struct KeyframeContact {
  BodyPart part = BodyPart::table;
  Vec3<double> p_O = Vec3<double>::Zero();       ///< point on the object, object frame, m
  Vec3<double> p_P = Vec3<double>::Zero();       ///< point on the part, the part's frame (table: world), m
  Vec3<double> n_O = Vec3<double>::UnitZ();      ///< unit normal out of the object at p_O, object frame
  Mat3<double> R_PO = Mat3<double>::Identity();  ///< orientation of the object frame in the part's frame
  double distance = 0;  ///< m: the signed distance from p_O to p_P along the normal (< 0: overlap)
  double force = 0;     ///< N, the contact force the world reported (0 for a knuckle contact)
  /// m: the distance along the normal the grasp controller holds the part at (3.3.1, 7.2.2, 7.3):
  /// keyframe adjustment deepens it (more negative: pressed further in, so the servo pushes
  /// harder) for a contact that is not made or slips. Absent: `distance` (as recorded or mapped).
  std::optional<double> desired_distance;

  [[nodiscard]] double desired() const { return desired_distance.value_or(distance); }
};

/// One hand at a keyframe (4.3).
struct HandState {
  bool grasping = false;
  Preshape preshape = Preshape::flat;
  GraspForce force = GraspForce::high;
  /// The knuckle contact, when the hand touches or grasps the object.
  std::optional<KeyframeContact> contact;
};

/// A gain or loss of contact with a part, as a keyframe lists the events merged into it.
struct PartChange {
  double time = 0;  ///< s
  bool gained = true;
  BodyPart part = BodyPart::table;
  friend bool operator==(const PartChange&, const PartChange&) = default;
};

/// One keyframe of a grasp sequence.
struct Keyframe {
  KeyframeKind kind = KeyframeKind::contact;
  double time = 0;                 ///< s into the demonstration: the instant of the recorded state
  std::vector<PartChange> events;  ///< the events merged into this keyframe (empty for start and end)
  Eigen::VectorXd q;               ///< the robot's whole configuration (arm angles within it)
  RigidTransform<double> X_WO;     ///< the object frame in the world
  /// Contacts of the object with every touching part but the hands (one per touching contact
  /// patch, as the world reports them), and with the table.
  std::vector<KeyframeContact> contacts;
  std::array<HandState, 2> hands;  ///< indexed by index_of(Side)

  /// Every part touching the object at `time` (a hand when any of its links touches, whatever
  /// its knuckle contact's distance), the table included, each once, in BodyPart order.
  std::vector<BodyPart> touching;

  /// Set by keyframe adjustment (7.4.1): the parts that move the object in this keyframe (the
  /// touching hands; else the touching arm parts). Empty in recorded and mapped sequences.
  std::vector<BodyPart> controlling;
  /// Set by keyframe adjustment (7.5): whether this keyframe must hold the object off the table
  /// (the end and table-depart keyframes). Absent: not adjusted.
  std::optional<bool> avoid_table;

  [[nodiscard]] bool touches(BodyPart p) const { return std::ranges::find(touching, p) != touching.end(); }
  [[nodiscard]] bool on_table() const { return touches(BodyPart::table); }
};

/// A demonstration's gist: its keyframes, with the object and the robot they were recorded on.
/// Where a sequence came from, for a reader of its file: the program and command that wrote it,
/// its inputs by file name, and the settings that shaped it. Free text, not read by any stage.
struct SequenceProvenance {
  std::string tool;      ///< program, version and command: "wbgrasp 0.1.0 demo record"
  std::string source;    ///< what it was made from: the stream file, or the template sequence and its database
  std::string object;    ///< the object file
  std::string robot;     ///< the robot file
  std::string settings;  ///< the settings that shape the result ("contact analytic, merge window 0.05 s, ...")
  std::string report;    ///< what the stage found (keyframe adjustment: per keyframe its verdict and loops)
  friend bool operator==(const SequenceProvenance&, const SequenceProvenance&) = default;
};

struct GraspSequence {
  std::string name;
  std::optional<int> template_id;                ///< the template grasp (5.3) it demonstrates, if any
  std::string robot;                             ///< the robot model's name
  ObjectModel object;                            ///< the object, as placed at the start
  std::vector<Keyframe> keyframes;               ///< start first, end last
  std::optional<SequenceProvenance> provenance;  ///< who wrote it from what, if known
};

}  // namespace wbgrasp
