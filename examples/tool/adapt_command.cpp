// wbgrasp adapt, wbgrasp learn: adapt a template grasp to an object (thesis ch. 6), and learn the
// quality coefficients from labelled candidates (6.6).
//
//   wbgrasp adapt OBJECT.json [--template ID] [--database FILE] [--coefficients FILE]
//                 [--robot R.json|R.urdf] [--robot-sidecar FILE]
//                 [--group-sets thesis|contiguous-runs|with-gaps] [--top N] [--out SEQ.json]
//                 [--candidate K] [--json]
//
// Without --template the template is the database's choice (select). Every candidate (functional
// group sets of both objects, rotation, flip; 6.2) is scored by the ten penalties and ranked by
// quality with the coefficients (default: the shipped, learned examples/data/adaptation/
// coefficients.json). Prints the candidates best first, each with its groups, rotation, flip,
// quality and ten penalties, then the best one's mapped contacts; --out writes the template's
// sequence mapped onto the object through the best candidate (a grasp-sequence file, atomically),
// or through the K-th ranked one with --candidate K (1-based; 1, the best, by default): the
// fallbacks when the best fails later. K must be from 1 to the number of candidates, which is only
// known once they are ranked: a bad K exits 2 after ranking, before anything is written.
//
//   wbgrasp learn [--labels FILE] [--database FILE] [--robot R.json|R.urdf] [--robot-sidecar FILE]
//                 [--out FILE] [--iterations N] [--seed S] [--leave-one-out]
//
// Scores every candidate of every labelled object (examples/data/adaptation/labels.json by
// default) against its labelled template, then anneals the coefficients on the rank-order
// objective from all-ones, and writes them (default: print only). Exit 1 if some object's best
// candidate is labelled unacceptable with the learned coefficients. --leave-one-out also judges
// the learning out of sample: each object ranked by coefficients learned on all the others.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/learning_set.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/selection/database.hpp"

