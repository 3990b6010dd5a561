#include "wbgrasp/io/xml.hpp"

#include <doctest/doctest.h>

#include <random>
#include <string>

namespace io_xml_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

std::string error_of(const std::string& text) {
  const io::Result<io::XmlElement> r = io::parse_xml(text, "t.xml");
  return r ? std::string("(parsed)") : r.error().message;
}

}  // namespace

TEST_CASE("parse_xml: elements, attributes, text, comments, declaration, references and lines") {
  const std::string text =
      "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"utf-8\" standalone=\"yes\"?>\n"
      "<!-- a comment -->\n"
      "<robot name=\"r &amp; d\">\n"
      "  <link name='a&lt;b&gt;' note=\"&quot;q&quot; &apos;x&apos; &#65;&#x42;&#xe9;\"/>\n"
      "  <joint\n"
      "     name=\"j\"\n"
      "     type=\"fixed\">text &#38; more<![CDATA[<raw>]]><!-- inside --></joint>\n"
      "</robot>\n"
      "<!-- after -->\n";
  const io::Result<io::XmlElement> r = io::parse_xml(text, "t.xml");
  REQUIRE_MESSAGE(r.ok(), r.error().message);
  const io::XmlElement& robot = r.value();
  CHECK(robot.name == "robot");
  CHECK(robot.line == 3);
  REQUIRE(robot.attribute("name") != nullptr);
  CHECK(robot.attribute("name")->value == "r & d");
  CHECK(robot.attribute("nope") == nullptr);
  REQUIRE(robot.children.size() == 2);
  const io::XmlElement& link = robot.children[0];
  CHECK(link.name == "link");
  CHECK(link.line == 4);
  CHECK(link.attribute("name")->value == "a<b>");
  CHECK(link.attribute("note")->value == "\"q\" 'x' AB\xC3\xA9");
  CHECK(link.children.empty());
  const io::XmlElement& joint = robot.children[1];
  CHECK(joint.line == 5);
  CHECK(joint.attributes[0].line == 6);
  CHECK(joint.attributes[1].line == 7);
  CHECK(joint.text == "text & more<raw>");
}

TEST_CASE("parse_xml: white space in attribute values becomes spaces, CR LF becomes LF in text") {
  const io::Result<io::XmlElement> r = io::parse_xml("<a v=\"1\t2\n3\">x\r\ny\rz</a>", "t.xml");
  REQUIRE(r.ok());
  CHECK(r.value().attribute("v")->value == "1 2 3");
  CHECK(r.value().text == "x\ny\nz");
}

