// wbgrasp: strict JSON input for the io formats, with messages that name the file, the JSON path
// and the bad value.
//
// parse_json reads one JSON document and rejects what nlohmann::json would let through silently:
// a key given twice in one object (nlohmann keeps the last one), and nesting deeper than
// max_json_depth. A number too large for a double (1e999) is reported with its JSON path.
// read_text_file reads a whole file. JsonField walks a parsed document for a format reader; its
// checks throw detail::InputFailure, which the reader catches at its public function and turns
// into an Error, so a reader is written as straight-line code and still returns values.
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "wbgrasp/base/messages.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"

namespace wbgrasp::io {

/// Deepest nesting of arrays and objects parse_json accepts.
inline constexpr std::size_t max_json_depth = 64;

namespace detail {

/// A bad input found by a JsonField check; `message` is the finished one-line message. Caught by
/// the io readers at their public functions: never escapes the library.
struct InputFailure {
  std::string message;
};

/// nlohmann SAX handler that builds the document and keeps the JSON path of the value being read,
/// for messages about duplicate keys and numbers out of range.
class StrictJsonBuilder {
 public:
  explicit StrictJsonBuilder(std::string_view source) : source_(source) {}

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool v) { return put(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
  bool number_float(Json::number_float_t v, const std::string&) { return put(Json(v)); }
  bool string(std::string& v) { return put(Json(std::move(v))); }
  bool binary(Json::binary_t& v) { return put(Json(std::move(v))); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    if (containers_.back()->contains(k)) {
      error_ = located(source_, key_path(frames_.back().path, k), "duplicate key");
      return false;
    }
    frames_.back().key = std::move(k);
    return true;
  }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception& ex) {
    if (ex.id == 406) {  // out_of_range.406: a number literal beyond the double range
      error_ = located(source_, next_path(), "must be a finite number, got " + last_token);
      return false;
    }
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while ..."
    const std::string what = ex.what();
    const std::string marker = "parse error at ";
    std::string detail;
    if (const auto at = what.find(marker); at != std::string::npos)
      detail = "invalid JSON at " + what.substr(at + marker.size());
    else if (const auto bracket = what.find("] "); bracket != std::string::npos)
      detail = "invalid JSON: " + what.substr(bracket + 2);
    else
      detail = "invalid JSON: " + what;
    error_ = located(source_, "", detail);
    return false;
  }

  Json& document() { return root_; }
  const std::optional<std::string>& error() const { return error_; }

 private:
  struct Frame {
    std::string path;       ///< JSON path of this container
    std::string key;        ///< the last key read (objects)
    std::size_t count = 0;  ///< elements read so far (arrays)
  };

  /// JSON path of the value about to be read.
  std::string next_path() const {
    if (frames_.empty()) return "";
    const Frame& f = frames_.back();
    return containers_.back()->is_array() ? index_path(f.path, f.count) : key_path(f.path, f.key);
  }
  Json* put_value(Json v) {
    if (containers_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& c = *containers_.back();
    Frame& f = frames_.back();
    if (c.is_array()) {
      ++f.count;
      c.push_back(std::move(v));
      return &c.back();
    }
    Json& slot = c[f.key];
    slot = std::move(v);
    return &slot;
  }
  bool put(Json v) {
    put_value(std::move(v));
    return true;
  }
  // A container's parent gets no new element while the container is open, so the pointer to it stays valid.
  bool open(Json v) {
    if (frames_.size() >= max_json_depth) {
      error_ = located(source_, next_path(),
                       "invalid JSON: nested deeper than " + std::to_string(max_json_depth) + " levels");
      return false;
    }
    std::string path = next_path();
    containers_.push_back(put_value(std::move(v)));
    frames_.push_back({std::move(path), {}, 0});
    return true;
  }
  bool close() {
    containers_.pop_back();
    frames_.pop_back();
    return true;
  }

  std::string source_;
  Json root_;
  std::vector<Json*> containers_;
  std::vector<Frame> frames_;
  std::optional<std::string> error_;
};

}  // namespace detail

/// Parses one JSON document strictly: nothing but white space after it, no key twice in one
/// object, every number within the double range, nesting at most max_json_depth deep.
/// @param text the document
/// @param source what to call it in messages (normally the file name)
/// @return the document, or an Error: "<source>: invalid JSON at line L, column C: <what>",
///   "<source>: <path>: duplicate key", "<source>: <path>: must be a finite number, got 1e999".
inline Result<Json> parse_json(std::string_view text, std::string_view source) {
  detail::StrictJsonBuilder builder(source);
  bool ok = false;
  try {
    ok = Json::sax_parse(text, &builder, Json::input_format_t::json, true, false);
  } catch (const nlohmann::json::exception& e) {  // not expected: the handler reports errors itself
    return Error{located(source, "", std::string("invalid JSON: ") + e.what())};
  }
  if (builder.error()) return Error{*builder.error()};
  if (!ok) return Error{located(source, "", "invalid JSON")};
  return std::move(builder.document());
}

/// Reads a whole file as bytes.
/// @return its contents, or an Error "<file>: cannot read: <reason>" (the file as given).
inline Result<std::string> read_text_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return Error{located(name, "", "cannot read: is a directory")};
  std::FILE* f = std::fopen(name.c_str(), "rb");
  if (f == nullptr)
    return Error{located(name, "", "cannot read: " + std::error_code(errno, std::generic_category()).message())};
  std::string text;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed)
    return Error{located(name, "", "cannot read: " + std::error_code(err, std::generic_category()).message())};
  return text;
}