namespace wbgrasp::tool {

namespace {

using io::Json;

struct AdaptCommandOptions : AdaptStageOptions {
  std::size_t top = 10;
  std::string out;
  bool json = false;
};

Json penalties_json(const Penalties& p) {
  Json j = Json::object();
  for (std::size_t i = 0; i < penalty_count; ++i) j[std::string(name_of(static_cast<Penalty>(i)))] = p.values[i];
  return j;
}

Json contact_json(const KeyframeContact& c, const RigidTransform<double>& X_WO) {
  return Json{{"part", name_of(c.part)},
              {"p_O", json_vec(c.p_O)},
              {"p_W", json_vec(X_WO * c.p_O)},
              {"n_O", json_vec(c.n_O)},
              {"distance", c.distance}};
}

/// The keyframes' mapped contacts (non-table, and the hands' knuckle contacts).
void for_each_mapped_contact(const GraspSequence& s,
                             const std::function<void(std::size_t, const KeyframeContact&)>& f) {
  for (std::size_t k = 0; k < s.keyframes.size(); ++k) {
    const Keyframe& kf = s.keyframes[k];
    for (Side side : both_sides)
      if (const auto& h = kf.hands[index_of(side)].contact) f(k, *h);
    for (const KeyframeContact& c : kf.contacts)
      if (c.part != BodyPart::table) f(k, c);
  }
}

/// The adaptation's options: the coefficients file's group sets unless --group-sets names others.
std::optional<AdaptOptions> adapt_options_or_report(const AdaptStageOptions& opt, const io::CoefficientsFile& c) {
  AdaptOptions ao;
  ao.match.rules = c.group_sets;
  if (opt.group_sets.empty()) return ao;
  const auto r = group_set_rules_from_name(opt.group_sets);
  if (!r) {
    report("--group-sets: must be thesis, contiguous-runs or with-gaps, got " + io::json_string(opt.group_sets));
    return std::nullopt;
  }
  ao.match.rules = *r;
  return ao;
}

/// The template: --template's, else the database's choice (5.3); nullptr after reporting why none.
const GraspSequence* template_or_report(const AdaptStageOptions& opt, const TemplateDatabase& db,
                                        const PlacedObject& placed, int& template_id) {
  template_id = opt.template_id;
  if (template_id == 0) {
    io::Result<TemplateRanking> ranked = db.rank(placed);
    if (!ranked || !ranked.value().selected()) {
      report(opt.object + ": no template can be selected" + (ranked ? "" : ": " + ranked.error().message));
      return nullptr;
    }
    template_id = *ranked.value().selected();
  }
  const GraspSequence* templ = db.find_template(template_id);
  if (templ == nullptr)
    report("--template: no template " + std::to_string(template_id) + " in the database " + opt.database);
  return templ;
}

/// --candidate's K (1-based) if it is a whole number from 1 to `candidates`; nullopt after
/// reporting the option, the value and the number of candidates.
std::optional<std::size_t> candidate_or_report(const std::string& value, std::size_t candidates) {
  std::size_t k = 0;
  const char* first = value.data();
  const char* last = first + value.size();
  const bool digits = !value.empty() && std::all_of(first, last, [](char c) { return c >= '0' && c <= '9'; });
  const auto [end, ec] = std::from_chars(first, last, k);
  const bool whole = digits && end == last && ec == std::errc();
  if (whole && k >= 1 && k <= candidates) return k;
  report("--candidate: must be a whole number from 1 to " + std::to_string(candidates) + " (there are " +
         std::to_string(candidates) + (candidates == 1 ? " candidate" : " candidates") + "), got " +
         (digits ? value : io::json_string(value)));
  return std::nullopt;
}

/// What the mapped sequence file says of where it came from (inputs by file name).
SequenceProvenance adapt_provenance(const AdaptStageOptions& opt, int template_id, const GraspSequence& templ,
                                    const AdaptOptions& ao, std::size_t candidate, std::size_t candidates) {
  namespace fs = std::filesystem;
  SequenceProvenance p;
  p.tool = "wbgrasp " WBGRASP_VERSION " adapt";
  p.source = "template " + std::to_string(template_id) + " (" + templ.name + ") of " +
             fs::path(opt.database).filename().string();
  p.object = fs::path(opt.object).filename().string();
  p.robot = fs::path(opt.robot).filename().string();
  p.settings = "candidate " + std::to_string(candidate) + " of " + std::to_string(candidates) + " by quality, " +
               std::string(name_of(ao.match.rules)) + " group sets, coefficients " +
               fs::path(opt.coefficients).filename().string();
  return p;
}

/// The stage's inputs read and the template adapted: the database, coefficients and robot files,
/// the template, every candidate; nullopt (rc set) after reporting.
struct AdaptStage {
  RobotModel robot;
  TemplateDatabase db;
  AdaptOptions options;
  PlacedObject placed;
  int template_id = 0;
  const GraspSequence* templ = nullptr;
  Adaptation adaptation;
  std::size_t candidate = 1;  ///< --candidate's K, checked
  double ms = 0;              ///< the adaptation's wall time
};

}  // namespace

void add_adapt_stage_options(CLI::App* cmd, AdaptStageOptions& opt) {
  opt.database = data_file("database.json");
  opt.coefficients = data_file(std::filesystem::path("adaptation") / "coefficients.json");
  cmd->add_option("--template", opt.template_id, "Template id (1-7); default: the database's choice")
      ->check(CLI::Range(1, 7))
      ->type_name("ID");
  cmd->add_option("--database", opt.database, "Template database file")->capture_default_str()->type_name("FILE");
  cmd->add_option("--coefficients", opt.coefficients, "Quality coefficients file")
      ->capture_default_str()
      ->type_name("FILE");
  cmd->add_option("--group-sets", opt.group_sets,
                  "Group-set reading instead of the coefficients': thesis, contiguous-runs, with-gaps")
      ->type_name("R");
  cmd->add_option("--candidate", opt.candidate,
                  "Which ranked candidate to map through, 1-based: 1 is the best; at most the number of candidates")
      ->capture_default_str()
      ->type_name("K");
}

namespace {

/// Reads the stage's inputs and adapts (run_adapt and mapped_sequence_or_report); returns the
/// exit code, exit_ok when `out` is complete.
int run_adapt_stage(const AdaptStageOptions& opt, const ObjectModel& m, std::optional<AdaptStage>& out) {
  const std::optional<RobotModel> robot = read_robot_option(opt.robot, opt.robot_sidecar);
  if (!robot) return exit_bad_input;
  // the templates' keyframes must have the robot's joint angles
  const std::optional<TemplateDatabase> db =
      read_or_report(io::read_database(opt.database, robot->configuration_size()));
  if (!db) return exit_bad_input;
  const std::optional<io::CoefficientsFile> coeffs = read_or_report(io::read_coefficients(opt.coefficients));
  if (!coeffs) return exit_bad_input;
  const std::optional<AdaptOptions> ao = adapt_options_or_report(opt, *coeffs);
  if (!ao) return exit_bad_input;
  out.emplace(AdaptStage{*robot, *db, *ao, place_on_table(m), 0, nullptr, {}, 1, 0});
  AdaptStage& st = *out;
  st.templ = template_or_report(opt, st.db, st.placed, st.template_id);
  if (st.templ == nullptr) return exit_bad_input;
  const auto t0 = std::chrono::steady_clock::now();
  st.adaptation = adapt_candidates(st.robot, *st.templ, st.placed, coeffs->coefficients, st.options);
  st.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (st.adaptation.candidates.empty()) {
    report(opt.object + ": no candidate alignment with template " + std::to_string(st.template_id));
    return exit_failed;
  }
  const std::optional<std::size_t> k = candidate_or_report(opt.candidate, st.adaptation.candidates.size());
  if (!k) return exit_bad_input;
  st.candidate = *k;
  return exit_ok;
}

/// The stage's template mapped through ranked candidate k (1-based), with its provenance.
GraspSequence mapped_through(const AdaptStageOptions& opt, const AdaptStage& st, std::size_t k) {
  GraspSequence s = map_sequence(st.robot, *st.templ, st.placed, st.adaptation.candidates[k - 1].match);
  s.provenance = adapt_provenance(opt, st.template_id, *st.templ, st.options, k, st.adaptation.candidates.size());
  return s;
}

/// What run_adapt found, for printing.
struct AdaptRun {
  const AdaptCommandOptions& opt;
  const ObjectModel& object;
  int template_id;
  const GraspSequence& templ;
  const AdaptOptions& options;
  const Adaptation& adaptation;
  const GraspSequence& best;  ///< mapped through the best candidate: the contacts printed
  std::size_t candidate;      ///< --candidate's K: the one --out wrote
  double ms;
};

void print_adapt_json(const AdaptRun& r) {
  Json cands = Json::array();
  for (std::size_t i = 0; i < r.adaptation.candidates.size(); ++i) {
    const AdaptationCandidate& c = r.adaptation.candidates[i];
    cands.push_back({{"rank", i + 1},
                     {"index", c.index},
                     {"template_groups", to_string(c.match.template_groups)},
                     {"object_groups", to_string(c.match.object_groups)},
                     {"rotation_deg", degrees_of(c.match.rotation)},
                     {"flipped", c.match.flipped},
                     {"quality", c.quality},
                     {"penalties", penalties_json(c.penalties)}});
  }
  Json contacts = Json::array();
  for_each_mapped_contact(r.best, [&](std::size_t k, const KeyframeContact& c) {
    Json j = contact_json(c, r.best.keyframes[k].X_WO);
    j["keyframe"] = k;
    contacts.push_back(j);
  });
  const Json doc{{"file", r.opt.object},
                 {"name", r.object.name},
                 {"template", r.template_id},
                 {"template_name", r.templ.name},
                 {"group_sets", name_of(r.options.match.rules)},
                 {"candidate_count", r.adaptation.candidates.size()},
                 {"out", r.opt.out.empty() ? Json(nullptr) : Json(r.opt.out)},
                 {"written_candidate", r.opt.out.empty() ? Json(nullptr) : Json(r.candidate)},
                 {"arm_fits", r.adaptation.arm_fits},
                 {"milliseconds", r.ms},
                 {"candidates", cands},
                 {"best_contacts", contacts}};
  std::cout << doc.dump(2) << "\n";
}

void print_adapt_text(const AdaptRun& r) {
  const std::vector<AdaptationCandidate>& cands = r.adaptation.candidates;
  const std::size_t shown = std::min(r.opt.top, cands.size());
  std::cout << r.object.name << " (" << r.opt.object << "): template " << r.template_id << " " << r.templ.name << ", "
            << cands.size() << " candidates (" << name_of(r.options.match.rules) << " group sets), " << num(r.ms)
            << " ms\n";
  std::cout << "rank  quality   template -> object   rot  flip   penalties (1-10)\n";
  for (std::size_t i = 0; i < shown; ++i) {
    const AdaptationCandidate& c = cands[i];
    char line[160];
    std::snprintf(line, sizeof line, "%4zu  %.6f  %8s -> %-8s  %4d  %-5s ", i + 1, c.quality,
                  to_string(c.match.template_groups).c_str(), to_string(c.match.object_groups).c_str(),
                  degrees_of(c.match.rotation), c.match.flipped ? "yes" : "no");
    std::cout << line;
    for (double v : c.penalties.values) std::cout << " " << num(v);
    std::cout << "\n";
  }
  if (shown < cands.size()) std::cout << "  ... " << cands.size() - shown << " more (--top, --json)\n";
  std::cout << "mapped contacts of the best candidate (object frame; world at the keyframe's guessed pose):\n";
  for_each_mapped_contact(r.best, [&](std::size_t k, const KeyframeContact& c) {
    std::cout << "  keyframe " << k << "  " << name_of(c.part) << "  p_O " << vec(c.p_O) << "  p_W "
              << vec(r.best.keyframes[k].X_WO * c.p_O) << "\n";
  });
  if (!r.opt.out.empty())
    std::cout << "wrote " << r.opt.out << " (candidate " << r.candidate << " of " << cands.size() << ")\n";
}

int run_adapt(const AdaptCommandOptions& opt) {
  const std::optional<ObjectModel> m = read_or_report(io::read_object(opt.object));
  if (!m) return exit_bad_input;
  if (!opt.out.empty() && !output_directory_or_report(opt.out)) return exit_bad_input;
  std::optional<AdaptStage> st;
  if (const int rc = run_adapt_stage(opt, *m, st); rc != exit_ok) return rc;
  const GraspSequence best = mapped_through(opt, *st, 1);
  GraspSequence chosen;  // the K-th candidate's, when it is not the best
  if (st->candidate != 1) chosen = mapped_through(opt, *st, st->candidate);
  const GraspSequence& mapped = st->candidate == 1 ? best : chosen;
  if (!opt.out.empty()) {
    if (auto w = io::write_sequence(opt.out, mapped); !w) {
      report(w.error().message);
      return exit_failed;
    }
  }
  const AdaptRun run{opt, *m, st->template_id, *st->templ, st->options, st->adaptation, best, st->candidate, st->ms};
  if (opt.json)
    print_adapt_json(run);
  else
    print_adapt_text(run);
  return finish_output();
}

struct LearnCommandOptions {
  std::string labels;
  std::string database;
  std::string robot, robot_sidecar;
  std::string out;
  int iterations = 20000;
  std::uint64_t seed = 1;
  bool leave_one_out = false;
};

/// The learning judged out of sample: each object ranked by coefficients learned on the others.
void print_leave_one_out(const std::vector<LabelledObject>& objects, const std::vector<std::string>& names,
                         const QualityCoefficients& start, const AnnealingOptions& an) {
  const LeaveOneOut l = leave_one_out(std::span<const LabelledObject>(objects), start, an);
  std::cout << "leave-one-out (learned on " << objects.size() - 1 << ", the left-out object ranked): best candidate "
            << "acceptable or optimal for " << l.acceptable << " of " << objects.size() << ", optimal for " << l.optimal
            << "\n";
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (l.best[i] == CandidateLabel::unacceptable)
      std::cout << "  unacceptable best when left out: " << names[i] << "\n";
}

int run_learn(const LearnCommandOptions& opt) {
  const std::optional<io::LabelsFile> labels = read_or_report(io::read_labels(opt.labels));
  if (!labels) return exit_bad_input;
  const std::optional<RobotModel> robot = read_robot_option(opt.robot, opt.robot_sidecar);
  if (!robot) return exit_bad_input;
  const std::optional<TemplateDatabase> db =
      read_or_report(io::read_database(opt.database, robot->configuration_size()));
  if (!db) return exit_bad_input;
  if (!opt.out.empty() && !output_directory_or_report(opt.out)) return exit_bad_input;
  std::optional<io::LearningSet> set = read_or_report(io::assemble_learning_set(*labels, opt.labels, *db, *robot));
  if (!set) return exit_bad_input;
  const std::vector<LabelledObject>& objects = set->objects;
  const std::vector<std::string>& names = set->names;
  const QualityCoefficients start = io::all_ones_coefficients();
  AnnealingOptions an;
  an.iterations = opt.iterations;
  an.seed = opt.seed;
  const std::span<const LabelledObject> all(objects);
  const AnnealingResult r = learn_coefficients(all, start, an);
  io::CoefficientsFile f;
  f.group_sets = labels->group_sets;
  f.coefficients = r.coefficients;
  io::LearningRecord rec;
  rec.labels = std::filesystem::path(opt.labels).filename().string();
  rec.objects = static_cast<int>(objects.size());
  rec.best_acceptable = static_cast<int>(objects_with_best_at_least(all, r.coefficients, CandidateLabel::acceptable));
  rec.best_optimal = static_cast<int>(objects_with_best_at_least(all, r.coefficients, CandidateLabel::optimal));
  rec.objective = r.objective;
  rec.seed = opt.seed;
  rec.iterations = r.iterations;
  f.learned = rec;
  std::cout << "learned from " << objects.size() << " objects: best candidate acceptable or optimal for "
            << rec.best_acceptable << ", optimal for " << rec.best_optimal
            << " (from all-ones: " << objects_with_best_at_least(all, start, CandidateLabel::acceptable) << " and "
            << objects_with_best_at_least(all, start, CandidateLabel::optimal) << "); objective "
            << num(r.initial_objective) << " -> " << num(r.objective) << "\n";
  for (std::size_t i = 0; i < penalty_count; ++i)
    std::cout << "  " << name_of(static_cast<Penalty>(i)) << " " << num(r.coefficients.w[i]) << "\n";
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::span<const LabelledObject> one(&objects[i], 1);
    if (objects_with_best_at_least(one, r.coefficients, CandidateLabel::acceptable) == 0)
      std::cout << "  unacceptable best: " << names[i] << "\n";
  }
  if (opt.leave_one_out) print_leave_one_out(objects, names, start, an);
  if (!opt.out.empty()) {
    if (auto w = io::write_coefficients(opt.out, f); !w) {
      report(w.error().message);
      return exit_failed;
    }
    std::cout << "wrote " << opt.out << "\n";
  } else {
    std::cout << io::format_coefficients(f);
  }
  if (const int rc = finish_output(); rc != exit_ok) return rc;
  return rec.best_acceptable == rec.objects ? exit_ok : exit_failed;
}

}  // namespace