TEST_CASE("parse_xml: errors name the file, the line, the element and the value") {
  CHECK(error_of("<a>\n<b>\n</c>\n</a>") == "t.xml:3: end tag </c> does not match <b> (opened at line 2)");
  CHECK(error_of("<a>\n  <b>") == "t.xml:2: element <b> (opened at line 2) is not closed at the end of the file");
  CHECK(error_of("<a x=\"1\"\n x=\"2\"/>") == "t.xml:2: <a>: attribute given twice, got \"x\"");
  CHECK(error_of("<a x=1/>") == "t.xml:1: <a>: attribute x: the value must be in quotes, got \"1/>\"");
  CHECK(error_of("<a x=\"&foo;\"/>") ==
        "t.xml:1: unknown entity (only &lt; &gt; &amp; &quot; &apos; and &#N; are known), got \"&foo;\"");
  CHECK(error_of("<a>&#0;</a>") == "t.xml:1: character reference must name a character XML allows, got \"&#0;\"");
  CHECK(error_of("<a>&#x110000;</a>") ==
        "t.xml:1: character reference must name a character XML allows, got \"&#x110000;\"");
  CHECK(error_of("<a>AT&T</a>").find("'&' must start a reference") != std::string::npos);
  CHECK(error_of("<!DOCTYPE a [<!ENTITY e \"x\">]>\n<a>&e;</a>") ==
        "t.xml:1: a DOCTYPE is not supported (URDF needs none)");
  CHECK(error_of("<a><!DOCTYPE b></a>") == "t.xml:1: a DOCTYPE is not supported (URDF needs none)");
  CHECK(error_of("<?xml-stylesheet href=\"s\"?><a/>") ==
        "t.xml:1: processing instructions are not supported, got \"<?xml-stylesheet hre\"");
  CHECK(error_of("\n<?xml version=\"1.0\"?><a/>") ==
        "t.xml:2: the XML declaration <?xml ...?> must be at the very start of the file");
  CHECK(error_of("<?xml version=\"1.0\" encoding=\"latin1\"?><a/>") ==
        "t.xml:1: <?xml: encoding must be UTF-8 (the only one supported), got \"latin1\"");
  CHECK(error_of("<?xml version=\"2.0\"?><a/>") ==
        "t.xml:1: <?xml: version must come first and be \"1.0\" or \"1.1\", got \"2.0\"");
  CHECK(error_of("<a><!-- x -- y --></a>") == "t.xml:1: \"--\" is not allowed inside a comment");
  CHECK(error_of("<a/>\n<b/>") == "t.xml:2: only one root element is allowed, got \"<b/>\"");
  CHECK(error_of("hello <a/>") == "t.xml:1: text before the root element, got \"hello <a/>\"");
  CHECK(error_of("<a/> tail") == "t.xml:1: text after the root element, got \"tail\"");
  CHECK(error_of("") == "t.xml:1: no root element: the file holds no XML element");
  CHECK(error_of("<a x=\"<\"/>") == "t.xml:1: <a>: attribute x: '<' must be written &lt; in a value");
  CHECK(error_of("<a>\x01</a>") == "t.xml:1: control characters are not allowed in XML, got 0x01");
  CHECK(error_of("<a>\n\xFF</a>") == "t.xml:2: the text is not valid UTF-8");
  CHECK(error_of("<a><![CDATA[x</a>") == "t.xml:1: unclosed CDATA section at the end of the file");
  CHECK(error_of("<a>x ]]> y</a>") == "t.xml:1: \"]]>\" is not allowed in text (write > as &gt;)");
  CHECK(error_of("<a>< b/></a>") == "t.xml:1: '<' must start a tag (write a literal < as &lt;), got \"< b/></a>\"");
  CHECK(error_of("<a b=\"1\"c=\"2\"/>") ==
        "t.xml:1: <a>: expected white space, '>' or '/>' after the attribute, got \"c=\\\"2\\\"/>\"");
}

TEST_CASE("parse_xml: deep nesting is refused, not a crash; random damage gives an error or a tree") {
  std::string deep;
  for (int i = 0; i < 300; ++i) deep += "<a>";
  CHECK(error_of(deep).find("nested deeper than 256 levels") != std::string::npos);
  std::string ok;
  for (int i = 0; i < 200; ++i) ok += "<a>";
  for (int i = 0; i < 200; ++i) ok += "</a>";
  CHECK(io::parse_xml(ok, "t.xml").ok());

  const std::string base =
      "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\"><inertial><mass "
      "value=\"1\"/></inertial></link>\n"
      "  <!-- c -->\n  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n";
  REQUIRE(io::parse_xml(base, "t.xml").ok());
  std::mt19937 rng(7);
  const std::string alphabet = "<>/=\"'&;!-?[] \nax#";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0:
          t.erase(at, 1);
          break;
        case 1:
          t.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          t[at] = alphabet[rng() % alphabet.size()];
      }
    }
    const io::Result<io::XmlElement> r = io::parse_xml(t, "t.xml");
    if (!r) {
      const std::string& m = r.error().message;
      CHECK(m.rfind("t.xml:", 0) == 0);
      CHECK(m.find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("xml_escape: the reserved characters round-trip through an attribute") {
  const std::string v = "a<b>&\"c\"'d'";
  const io::Result<io::XmlElement> r = io::parse_xml("<x v=\"" + io::xml_escape(v) + "\"/>", "t.xml");
  REQUIRE(r.ok());
  CHECK(r.value().attribute("v")->value == v);
}

}  // namespace io_xml_test
