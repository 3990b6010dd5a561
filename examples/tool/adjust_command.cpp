// wbgrasp adjust: keyframe adjustment (thesis ch. 7) of a mapped grasp sequence.
//
//   wbgrasp adjust SEQUENCE.json --object OBJECT.json [--out ADJUSTED.json] [--json]
//                  [--trace TRACE.jsonl] [--force trials|low|high] [--robot R.json|R.urdf]
//                  [--robot-sidecar FILE]
//   wbgrasp adjust OBJECT.json [--template ID] [--candidate K] [--database FILE]
//                  [--coefficients FILE] [--group-sets R] [--out ...] [--json] [--trace ...]
//
// SEQUENCE.json is a mapped sequence (`adapt --out`); OBJECT.json the object it was mapped onto.
// The second form runs selection and adaptation first, as `adapt OBJECT.json --out` would (the
// template --template's or the database's choice, mapped through the K-th ranked candidate).
// Every keyframe is minimised (7.1), set up in the simulator and made to touch (7.2), and held
// under gravity (7.3), with the grasp controller of 7.4 (adjustment/adjust_keyframes.hpp).
// Prints per keyframe its kind, the desired and the made contacts by part, the loops' iterations,
// the hold's displacement, rotation and height above the table, the largest arm servo saturation,
// each method's final cost and the winner, the verdict and reason, wall and simulated seconds.
// --out writes the adjusted sequence (a grasp-sequence file with each contact's desired distance,
// each keyframe's controlling parts and table flag, the report in its provenance), atomically, and
// only when every keyframe is feasible. --trace writes one JSON line per control step (keyframe,
// stage, iteration, time, the object's pose, touching and controlling parts, both phases' costs and
// object poses, the most saturated arm joint, and every contact of the object: link, force, depth,
// point and normal), atomically, feasible or not. By default the sequence is adjusted with the
// hands at low force and, if that fails in the simulation, again at high (AdjustOptions::force),
// then once more at that level without the wrap (AdjustOptions::unwrapped_trial);
// --force low|high runs that level alone (and its unwrapped trial). Exit 0 feasible, 1 infeasible
// (the reason on stderr too), 2 bad input.
#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "wbgrasp/adjustment/adjust_keyframes.hpp"
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace wbgrasp::tool {

namespace {

using io::Json;

struct AdjustCommandOptions {
  std::string sequence;  ///< the mapped sequence, or the object of the convenience form
  std::string object;    ///< empty: the convenience form (selection and adaptation first)
  std::string robot, robot_sidecar;
  AdaptStageOptions stage;  ///< the convenience form's --template, --candidate, --database, ...
  bool stage_options_given = false;
  std::string adapted;  ///< the convenience form: where the mapped sequence came from (its provenance)
  std::string out;
  std::string trace;
  std::string force = "trials";  ///< the hands' force level (AdjustOptions::force)
  bool json = false;
};

Json parts_json(std::span<const BodyPart> parts) {
  Json j = Json::array();
  for (BodyPart p : parts) j.push_back(name_of(p));
  return j;
}

/// The unweighted terms of the 7.1 cost at the winner (KeyframeCostTerms), and their weighted sum.
Json terms_json(const KeyframeCostTerms& t) {
  return {{"arm", t.arm},
          {"object_position", t.object_position},
          {"object_orientation", t.object_orientation},
          {"contact_position", t.contact_position},
          {"contact_orientation", t.contact_orientation},
          {"contact_distance", t.contact_distance},
          {"penetration", t.penetration},
          {"table", t.table}};
}

Json keyframe_json(const KeyframeAdjustment& a) {
  Json methods = Json::array();
  for (const MethodOutcome& m : a.minimization.methods)
    methods.push_back({{"method", m.method}, {"cost", m.cost}, {"evaluations", m.evaluations}});
  Json desired = Json::array();
  auto add = [&](const KeyframeContact& c) {
    desired.push_back({{"part", name_of(c.part)}, {"desired_distance", c.desired()}});
  };
  for (const KeyframeContact& c : a.keyframe.contacts) add(c);
  for (const HandState& h : a.keyframe.hands)
    if (h.contact) add(*h.contact);
  Json slid = Json::array();
  for (const auto& [part, off] : a.slid) slid.push_back({{"part", name_of(part)}, {"distance_from_target", off}});
  return Json{{"kind", name_of(a.keyframe.kind)},
              {"feasible", a.feasible()},
              {"reason", name_of(a.failure)},
              {"detail", a.detail},
              {"desired_parts", parts_json(a.desired)},
              {"made_parts", parts_json(a.made)},
              {"lifted_by_grip", a.lifted_by_grip},
              {"wrap", {{"push", a.wrap_push}, {"undone", a.wrap_undone}}},
              {"slid", slid},
              {"controlling", parts_json(a.keyframe.controlling)},
              {"avoid_table", a.keyframe.avoid_table.value_or(false)},
              {"contact_iterations", a.contact_iterations},
              {"holds", a.holds},
              {"desired_distances", desired},
              {"hold",
               {{"displacement", a.hold_displacement},
                {"rotation", a.hold_rotation},
                {"height_above_table", a.hold_height},
                {"max_saturation", a.max_saturation}}},
              {"minimization",
               {{"quick_cost", a.minimization.quick_cost},
                {"methods", methods},
                {"winner", a.minimization.winner},
                {"cost", a.minimization.terms.total},
                {"deepest_collision", a.minimization.terms.deepest},
                {"terms", terms_json(a.minimization.terms)},
                {"evaluations", a.minimization.evaluations}}},
              {"simulated_seconds", a.simulated_seconds},
              {"wall_seconds", a.wall_seconds}};
}

Json quaternion_json(const Mat3<double>& R) {
  const Eigen::Quaterniond q(R);
  return Json::array({q.w(), q.x(), q.y(), q.z()});
}

/// One control step as a line of the trace file.
/// With the world, the object's contacts now: the link (or the table) each touches, its normal
/// force, depth, point on the object (object frame) and normal (world).
std::string trace_line(const RobotModel& robot, const AdjustTraceStep& t, const simbody::RobotWorld* world) {
  const ControlStep& c = t.step;
  Eigen::Index worst = -1;
  for (Side sd : both_sides)
    for (Eigen::Index i : robot.arm_q_indices(sd))
      if (worst < 0 || c.saturation[i] > c.saturation[worst]) worst = i;
  Json j{{"keyframe", t.keyframe},
         {"force", name_of(t.force)},
         {"stage", t.stage},
         {"iteration", t.iteration},
         {"time", c.time},
         {"object_position", json_vec(c.X_WO.p)},
         {"object_quaternion", quaternion_json(c.X_WO.R)},
         {"target_position", json_vec(c.X_WO_target.p)},
         {"target_quaternion", quaternion_json(c.X_WO_target.R)},
         {"step_position", json_vec(c.X_WO_step.p)},
         {"touching", parts_json(c.touching)},
         {"controlling", parts_json(c.controlling)},
         {"phase1_cost", c.phase1_cost},
         {"phase2_cost", c.phase2_cost},
         {"evaluations", c.evaluations}};
  if (worst >= 0)
    j["max_saturation"] = {{"joint", robot.link(robot.joint_of_q(worst)).name}, {"value", c.saturation[worst]}};
  if (world) {
    Json contacts = Json::array();
    for (const simbody::PartContact& pc : world->contacts())
      contacts.push_back({{"link", pc.link < 0 ? std::string("table") : robot.link(pc.link).name},
                          {"force", pc.force},
                          {"depth", pc.depth},
                          {"p_O", json_vec(pc.p_O)},
                          {"n_W", json_vec(pc.n_W)}});
    j["contacts"] = std::move(contacts);
  }
  return j.dump() + "\n";
}

Json trials_json(std::span<const AdjustTrial> trials) {
  Json j = Json::array();
  for (const AdjustTrial& t : trials) {
    Json r{{"force", name_of(t.force)},
           {"wrapped", t.wrapped},
           {"feasible", t.failure == AdjustFailure::none},
           {"reason", name_of(t.failure)},
           {"simulated_seconds", t.simulated_seconds},
           {"wall_seconds", t.wall_seconds}};
    if (t.failed_keyframe >= 0) {
      r["failed_keyframe"] = t.failed_keyframe + 1;
      r["detail"] = t.detail;
    }
    j.push_back(std::move(r));
  }
  return j;
}

std::string trial_line(const AdjustTrial& t) {
  return "trial at " + std::string(name_of(t.force)) + " force" + (t.wrapped ? "" : " without the wrap") + ": " +
         (t.failure == AdjustFailure::none
              ? std::string("feasible")
              : std::string(name_of(t.failure)) + " at keyframe " + std::to_string(t.failed_keyframe + 1)) +
         "; " + num(t.simulated_seconds) + " s simulated, " + num(t.wall_seconds) + " s wall";
}

std::string keyframe_line(std::size_t i, const KeyframeAdjustment& a) {
  std::string parts;
  for (BodyPart p : a.made) parts += (parts.empty() ? "" : ",") + std::string(name_of(p));
  std::string line = "keyframe " + std::to_string(i + 1) + " (" + std::string(name_of(a.keyframe.kind)) +
                     "): " + (a.feasible() ? "feasible" : std::string(name_of(a.failure))) + "; made " +
                     (parts.empty() ? "-" : parts) + "; contact loops " + std::to_string(a.contact_iterations) +
                     ", holds " + std::to_string(a.holds) + "; moved " + num(a.hold_displacement) + " m, turned " +
                     num(a.hold_rotation) + " rad, lowest point " + num(a.hold_height) + " m, saturation " +
                     num(a.max_saturation) + "; winner " + a.minimization.winner + " (" +
                     num(a.minimization.terms.total) + "); " + num(a.simulated_seconds) + " s simulated, " +
                     num(a.wall_seconds) + " s wall";
  if (!a.detail.empty()) line += "; " + a.detail;
  return line;
}

/// The sequence to adjust: the file's, or in the convenience form the object's mapped sequence
/// (as `adapt OBJECT.json --out` would write it); nullopt (rc set) after reporting.
std::optional<GraspSequence> sequence_or_report(AdjustCommandOptions& opt, int& rc) {
  if (!opt.object.empty()) {
    if (opt.stage_options_given) {
      report(
          "--template, --candidate, --database, --coefficients and --group-sets go with adjust OBJECT.json, "
          "not with a sequence and --object");
      rc = exit_bad_input;
      return std::nullopt;
    }
    std::optional<GraspSequence> seq = read_or_report(io::read_sequence(opt.sequence));
    if (!seq) rc = exit_bad_input;
    return seq;
  }
  opt.object = opt.sequence;
  opt.stage.object = opt.sequence;
  opt.stage.robot = opt.robot;
  opt.stage.robot_sidecar = opt.robot_sidecar;
  GraspSequence mapped;
  rc = mapped_sequence_or_report(opt.stage, mapped);
  if (rc != exit_ok) return std::nullopt;
  const SequenceProvenance p = mapped.provenance.value_or(SequenceProvenance{});
  opt.adapted = p.source + ", " + p.settings;
  opt.sequence = opt.object + " (adapted: " + opt.adapted + ")";
  return mapped;
}

int run_adjust(AdjustCommandOptions opt) {
  const std::optional<RobotModel> robot = read_robot_option(opt.robot, opt.robot_sidecar);
  if (!robot) return exit_bad_input;
  int rc = exit_ok;
  std::optional<GraspSequence> seq = sequence_or_report(opt, rc);
  if (!seq) return rc;
  if (auto c = io::check_sequence_robot(*seq, robot->configuration_size(), opt.sequence); !c) {
    report(c.error().message);
    return exit_bad_input;
  }
  const std::optional<ObjectModel> m = read_or_report(io::read_object(opt.object));
  if (!m) return exit_bad_input;
  if (!opt.out.empty() && !output_directory_or_report(opt.out)) return exit_bad_input;
  if (!opt.trace.empty() && !output_directory_or_report(opt.trace)) return exit_bad_input;
  const PlacedObject placed = place_on_table(*m);
  // the object must stand clear of the robot at rest, where every world starts (demo record's
  // check): the start keyframe is the demonstration's first recorded state, which no adjustment
  // world sets up (the arms of the two-hand template's start hover where a crate 38 cm wide
  // stands) and which execution replaces with its own start (9.1)
  if (!placeable_or_report(*robot, robot->neutral_configuration(), placed, opt.object)) return exit_bad_input;

  const auto t0 = std::chrono::steady_clock::now();
  SequenceAdjustment a;
  std::string trace;
  AdjustOptions adjust;
  if (opt.force != "trials") adjust.force = opt.force == "high" ? GraspForce::high : GraspForce::low;
  const simbody::RobotWorld* traced = nullptr;
  if (!opt.trace.empty()) adjust.trace = [&](const AdjustTraceStep& t) { trace += trace_line(*robot, t, traced); };
  auto write_trace = [&] {
    if (opt.trace.empty()) return true;
    if (auto w = io::write_file_atomically(opt.trace, trace); !w) {
      report(w.error().message);
      return false;
    }
    return true;
  };
  simbody::SimulationStatistics integrator{};
  try {
    simbody::RobotWorld world(*robot, placed);
    traced = &world;
    a = adjust_sequence(world, *robot, placed, *seq, adjust);
    integrator = world.simulation().statistics();
  } catch (const simbody::SimulationFailure& e) {
    report(opt.sequence + ": the simulation failed at " + num(e.time()) + " s: " + e.why());
    write_trace();
    return exit_failed;
  }
  if (!write_trace()) return exit_failed;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string lines;
  for (const AdjustTrial& t : a.trials) lines += trial_line(t) + "\n";
  for (std::size_t i = 0; i < a.keyframes.size(); ++i) lines += keyframe_line(i, a.keyframes[i]) + "\n";
  if (a.feasible() && !opt.out.empty()) {
    GraspSequence out = a.sequence;
    SequenceProvenance p = seq->provenance.value_or(SequenceProvenance{});
    p.tool = std::string("wbgrasp ") + WBGRASP_VERSION + " adjust";
    p.source = opt.adapted.empty() ? std::filesystem::path(opt.sequence).filename().string()
                                   : "adapted on the fly: " + opt.adapted;
    p.object = std::filesystem::path(opt.object).filename().string();
    p.robot = std::filesystem::path(robot_file_of(opt.robot)).filename().string();
    p.report = lines.substr(0, lines.empty() ? 0 : lines.size() - 1);
    out.provenance = p;
    out.object = *m;
    if (auto w = io::write_sequence(opt.out, out); !w) {
      report(w.error().message);
      return exit_failed;
    }
  }
  if (opt.json) {
    Json ks = Json::array();
    for (const KeyframeAdjustment& k : a.keyframes) ks.push_back(keyframe_json(k));
    Json j{{"sequence", opt.sequence},
           {"object", opt.object},
           {"feasible", a.feasible()},
           {"reason", name_of(a.failure)},
           {"keyframes", ks},
           {"adjusted_keyframes", a.feasible() ? static_cast<int>(a.sequence.keyframes.size()) - 1 : 0},
           {"trials", trials_json(a.trials)},
           {"integrator",
            {{"steps", integrator.steps},
             {"realizations", integrator.realizations},
             {"error_test_failures", integrator.error_test_failures},
             {"convergence_failures", integrator.convergence_failures},
             {"jacobians", integrator.jacobians},
             {"restarts", integrator.restarts}}},
           {"wall_seconds", wall}};
    if (a.feasible() && !opt.out.empty()) j["out"] = opt.out;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << opt.sequence << " on " << opt.object << ": " << (a.feasible() ? "feasible" : "infeasible") << ", "
              << a.keyframes.size() << " keyframes adjusted in " << num(wall) << " s\n"
              << lines;
    if (a.feasible() && !opt.out.empty()) std::cout << "wrote " << opt.out << "\n";
  }
  if (!a.feasible()) {
    const KeyframeAdjustment& f = a.keyframes[static_cast<std::size_t>(a.failed_keyframe)];
    report(opt.sequence + ": keyframe " + std::to_string(a.failed_keyframe + 1) +
           " is infeasible: " + std::string(name_of(f.failure)) + (f.detail.empty() ? "" : " (" + f.detail + ")"));
    const int rc = finish_output();
    return rc == exit_ok ? exit_failed : rc;
  }
  return finish_output();
}

}  // namespace

void add_adjust_command(CLI::App& app, std::function<int()>& action) {
  auto opt = std::make_shared<AdjustCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "adjust",
      "Adjust a mapped grasp sequence until every keyframe makes its contacts and holds the object "
      "under gravity (thesis ch. 7). Exit 0 feasible, 1 infeasible (reason on stderr), 2 bad input.");
  cmd->add_option("sequence", opt->sequence,
                  "The mapped sequence (adapt --out); or an object, adapted first (selection and adaptation as "
                  "adapt OBJECT.json --out would run them)")
      ->required()
      ->type_name("SEQ.json|OBJECT.json");
  cmd->add_option("--object", opt->object, "The object the sequence was mapped onto (omit for adjust OBJECT.json)")
      ->type_name("OBJECT.json");
  add_adapt_stage_options(cmd, opt->stage);
  cmd->add_option("--out", opt->out, "Write the adjusted sequence here (only when feasible)")
      ->type_name("ADJUSTED.json");
  cmd->add_option("--trace", opt->trace, "Write every control step as a line of JSON here")->type_name("TRACE.jsonl");
  cmd->add_option("--force", opt->force,
                  "The grasping hands' force level: trials (the default: the whole sequence at low, then at high "
                  "if the grasp failed in the simulation, as execution's two trials), low or high (that trial "
                  "alone); either way, if the grasp still failed in the simulation, one more trial at the last "
                  "level without the wrap (the controller closes the hands as it drives)")
      ->check(CLI::IsMember({"trials", "low", "high"}))
      ->type_name("trials|low|high");
  cmd->add_flag("--json", opt->json, "Print the report as JSON");
  add_robot_options(cmd, opt->robot, opt->robot_sidecar);
  cmd->callback([opt, cmd, &action] {
    for (const char* o : {"--template", "--candidate", "--database", "--coefficients", "--group-sets"})
      if (cmd->count(o) > 0) opt->stage_options_given = true;
    action = [opt] { return run_adjust(*opt); };
  });
}

}  // namespace wbgrasp::tool
