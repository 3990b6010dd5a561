// The cost of adapting a template to a new object (thesis ch. 6): one adapt_candidates call scores
// every candidate (functional group sets of both objects, rotation, flip) by all ten penalties
// (the default AdaptOptions) and ranks them with the shipped, learned coefficients
// (examples/data/adaptation/coefficients.json). The targets: at most 20 ms on one core for two
// three-primitive objects, at most 0.5 ms for two one-primitive objects.
//
// The pairs (arg "pair" of the breakdown benchmarks):
//  0  one primitive: the palm-top template (its jar, one cylinder) and the tuna can (one cylinder);
//  1  three primitives: no shipped template has three primitives, so the under-arm template's
//     sequence with its object replaced by the serving tray (three boxes,
//     examples/data/objects/training/7-serving-tray.json); its recorded contacts then lie off the
//     tray's surface (they were made on the sign), which changes the penalties' values but not
//     the work done, so it is fine for timing. The new object: examples/data/objects/paddle.json
//     (sphere, cylinder, box);
//  2  the real under-arm template (its sign, two primitives) and the same paddle, for reference.
// Counters: candidates per call, arm_fits (the fits computed; the other candidates' penalties 8
// and 9 came from adapt_candidates' cache of identical first-keyframe mappings) and the best
// quality.
//
// The BM_AdaptPiece_* benchmarks time the pieces of one call separately, written out as
// adapt_candidates does them (same calls, same order), so that their sum accounts for the whole:
// the set-up (the template's and the object's volume samples), enumerating the matches and their
// group shapes, mapping the contacts (penalties 7 and 10), the volume ratios (1-6) and the arm fits
// (8 and 9; arg "uncached" 1 fits every candidate, i.e. without the cache).
#include <benchmark/benchmark.h>

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fixtures.hpp"
#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/learning_set.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace {

using namespace wbgrasp;

const std::filesystem::path data_dir = std::filesystem::path(__FILE__).parent_path() / "../../examples/data";

GraspSequence sequence(const std::string& name) {
  return io::read_sequence(data_dir / "templates" / (name + ".sequence.json")).value();
}
ObjectModel object(const std::string& path) { return io::read_object(data_dir / "objects" / path).value(); }

const io::CoefficientsFile& coefficients() {
  static const io::CoefficientsFile c = io::read_coefficients(data_dir / "adaptation" / "coefficients.json").value();
  return c;
}

/// A template sequence and a placed new object.
struct Pair {
  std::string name;
  GraspSequence templ;
  PlacedObject object;
};

const Pair& pair(int i) {
  static const std::array<Pair, 3> pairs = [] {
    GraspSequence tray_template = sequence("7-under-arm");
    tray_template.object = object("training/7-serving-tray.json");  // contacts off its surface: timing only
    return std::array<Pair, 3>{
        Pair{"palm-top jar -> tuna can", sequence("3-palm-top"), place_on_table(object("examples/3-tuna-can.json"))},
        Pair{"under-arm on serving tray -> paddle", tray_template, place_on_table(object("paddle.json"))},
        Pair{"under-arm sign -> paddle", sequence("7-under-arm"), place_on_table(object("paddle.json"))}};
  }();
  return pairs.at(static_cast<std::size_t>(i));
}

/// The default options (contiguous-runs group sets, the flip, every penalty), with the group-set
/// reading the coefficients were learned under (the same, contiguous-runs, for the shipped file).
AdaptOptions options() {
  AdaptOptions o;
  o.match.rules = coefficients().group_sets;
  return o;
}

void adapt_pair(benchmark::State& state, int which) {
  const RobotModel& robot = bench::humanoid();
  const Pair& p = pair(which);
  const AdaptOptions opt = options();
  const QualityCoefficients& c = coefficients().coefficients;
  Adaptation a;
  for (auto _ : state) {
    a = adapt_candidates(robot, p.templ, p.object, c, opt);
    benchmark::DoNotOptimize(a.candidates.data());
  }
  state.SetLabel(p.name);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(a.candidates.size()));
  state.counters["candidates"] = double(a.candidates.size());
  state.counters["arm_fits"] = double(a.arm_fits);
  state.counters["best_quality"] = a.candidates.empty() ? 0.0 : a.candidates.front().quality;
}

