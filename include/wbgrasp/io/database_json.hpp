// wbgrasp: the template database file (thesis 5.1-5.4): a manifest of grasp sequence and object
// files.
//
//   { "format": "wbgrasp-template-database", "version": 1,
//     "name": "thesis",
//     "feature_scaling": "log",
//     "templates": ["templates/1-precision-top.sequence.json", ...],
//     "objects": [ {"file": "objects/examples/1-cork.json", "template": 1, "source": "example"},
//                  ... ] }
//
// "templates" lists grasp sequence files (io/sequence_json.hpp), each with its template id; the
// template's own object is the one embedded in its sequence, and becomes the database's template
// entry (so the object files of the template objects are not listed: they would be the same
// objects twice). "objects" lists object files (io/object_json.hpp), each with the template it
// belongs to and its source, "example" (5.4) or "learned" (added after a successful grasp, 5.1).
// Paths are relative to the manifest's directory (or absolute), written with "/".
//
// Required: "format", "version" (1), "name" (a non-empty string), "templates" (a non-empty array
// of non-empty strings, no file twice). Optional: "feature_scaling" ("raw", "log",
// "standardised" or "log_standardised"; default "log"; selection/features.hpp), "objects" ([]), and
// in an object "source" ("example"). An object's "template" is an integer 1..7 that one of the
// templates has; no file is listed twice. Unknown keys and keys given twice are errors.
//
// Reading is strict, like the other formats: every message names the file, the JSON path and the
// bad value, `database.json: objects[3].template: no template in "templates" has this id, got 9`; a
// listed file that cannot be read or is bad gives its own message after the manifest's place,
// `database.json: templates[2]: data/templates/3-palm-top.sequence.json: cannot read: No such
// file or directory`. Reading a database reads every listed file (the tree and the scaling are
// built from them; nothing derived is stored). Writing is deterministic and atomic: the manifest
// (write_database_manifest), or a whole database (write_database: its sequences and object files
// beside the manifest, in the layout of examples/data, the manifest last).
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/io/stream_json.hpp"
#include "wbgrasp/selection/database.hpp"

namespace wbgrasp::io {

inline constexpr std::string_view database_format_name = "wbgrasp-template-database";

/// An object file listed in a database manifest.
struct DatabaseObjectFile {
  std::string file;  ///< relative to the manifest's directory, or absolute
  int template_id = 0;
  EntrySource source = EntrySource::example;  ///< example or learned
  friend bool operator==(const DatabaseObjectFile&, const DatabaseObjectFile&) = default;
};

/// The database file as a value: what it lists, before any listed file is read.
struct DatabaseManifest {
  std::string name;
  FeatureScaling scaling = FeatureScaling::log;
  std::vector<std::string> templates;  ///< grasp sequence files
  std::vector<DatabaseObjectFile> objects;
  friend bool operator==(const DatabaseManifest&, const DatabaseManifest&) = default;
};

namespace detail {

/// The first broken value rule of a manifest (as "<path>: <problem>, got <value>"), empty if none.
/// Template ids are checked against the sequences when the database is loaded.
inline std::string first_manifest_problem(const DatabaseManifest& m) {
  if (m.name.empty()) return "name: must not be empty, got \"\"";
  if (m.templates.empty()) return "templates: must list at least one grasp sequence file, got []";
  std::map<std::string, std::string> seen;  // file -> where it was listed first
  auto once = [&](const std::string& file, const std::string& at) -> std::string {
    if (file.empty()) return at + ": must be a non-empty file name, got \"\"";
    const auto [it, fresh] = seen.emplace(std::filesystem::path(file).lexically_normal().generic_string(), at);
    if (!fresh) return at + ": file listed twice (also at " + it->second + "), got " + json_string(file);
    return {};
  };
  for (std::size_t i = 0; i < m.templates.size(); ++i)
    if (std::string p = once(m.templates[i], index_path("templates", i)); !p.empty()) return p;
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    const DatabaseObjectFile& o = m.objects[i];
    const std::string at = index_path("objects", i);
    if (std::string p = once(o.file, at + ".file"); !p.empty()) return p;
    if (o.template_id < min_template_id || o.template_id > max_template_id)
      return at + ".template: must be an integer from 1 to 7, got " + std::to_string(o.template_id);
    if (o.source == EntrySource::template_object)
      return at +
             ".source: must be \"example\" or \"learned\" (template objects come from their sequences), got "
             "\"template\"";
  }
  return {};
}

inline DatabaseManifest read_manifest_document(const JsonField& root) {
  root.expect_object({"format", "version", "name", "feature_scaling", "templates", "objects"});
  expect_format(root, database_format_name);
  DatabaseManifest m;
  m.name = root.required("name").string();
  if (const auto s = root.optional("feature_scaling")) {
    const auto k = feature_scaling_from_name(s->string());
    if (!k) s->fail_expected("\"raw\", \"log\", \"standardised\" or \"log_standardised\"");
    m.scaling = *k;
  }
  for (const JsonField& t : root.required("templates").elements("an array of grasp sequence file names"))
    m.templates.push_back(t.string());
  if (const auto objects = root.optional("objects")) {
    for (const JsonField& o : objects->elements("an array of objects")) {
      o.expect_object({"file", "template", "source"}, "a database object");
      DatabaseObjectFile f;
      f.file = o.required("file").string();
      f.template_id = static_cast<int>(o.required("template").integer(min_template_id, max_template_id));
      if (const auto s = o.optional("source")) {
        const std::string v = s->string();
        if (v == "template")
          s->fail_expected("\"example\" or \"learned\" (template objects come from their sequences)");
        const auto src = entry_source_from_name(v);
        if (!src) s->fail_expected("\"example\" or \"learned\"");
        f.source = *src;
      }
      m.objects.push_back(std::move(f));
    }
  }
  if (std::string p = first_manifest_problem(m); !p.empty()) throw InputFailure{std::string(root.source()) + ": " + p};
  return m;
}

/// A listed file's path as it is opened and named in messages: relative to the manifest's directory.
inline std::filesystem::path listed_path(const std::filesystem::path& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() || base_dir.empty() ? p : (base_dir / p).lexically_normal();
}

/// A file name of letters, digits, '.', '_' and '-' for a name (others become '-').
inline std::string file_stem_for(std::string_view name) {
  std::string s;
  for (char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    s += ok ? c : '-';
  }
  while (!s.empty() && s.front() == '.') s.erase(s.begin());  // no hidden files
  return s.empty() ? "unnamed" : s;
}

}  // namespace detail

