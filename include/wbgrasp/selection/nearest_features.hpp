// wbgrasp: nearest feature vectors and the ranking of labels by them (thesis 5.2: "use the sum of
// squared differences ... to rank the objects by similarity").
//
// Two back ends answer "the k vectors of a range nearest a query", with identical answers:
//   BruteForceSearchTpl  every distance, the k nearest kept: O(n log k) a query, nothing built
//   FeatureKdTreeTpl     a k-d tree (nanoflann, the only header that includes it): O(n log n) to
//                        build, about O(log n + k log k) a query in 8 dimensions for clustered data
// Both order the answer by (squared distance, index): a tie goes to the lower index. Both compute
// each distance with the same function (detail::squared_distance, the terms summed in dimension
// order), so the distances are equal bit for bit, and the k-d tree's result set admits candidates
// tied with its current k-th (nanoflann keeps only those strictly nearer), so the ties resolve the
// same way. A query or a vector with a non-finite element is the caller's error: the brute force
// then orders NaN distances last, the tree gives no guarantee (a database never holds one).
//
// The thesis's ranking: each vector carries a label (a template id), and the labels are ranked by
// their nearest vector, every label once, so the list is complete (the fallback stage, ch. 10,
// walks it to the end). rank_labels_brute_force does it in one pass; LabelledFeatureIndexTpl keeps
// one k-d tree per label and asks each for its nearest vector. They agree as the searches do.
//
// The ranges are any FeatureVectorRange (selection/features.hpp): the database's vectors, a
// std::vector<std::array<double, 8>>, a view over a user's own storage. A search keeps a pointer
// to its range, which must outlive it and stay unchanged.
#pragma once

#include <nanoflann.hpp>  // 1.4 (Debian libnanoflann-dev), header-only

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <ranges>
#include <vector>

#include "wbgrasp/selection/features.hpp"

namespace wbgrasp {

/// One answer of a nearest search: the vector's index in its range and its squared distance.
template <Scalar S>
struct NeighbourTpl {
  std::size_t index = 0;
  S squared_distance = S(0);
  friend bool operator==(const NeighbourTpl&, const NeighbourTpl&) = default;
};
using Neighbour = NeighbourTpl<double>;

/// A search that answers the k nearest vectors of its range to a query, ordered by (squared
/// distance, index), and knows the size of its range. BruteForceSearchTpl and FeatureKdTreeTpl
/// are two.
template <class T, class S>
concept NearestFeatureSearch = requires(const T& t, const FeatureVectorTpl<S>& q, std::size_t k) {
  { t.nearest(q, k) } -> std::same_as<std::vector<NeighbourTpl<S>>>;
  { t.size() } -> std::convertible_to<std::size_t>;
};

namespace detail {

/// Sum over the dimensions, in order, of (q[i] - v[i])^2: the one distance both back ends use.
template <Scalar S, class V>
S squared_distance(const S* q, const V& v) {
  S d = S(0);
  for (std::size_t i = 0; i < feature_count; ++i) {
    const S diff = q[i] - feature_at<S>(v, i);
    d += diff * diff;
  }
  return d;
}

/// The answer order: by squared distance, NaN after every number, then by index.
template <Scalar S>
bool nearer(S da, std::size_t ia, S db, std::size_t ib) {
  const bool na = std::isnan(da), nb = std::isnan(db);
  if (na != nb) return nb;
  if (!na && da != db) return da < db;
  return ia < ib;
}

template <Scalar S>
bool finite_query(const FeatureVectorTpl<S>& q) {
  return q.allFinite();
}

/// The k nearest candidates seen so far, as a max-heap on the answer order, for nanoflann's
/// findNeighbors. worstDist() is the k-th distance raised by a few ulps, so that a candidate tied
/// with it is offered too (nanoflann offers only strictly nearer ones) and the ties resolve by
/// index as the brute force does; the margin also covers rounding in nanoflann's incremental
/// lower bounds. Any candidate it lets through is judged exactly by addPoint.
template <Scalar S>
class KNearestSet {
 public:
  using DistanceType = S;
  using IndexType = std::size_t;

  explicit KNearestSet(std::size_t k) : k_(k) {}