/// A value inside a parsed JSON document, with its JSON path, for a format reader to check and
/// convert. Every check that fails throws detail::InputFailure with the finished message
/// "<source>: <path>: <problem>, got <value>". Holds a reference into the document.
class JsonField {
 public:
  JsonField(const Json& value, std::string_view source, std::string path = {})
      : value_(&value), source_(source), path_(std::move(path)) {}

  [[nodiscard]] const Json& json() const { return *value_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string_view source() const { return source_; }

  /// Throws InputFailure "<source>: <path>: <what>".
  [[noreturn]] void fail(std::string_view what) const { throw detail::InputFailure{located(source_, path_, what)}; }
  /// Throws InputFailure "<source>: <path>: must be <expected>, got <this value>".
  [[noreturn]] void fail_expected(std::string_view expected) const {
    fail("must be " + std::string(expected) + ", got " + describe(*value_));
  }

  /// Requires an object whose keys are all in `allowed`; the first other key (in file order)
  /// fails as "<path>.<key>: unknown key[ for <what>] (allowed: a, b, c)".
  void expect_object(std::initializer_list<std::string_view> allowed, std::string_view what = {}) const {
    if (!value_->is_object()) fail_expected("an object");
    for (const auto& [k, v] : value_->items()) {
      bool known = false;
      for (std::string_view a : allowed) known = known || k == a;
      if (known) continue;
      std::string msg = "unknown key";
      if (!what.empty()) msg += " for " + std::string(what);
      msg += " (allowed:";
      bool first = true;
      for (std::string_view a : allowed) {
        msg += first ? " " : ", ";
        msg += a;
        first = false;
      }
      msg += ")";
      throw detail::InputFailure{located(source_, key_path(path_, k), msg)};
    }
  }

  /// Member `key` of this object; fails as "<path>.<key>: missing required key".
  [[nodiscard]] JsonField required(std::string_view key) const {
    if (auto f = optional(key)) return *f;
    throw detail::InputFailure{located(source_, key_path(path_, key), "missing required key")};
  }
  /// Member `key` of this object, if present.
  [[nodiscard]] std::optional<JsonField> optional(std::string_view key) const {
    const auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return JsonField(*it, source_, key_path(path_, key));
  }

  /// The elements of this array; fails unless it is an array (of `size` elements when given),
  /// as "must be <what>, got <value>".
  [[nodiscard]] std::vector<JsonField> elements(std::string_view what = "an array",
                                                std::optional<std::size_t> size = std::nullopt) const {
    if (!value_->is_array() || (size && value_->size() != *size)) fail_expected(what);
    std::vector<JsonField> out;
    out.reserve(value_->size());
    for (std::size_t i = 0; i < value_->size(); ++i) out.emplace_back((*value_)[i], source_, index_path(path_, i));
    return out;
  }

  /// This number as a double (integers convert); fails unless it is a finite number.
  [[nodiscard]] double number() const {
    if (!value_->is_number()) fail_expected("a number");
    const double v = value_->get<double>();
    if (!std::isfinite(v)) fail_expected("a finite number");
    return v;
  }
  /// This number; fails unless it is finite and within [lo, hi] ("must be from lo to hi unit,
  /// got v").
  [[nodiscard]] double number(double lo, double hi, std::string_view unit) const {
    const double v = number();
    if (v < lo || v > hi)
      fail_expected("from " + format_number(lo) + " to " + format_number(hi) + " " + std::string(unit));
    return v;
  }
  /// This integer; fails unless it is an integer literal within [lo, hi] ("must be an integer
  /// from lo to hi, got 7.5"; 7.0 is a float and fails too).
  [[nodiscard]] std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    const std::string expected = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (value_->is_number_unsigned()) {
      const auto u = value_->get<std::uint64_t>();
      if (hi < 0 || u > static_cast<std::uint64_t>(hi) || static_cast<std::int64_t>(u) < lo) fail_expected(expected);
      return static_cast<std::int64_t>(u);
    }
    if (!value_->is_number_integer()) fail_expected(expected);
    const auto i = value_->get<std::int64_t>();
    if (i < lo || i > hi) fail_expected(expected);
    return i;
  }
  /// This string; fails unless it is a string.
  [[nodiscard]] std::string string() const {
    if (!value_->is_string()) fail_expected("a string");
    return value_->get<std::string>();
  }

 private:
  const Json* value_;
  std::string_view source_;
  std::string path_;
};

/// Parses the text of a document with `reader`, a function of the root JsonField that checks and
/// converts it by JsonField's throwing checks; `source` names the document in messages. Every
/// format's parse_* is this with its own reader.
template <class Reader>
[[nodiscard]] auto parse_document(std::string_view text, std::string_view source, Reader&& reader)
    -> Result<std::invoke_result_t<Reader&, const JsonField&>> {
  Result<Json> doc = parse_json(text, source);
  if (!doc) return doc.error();
  try {
    return reader(JsonField(doc.value(), source));
  } catch (const detail::InputFailure& f) {
    return Error{f.message};
  }
}

/// Reads a file and parses it with `reader` (parse_document); messages name the file.
template <class Reader>
[[nodiscard]] auto read_document(const std::filesystem::path& file, Reader&& reader)
    -> Result<std::invoke_result_t<Reader&, const JsonField&>> {
  Result<std::string> text = read_text_file(file);
  if (!text) return text.error();
  return parse_document(text.value(), file.string(), reader);
}

}  // namespace wbgrasp::io
