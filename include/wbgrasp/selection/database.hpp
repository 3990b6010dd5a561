// wbgrasp: the template database and the ranking of templates for a new object (thesis 5, 5.1-5.4).
//
// A database holds the template grasps (GraspSequence values with their template ids, 5.3) and
// its entries: objects, each with the template it belongs to and where it came from, the
// template's own object (from its sequence, 5.3), an example object (5.4), or an object the
// planner grasped successfully and learned (5.1, ch. 10). Every entry contributes three feature
// vectors (5.2): the object as it stands and rotated by +90 and -90 degrees about the world z
// axis; vector v belongs to entry v / 3 in rotation all_rotations[v % 3].
//
// rank(object) is the algorithm of chapter 5: the query's features, scaled as the database's
// (selection/features.hpp), against every vector by squared distance; the templates ordered by
// their nearest vector, each once, with that vector's entry and rotation, and the nearest entries,
// each once at its best rotation. The template list is complete (every template in the database),
// because the fallback stage walks it to the end; its first element is the thesis's choice.
//
// Back ends (selection/nearest_features.hpp): up to brute_force_limit() vectors (default 4096)
// rank uses brute force and no tree is built; above it k-d trees over the scaled vectors are built
// with the database and kept, shared by its copies (they are immutable): one per template, which
// rank the templates with a nearest-vector query each, and one over all, which finds the nearest
// entries. Either back end gives the same ranking. Asking for all entries (RankRequest's default)
// makes the automatic choice brute force, which has to look at every vector anyway; a large
// database asks for a few. The limit (benchmarks/selection/bench_select.cpp, 7 templates, 2.6 GHz):
// ranking 4096 vectors takes about 23 us by brute force and 16 us with the trees, which cost about
// 1 ms to rebuild on every add; at 10^6 vectors, 18 ms against 0.45 ms (and 0.8 s to build).
//
// Growing: add(entry) appends an entry (a later stage adds every successfully grasped object) and
// refits the scaling to all vectors, rescales them and rebuilds the trees if there are any: O(n)
// and O(n log n). A standardising scaling thus moves every vector a little when an entry comes; the
// ranking always compares the query in the statistics of the database as it is. To load many
// entries at once, make() fits and builds once.
//
// Values: a database is a value changed only by the explicit add and set calls; its copies share
// the trees (immutable), so a copy does not rebuild them. The scalar is double: grasp sequences are recorded
// in double (demonstration/keyframe.hpp). File format: io/database_json.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/base/messages.hpp"
#include "wbgrasp/base/result.hpp"
#include "wbgrasp/geometry/validate_object.hpp"
#include "wbgrasp/selection/features.hpp"
#include "wbgrasp/selection/nearest_features.hpp"

namespace wbgrasp {

/// Where a database entry came from (5.1, 5.3, 5.4).
enum class EntrySource : int {
  template_object,  ///< the template's own object, from its grasp sequence (5.3)
  example,          ///< an example object given with the template (5.4)
  learned           ///< an object the planner grasped with the template and added (5.1, ch. 10)
};

/// "template", "example", "learned".
[[nodiscard]] constexpr std::string_view name_of(EntrySource s) {
  return s == EntrySource::template_object ? "template" : s == EntrySource::example ? "example" : "learned";
}
[[nodiscard]] constexpr std::optional<EntrySource> entry_source_from_name(std::string_view n) {
  for (EntrySource s : {EntrySource::template_object, EntrySource::example, EntrySource::learned})
    if (name_of(s) == n) return s;
  return std::nullopt;
}

/// One object of the database with the template grasp it belongs to.
struct DatabaseEntry {
  ObjectModel object;
  int template_id = 0;
  EntrySource source = EntrySource::example;
};

/// Which nearest-neighbour back end a ranking uses.
enum class SearchBackend : int {
  automatic,    ///< brute force up to brute_force_limit() vectors, or when most vectors are asked for
  brute_force,  ///< every distance
  kd_tree       ///< the database's k-d tree (built for this query if the database has none)
};
[[nodiscard]] constexpr std::string_view name_of(SearchBackend b) {
  return b == SearchBackend::automatic ? "automatic" : b == SearchBackend::brute_force ? "brute_force" : "kd_tree";
}

/// Settings of a ranking.
struct RankRequest {
  /// How many nearest entries to list in TemplateRanking::entries (all by default; a large
  /// database asks for a few, so that the k-d tree need not visit every vector).
  std::size_t max_entries = std::numeric_limits<std::size_t>::max();
  SearchBackend backend = SearchBackend::automatic;
};

/// A template's place in a ranking: at its nearest database vector.
struct RankedTemplate {
  int template_id = 0;
  double squared_distance = 0;  ///< in the database's scaling
  std::size_t entry = 0;        ///< index into TemplateDatabase::entries() of the nearest entry
  std::string entry_name;       ///< that entry's object name
  EntrySource entry_source = EntrySource::template_object;
  Rotation rotation = Rotation::none;  ///< the rotation of that entry that is nearest
};

/// An entry's place in a ranking: at its nearest rotation.
struct RankedEntry {
  std::size_t entry = 0;  ///< index into TemplateDatabase::entries()
  std::string name;
  int template_id = 0;
  EntrySource source = EntrySource::example;
  Rotation rotation = Rotation::none;
  double squared_distance = 0;
};

/// The answer of TemplateDatabase::rank.
struct TemplateRanking {
  FeatureVector features = FeatureVector::Zero();      ///< the query's raw features (5.2)
  FeatureVector scaled = FeatureVector::Zero();        ///< as compared (the database's scaling)
  std::vector<RankedTemplate> templates;               ///< every template of the database, nearest first
  std::vector<RankedEntry> entries;                    ///< the nearest entries, each once, nearest first
  SearchBackend backend = SearchBackend::brute_force;  ///< the back end used (never automatic)