/// Checks the value rules of the manifest format (the name, the file lists, ids and sources).
/// @return success, or an Error "<source>: <path>: <problem>, got <value>".
inline Result<void> validate_database_manifest(const DatabaseManifest& m, std::string_view source) {
  if (std::string p = detail::first_manifest_problem(m); !p.empty()) return Error{std::string(source) + ": " + p};
  return {};
}

/// Parses the text of a database file (the manifest only; load_database reads what it lists).
inline Result<DatabaseManifest> parse_database_manifest(std::string_view text, std::string_view source) {
  return parse_document(text, source, detail::read_manifest_document);
}

/// Reads a database file's manifest.
inline Result<DatabaseManifest> read_database_manifest(const std::filesystem::path& file) {
  return read_document(file, detail::read_manifest_document);
}

/// The text of a database file for m: deterministic, every key written, one listed file a line.
inline Result<std::string> format_database_manifest(const DatabaseManifest& m, std::string_view source = "database") {
  if (Result<void> v = validate_database_manifest(m, source); !v) return v.error();
  std::string s = "{\n";
  s += "  \"format\": " + json_string(database_format_name) + ",\n  \"version\": 1,\n";
  s += "  \"name\": " + json_string(m.name) + ",\n";
  s += "  \"feature_scaling\": " + json_string(name_of(m.scaling)) + ",\n";
  s += "  \"templates\": [\n";
  for (std::size_t i = 0; i < m.templates.size(); ++i)
    s += "    " + json_string(m.templates[i]) + (i + 1 < m.templates.size() ? ",\n" : "\n");
  s += "  ],\n  \"objects\": [";
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    const DatabaseObjectFile& o = m.objects[i];
    s += std::string(i ? ",\n" : "\n") + "    {\"file\": " + json_string(o.file) +
         ", \"template\": " + std::to_string(o.template_id) + ", \"source\": " + json_string(name_of(o.source)) + "}";
  }
  s += m.objects.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return s;
}

/// Writes a manifest atomically (nothing half-written on an error). The directory must exist.
inline Result<void> write_database_manifest(const std::filesystem::path& file, const DatabaseManifest& m) {
  Result<std::string> text = format_database_manifest(m, file.string());
  if (!text) return text.error();
  return write_file_atomically(file, text.value());
}

