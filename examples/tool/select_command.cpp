// wbgrasp select: pick a template grasp for an object (thesis ch. 5).
//
//   wbgrasp select OBJECT.json [--database FILE] [--scaling S] [--json]
//
// Reads the object and the template database (default: the shipped examples/data/database.json,
// seven templates and 21 example objects), ranks the templates by the nearest of their objects'
// feature vectors (5.2, in three rotations), and prints every template in order with its squared
// distance and the nearest database object (with its source and rotation), then the nearest
// objects, then the choice: the first template. --scaling overrides the database's feature
// scaling (raw, log, standardised, log_standardised; selection/features.hpp). Both files are read
// before anything is printed; a bad one exits 2 with its one line on stderr. Nothing is written.
//
// --json fields: file, name, database, database_name, scaling, features (the eight, by name, SI),
// scaled_features (as compared), selected_template, selected_template_name, templates (rank,
// template, name, squared_distance, nearest_object, nearest_source, rotation_deg), nearest_objects
// (rank, name, template, source, rotation_deg, squared_distance; all of the database's objects).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/selection/database.hpp"

namespace wbgrasp::tool {

namespace {

using io::Json;

/// Nearest objects the text output lists (--json lists all).
constexpr std::size_t text_nearest_objects = 10;

struct SelectOptions {
  std::string object;
  std::string database;
  std::string scaling;  // empty: the database's
  bool json = false;
};

std::string template_name(const TemplateDatabase& db, int id) {
  const GraspSequence* t = db.find_template(id);
  return t != nullptr ? t->name : std::string();
}

std::string rotation_text(Rotation r) { return std::string(name_of(r)) + " deg"; }

/// A number padded to `width` characters on the left.
std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}
std::string left(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

Json select_json(const SelectOptions& opt, const ObjectModel& m, const TemplateDatabase& db, const TemplateRanking& r) {
  Json j;
  j["file"] = opt.object;
  j["name"] = m.name;
  j["database"] = opt.database;
  j["database_name"] = db.name();
  j["scaling"] = std::string(name_of(db.scaling()));
  Json f = Json::object();
  for (Feature k : all_features) f[std::string(name_of(k))] = r.features[static_cast<int>(k)];
  j["features"] = f;
  Json scaled = Json::array();
  for (int i = 0; i < static_cast<int>(feature_count); ++i) scaled.push_back(r.scaled[i]);
  j["scaled_features"] = scaled;
  if (r.selected()) {
    j["selected_template"] = *r.selected();
    j["selected_template_name"] = template_name(db, *r.selected());
  } else {
    j["selected_template"] = nullptr;
    j["selected_template_name"] = nullptr;
  }
  Json templates = Json::array();
  for (std::size_t i = 0; i < r.templates.size(); ++i) {
    const RankedTemplate& t = r.templates[i];
    templates.push_back({{"rank", i + 1},
                         {"template", t.template_id},
                         {"name", template_name(db, t.template_id)},
                         {"squared_distance", t.squared_distance},
                         {"nearest_object", t.entry_name},
                         {"nearest_source", std::string(name_of(t.entry_source))},
                         {"rotation_deg", degrees(t.rotation)}});
  }
  j["templates"] = templates;
  Json entries = Json::array();
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    const RankedEntry& e = r.entries[i];
    entries.push_back({{"rank", i + 1},
                       {"name", e.name},
                       {"template", e.template_id},
                       {"source", std::string(name_of(e.source))},
                       {"rotation_deg", degrees(e.rotation)},
                       {"squared_distance", e.squared_distance}});
  }
  j["nearest_objects"] = entries;
  return j;
}

void print_select_text(const SelectOptions& opt, const ObjectModel& m, const TemplateDatabase& db,
                       const TemplateRanking& r) {
  const FeatureVector& f = r.features;
  std::cout << m.name << "  (" << opt.object << ")\n"
            << "  features   mass " << num(f[0]) << " kg, size (" << num(f[1]) << ", " << num(f[2]) << ", " << num(f[3])
            << ") m, inertia (" << num(f[4]) << ", " << num(f[5]) << ", " << num(f[6]) << ") kg m^2, z axis "
            << (f[7] == 1.0 ? "vertical" : "horizontal") << "\n"
            << "  database   " << opt.database << ": " << (db.name().empty() ? "" : db.name() + ", ")
            << db.templates().size() << " templates, " << db.entries().size() << " objects (" << db.vector_count()
            << " feature vectors), scaling " << name_of(db.scaling()) << "\n"
            << "  rank  template              squared distance  nearest object (source, rotation)\n";
  for (std::size_t i = 0; i < r.templates.size(); ++i) {
    const RankedTemplate& t = r.templates[i];
    std::cout << "  " << padded(std::to_string(i + 1), 4) << "  "
              << left(std::to_string(t.template_id) + " " + template_name(db, t.template_id), 20) << "  "
              << padded(num(t.squared_distance), 16) << "  " << t.entry_name << " (" << name_of(t.entry_source) << ", "
              << rotation_text(t.rotation) << ")\n";
  }
  const std::size_t shown = std::min(text_nearest_objects, r.entries.size());
  std::cout << "  nearest objects (" << shown << " of " << r.entries.size() << ")\n";
  for (std::size_t i = 0; i < shown; ++i) {
    const RankedEntry& e = r.entries[i];
    std::cout << "  " << padded(std::to_string(i + 1), 4) << "  " << left(e.name, 20) << "  template " << e.template_id
              << "  " << left(std::string(name_of(e.source)), 8) << "  " << left(rotation_text(e.rotation), 7) << "  "
              << num(e.squared_distance) << "\n";
  }
  if (r.selected())
    std::cout << "  selected   template " << *r.selected() << " (" << template_name(db, *r.selected()) << ")\n";
  else
    std::cout << "  selected   none: the database has no templates\n";
}

int run_select(const SelectOptions& opt) {
  std::optional<FeatureScaling> scaling;
  if (!opt.scaling.empty()) {
    scaling = feature_scaling_from_name(opt.scaling);
    if (!scaling) {
      report("--scaling: must be raw, log, standardised or log_standardised, got " + io::json_string(opt.scaling));
      return exit_bad_input;
    }
  }
  const std::optional<ObjectModel> m = read_or_report(io::read_object(opt.object));
  if (!m) return exit_bad_input;
  std::optional<TemplateDatabase> db = read_or_report(io::read_database(opt.database));
  if (!db) return exit_bad_input;
  if (scaling) db->set_scaling(*scaling);
  io::Result<TemplateRanking> ranked = db->rank(*m);
  if (!ranked) {  // the object was read, so only features that overflow get here; name the file
    std::string message = ranked.error().message;
    if (const std::string prefix = m->name + ": "; message.starts_with(prefix)) message.erase(0, prefix.size());
    report(opt.object + ": " + message);
    return exit_bad_input;
  }
  const TemplateRanking& r = ranked.value();
  if (opt.json)
    std::cout << select_json(opt, *m, *db, r).dump(2) << "\n";
  else
    print_select_text(opt, *m, *db, r);
  return finish_output();
}

}  // namespace

void add_select_command(CLI::App& app, std::function<int()>& action) {
  auto opt = std::make_shared<SelectOptions>();
  opt->database = data_file("database.json");
  CLI::App* cmd = app.add_subcommand(
      "select",
      "Pick a template grasp for an object (thesis ch. 5): rank the database's templates by the nearest of their "
      "objects' feature vectors, each in three rotations; print every template in order, with its nearest object");
  cmd->add_option("object", opt->object, "Object file (.json)")->required()->type_name("OBJECT.json");
  cmd->add_option("--database", opt->database, "Template database file")->capture_default_str()->type_name("FILE");
  cmd->add_option("--scaling", opt->scaling,
                  "Feature scaling instead of the database's: raw, log, standardised, log_standardised")
      ->type_name("S");
  cmd->add_flag("--json", opt->json,
                "Print a JSON document: features, every template ranked with its distance and nearest object, and "
                "the nearest objects");
  cmd->callback([opt, &action] { action = [opt] { return run_select(*opt); }; });
}

}  // namespace wbgrasp::tool