/// Two three-primitive objects (pair 1): target <= 20 ms.
void BM_AdaptThreePrimitive(benchmark::State& state) { adapt_pair(state, 1); }
BENCHMARK(BM_AdaptThreePrimitive)->Unit(benchmark::kMillisecond);

/// Two one-primitive objects (pair 0): target <= 0.5 ms.
void BM_AdaptOnePrimitive(benchmark::State& state) { adapt_pair(state, 0); }
BENCHMARK(BM_AdaptOnePrimitive)->Unit(benchmark::kMillisecond);

/// The real under-arm template (two primitives) and the paddle (pair 2), for reference.
void BM_AdaptUnderArmPaddle(benchmark::State& state) { adapt_pair(state, 2); }
BENCHMARK(BM_AdaptUnderArmPaddle)->Unit(benchmark::kMillisecond);

// ---- the pieces of one adapt_candidates call ------------------------------------------------

/// Everything adapt_candidates computes before its loop, and per candidate what the pieces need.
struct Prepared {
  detail::PreparedTemplate T;
  VolumeSamples samples_N;
  std::vector<GroupMatch> matches;
  std::vector<std::vector<GroupShape>> shapes_T, shapes_N;
  std::vector<std::size_t> salient;
  /// the first arm keyframe's mapped contacts per candidate, and whether it is the first of its key
  std::vector<std::vector<KeyframeContact>> first;
  std::vector<bool> distinct;

  explicit Prepared(const Pair& p, const AdaptOptions& opt) {
    T = detail::prepare_template(p.templ, opt);
    samples_N = make_volume_samples(p.object.model, p.object.X_MO, opt.volume);
    const MatchObject view_T = match_object(T.placed.model, T.placed.X_WM, T.placed.X_MO);
    const MatchObject view_N = match_object(p.object.model, p.object.X_WM, p.object.X_MO);
    matches = wbgrasp::matches(view_T, view_N, opt.match);
    std::map<std::vector<long long>, bool> keys;
    for (const GroupMatch& m : matches) {
      shapes_T.push_back(detail::shapes_of(T.placed, m.template_groups, m.flipped));
      shapes_N.push_back(detail::shapes_of(p.object, m.object_groups, false));
      std::vector<KeyframeContact> f;
      std::vector<bool> has(m.template_groups.size(), false);
      for (const auto& ref : T.contacts) {
        if (ref.table) continue;
        const detail::MappedContact mc = detail::map_one(detail::contact_of(p.templ, ref), ref.primitive, m,
                                                         shapes_T.back(), shapes_N.back(), T.placed);
        if (!mc.left_out) has[*m.template_groups.group_of(ref.primitive)] = true;
        if (int(ref.keyframe) == T.first_arm_keyframe) f.push_back(mc.contact);
      }
      std::size_t s = 0;
      double best = -1;
      for (int pass = 0; pass < 2 && best < 0; ++pass)
        for (std::size_t g = 0; g < shapes_T.back().size(); ++g)
          if ((pass == 1 || has[g]) && shapes_T.back()[g].volume > best) best = shapes_T.back()[g].volume, s = g;
      salient.push_back(s);
      // adapt_candidates' cache key: the flip, each contact's part, p_O and R_PO rounded to 1e-7
      std::vector<long long> key{m.flipped ? 1 : 0};
      for (const auto& x : f) {
        key.push_back(static_cast<long long>(index_of(x.part)));
        for (int i = 0; i < 3; ++i) key.push_back(std::llround(x.p_O[i] * 1e7));
        for (int i = 0; i < 9; ++i) key.push_back(std::llround(x.R_PO(i / 3, i % 3) * 1e7));
      }
      distinct.push_back(!f.empty() && keys.emplace(key, true).second);
      first.push_back(std::move(f));
    }
  }
};

const Prepared& prepared(int which) {
  static std::map<int, Prepared> cache;
  auto it = cache.find(which);
  if (it == cache.end()) it = cache.emplace(which, Prepared(pair(which), options())).first;
  return it->second;
}

