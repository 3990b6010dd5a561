// wbgrasp: the adaptation stage's files: the learned quality coefficients and the candidate labels
// they are learned from (thesis 6.6).
//
// Coefficients, "wbgrasp-quality-coefficients" version 1:
//   {"format": "wbgrasp-quality-coefficients", "version": 1,
//    "group_sets": "contiguous-runs",            // the enumeration they were learned under
//    "coefficients": {"unscaled_template": 0.5, ...},   // all ten penalties, each >= 0
//    "learned": {"labels": "labels.json", "objects": 35, "best_acceptable": 35,
//                "best_optimal": 30, "objective": 0.12, "seed": 1, "iterations": 20000}}  // optional
//
// Labels, "wbgrasp-adaptation-labels" version 1: per object, the candidates labelled optimal and
// acceptable by patterns; every other candidate is unacceptable (0). A pattern names the template's
// and the object's group sets as GroupSet text ("[0-1][2]"), the rotation in degrees (0, 90, -90)
// and the flip; any of them may be "any". The reason says in one line why the optimal choice is.
//   {"format": "wbgrasp-adaptation-labels", "version": 1, "group_sets": "contiguous-runs",
//    "objects": [{"object": "objects/examples/1-cork.json", "template": 1,
//                 "reason": "...",
//                 "optimal": [{"template_groups": "[0]", "object_groups": "[0]", "rotation": "any",
//                              "flipped": false}],
//                 "acceptable": [...]}]}
// Object paths are relative to the labels file.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "wbgrasp/adaptation/functional_groups.hpp"
#include "wbgrasp/adaptation/quality.hpp"
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/stream_json.hpp"

namespace wbgrasp::io {

inline constexpr std::string_view coefficients_format_name = "wbgrasp-quality-coefficients";
inline constexpr std::string_view labels_format_name = "wbgrasp-adaptation-labels";

/// How a set of coefficients was learned (6.6), as the file records it.
struct LearningRecord {
  std::string labels;  ///< the labels file, as given to the learner
  int objects = 0;
  int best_acceptable = 0;  ///< objects whose best candidate is labelled acceptable or optimal
  int best_optimal = 0;     ///< objects whose best candidate is labelled optimal
  double objective = 0;
  std::uint64_t seed = 1;
  int iterations = 0;
};

/// A coefficients file.
struct CoefficientsFile {
  GroupSetRules group_sets = GroupSetRules::contiguous_runs();
  QualityCoefficients coefficients;
  std::optional<LearningRecord> learned;
};

/// One labelling pattern; nullopt fields match anything.
struct CandidatePattern {
  std::optional<std::string> template_groups;
  std::optional<std::string> object_groups;
  std::optional<int> rotation_deg;
  std::optional<bool> flipped;

  [[nodiscard]] bool matches(const GroupMatch& m) const {
    return (!template_groups || *template_groups == to_string(m.template_groups)) &&
           (!object_groups || *object_groups == to_string(m.object_groups)) &&
           (!rotation_deg || *rotation_deg == degrees_of(m.rotation)) && (!flipped || *flipped == m.flipped);
  }
};

/// The labels of one object's candidates.
struct ObjectLabels {
  std::string object;                 ///< path as written in the file
  std::filesystem::path object_path;  ///< resolved against the labels file
  int template_id = 0;
  std::string reason;
  std::vector<CandidatePattern> optimal;
  std::vector<CandidatePattern> acceptable;
  std::string json_path;  ///< where it is in the file ("objects[3]"), for messages

