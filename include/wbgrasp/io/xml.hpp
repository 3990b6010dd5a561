// wbgrasp: a small, strict XML reader (for URDF robots, io/robot_urdf.hpp), the project's own.
//
// It reads the XML a robot description uses and refuses the rest with a message, rather than
// guessing: elements, attributes (in single or double quotes), character data, comments, CDATA
// sections, an XML declaration at the very start (version 1.0 or 1.1, encoding UTF-8 if given),
// an optional UTF-8 byte order mark, and the references &lt; &gt; &amp; &quot; &apos; &#N; &#xH;.
// Refused: a DOCTYPE (and with it every other entity), processing instructions, "--" inside a
// comment, an end tag that does not match, an attribute given twice, text outside the root,
// control characters, invalid UTF-8, nesting deeper than max_xml_depth.
//
// Every element and attribute keeps the line it starts on, so that a format reader can say where
// a value is. Errors are one line: "<source>:<line>: <element>: <problem>, got <value>", e.g.
//
//   robot.urdf:12: <joint>: attribute given twice, got "name"
//   robot.urdf:40: end tag </link> does not match <joint> (opened at line 31)
#pragma once

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wbgrasp/io/json_input.hpp"  // read_text_file
#include "wbgrasp/io/json_text.hpp"   // json_string
#include "wbgrasp/io/result.hpp"

namespace wbgrasp::io {

/// Deepest nesting of elements parse_xml accepts.
inline constexpr std::size_t max_xml_depth = 256;

/// One attribute: its name, its value with references replaced, the line it starts on.
struct XmlAttribute {
  std::string name;
  std::string value;
  int line = 0;
};

/// One element: name, attributes in file order, child elements in file order, the character data
/// directly inside it (all pieces joined, references replaced), the line its start tag begins on.
struct XmlElement {
  std::string name;
  int line = 0;
  std::vector<XmlAttribute> attributes;
  std::vector<XmlElement> children;
  std::string text;