/// The set-up: the template placed, its contacts' primitives and volume samples; the new object's
/// volume samples; the two matcher views; the robot data.
void BM_AdaptPiece_Setup(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  const AdaptOptions opt = options();
  for (auto _ : state) {
    detail::PreparedTemplate T = detail::prepare_template(p.templ, opt);
    VolumeSamples s = make_volume_samples(p.object.model, p.object.X_MO, opt.volume);
    MatchObject vT = match_object(T.placed.model, T.placed.X_WM, T.placed.X_MO);
    MatchObject vN = match_object(p.object.model, p.object.X_WM, p.object.X_MO);
    RobotData data(bench::humanoid());
    benchmark::DoNotOptimize(T.samples.points.data());
    benchmark::DoNotOptimize(s.points.data());
    benchmark::DoNotOptimize(vT);
    benchmark::DoNotOptimize(vN);
    benchmark::DoNotOptimize(data);
  }
  state.SetLabel(p.name);
  state.counters["points_T"] = double(prepared(int(state.range(0))).T.samples.points.size());
  state.counters["points_N"] = double(prepared(int(state.range(0))).samples_N.points.size());
}
BENCHMARK(BM_AdaptPiece_Setup)->ArgName("pair")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// Enumerating the matches, and each candidate's group shapes of both objects.
void BM_AdaptPiece_MatchesAndShapes(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  const Prepared& P = prepared(static_cast<int>(state.range(0)));
  const AdaptOptions opt = options();
  const MatchObject vT = match_object(P.T.placed.model, P.T.placed.X_WM, P.T.placed.X_MO);
  const MatchObject vN = match_object(p.object.model, p.object.X_WM, p.object.X_MO);
  for (auto _ : state) {
    std::size_t n = 0;
    for_each_match(vT, vN, opt.match, [&](const GroupMatch& m) {
      std::vector<GroupShape> a = detail::shapes_of(P.T.placed, m.template_groups, m.flipped);
      std::vector<GroupShape> b = detail::shapes_of(p.object, m.object_groups, false);
      benchmark::DoNotOptimize(a.data());
      benchmark::DoNotOptimize(b.data());
      ++n;
    });
    benchmark::DoNotOptimize(n);
  }
  state.SetLabel(p.name);
  state.counters["candidates"] = double(P.matches.size());
}
BENCHMARK(BM_AdaptPiece_MatchesAndShapes)->ArgName("pair")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// Mapping every non-table template contact of every candidate (penalties 7 and 10).
void BM_AdaptPiece_MapContacts(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  const Prepared& P = prepared(static_cast<int>(state.range(0)));
  std::size_t mapped = 0;
  for (auto _ : state) {
    mapped = 0;
    for (std::size_t i = 0; i < P.matches.size(); ++i)
      for (const auto& ref : P.T.contacts) {
        if (ref.table) continue;
        const detail::MappedContact mc = detail::map_one(detail::contact_of(p.templ, ref), ref.primitive, P.matches[i],
                                                         P.shapes_T[i], P.shapes_N[i], P.T.placed);
        benchmark::DoNotOptimize(mc.displacement);
        ++mapped;
      }
  }
  state.SetLabel(p.name);
  state.counters["contacts"] = double(mapped);
}
BENCHMARK(BM_AdaptPiece_MapContacts)->ArgName("pair")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// The mismatched volume ratios of every candidate (penalties 1-6), the model overload as
/// adapt_candidates calls it (it builds the group shapes again).
void BM_AdaptPiece_VolumeRatios(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  const Prepared& P = prepared(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (std::size_t i = 0; i < P.matches.size(); ++i) {
      const GroupMatch& m = P.matches[i];
      std::vector<std::pair<PrimitiveRun, PrimitiveRun>> pairs;
      for (std::size_t g = 0; g < m.template_groups.size(); ++g)
        pairs.emplace_back(m.template_groups.groups[g], m.object_groups.groups[m.pairing[g]]);
      const VolumeRatios v = mismatched_volume_ratios(P.T.placed.model, P.T.placed.X_MO, P.T.samples, p.object.model,
                                                      p.object.X_MO, P.samples_N, pairs, m.R_NT, P.salient[i]);
      benchmark::DoNotOptimize(v);
    }
  }
  state.SetLabel(p.name);
  state.counters["calls"] = double(P.matches.size());
}
BENCHMARK(BM_AdaptPiece_VolumeRatios)->ArgName("pair")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// The arm fits (penalties 8 and 9): uncached 0, one per distinct first-keyframe mapping (what
/// adapt_candidates computes); uncached 1, one per candidate (the cost without the cache).
void BM_AdaptPiece_ArmFits(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const bool uncached = state.range(1) != 0;
  const Pair& p = pair(which);
  const Prepared& P = prepared(which);
  const RobotModel& robot = bench::humanoid();
  RobotData data(robot);
  const AdaptOptions opt = options();
  const Keyframe& kf = p.templ.keyframes.at(static_cast<std::size_t>(P.T.first_arm_keyframe));
  const RigidTransform<double> X_WO = p.object.X_WO();
  std::size_t fits = 0;
  int ik_calls = 0;
  for (auto _ : state) {
    fits = 0;
    ik_calls = 0;
    for (std::size_t i = 0; i < P.matches.size(); ++i) {
      if (P.first[i].empty() || !(uncached || P.distinct[i])) continue;
      const GroupMatch& m = P.matches[i];
      const auto [q0, preshapes] = initial_grasp_start(robot, kf, m.flipped);
      const ArmFit fit = fit_initial_grasp(robot, data, q0, X_WO, p.object.model, p.object.X_WM,
                                           std::span<const KeyframeContact>(P.first[i]), preshapes, opt.arm_fit);
      benchmark::DoNotOptimize(fit.awkwardness);
      ++fits;
      ik_calls += fit.ik_calls;
    }
  }
  state.SetLabel(p.name);
  state.counters["arm_fits"] = double(fits);
  state.counters["ik_calls"] = double(ik_calls);
  state.counters["time_per_fit"] =
      benchmark::Counter(double(fits), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AdaptPiece_ArmFits)
    ->ArgNames({"pair", "uncached"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMicrosecond);

// ---- inside one arm fit of the one-primitive pair -------------------------------------------

/// A pair's distinct fits (those adapt_candidates computes) with the effort cut down, to see
/// where a fit's time goes: variant 0 the default options; 1 no push-out attempts (the awkwardness
/// IK and one collision check only); 2 one IK start (no seeded restarts); 3 both. Counters: the
/// first (awkwardness) IK's outcome per fitted side, the push-out attempts made, and the mean
/// penalties (which the cut-down variants change).
void BM_AdaptPiece_ArmFitVariants(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Pair& p = pair(which);
  const Prepared& P = prepared(which);
  const RobotModel& robot = bench::humanoid();
  RobotData data(robot);
  ArmFitOptions opt = options().arm_fit;
  const int variant = static_cast<int>(state.range(1));
  if (variant & 1) opt.push_attempts = 0;
  if (variant & 2) opt.ik_starts = 1;
  const Keyframe& kf = p.templ.keyframes.at(static_cast<std::size_t>(P.T.first_arm_keyframe));
  const RigidTransform<double> X_WO = p.object.X_WO();
  int ik_calls = 0, reached = 0, local_minimum = 0, iteration_limit = 0, attempts = 0, fits = 0;
  double awkwardness = 0, collision = 0, collision_initial = 0;
  for (auto _ : state) {
    ik_calls = reached = local_minimum = iteration_limit = attempts = fits = 0;
    awkwardness = collision = collision_initial = 0;
    for (std::size_t i = 0; i < P.matches.size(); ++i) {
      if (!P.distinct[i]) continue;
      const GroupMatch& m = P.matches[i];
      const auto [q0, preshapes] = initial_grasp_start(robot, kf, m.flipped);
      const ArmFit fit = fit_initial_grasp(robot, data, q0, X_WO, p.object.model, p.object.X_WM,
                                           std::span<const KeyframeContact>(P.first[i]), preshapes, opt);
      benchmark::DoNotOptimize(fit.awkwardness);
      ++fits;
      ik_calls += fit.ik_calls;
      for (const ArmSideFit& sf : fit.sides) {
        if (!sf.fitted) continue;
        reached += sf.status == IkStatus::reached;
        local_minimum += sf.status == IkStatus::local_minimum;
        iteration_limit += sf.status == IkStatus::iteration_limit;
        attempts += sf.attempts;
      }
      awkwardness += fit.awkwardness;
      collision += fit.collision;
      collision_initial += fit.collision_initial;
    }
  }
  state.SetLabel(p.name);
  state.counters["arm_fits"] = fits;
  state.counters["ik_calls"] = ik_calls;
  state.counters["ik_reached"] = reached;
  state.counters["ik_local_min"] = local_minimum;
  state.counters["ik_iter_limit"] = iteration_limit;
  state.counters["push_attempts"] = attempts;
  state.counters["mean_awk_mm"] = 1000 * awkwardness / fits;
  state.counters["mean_coll_mm"] = 1000 * collision / fits;
  state.counters["mean_coll0_mm"] = 1000 * collision_initial / fits;
}
BENCHMARK(BM_AdaptPiece_ArmFitVariants)
    ->ArgNames({"pair", "variant"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMicrosecond);

/// One collision check of the fitted hand against the tuna can and the table (candidate 0's fit).
void BM_AdaptPiece_HandCollisions(benchmark::State& state) {
  const Pair& p = pair(0);
  const Prepared& P = prepared(0);
  const RobotModel& robot = bench::humanoid();
  RobotData data(robot);
  const Keyframe& kf = p.templ.keyframes.at(static_cast<std::size_t>(P.T.first_arm_keyframe));
  std::array<std::optional<Preshape>, 2> preshapes{};
  Side side = Side::right;
  for (Side s : both_sides)
    if (kf.hands[index_of(s)].contact) preshapes[index_of(s)] = kf.hands[index_of(s)].preshape, side = s;
  const ArmFit fit = fit_initial_grasp(robot, data, kf.q, p.object.X_WO(), p.object.model, p.object.X_WM,
                                       std::span<const KeyframeContact>(P.first[0]), preshapes);
  forward_kinematics(robot, data, fit.q);
  for (auto _ : state) {
    const HandCollision c = hand_collisions(robot, data, side, p.object.model, p.object.X_WM);
    benchmark::DoNotOptimize(c.score);
  }
}
BENCHMARK(BM_AdaptPiece_HandCollisions)->Unit(benchmark::kMicrosecond);

/// For comparison: the template's own hand contact on its own jar, warm-started from its keyframe
/// (bench_arm_fit.cpp's BM_fit_initial_grasp/1/0, which arm_fit.hpp quotes at about 20 us).
void BM_AdaptPiece_ArmFitOwnJar(benchmark::State& state) {
  const Pair& p = pair(0);
  const Prepared& P = prepared(0);
  const RobotModel& robot = bench::humanoid();
  RobotData data(robot);
  const std::size_t k = static_cast<std::size_t>(P.T.first_arm_keyframe);
  const Keyframe& kf = p.templ.keyframes.at(k);
  std::vector<KeyframeContact> contacts;
  std::array<std::optional<Preshape>, 2> preshapes{};
  for (Side s : both_sides)
    if (const auto& h = kf.hands[index_of(s)].contact)
      contacts.push_back(*h), preshapes[index_of(s)] = kf.hands[index_of(s)].preshape;
  const PlacedObject jar = place_on_table(p.templ.object);
  ArmFit fit;
  for (auto _ : state) {
    fit = fit_initial_grasp(robot, data, kf.q, jar.X_WO(), jar.model, jar.X_WM,
                            std::span<const KeyframeContact>(contacts), preshapes);
    benchmark::DoNotOptimize(fit.awkwardness);
  }
  state.counters["ik_calls"] = fit.ik_calls;
  state.counters["awkwardness_mm"] = 1000 * fit.awkwardness;
  state.counters["collision_mm"] = 1000 * fit.collision;
  state.counters["collision_initial_mm"] = 1000 * fit.collision_initial;
}
BENCHMARK(BM_AdaptPiece_ArmFitOwnJar)->Unit(benchmark::kMicrosecond);

/// Learning the quality coefficients (6.6) as `wbgrasp learn` does: 20,000 annealing steps from
/// all-ones over the shipped labels' 35 objects (their candidates scored once, outside the timing).
/// The README's learning time.
void BM_LearnCoefficients(benchmark::State& state) {
  const io::LabelsFile labels = io::read_labels(data_dir / "adaptation" / "labels.json").value();
  const TemplateDatabase db = io::read_database(data_dir / "database.json").value();
  const io::LearningSet set = io::assemble_learning_set(labels, "labels.json", db, bench::humanoid()).value();
  const std::span<const LabelledObject> objects(set.objects);
  AnnealingResult r;
  for (auto _ : state) {
    r = learn_coefficients(objects, io::all_ones_coefficients(), AnnealingOptions{});
    benchmark::DoNotOptimize(r);
  }
  state.counters["objects"] = static_cast<double>(set.objects.size());
  state.counters["best_acceptable"] =
      static_cast<double>(objects_with_best_at_least(objects, r.coefficients, CandidateLabel::acceptable));
}
BENCHMARK(BM_LearnCoefficients)->Unit(benchmark::kMillisecond);

}  // namespace