  bool addPoint(S d, std::size_t i) {
    if (heap_.size() < k_) {
      heap_.push_back({i, d});
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    } else if (k_ > 0 && nearer(d, i, heap_.front().squared_distance, heap_.front().index)) {
      std::pop_heap(heap_.begin(), heap_.end(), cmp);
      heap_.back() = {i, d};
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    }
    return true;
  }
  [[nodiscard]] S worstDist() const {
    if (heap_.size() < k_) return std::numeric_limits<S>::max();
    const S w = heap_.front().squared_distance;
    return w + std::abs(w) * S(64) * std::numeric_limits<S>::epsilon() + std::numeric_limits<S>::min();
  }
  [[nodiscard]] bool full() const { return heap_.size() == k_; }
  [[nodiscard]] std::size_t size() const { return heap_.size(); }

  /// The answer, nearest first.
  std::vector<NeighbourTpl<S>> take_sorted() {
    std::sort_heap(heap_.begin(), heap_.end(), cmp);
    return std::move(heap_);
  }

 private:
  static bool cmp(const NeighbourTpl<S>& a, const NeighbourTpl<S>& b) {
    return nearer(a.squared_distance, a.index, b.squared_distance, b.index);
  }
  std::size_t k_;
  std::vector<NeighbourTpl<S>> heap_;
};

/// nanoflann's dataset adaptor over a FeatureVectorRange.
template <Scalar S, class R>
struct RangeDataset {
  const R* range = nullptr;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return std::ranges::size(*range); }
  [[nodiscard]] S kdtree_get_pt(std::size_t idx, std::size_t dim) const {
    return feature_at<S>(std::ranges::begin(*range)[static_cast<std::ptrdiff_t>(idx)], dim);
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;  // let nanoflann compute it
  }
};

/// nanoflann's distance: detail::squared_distance for whole vectors, so that the tree's
/// distances are the brute force's bit for bit.
template <Scalar S, class Dataset>
struct SquaredL2Metric {
  using ElementType = S;
  using DistanceType = S;
  const Dataset& data_source;
  explicit SquaredL2Metric(const Dataset& d) : data_source(d) {}
  [[nodiscard]] S evalMetric(const S* a, std::size_t b, std::size_t /*size*/) const {
    return squared_distance<S>(a, std::ranges::begin(*data_source.range)[static_cast<std::ptrdiff_t>(b)]);
  }
  template <class U, class V>
  [[nodiscard]] S accum_dist(const U a, const V b, std::size_t /*dim*/) const {
    const S d = static_cast<S>(a) - static_cast<S>(b);
    return d * d;
  }
};

}  // namespace detail

/// The k vectors of `vectors` nearest `query` by squared distance, nearest first, ties to the
/// lower index (all of them if k >= n). NaN distances come last. Complexity O(n log k) for k <
/// n / 16 (a bounded heap), else O(n + k log k) (a partial sort).
template <Scalar S, FeatureVectorRange<S> R>
[[nodiscard]] std::vector<NeighbourTpl<S>> nearest_brute_force(const R& vectors, const FeatureVectorTpl<S>& query,
                                                               std::size_t k) {
  const std::size_t n = std::ranges::size(vectors);
  if (k < n / 16) {  // few of many: a bounded heap, O(n log k), no array of n
    detail::KNearestSet<S> set(k);
    auto it = std::ranges::begin(vectors);
    for (std::size_t i = 0; i < n; ++i, ++it) set.addPoint(detail::squared_distance<S>(query.data(), *it), i);
    return set.take_sorted();
  }
  std::vector<NeighbourTpl<S>> all(n);
  auto it = std::ranges::begin(vectors);
  for (std::size_t i = 0; i < n; ++i, ++it) all[i] = {i, detail::squared_distance<S>(query.data(), *it)};
  auto cmp = [](const NeighbourTpl<S>& a, const NeighbourTpl<S>& b) {
    return detail::nearer(a.squared_distance, a.index, b.squared_distance, b.index);
  };
  k = std::min(k, n);
  const auto kth = all.begin() + static_cast<std::ptrdiff_t>(k);
  if (k < n) std::nth_element(all.begin(), kth, all.end(), cmp);
  all.resize(k);
  std::sort(all.begin(), all.end(), cmp);
  return all;
}