int mapped_sequence_or_report(const AdaptStageOptions& opt, GraspSequence& out) {
  const std::optional<ObjectModel> m = read_or_report(io::read_object(opt.object));
  if (!m) return exit_bad_input;
  std::optional<AdaptStage> st;
  if (const int rc = run_adapt_stage(opt, *m, st); rc != exit_ok) return rc;
  out = mapped_through(opt, *st, st->candidate);
  return exit_ok;
}

void add_adapt_command(CLI::App& app, std::function<int()>& action) {
  auto opt = std::make_shared<AdaptCommandOptions>();
  opt->robot = default_robot_path();
  CLI::App* cmd = app.add_subcommand(
      "adapt",
      "Adapt a template grasp to an object (thesis ch. 6): score every functional-group, rotation and flip "
      "candidate by the ten penalties, rank them by quality, and map the template's contacts through the best "
      "(--out: through the best, or the K-th of --candidate K)");
  cmd->add_option("object", opt->object, "Object file (.json)")->required()->type_name("OBJECT.json");
  add_adapt_stage_options(cmd, *opt);
  add_robot_options(cmd, opt->robot, opt->robot_sidecar);
  cmd->add_option("--top", opt->top, "Candidates to print (text)")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--out", opt->out, "Write the sequence mapped through the best candidate (or --candidate's)")
      ->type_name("SEQ.json");
  cmd->add_flag("--json", opt->json,
                "Print a JSON document: every candidate with its penalties, the best's contacts, --out and the "
                "candidate written");
  cmd->callback([opt, &action] { action = [opt] { return run_adapt(*opt); }; });

  auto lopt = std::make_shared<LearnCommandOptions>();
  lopt->labels = data_file(std::filesystem::path("adaptation") / "labels.json");
  lopt->database = opt->database;
  lopt->robot = opt->robot;
  CLI::App* learn = app.add_subcommand(
      "learn",
      "Learn the quality coefficients (thesis 6.6): score every candidate of every labelled object, then anneal "
      "the coefficients on the rank-order objective; exit 1 unless every object's best candidate is acceptable");
  learn->add_option("--labels", lopt->labels, "Labels file")->capture_default_str()->type_name("FILE");
  learn->add_option("--database", lopt->database, "Template database file")->capture_default_str()->type_name("FILE");
  add_robot_options(learn, lopt->robot, lopt->robot_sidecar);
  learn->add_option("--out", lopt->out, "Write the coefficients file here (default: print it)")->type_name("FILE");
  learn->add_option("--iterations", lopt->iterations, "Annealing iterations")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  learn->add_option("--seed", lopt->seed, "Annealing seed")->capture_default_str();
  learn->add_flag("--leave-one-out", lopt->leave_one_out,
                  "Also judge the learning out of sample: for each object, learn on the others and rank it");
  learn->callback([lopt, &action] { action = [lopt] { return run_learn(*lopt); }; });
}

}  // namespace wbgrasp::tool