  /// The attribute called `n`, or nullptr.
  [[nodiscard]] const XmlAttribute* attribute(std::string_view n) const {
    for (const XmlAttribute& a : attributes)
      if (a.name == n) return &a;
    return nullptr;
  }
};

/// "<source>:<line>: <what>", on one line.
inline std::string xml_located(std::string_view source, int line, std::string_view what) {
  return located(std::string(source) + ":" + std::to_string(line), "", what);
}

/// Text with the five characters XML reserves (< > & " ') written as references, for attribute
/// values and character data.
inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace detail {

class XmlParser {
 public:
  XmlParser(std::string_view text, std::string_view source) : s_(text), source_(source) {
    for (std::size_t k = 0; k < s_.size(); ++k)
      if (s_[k] == '\n') newlines_.push_back(k);
  }

  Result<XmlElement> parse() {
    try {
      return document();
    } catch (const InputFailure& f) {
      return Error{f.message};
    }
  }

 private:
  // ---- positions and failures

  int line_at(std::size_t pos) const {
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), pos) - newlines_.begin());
  }
  [[noreturn]] void fail_at(std::size_t pos, std::string_view what) const {
    throw InputFailure{xml_located(source_, line_at(pos), what)};
  }
  [[noreturn]] void fail_here(std::string_view what) const { fail_at(i_, what); }
  static std::string tag(std::string_view name) { return "<" + std::string(name) + ">"; }
  /// The next few characters, for "got ..." (cut at a line end).
  std::string next_text(std::size_t pos) const {
    std::string t(s_.substr(pos, 20));
    if (const auto nl = t.find_first_of("\r\n"); nl != std::string::npos) t.resize(nl);
    return t.empty() ? std::string("the end of the file") : json_string(t);
  }

  bool at_end() const { return i_ >= s_.size(); }
  bool starts(std::string_view t) const { return s_.substr(i_, t.size()) == t; }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (!at_end() && is_space(s_[i_])) ++i_;
  }
  static bool name_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' ||
           static_cast<unsigned char>(c) >= 0x80;
  }
  static bool name_char(char c) { return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

  std::string name(std::string_view what) {
    if (at_end() || !name_start(s_[i_])) fail_here("expected " + std::string(what) + ", got " + next_text(i_));
    const std::size_t b = i_;
    while (!at_end() && name_char(s_[i_])) ++i_;
    return std::string(s_.substr(b, i_ - b));
  }

  /// Checks the characters of the whole document once: valid UTF-8, no control characters.
  void check_characters() const {
    if (!is_valid_utf8(s_)) {
      std::size_t lo = 0;  // the first line that is not valid UTF-8
      for (std::size_t k = 0; k <= s_.size(); ++k)
        if (k == s_.size() || s_[k] == '\n') {
          if (!is_valid_utf8(s_.substr(lo, k - lo))) fail_at(lo, "the text is not valid UTF-8");
          lo = k + 1;
        }
      fail_at(0, "the text is not valid UTF-8");
    }
    for (std::size_t k = 0; k < s_.size(); ++k) {
      const auto c = static_cast<unsigned char>(s_[k]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
        char buf[8];
        std::snprintf(buf, sizeof buf, "0x%02X", c);
        fail_at(k, std::string("control characters are not allowed in XML, got ") + buf);
      }
    }
  }

  // ---- references

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  /// At '&': appends what the reference stands for and moves past its ';'.
  void reference(std::string& out) {
    const std::size_t b = i_;
    const std::size_t semi = s_.find(';', b);
    if (semi == std::string_view::npos || semi - b > 12)
      fail_at(b, "'&' must start a reference such as &amp; (write a literal & as &amp;), got " + next_text(b));
    const std::string_view ref = s_.substr(b + 1, semi - b - 1);
    const std::string got = json_string(s_.substr(b, semi - b + 1));
    if (ref == "lt")
      out += '<';
    else if (ref == "gt")
      out += '>';
    else if (ref == "amp")
      out += '&';
    else if (ref == "quot")
      out += '"';
    else if (ref == "apos")
      out += '\'';
    else if (!ref.empty() && ref[0] == '#') {
      const bool hex = ref.size() > 1 && ref[1] == 'x';
      const std::string_view digits = ref.substr(hex ? 2 : 1);
      std::uint32_t cp = 0;
      bool ok = !digits.empty() && digits.size() <= 8;
      for (char c : digits) {
        int d = -1;
        if (c >= '0' && c <= '9')
          d = c - '0';
        else if (hex && c >= 'a' && c <= 'f')
          d = c - 'a' + 10;
        else if (hex && c >= 'A' && c <= 'F')
          d = c - 'A' + 10;
        if (d < 0)
          ok = false;
        else
          cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
        if (cp > 0x10FFFF) ok = false;
      }
      const bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
                           (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
      if (!ok || !allowed) fail_at(b, "character reference must name a character XML allows, got " + got);
      append_utf8(out, cp);
    } else {
      fail_at(b, "unknown entity (only &lt; &gt; &amp; &quot; &apos; and &#N; are known), got " + got);
    }
    i_ = semi + 1;
  }

  // ---- markup

  /// Attributes up to '>' or '/>' (not consumed), for element `el` (or the XML declaration).
  std::vector<XmlAttribute> attributes(std::string_view el) {
    std::vector<XmlAttribute> out;
    for (;;) {
      const std::size_t before = i_;
      skip_space();
      if (at_end()) fail_here("unclosed start tag " + tag(el) + " at the end of the file");
      if (s_[i_] == '>' || s_[i_] == '/' || s_[i_] == '?') return out;
      if (i_ == before)
        fail_here(tag(el) + ": expected white space, '>' or '/>' after the attribute, got " + next_text(i_));
      XmlAttribute a;
      a.line = line_at(i_);
      const std::size_t at = i_;
      a.name = name("an attribute name or '>'");
      for (const XmlAttribute& o : out)
        if (o.name == a.name) fail_at(at, tag(el) + ": attribute given twice, got " + json_string(a.name));
      skip_space();
      if (at_end() || s_[i_] != '=')
        fail_here(tag(el) + ": attribute " + a.name + ": expected '=', got " + next_text(i_));
      ++i_;
      skip_space();
      if (at_end() || (s_[i_] != '"' && s_[i_] != '\''))
        fail_here(tag(el) + ": attribute " + a.name + ": the value must be in quotes, got " + next_text(i_));
      const char q = s_[i_++];
      for (;;) {
        if (at_end()) fail_at(at, tag(el) + ": attribute " + a.name + ": the value's closing quote is missing");
        const char c = s_[i_];
        if (c == q) break;
        if (c == '<') fail_here(tag(el) + ": attribute " + a.name + ": '<' must be written &lt; in a value");
        if (c == '&') {
          reference(a.value);
          continue;
        }
        // attribute-value normalisation: white space characters become spaces
        a.value += (c == '\t' || c == '\n' || c == '\r') ? ' ' : c;
        ++i_;
      }
      ++i_;
      out.push_back(std::move(a));
    }
  }

  /// At "<!--": skips the comment.
  void comment() {
    const std::size_t b = i_;
    const std::size_t end = s_.find("--", b + 4);
    if (end == std::string_view::npos) fail_at(b, "unclosed comment <!-- at the end of the file");
    if (end + 2 >= s_.size() || s_[end + 2] != '>') fail_at(end, "\"--\" is not allowed inside a comment");
    i_ = end + 3;
  }

  /// Comments, white space and refusals between the declaration, the root and the end.
  void misc(bool after_root) {
    for (;;) {
      skip_space();
      if (at_end()) return;
      if (starts("<!--")) {
        comment();
      } else if (starts("<!DOCTYPE")) {
        fail_here("a DOCTYPE is not supported (URDF needs none)");
      } else if (starts("<?xml") && (i_ + 5 >= s_.size() || !name_char(s_[i_ + 5]))) {
        fail_here("the XML declaration <?xml ...?> must be at the very start of the file");
      } else if (starts("<?")) {
        fail_here("processing instructions are not supported, got " + next_text(i_));
      } else if (s_[i_] == '<' && !after_root) {
        return;
      } else if (after_root && s_[i_] == '<') {
        fail_here("only one root element is allowed, got " + next_text(i_));
      } else {
        fail_here(std::string(after_root ? "text after" : "text before") + " the root element, got " + next_text(i_));
      }
    }
  }

  void declaration() {
    if (!starts("<?xml") || (i_ + 5 < s_.size() && name_char(s_[i_ + 5]))) return;
    const std::size_t b = i_;
    i_ += 5;
    const std::vector<XmlAttribute> attrs = attributes("?xml");
    if (!starts("?>")) fail_here("<?xml: the declaration must end with \"?>\", got " + next_text(i_));
    i_ += 2;
    for (std::size_t k = 0; k < attrs.size(); ++k) {
      const XmlAttribute& a = attrs[k];
      if (a.name == "version") {
        if (k != 0 || (a.value != "1.0" && a.value != "1.1"))
          fail_at(b, "<?xml: version must come first and be \"1.0\" or \"1.1\", got " + json_string(a.value));
      } else if (a.name == "encoding") {
        std::string e = a.value;
        for (char& c : e) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (e != "UTF-8" && e != "UTF8")
          fail_at(b, "<?xml: encoding must be UTF-8 (the only one supported), got " + json_string(a.value));
      } else if (a.name == "standalone") {
        if (a.value != "yes" && a.value != "no")
          fail_at(b, "<?xml: standalone must be \"yes\" or \"no\", got " + json_string(a.value));
      } else {
        fail_at(b, "<?xml: unknown attribute (allowed: version, encoding, standalone), got " + json_string(a.name));
      }
    }
    if (attrs.empty() || attrs[0].name != "version") fail_at(b, "<?xml: version is required");
  }

  XmlElement document() {
    check_characters();
    if (starts("\xEF\xBB\xBF")) i_ += 3;
    declaration();
    misc(false);
    if (at_end()) fail_here("no root element: the file holds no XML element");
    XmlElement root = element_tree();
    misc(true);
    return root;
  }

  /// At '<' of the root's start tag: the whole tree, read without recursion.
  XmlElement element_tree() {
    std::vector<XmlElement> open;     // the elements whose end tag is still to come, outermost first
    auto start_tag = [&]() -> bool {  // at '<' + name start; returns true if the element stays open
      XmlElement e;
      e.line = line_at(i_);
      ++i_;
      e.name = name("an element name");
      e.attributes = attributes(e.name);
      if (starts("/>")) {
        i_ += 2;
        if (open.empty()) {
          open.push_back(std::move(e));
          return false;
        }
        open.back().children.push_back(std::move(e));
        return true;
      }
      if (s_[i_] != '>') fail_here(tag(e.name) + ": expected '>' or '/>', got " + next_text(i_));
      ++i_;
      if (open.size() >= max_xml_depth)
        fail_at(i_ - 1, tag(e.name) + ": elements nested deeper than " + std::to_string(max_xml_depth) + " levels");
      open.push_back(std::move(e));
      return true;
    };
    if (!start_tag()) return std::move(open.back());  // an empty root <robot/>
    for (;;) {
      if (at_end()) {
        const XmlElement& e = open.back();
        fail_here("element " + tag(e.name) + " (opened at line " + std::to_string(e.line) +
                  ") is not closed at the end of the file");
      }
      const char c = s_[i_];
      if (c == '<') {
        if (starts("</")) {
          const std::size_t b = i_;
          i_ += 2;
          const std::string n = name("an element name after \"</\"");
          skip_space();
          if (at_end() || s_[i_] != '>') fail_here("end tag </" + n + ">: expected '>', got " + next_text(i_));
          ++i_;
          if (n != open.back().name)
            fail_at(b, "end tag </" + n + "> does not match " + tag(open.back().name) + " (opened at line " +
                           std::to_string(open.back().line) + ")");
          XmlElement done = std::move(open.back());
          open.pop_back();
          if (open.empty()) return done;
          open.back().children.push_back(std::move(done));
        } else if (starts("<!--")) {
          comment();
        } else if (starts("<![CDATA[")) {
          const std::size_t end = s_.find("]]>", i_ + 9);
          if (end == std::string_view::npos) fail_here("unclosed CDATA section at the end of the file");
          open.back().text += s_.substr(i_ + 9, end - i_ - 9);
          i_ = end + 3;
        } else if (starts("<!DOCTYPE")) {
          fail_here("a DOCTYPE is not supported (URDF needs none)");
        } else if (starts("<?")) {
          fail_here("processing instructions are not supported, got " + next_text(i_));
        } else if (starts("<!")) {
          fail_here("unsupported markup, got " + next_text(i_));
        } else if (i_ + 1 < s_.size() && name_start(s_[i_ + 1])) {
          (void)start_tag();
        } else {
          fail_here("'<' must start a tag (write a literal < as &lt;), got " + next_text(i_));
        }
      } else if (c == '&') {
        reference(open.back().text);
      } else {
        if (starts("]]>")) fail_here("\"]]>\" is not allowed in text (write > as &gt;)");
        open.back().text += c == '\r' ? '\n' : c;
        if (c == '\r' && i_ + 1 < s_.size() && s_[i_ + 1] == '\n') ++i_;
        ++i_;
      }
    }
  }

  std::string_view s_;
  std::string_view source_;
  std::size_t i_ = 0;
  std::vector<std::size_t> newlines_;  // offsets of the '\n's, for line_at
};

}  // namespace detail

/// Parses one XML document (the subset above).
/// @param source what to call the text in messages (normally the file name)
/// @return the root element, or an Error "<source>:<line>: <problem>".
inline Result<XmlElement> parse_xml(std::string_view text, std::string_view source) {
  return detail::XmlParser(text, source).parse();
}

/// Reads and parses an XML file; messages name the file as given.
inline Result<XmlElement> read_xml(const std::filesystem::path& file) {
  Result<std::string> text = read_text_file(file);
  if (!text) return text.error();
  return parse_xml(text.value(), file.string());
}

}  // namespace wbgrasp::io