  /// The thesis's choice (5): the template of the nearest vector; none for an empty database.
  [[nodiscard]] std::optional<int> selected() const {
    if (templates.empty()) return std::nullopt;
    return templates.front().template_id;
  }
};

namespace detail {

using FeatureVectorList = std::vector<FeatureVector>;

/// The scaled vectors and, for a large database, a k-d tree over them (for the nearest entries)
/// and one per template (for the ranking of the templates). Immutable once built and kept at a
/// fixed address (the tree points at `scaled`), shared by copies of the database.
struct DatabaseIndex {
  FeatureVectorList scaled;
  std::unique_ptr<FeatureKdTreeTpl<double, FeatureVectorList>> tree;
  LabelledFeatureIndexTpl<double> per_template;
};

}  // namespace detail

/// The template database of chapter 5: templates, entries, their feature vectors, the scaling,
/// and the ranking. See the header comment.
class TemplateDatabase {
 public:
  /// Vectors up to which rank() uses brute force and no tree is built.
  static constexpr std::size_t default_brute_force_limit = 4096;

  explicit TemplateDatabase(FeatureScaling scaling = FeatureScaling::log) : scaling_(scaling) { refit(); }

  /// A database built at once: the templates (each adds its object as a template entry), then the
  /// entries, the scaling fitted and the index built once. The errors are add_template's and
  /// add's, their source "<source>: templates[i]" or "<source>: entries[i]".
  [[nodiscard]] static Result<TemplateDatabase> make(std::vector<GraspSequence> templates,
                                                         std::vector<DatabaseEntry> entries,
                                                         FeatureScaling scaling = FeatureScaling::log,
                                                         std::string_view source = "database") {
    TemplateDatabase db(scaling);
    db.deferred_ = true;
    for (std::size_t i = 0; i < templates.size(); ++i)
      if (Result<void> r =
              db.add_template(std::move(templates[i]), located(source, "", index_path("templates", i)));
          !r)
        return r.error();
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (Result<void> r = db.add(std::move(entries[i]), located(source, "", index_path("entries", i))); !r)
        return r.error();
    db.deferred_ = false;
    db.refit();
    return db;
  }

  /// Adds a template grasp and its object (the sequence's, as a template entry). Fails if it has
  /// no template id, if the database has that id already, or if its object breaks a rule of the
  /// object format (validate_object). `source` names it in messages.
  /// @return success, or an Error "<source>: template: ..." / "<source>: object.<path>: ...".
  Result<void> add_template(GraspSequence t, std::string_view source = "template") {
    if (!t.template_id) return Error{located(source, "template", "missing (a template grasp needs its id)")};
    const int id = *t.template_id;
    if (find_template(id) != nullptr)
      return Error{located(source, "template", "already in the database, got " + std::to_string(id))};
    const std::string object_source = std::string(source) + ": object";
    Result<std::array<FeatureVector, 3>> f = entry_features(t.object, object_source);
    if (!f) return f.error();
    DatabaseEntry e{t.object, id, EntrySource::template_object};
    templates_.push_back(std::move(t));
    append(std::move(e), f.value());
    return {};
  }