  [[nodiscard]] CandidateLabel label(const GroupMatch& m) const {
    for (const auto& p : optimal)
      if (p.matches(m)) return CandidateLabel::optimal;
    for (const auto& p : acceptable)
      if (p.matches(m)) return CandidateLabel::acceptable;
    return CandidateLabel::unacceptable;
  }
};

/// A labels file.
struct LabelsFile {
  GroupSetRules group_sets = GroupSetRules::contiguous_runs();
  std::vector<ObjectLabels> objects;
};

namespace detail {

inline GroupSetRules read_group_set_rules(const JsonField& f) {
  const auto r = group_set_rules_from_name(f.string());
  if (!r) f.fail_expected("\"thesis\", \"contiguous-runs\" or \"with-gaps\"");
  return *r;
}

inline bool group_set_text_ok(const std::string& s) {
  // "[a]" or "[a-b]" repeated, digits only
  if (s.empty()) return false;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] != '[') return false;
    const std::size_t close = s.find(']', i);
    if (close == std::string::npos || close == i + 1) return false;
    const std::string inner = s.substr(i + 1, close - i - 1);
    bool dash = false;
    for (std::size_t k = 0; k < inner.size(); ++k) {
      if (inner[k] == '-' && !dash && k > 0 && k + 1 < inner.size()) {
        dash = true;
        continue;
      }
      if (inner[k] < '0' || inner[k] > '9') return false;
    }
    i = close + 1;
  }
  return true;
}

inline CandidatePattern read_pattern(const JsonField& f) {
  f.expect_object({"template_groups", "object_groups", "rotation", "flipped"}, "a candidate pattern");
  CandidatePattern p;
  auto groups = [](const JsonField& g) -> std::optional<std::string> {
    const std::string s = g.string();
    if (s == "any") return std::nullopt;
    if (!group_set_text_ok(s)) g.fail_expected("\"any\" or group-set text such as \"[0-1][2]\"");
    return s;
  };
  if (auto g = f.optional("template_groups")) p.template_groups = groups(*g);
  if (auto g = f.optional("object_groups")) p.object_groups = groups(*g);
  if (auto r = f.optional("rotation")) {
    if (r->json().is_string()) {
      if (r->string() != "any") r->fail_expected("0, 90, -90 or \"any\"");
    } else {
      const auto d = r->integer(-90, 90);
      if (!template_rotation_from_degrees(static_cast<int>(d))) r->fail_expected("0, 90, -90 or \"any\"");
      p.rotation_deg = static_cast<int>(d);
    }
  }
  if (auto fl = f.optional("flipped")) {
    if (fl->json().is_string()) {
      if (fl->string() != "any") fl->fail_expected("true, false or \"any\"");
    } else if (fl->json().is_boolean()) {
      p.flipped = fl->json().get<bool>();
    } else {
      fl->fail_expected("true, false or \"any\"");
    }
  }
  return p;
}

inline QualityCoefficients read_coefficient_values(const JsonField& f) {
  if (!f.json().is_object()) f.fail_expected("an object of the ten penalties' coefficients");
  QualityCoefficients c;
  std::array<bool, penalty_count> seen{};
  for (const auto& [k, v] : f.json().items()) {
    const JsonField e(v, f.source(), key_path(f.path(), k));
    const auto p = penalty_from_name(k);
    if (!p) e.fail("unknown penalty (the ten of 6.4: unscaled_template, ..., left_out_contacts)");
    const double w = e.number();
    if (w < 0) e.fail_expected("a coefficient >= 0");
    c[*p] = w;
    seen[static_cast<std::size_t>(*p)] = true;
  }
  for (std::size_t i = 0; i < penalty_count; ++i)
    if (!seen[i]) static_cast<void>(f.required(name_of(static_cast<Penalty>(i))));  // "missing required key"
  return c;
}

inline CoefficientsFile read_coefficients_document(const JsonField& root) {
  root.expect_object({"format", "version", "group_sets", "coefficients", "learned"});
  expect_format(root, coefficients_format_name);
  CoefficientsFile c;
  c.group_sets = read_group_set_rules(root.required("group_sets"));
  c.coefficients = read_coefficient_values(root.required("coefficients"));
  if (auto l = root.optional("learned")) {
    l->expect_object({"labels", "objects", "best_acceptable", "best_optimal", "objective", "seed", "iterations"},
                     "the learning record");
    LearningRecord r;
    r.labels = l->required("labels").string();
    r.objects = static_cast<int>(l->required("objects").integer(0, 1 << 30));
    // best_optimal <= best_acceptable <= objects: an optimal best is also acceptable or optimal
    r.best_acceptable = static_cast<int>(l->required("best_acceptable").integer(0, r.objects));
    r.best_optimal = static_cast<int>(l->required("best_optimal").integer(0, r.best_acceptable));
    r.objective = l->required("objective").number();
    r.seed = static_cast<std::uint64_t>(l->required("seed").integer(0, std::numeric_limits<std::int64_t>::max()));
    r.iterations = static_cast<int>(l->required("iterations").integer(0, 1 << 30));
    c.learned = r;
  }
  return c;
}