/// Builds the database a manifest lists: reads every sequence and object file (relative to
/// `base_dir`, normally the manifest's directory), checks that each template id is given once and
/// that each object's template is among them, and fits the scaling once (TemplateDatabase::make).
/// @param source names the manifest in messages
/// @return the database (named as the manifest), or an Error "<source>: <path>: <problem>" or
///   "<source>: <path>: <the listed file's own message>".
/// @param configuration_size when given, every template's keyframes must have this many joint
///   angles (the robot's, check_sequence_robot): "<source>: templates[i]: <file>: keyframes[k].q: ..."
inline Result<TemplateDatabase> load_database(const DatabaseManifest& m, const std::filesystem::path& base_dir,
                                              std::string_view source,
                                              std::optional<Eigen::Index> configuration_size = std::nullopt) {
  if (Result<void> v = validate_database_manifest(m, source); !v) return v.error();
  std::vector<GraspSequence> templates;
  std::map<int, std::size_t> listed_at;  // template id -> index in "templates"
  for (std::size_t i = 0; i < m.templates.size(); ++i) {
    const std::string at = index_path("templates", i);
    const std::filesystem::path file = detail::listed_path(base_dir, m.templates[i]);
    Result<GraspSequence> s = read_sequence(file);
    if (!s) return Error{located(source, at, s.error().message)};
    if (configuration_size)
      if (Result<void> r = check_sequence_robot(s.value(), *configuration_size, file.string()); !r)
        return Error{located(source, at, r.error().message)};
    if (!s.value().template_id)
      return Error{located(source, at, file.string() + ": template: missing (a template grasp needs its template id)")};
    const int id = *s.value().template_id;
    if (const auto [it, fresh] = listed_at.emplace(id, i); !fresh)
      return Error{located(source, at,
                           file.string() + ": template: template " + std::to_string(id) + " given twice (also at " +
                               index_path("templates", it->second) + "), got " + std::to_string(id))};
    templates.push_back(std::move(s).value());
  }
  std::vector<DatabaseEntry> entries;
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    const DatabaseObjectFile& o = m.objects[i];
    const std::string at = index_path("objects", i);
    if (!listed_at.contains(o.template_id))
      return Error{located(source, at + ".template",
                           "no template in \"templates\" has this id, got " + std::to_string(o.template_id))};
    Result<ObjectModel> obj = read_object(detail::listed_path(base_dir, o.file));
    if (!obj) return Error{located(source, at + ".file", obj.error().message)};
    entries.push_back({std::move(obj).value(), o.template_id, o.source});
  }
  Result<TemplateDatabase> db = TemplateDatabase::make(std::move(templates), std::move(entries), m.scaling, source);
  if (!db) return db.error();
  db.value().set_name(m.name);
  return db;
}

/// Reads a database file and everything it lists (paths relative to the file's directory).
/// @param configuration_size when given, the robot's: every template's keyframes must fit it (load_database)
inline Result<TemplateDatabase> read_database(const std::filesystem::path& file,
                                              std::optional<Eigen::Index> configuration_size = std::nullopt) {
  Result<DatabaseManifest> m = read_database_manifest(file);
  if (!m) return m.error();
  return load_database(m.value(), file.parent_path(), file.string(), configuration_size);
}

/// Writes a whole database beside `file`: each template's sequence to
/// templates/<id>-<name>.sequence.json, each example or learned entry's object to
/// objects/examples/ or objects/learned/<template id>-<name>.json (a "-2", "-3" ... suffix where
/// names repeat; characters other than letters, digits, '.', '_', '-' become '-'), creating the
/// folders, then the manifest (named as the database, or "database" if it has no name). Every
/// file is written atomically and the manifest last, so a failure leaves any earlier manifest
/// valid; files of the same names are replaced. Read back, the template entries come first.
/// @return success, or the Error of the first file that could not be written.
inline Result<void> write_database(const std::filesystem::path& file, const TemplateDatabase& db) {
  namespace fs = std::filesystem;
  const fs::path dir = file.parent_path();
  DatabaseManifest m;
  m.name = db.name().empty() ? "database" : db.name();
  m.scaling = db.scaling();
  std::set<std::string> used;
  auto unique_name = [&used](const std::string& folder, const std::string& stem, const std::string& ext) {
    std::string rel = folder + "/" + stem + ext;
    for (int n = 2; !used.insert(rel).second; ++n) rel = folder + "/" + stem + "-" + std::to_string(n) + ext;
    return rel;
  };
  auto make_dir = [&](const std::string& folder) -> Result<void> {
    std::error_code ec;
    fs::create_directories(dir / folder, ec);
    if (ec) return Error{located((dir / folder).string(), "", "cannot create directory: " + ec.message())};
    return {};
  };
  if (!db.templates().empty())
    if (Result<void> r = make_dir("templates"); !r) return r;
  for (const GraspSequence& t : db.templates()) {
    const std::string rel = unique_name(
        "templates", std::to_string(t.template_id.value_or(0)) + "-" + detail::file_stem_for(t.name), ".sequence.json");
    if (Result<void> r = write_sequence(dir / rel, t); !r) return r;
    m.templates.push_back(rel);
  }
  for (const DatabaseEntry& e : db.entries()) {
    if (e.source == EntrySource::template_object) continue;
    const std::string folder = e.source == EntrySource::example ? "objects/examples" : "objects/learned";
    if (Result<void> r = make_dir(folder); !r) return r;
    const std::string rel =
        unique_name(folder, std::to_string(e.template_id) + "-" + detail::file_stem_for(e.object.name), ".json");
    if (Result<void> r = write_object(dir / rel, e.object); !r) return r;
    m.objects.push_back({rel, e.template_id, e.source});
  }
  return write_database_manifest(file, m);
}

}  // namespace wbgrasp::io