/// The brute-force back end as a NearestFeatureSearch: nothing built, every query O(n).
template <Scalar S, FeatureVectorRange<S> R>
class BruteForceSearchTpl {
 public:
  /// `vectors` must outlive the search and stay unchanged.
  explicit BruteForceSearchTpl(const R& vectors) : vectors_(&vectors) {}
  explicit BruteForceSearchTpl(const R&&) = delete;  // a temporary range would dangle
  [[nodiscard]] std::vector<NeighbourTpl<S>> nearest(const FeatureVectorTpl<S>& query, std::size_t k) const {
    return nearest_brute_force<S>(*vectors_, query, k);
  }
  [[nodiscard]] std::size_t size() const { return std::ranges::size(*vectors_); }

 private:
  const R* vectors_;
};

/// The k-d tree back end (nanoflann) as a NearestFeatureSearch. Building it costs O(n log n) and
/// copies nothing but an index per vector; the range must outlive the tree and stay unchanged.
/// Its answers equal nearest_brute_force's for finite queries and vectors (see the header).
/// Movable, not copyable.
template <Scalar S, FeatureVectorRange<S> R>
class FeatureKdTreeTpl {
 public:
  /// Leaf size of the tree: nanoflann's default, about the best for 8-dimensional data here.
  static constexpr std::size_t default_leaf_size = 10;

  explicit FeatureKdTreeTpl(const R& vectors, std::size_t leaf_size = default_leaf_size)
      : dataset_(std::make_unique<Dataset>(Dataset{&vectors})),
        index_(
            std::make_unique<Index>(static_cast<int>(feature_count), *dataset_,
                                    nanoflann::KDTreeSingleIndexAdaptorParams(std::max<std::size_t>(1, leaf_size)))) {}
  FeatureKdTreeTpl(const R&&, std::size_t = default_leaf_size) = delete;  // a temporary range would dangle

  /// The k nearest, nearest first, ties to the lower index; empty for a non-finite query.
  [[nodiscard]] std::vector<NeighbourTpl<S>> nearest(const FeatureVectorTpl<S>& query, std::size_t k) const {
    k = std::min(k, size());
    if (k == 0 || !detail::finite_query(query)) return {};
    detail::KNearestSet<S> set(k);
    index_->findNeighbors(set, query.data(), nanoflann::SearchParams());
    return set.take_sorted();
  }
  [[nodiscard]] std::size_t size() const { return dataset_->kdtree_get_point_count(); }

 private:
  using Dataset = detail::RangeDataset<S, R>;
  using Index = nanoflann::KDTreeSingleIndexAdaptor<detail::SquaredL2Metric<S, Dataset>, Dataset,
                                                    static_cast<int>(feature_count), std::size_t>;
  std::unique_ptr<Dataset> dataset_;  // the index refers to it: kept at a fixed address
  std::unique_ptr<Index> index_;
};

/// A label's place in a ranking: its nearest vector and that vector's squared distance.
template <Scalar S>
struct RankedLabelTpl {
  int label = 0;
  S squared_distance = S(0);
  std::size_t index = 0;  ///< of the nearest vector with this label
  friend bool operator==(const RankedLabelTpl&, const RankedLabelTpl&) = default;
};

namespace detail {

template <Scalar S>
void sort_ranked(std::vector<RankedLabelTpl<S>>& r) {
  std::sort(r.begin(), r.end(), [](const RankedLabelTpl<S>& a, const RankedLabelTpl<S>& b) {
    return nearer(a.squared_distance, a.index, b.squared_distance, b.index);
  });
}

}  // namespace detail