inline LabelsFile read_labels_document(const JsonField& root, const std::filesystem::path& base) {
  root.expect_object({"format", "version", "group_sets", "objects"});
  expect_format(root, labels_format_name);
  LabelsFile L;
  L.group_sets = read_group_set_rules(root.required("group_sets"));
  for (const JsonField& o : root.required("objects").elements("an array of labelled objects")) {
    o.expect_object({"object", "template", "reason", "optimal", "acceptable"}, "a labelled object");
    ObjectLabels l;
    l.json_path = o.path();
    l.object = o.required("object").string();
    l.object_path = base / l.object;
    l.template_id = static_cast<int>(o.required("template").integer(min_template_id, max_template_id));
    const JsonField reason = o.required("reason");
    l.reason = reason.string();
    if (l.reason.empty()) reason.fail_expected("a one-line reason for the optimal choice");
    const JsonField opt = o.required("optimal");
    for (const JsonField& p : opt.elements("an array of candidate patterns")) l.optimal.push_back(read_pattern(p));
    if (l.optimal.empty()) opt.fail_expected("at least one pattern (every object has an optimal choice)");
    if (auto a = o.optional("acceptable"))
      for (const JsonField& p : a->elements("an array of candidate patterns")) l.acceptable.push_back(read_pattern(p));
    L.objects.push_back(std::move(l));
  }
  return L;
}

}  // namespace detail

/// Parses a coefficients file's text.
inline Result<CoefficientsFile> parse_coefficients(std::string_view text, std::string_view source) {
  return parse_document(text, source, detail::read_coefficients_document);
}
/// Reads a coefficients file.
inline Result<CoefficientsFile> read_coefficients(const std::filesystem::path& file) {
  return read_document(file, detail::read_coefficients_document);
}

/// Reads a labels file; object paths resolve against its directory.
inline Result<LabelsFile> read_labels(const std::filesystem::path& file) {
  const std::filesystem::path base = file.parent_path();
  return read_document(file, [&](const JsonField& root) { return detail::read_labels_document(root, base); });
}
/// Parses a labels file's text; object paths resolve against `base`.
inline Result<LabelsFile> parse_labels(std::string_view text, std::string_view source,
                                       const std::filesystem::path& base) {
  return parse_document(text, source, [&](const JsonField& root) { return detail::read_labels_document(root, base); });
}

/// The text of a coefficients file.
[[nodiscard]] inline std::string format_coefficients(const CoefficientsFile& c) {
  std::string s = "{\n  \"format\": " + json_string(coefficients_format_name) + ",\n  \"version\": 1,\n";
  s += "  \"group_sets\": " + json_string(name_of(c.group_sets)) + ",\n  \"coefficients\": {";
  for (std::size_t i = 0; i < penalty_count; ++i)
    s += std::string(i ? "," : "") + "\n    " + json_string(name_of(static_cast<Penalty>(i))) + ": " +
         format_number(c.coefficients.w[i]);
  s += "\n  }";
  if (c.learned) {
    const LearningRecord& r = *c.learned;
    s += ",\n  \"learned\": {\"labels\": " + json_string(r.labels) + ", \"objects\": " + std::to_string(r.objects) +
         ", \"best_acceptable\": " + std::to_string(r.best_acceptable) +
         ", \"best_optimal\": " + std::to_string(r.best_optimal) + ", \"objective\": " + format_number(r.objective) +
         ", \"seed\": " + std::to_string(r.seed) + ", \"iterations\": " + std::to_string(r.iterations) + "}";
  }
  return s + "\n}\n";
}

/// Writes a coefficients file atomically.
inline Result<void> write_coefficients(const std::filesystem::path& file, const CoefficientsFile& c) {
  return write_file_atomically(file, format_coefficients(c));
}

}  // namespace wbgrasp::io