  /// Adds an example or learned object to the template it belongs to, refits the scaling and
  /// rebuilds the index (see the header comment). Fails if the template is not in the database,
  /// if the entry claims to be a template object (those come with add_template), or if the
  /// object breaks a rule of the object format.
  /// @return success, or an Error "<source>: template: ..." / "<source>: source: ..." / "<source>: <path>: ...".
  Result<void> add(DatabaseEntry e, std::string_view source = "entry") {
    if (find_template(e.template_id) == nullptr)
      return Error{located(
          source, "template", "no template grasp with this id in the database, got " + std::to_string(e.template_id))};
    if (e.source == EntrySource::template_object)
      return Error{located(source, "source",
                                   "must be \"example\" or \"learned\" (template objects come with their "
                                   "templates), got \"template\"")};
    Result<std::array<FeatureVector, 3>> f = entry_features(e.object, source);
    if (!f) return f.error();
    append(std::move(e), f.value());
    return {};
  }

  [[nodiscard]] const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  /// The template grasps, in the order added.
  [[nodiscard]] const std::vector<GraspSequence>& templates() const { return templates_; }
  /// The template with id `id`, or nullptr.
  [[nodiscard]] const GraspSequence* find_template(int id) const {
    for (const GraspSequence& t : templates_)
      if (t.template_id == id) return &t;
    return nullptr;
  }
  /// The entries, in the order added (a template's entry when the template was added).
  [[nodiscard]] const std::vector<DatabaseEntry>& entries() const { return entries_; }

  /// Three vectors per entry: entry v / 3, rotation all_rotations[v % 3].
  [[nodiscard]] std::size_t vector_count() const { return raw_.size(); }
  [[nodiscard]] static std::size_t entry_of(std::size_t vector) { return vector / 3; }
  [[nodiscard]] static Rotation rotation_of(std::size_t vector) { return all_rotations[vector % 3]; }
  /// The raw feature vectors (5.2), vector_count() of them.
  [[nodiscard]] const std::vector<FeatureVector>& raw_vectors() const { return raw_; }
  /// The vectors as compared (scaler() applied to raw_vectors()).
  [[nodiscard]] const std::vector<FeatureVector>& scaled_vectors() const { return index_->scaled; }
  /// The template id of vector v.
  [[nodiscard]] int template_of(std::size_t vector) const { return entries_[entry_of(vector)].template_id; }

  [[nodiscard]] FeatureScaling scaling() const { return scaling_; }
  /// The scaling with the statistics of the database's vectors (fitted when they change).
  [[nodiscard]] const FeatureScaler& scaler() const { return scaler_; }
  /// Changes the scaling: refits and rebuilds.
  void set_scaling(FeatureScaling s) {
    scaling_ = s;
    refit();
  }

  [[nodiscard]] std::size_t brute_force_limit() const { return brute_force_limit_; }
  /// Sets the number of vectors above which a k-d tree is kept (0: always); builds or drops it.
  void set_brute_force_limit(std::size_t limit) {
    brute_force_limit_ = limit;
    refit();
  }
  /// True if the database keeps a k-d tree (more vectors than brute_force_limit()).
  [[nodiscard]] bool has_kd_tree() const { return index_->tree != nullptr; }

