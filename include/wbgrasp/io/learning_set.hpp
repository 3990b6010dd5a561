// wbgrasp: the training set of the quality learning (thesis 6.6) assembled from a labels file:
// every labelled object read, placed on the table and adapted to its template with all-ones
// coefficients (the penalties do not depend on the coefficients), each candidate labelled
// optimal, acceptable or unacceptable by the file's patterns.
//
// The result feeds learn_coefficients (adaptation/quality.hpp); `wbgrasp learn` and the learning
// tests use it. Errors name the labels file, the object's place in it and the value: an object
// file that does not read, a template the database lacks, a template whose keyframes do not have
// the robot's joint count, or optimal patterns that match none of the object's candidates.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/adaptation/quality.hpp"
#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/selection/database.hpp"

namespace wbgrasp::io {

/// The labelled candidates of every object of a labels file, in file order.
struct LearningSet {
  std::vector<LabelledObject> objects;
  std::vector<std::string> names;  ///< each object's model name
  AdaptOptions adapt;              ///< the options the candidates were made with (the file's group sets)
};

/// The all-ones coefficients the candidates are first ranked with (learning starts there).
[[nodiscard]] inline QualityCoefficients all_ones_coefficients() {
  QualityCoefficients c;
  c.w.fill(1.0);
  return c;
}

/// Assembles the learning set of `labels` (read from `labels_source`, named in messages).
/// Complexity: one adapt_candidates per object.
template <GraspingRobot R>
requires std::same_as < robot_scalar_t<R>,
double > [[nodiscard]] Result<LearningSet> assemble_learning_set(const LabelsFile& labels,
                                                                 std::string_view labels_source,
                                                                 const TemplateDatabase& db, const R& robot) {
  LearningSet set;
  set.adapt.match.rules = labels.group_sets;
  const QualityCoefficients start = all_ones_coefficients();
  for (const ObjectLabels& ol : labels.objects) {
    Result<ObjectModel> m = read_object(ol.object_path);
    if (!m) return m.error();
    const GraspSequence* templ = db.find_template(ol.template_id);
    if (templ == nullptr)
      return Error{std::string(labels_source) + ": " + ol.json_path + ".template: no template " +
                   std::to_string(ol.template_id) + " in the database"};
    if (Result<void> fits = check_sequence_robot(
            *templ, robot_traits<R>::configuration_size(robot),
            std::string(labels_source) + ": " + ol.json_path + ".template: template " + std::to_string(ol.template_id));
        !fits)
      return fits.error();
    const Adaptation a = adapt_candidates(robot, *templ, place_on_table(m.value()), start, set.adapt);
    LabelledObject lo;
    bool any_optimal = false;
    for (const AdaptationCandidate& c : a.candidates) {
      lo.penalties.push_back(c.penalties);
      lo.labels.push_back(ol.label(c.match));
      any_optimal = any_optimal || lo.labels.back() == CandidateLabel::optimal;
    }
    if (!any_optimal)
      return Error{std::string(labels_source) + ": " + ol.json_path + ".optimal: matches none of the " +
                   std::to_string(a.candidates.size()) + " candidates of " + ol.object};
    set.objects.push_back(std::move(lo));
    set.names.push_back(m.value().name);
  }
  return set;
}

}  // namespace wbgrasp::io