/// Ranks labels by similarity (5.2), by brute force: every label that some vector carries, once,
/// at its nearest vector, nearest first (ties by vector index, as the searches order them).
/// @param vectors any FeatureVectorRange
/// @param label_of vector index -> its label (a template id)
/// Complexity O(n + L log L) for L labels: one pass.
template <Scalar S, FeatureVectorRange<S> R, class LabelOf>
requires std::is_invocable_r_v<int, const LabelOf&, std::size_t>
[[nodiscard]] std::vector<RankedLabelTpl<S>> rank_labels_brute_force(const R& vectors, const LabelOf& label_of,
                                                                     const FeatureVectorTpl<S>& query) {
  std::vector<RankedLabelTpl<S>> best;  // one per label, few: a linear lookup beats a map
  auto it = std::ranges::begin(vectors);
  const std::size_t n = std::ranges::size(vectors);
  std::size_t last = 0;  // where the previous vector's label is: neighbours mostly share theirs
  for (std::size_t i = 0; i < n; ++i, ++it) {
    const S d = detail::squared_distance<S>(query.data(), *it);
    const int label = std::invoke(label_of, i);
    if (last >= best.size() || best[last].label != label) {
      last = static_cast<std::size_t>(
          std::find_if(best.begin(), best.end(), [&](const RankedLabelTpl<S>& r) { return r.label == label; }) -
          best.begin());
      if (last == best.size()) {
        best.push_back({label, d, i});
        continue;
      }
    }
    RankedLabelTpl<S>& b = best[last];
    if (detail::nearer(d, i, b.squared_distance, b.index)) b = {label, d, i};
  }
  detail::sort_ranked(best);
  return best;
}

/// One k-d tree per label over a range of labelled vectors, to rank every label by its nearest
/// vector with one nearest-vector query per label: the k-d tree back end of the ranking, equal to
/// rank_labels_brute_force for finite vectors and queries. (Asking one tree over all vectors for
/// more and more neighbours until every label appears can take most of the range when a label's
/// vectors are all far; one tree per label never does.) Each label's vectors are copied into its
/// own group, in the order of the range, so the range need not outlive the index.
/// Building O(n log n); a ranking O(L log n) for L labels. Movable, not copyable.
template <Scalar S>
class LabelledFeatureIndexTpl {
 public:
  LabelledFeatureIndexTpl() = default;

  /// Groups `vectors` by label_of(i) and builds a tree over each group.
  template <FeatureVectorRange<S> R, class LabelOf>
  requires std::is_invocable_r_v<int, const LabelOf&, std::size_t> LabelledFeatureIndexTpl(
      const R& vectors, const LabelOf& label_of,
      std::size_t leaf_size = FeatureKdTreeTpl<S, std::vector<FeatureVectorTpl<S>>>::default_leaf_size) {
    auto it = std::ranges::begin(vectors);
    const std::size_t n = std::ranges::size(vectors);
    for (std::size_t i = 0; i < n; ++i, ++it) {
      const int label = std::invoke(label_of, i);
      auto g = std::find_if(groups_.begin(), groups_.end(), [&](const auto& x) { return x->label == label; });
      if (g == groups_.end()) {
        groups_.push_back(std::make_unique<Group>());
        groups_.back()->label = label;
        g = groups_.end() - 1;
      }
      FeatureVectorTpl<S> v;
      for (std::size_t d = 0; d < feature_count; ++d) v[static_cast<int>(d)] = feature_at<S>(*it, d);
      (*g)->vectors.push_back(v);
      (*g)->index.push_back(i);
    }
    for (auto& g : groups_) g->tree = std::make_unique<Tree>(g->vectors, leaf_size);
    size_ = n;
  }

  /// Every label, at its nearest vector, nearest first (ties by vector index); empty for a
  /// non-finite query.
  [[nodiscard]] std::vector<RankedLabelTpl<S>> rank(const FeatureVectorTpl<S>& query) const {
    std::vector<RankedLabelTpl<S>> out;
    for (const auto& g : groups_) {
      const std::vector<NeighbourTpl<S>> nb = g->tree->nearest(query, 1);
      if (nb.empty()) return {};
      out.push_back({g->label, nb.front().squared_distance, g->index[nb.front().index]});
    }
    detail::sort_ranked(out);
    return out;
  }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] std::size_t label_count() const { return groups_.size(); }

 private:
  using Tree = FeatureKdTreeTpl<S, std::vector<FeatureVectorTpl<S>>>;
  struct Group {  // at a fixed address: its tree points at its vectors
    int label = 0;
    std::vector<FeatureVectorTpl<S>> vectors;
    std::vector<std::size_t> index;  ///< group position -> index in the range
    std::unique_ptr<Tree> tree;
  };
  std::vector<std::unique_ptr<Group>> groups_;
  std::size_t size_ = 0;
};

}  // namespace wbgrasp
