// The template database and the ranking of chapter 5, on the shipped database (examples/data):
// seven templates, 21 example objects, and the 14 training objects of 5.5.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/selection/database.hpp"

namespace selection_database_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

const fs::path data_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";

/// The shipped database, read once.
const TemplateDatabase& shipped() {
  static const TemplateDatabase db = io::read_database(data_dir / "database.json").value();
  return db;
}

struct Labelled {
  std::string file;
  int template_id = 0;
  ObjectModel object;
};

/// The objects of examples/data/objects/<sub>, named <template id>-<name>.json, sorted.
std::vector<Labelled> object_set(const std::string& sub) {
  std::vector<Labelled> out;
  for (const auto& e : fs::directory_iterator(data_dir / "objects" / sub))
    if (e.path().extension() == ".json")
      out.push_back(
          {e.path().filename().string(), e.path().filename().string()[0] - '0', io::read_object(e.path()).value()});
  std::sort(out.begin(), out.end(), [](const Labelled& a, const Labelled& b) { return a.file < b.file; });
  return out;
}

}  // namespace

TEST_CASE("TemplateDatabase: the shipped database has 7 templates and 28 entries of 3 vectors") {
  const TemplateDatabase& db = shipped();
  CHECK(db.name() == "thesis");
  CHECK(db.scaling() == FeatureScaling::log);
  REQUIRE(db.templates().size() == 7);
  REQUIRE(db.entries().size() == 28);
  CHECK(db.vector_count() == 84);
  CHECK(!db.has_kd_tree());
  for (int id = 1; id <= 7; ++id) {
    CAPTURE(id);
    REQUIRE(db.find_template(id) != nullptr);
    int templ = 0, examples = 0;
    for (const DatabaseEntry& e : db.entries())
      if (e.template_id == id) (e.source == EntrySource::template_object ? templ : examples) += 1;
    CHECK(templ == 1);
    CHECK(examples == 3);
  }
  // the template entry is the object of its sequence
  CHECK(db.entries()[0].object.name == db.templates()[0].object.name);
  CHECK(db.entries()[0].source == EntrySource::template_object);
  // under log_standardised the scaled vectors are standardised over all 84
  TemplateDatabase standardised = db;
  standardised.set_scaling(FeatureScaling::log_standardised);
  FeatureVector mean = FeatureVector::Zero();
  for (const FeatureVector& v : standardised.scaled_vectors()) mean += v;
  CHECK((mean / 84.0).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("TemplateDatabase: every example object ranks its own template first, at distance 0, unrotated") {
  const TemplateDatabase& db = shipped();
  for (const Labelled& o : object_set("examples")) {
    CAPTURE(o.file);
    const TemplateRanking r = db.rank(o.object).value();
    REQUIRE(r.templates.size() == 7);
    CHECK(r.selected() == o.template_id);
    CHECK(r.templates[0].squared_distance == 0.0);
    CHECK(r.templates[0].entry_name == o.object.name);
    CHECK(r.templates[0].rotation == Rotation::none);
    CHECK(r.templates[0].entry_source == EntrySource::example);
  }
}

TEST_CASE("TemplateDatabase: the 14 training objects of 5.5 each rank their intended template first") {
  const std::vector<Labelled> training = object_set("training");
  REQUIRE(training.size() == 14);
  int default_correct = 0;
  for (FeatureScaling s : all_feature_scalings) {
    TemplateDatabase db = shipped();
    db.set_scaling(s);
    int correct = 0;
    double closest = std::numeric_limits<double>::infinity();  // the smallest margin of the correct ones
    std::vector<double> margins;
    std::string closest_name, wrong;
    for (const Labelled& o : training) {
      const TemplateRanking r = db.rank(o.object).value();
      REQUIRE(r.templates.size() == 7);
      if (r.selected() == o.template_id) {
        ++correct;
        // the margin: how much farther the runner-up template is, as a ratio of distances
        const double ratio = r.templates[1].squared_distance / std::max(r.templates[0].squared_distance, 1e-300);
        margins.push_back(ratio);
        if (ratio < closest) {
          closest = ratio;
          closest_name = o.object.name + " (" + std::to_string(o.template_id) + " over " +
                         std::to_string(r.templates[1].template_id) + ")";
        }
      } else {
        wrong += " " + o.object.name + "->" + std::to_string(*r.selected());
      }
    }
    std::ostringstream msg;
    msg << "scaling " << name_of(s) << ": " << correct << " of 14 training objects ranked their template first";
    if (correct > 0)
      msg << "; closest margin: runner-up at " << std::setprecision(3) << closest << "x the winner's squared distance, "
          << closest_name;
    if (!margins.empty()) {
      std::sort(margins.begin(), margins.end());
      msg << "; median margin " << std::setprecision(3) << margins[margins.size() / 2] << "x";
    }
    if (!wrong.empty()) msg << "; wrong:" << wrong;
    MESSAGE(msg.str());
    if (s == FeatureScaling::log) default_correct = correct;
    // the README's figures: every scaling places all 14; the closest margins 5.17x (log, the croquet
    // mallet), 1.38x (log_standardised), 1.71x (raw), 2.98x (standardised); log's median 18.5x
    CHECK(correct == 14);
    const double readme_closest = s == FeatureScaling::log                ? 5.17
                                  : s == FeatureScaling::log_standardised ? 1.38
                                  : s == FeatureScaling::raw              ? 1.71
                                                                          : 2.98;
    CHECK(closest == doctest::Approx(readme_closest).epsilon(0.005));
    if (s == FeatureScaling::log) {
      CHECK(closest_name.find("croquet") != std::string::npos);
      CHECK(margins[margins.size() / 2] == doctest::Approx(18.5).epsilon(0.005));
    }
  }
  CHECK(default_correct == 14);  // the thesis's 14 of 14 (5.5)
}

TEST_CASE("TemplateDatabase: leave one out: each example object ranked by the database without it") {
  // Not a thesis number: a harder check of the scalings than the training set, which all of them
  // classify fully. Each of the 21 example objects is taken out and ranked by the other 27 entries.
  const TemplateDatabase& db = shipped();
  for (FeatureScaling s : all_feature_scalings) {
    int correct = 0;
    std::string wrong;
    for (std::size_t out = 0; out < db.entries().size(); ++out) {
      if (db.entries()[out].source != EntrySource::example) continue;
      std::vector<DatabaseEntry> rest;
      for (std::size_t i = 0; i < db.entries().size(); ++i)
        if (i != out && db.entries()[i].source != EntrySource::template_object) rest.push_back(db.entries()[i]);
      const TemplateDatabase without = TemplateDatabase::make(db.templates(), rest, s).value();
      const DatabaseEntry& e = db.entries()[out];
      const TemplateRanking r = without.rank(e.object).value();
      if (r.selected() == e.template_id)
        ++correct;
      else
        wrong += " " + e.object.name + "->" + std::to_string(*r.selected());
    }
    MESSAGE("scaling " << name_of(s) << ": leave-one-out " << correct << " of 21 example objects"
                       << (wrong.empty() ? std::string() : "; wrong:" + wrong));
    // the README's figures: log and log_standardised place all 21, raw and standardised 20
    const bool log_like = s == FeatureScaling::log || s == FeatureScaling::log_standardised;
    CHECK(correct == (log_like ? 21 : 20));
  }
}

TEST_CASE("TemplateDatabase: the sample objects of examples/data/objects, under each scaling") {
  // ball, bottle, box, mug, paddle, each with its intended template: reported, not required
  std::vector<Labelled> samples;
  for (const auto& e : fs::directory_iterator(data_dir / "objects"))
    if (e.path().extension() == ".json") {
      ObjectModel m = io::read_object(e.path()).value();
      if (m.intended_templates.size() == 1)
        samples.push_back({e.path().filename().string(), m.intended_templates[0], m});
    }
  std::sort(samples.begin(), samples.end(), [](const Labelled& a, const Labelled& b) { return a.file < b.file; });
  REQUIRE(samples.size() >= 5);
  for (FeatureScaling s : all_feature_scalings) {
    TemplateDatabase db = shipped();
    db.set_scaling(s);
    int correct = 0;
    std::string wrong;
    for (const Labelled& o : samples) {
      const int got = *db.rank(o.object).value().selected();
      if (got == o.template_id)
        ++correct;
      else
        wrong += " " + o.object.name + "->" + std::to_string(got) + " (not " + std::to_string(o.template_id) + ")";
    }
    MESSAGE("scaling " << name_of(s) << ": " << correct << " of " << samples.size() << " sample objects"
                       << (wrong.empty() ? std::string() : "; wrong:" + wrong));
  }
}

TEST_CASE("TemplateDatabase: the ranking is complete and each entry is listed once at its best rotation") {
  const TemplateDatabase& db = shipped();
  const ObjectModel m = object_set("training").front().object;
  const TemplateRanking r = db.rank(m).value();
  std::set<int> ids;
  for (std::size_t i = 0; i < r.templates.size(); ++i) {
    ids.insert(r.templates[i].template_id);
    if (i > 0) CHECK(r.templates[i - 1].squared_distance <= r.templates[i].squared_distance);
    const RankedTemplate& t = r.templates[i];
    CHECK(db.entries()[t.entry].template_id == t.template_id);
    CHECK(db.entries()[t.entry].object.name == t.entry_name);
  }
  CHECK(ids.size() == 7);
  REQUIRE(r.entries.size() == 28);
  std::set<std::size_t> entries;
  for (const RankedEntry& e : r.entries) {
    entries.insert(e.entry);
    // its distance is the least over its three rotations
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < 3; ++k)
      best = std::min(best, (db.scaled_vectors()[3 * e.entry + k] - r.scaled).squaredNorm());
    CHECK(e.squared_distance == doctest::Approx(best));
    CHECK((db.scaled_vectors()[3 * e.entry + index_of(e.rotation)] - r.scaled).squaredNorm() ==
          doctest::Approx(e.squared_distance));
  }
  CHECK(entries.size() == 28);
  // the nearest entry is the nearest template's
  CHECK(r.entries[0].entry == r.templates[0].entry);
  CHECK(db.rank(m, RankRequest{.max_entries = 3}).value().entries.size() == 3);
}

TEST_CASE("TemplateDatabase: a k-d tree and brute force rank random objects alike") {
  TemplateDatabase tree_db = shipped();
  tree_db.set_brute_force_limit(0);
  REQUIRE(tree_db.has_kd_tree());
  const std::vector<ObjectModel> objects = random_objects(RandomObjectSettings{}, 7, 60);
  for (const ObjectModel& m : objects) {
    CAPTURE(m.name);
    const TemplateRanking a = shipped().rank(m).value();
    const TemplateRanking b = tree_db.rank(m, RankRequest{.max_entries = 2}).value();
    const TemplateRanking c = shipped().rank(m, RankRequest{.backend = SearchBackend::kd_tree}).value();
    CHECK(a.backend == SearchBackend::brute_force);
    CHECK(b.backend == SearchBackend::kd_tree);
    CHECK(c.backend == SearchBackend::kd_tree);
    REQUIRE(b.templates.size() == 7);
    REQUIRE(c.templates.size() == 7);
    for (std::size_t i = 0; i < 7; ++i) {
      CHECK(a.templates[i].template_id == b.templates[i].template_id);
      CHECK(a.templates[i].entry == b.templates[i].entry);
      CHECK(a.templates[i].rotation == b.templates[i].rotation);
      CHECK(a.templates[i].squared_distance == b.templates[i].squared_distance);
      CHECK(a.templates[i].entry == c.templates[i].entry);
    }
    REQUIRE(b.entries.size() == 2);
    CHECK(b.entries[0].entry == a.entries[0].entry);
    CHECK(b.entries[1].entry == a.entries[1].entry);
  }
}

TEST_CASE("TemplateDatabase: add grows the database and refits the scaling, and refuses bad entries") {
  TemplateDatabase db = shipped();
  db.set_scaling(FeatureScaling::log_standardised);               // the shipped log scaling has no statistics to refit
  const ObjectModel newcomer = object_set("training")[0].object;  // 1-chess-pawn
  const FeatureVector mean_before = db.scaler().mean;
  REQUIRE(db.add({newcomer, 1, EntrySource::learned}).ok());
  CHECK(db.entries().size() == 29);
  CHECK(db.vector_count() == 87);
  CHECK(db.scaler().mean != mean_before);
  const TemplateRanking r = db.rank(newcomer).value();
  CHECK(r.templates[0].squared_distance == 0.0);
  CHECK(r.templates[0].entry_source == EntrySource::learned);
  CHECK(r.templates[0].entry == 28);

  SUBCASE("a template the database does not have") {
    const io::Result<void> e = db.add({newcomer, 9, EntrySource::learned}, "pawn.json");
    REQUIRE(!e.ok());
    CHECK(e.error().message == "pawn.json: template: no template grasp with this id in the database, got 9");
  }
  SUBCASE("a template object added as an entry") {
    const io::Result<void> e = db.add({newcomer, 1, EntrySource::template_object}, "pawn.json");
    REQUIRE(!e.ok());
    CHECK(e.error().message.find("pawn.json: source: must be \"example\" or \"learned\"") == 0);
  }
  SUBCASE("an invalid object") {
    ObjectModel bad = newcomer;
    bad.primitives[0] = Sphere{-0.01};
    const io::Result<void> e = db.add({bad, 1, EntrySource::learned}, "pawn.json");
    REQUIRE(!e.ok());
    CHECK(e.error().message == "pawn.json: primitives[0].radius: must be from 0.0005 to 0.6 m, got -0.01");
    CHECK(!db.rank(bad).ok());
    CHECK(db.rank(bad).error().message == "chess-pawn: primitives[0].radius: must be from 0.0005 to 0.6 m, got -0.01");
  }
  SUBCASE("an object past the size bound (its mass would not be a number)") {
    ObjectModel huge = newcomer;
    huge.primitives = {Box{Vec3<double>(1e200, 1e200, 1e200)}};
    const io::Result<void> e = db.add({huge, 1, EntrySource::learned}, "huge.json");
    REQUIRE(!e.ok());
    CHECK(e.error().message == "huge.json: primitives[0].size[0]: must be from 0.001 to 1.2 m, got 2e+200");
  }
  SUBCASE("a template twice, or without an id") {
    GraspSequence t = db.templates()[2];
    const io::Result<void> e = db.add_template(t, "t.json");
    REQUIRE(!e.ok());
    CHECK(e.error().message == "t.json: template: already in the database, got 3");
    t.template_id.reset();
    CHECK(db.add_template(t, "t.json").error().message == "t.json: template: missing (a template grasp needs its id)");
  }
  CHECK(db.entries().size() == 29);  // a failed add changes nothing
}

TEST_CASE("TemplateDatabase: an empty database ranks nothing, without failing") {
  const TemplateDatabase db;
  const TemplateRanking r = db.rank(object_set("training")[0].object).value();
  CHECK(r.templates.empty());
  CHECK(r.entries.empty());
  CHECK(!r.selected());
}

}  // namespace selection_database_test