  /// Ranks the templates for an object on the table (chapter 5): see the header comment.
  /// Fails only if the object breaks a rule of the object format or its features overflow (its
  /// name is the message's source).
  /// Complexity: O(n + k log k) by brute force; with the trees about O(T log n + k log k) for T
  /// templates and k = 3 max_entries nearest vectors (the entries' list).
  [[nodiscard]] Result<TemplateRanking> rank(const PlacedObject& o, const RankRequest& request = {}) const {
    const std::string source = o.model.name.empty() ? "object" : o.model.name;
    if (Result<void> v = validate_object(o.model, source); !v) return v.error();
    TemplateRanking out;
    out.features = features(o);
    if (!out.features.allFinite())
      return Error{located(source, "primitives", "too large: its mass or inertia overflows")};
    out.scaled = scaler_(out.features);
    const std::size_t n = vector_count();
    const std::size_t wanted = std::min(request.max_entries, entries_.size());
    const std::size_t min_neighbours = wanted >= entries_.size() ? n : std::min(n, 3 * wanted);
    auto label_of = [this](std::size_t v) { return template_of(v); };

    SearchBackend backend = request.backend;
    if (backend == SearchBackend::automatic)
      backend = has_kd_tree() && 4 * min_neighbours < n ? SearchBackend::kd_tree : SearchBackend::brute_force;
    if (!out.scaled.allFinite()) backend = SearchBackend::brute_force;  // the trees answer finite queries only
    out.backend = backend;
    std::vector<RankedLabelTpl<double>> labels;
    std::vector<NeighbourTpl<double>> neighbours;
    if (backend == SearchBackend::kd_tree) {
      const detail::DatabaseIndex* index = index_.get();
      std::unique_ptr<detail::DatabaseIndex> temporary;  // a small database keeps no trees: build them now
      if (!index->tree) {
        temporary = std::make_unique<detail::DatabaseIndex>();
        temporary->scaled = index_->scaled;
        build_trees(*temporary);
        index = temporary.get();
      }
      labels = index->per_template.rank(out.scaled);
      neighbours = index->tree->nearest(out.scaled, min_neighbours);
    } else {
      labels = rank_labels_brute_force<double>(index_->scaled, label_of, out.scaled);
      neighbours = nearest_brute_force<double>(index_->scaled, out.scaled, min_neighbours);
    }

    for (const RankedLabelTpl<double>& l : labels) {
      const std::size_t e = entry_of(l.index);
      out.templates.push_back(
          {l.label, l.squared_distance, e, entries_[e].object.name, entries_[e].source, rotation_of(l.index)});
    }
    std::vector<bool> listed(entries_.size(), false);
    for (const NeighbourTpl<double>& nb : neighbours) {
      if (out.entries.size() >= wanted) break;
      const std::size_t e = entry_of(nb.index);
      if (listed[e]) continue;
      listed[e] = true;
      const DatabaseEntry& d = entries_[e];
      out.entries.push_back({e, d.object.name, d.template_id, d.source, rotation_of(nb.index), nb.squared_distance});
    }
    return out;
  }

  /// rank(place_on_table(m), request).
  [[nodiscard]] Result<TemplateRanking> rank(const ObjectModel& m, const RankRequest& request = {}) const {
    if (Result<void> v = validate_object(m, m.name.empty() ? "object" : m.name); !v) return v.error();
    return rank(place_on_table(m), request);
  }

 private:
  /// The three vectors of an object, or an Error: it breaks a rule of the object format, or its
  /// features overflow (sizes so large that the mass or inertia is not a finite double).
  static Result<std::array<FeatureVector, 3>> entry_features(const ObjectModel& m, std::string_view source) {
    if (Result<void> v = validate_object(m, source); !v) return v.error();
    const std::array<FeatureVector, 3> f = rotated_features(place_on_table(m));
    for (const FeatureVector& v : f)
      if (!v.allFinite())
        return Error{located(source, "primitives", "too large: its mass or inertia overflows")};
    return f;
  }

  void append(DatabaseEntry e, const std::array<FeatureVector, 3>& f) {
    for (const FeatureVector& v : f) raw_.push_back(v);
    entries_.push_back(std::move(e));
    if (!deferred_) refit();
  }

  /// Fits the scaler to the raw vectors, rescales them and builds the index.
  void refit() {
    scaler_ = fit_feature_scaler<double>(scaling_, raw_);
    auto index = std::make_shared<detail::DatabaseIndex>();
    index->scaled.reserve(raw_.size());
    for (const FeatureVector& f : raw_) index->scaled.push_back(scaler_(f));
    if (index->scaled.size() > brute_force_limit_) build_trees(*index);
    index_ = std::move(index);
  }

  void build_trees(detail::DatabaseIndex& index) const {
    index.tree = std::make_unique<FeatureKdTreeTpl<double, detail::FeatureVectorList>>(index.scaled);
    index.per_template =
        LabelledFeatureIndexTpl<double>(index.scaled, [this](std::size_t v) { return template_of(v); });
  }

  std::string name_;
  FeatureScaling scaling_ = FeatureScaling::log;
  std::size_t brute_force_limit_ = default_brute_force_limit;
  std::vector<GraspSequence> templates_;
  std::vector<DatabaseEntry> entries_;
  std::vector<FeatureVector> raw_;
  FeatureScaler scaler_;
  std::shared_ptr<const detail::DatabaseIndex> index_;
  bool deferred_ = false;  // inside make(): fit once at the end
};

}  // namespace wbgrasp
