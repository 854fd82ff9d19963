// The pre-parse guards: bounded file reading and the linear XML scan that keeps TinyXML away from bad input.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "robot/model/model.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/xml_guard.h"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

void scan(const std::string& text, int max_depth = 100) { robot::checkXmlNesting(text, "t.xml", max_depth); }

std::string nested(int depth, const char* open = "<a>", const char* close = "</a>") {
  std::string s;
  for (int i = 0; i < depth; ++i) s += open;
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}

const std::string kOneLink = "<robot name=\"r\">\n<link name=\"a\"/>\n</robot>\n";

// a temporary directory, removed with everything in it
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "xml_guard_test.XXXXXX").string();
    REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

}  // namespace

TEST_CASE("xml guard accepts nesting up to the limit and refuses one level more", "[robot][xml]") {
  REQUIRE_NOTHROW(scan(nested(100)));
  REQUIRE_THROWS_WITH(scan(nested(101)), "t.xml:1: XML elements nested deeper than 100 levels");
  REQUIRE_THROWS_WITH(scan(nested(4), 3), "t.xml:1: XML elements nested deeper than 3 levels");
  // a self-closing element one level too deep counts too
  REQUIRE_THROWS_WITH(scan("<a><b><c/></b></a>", 2), "t.xml:1: XML elements nested deeper than 2 levels");
}

TEST_CASE("xml guard refuses a million nested elements without recursing", "[robot][xml]") {
  REQUIRE_THROWS_WITH(scan(nested(1000000)), "t.xml:1: XML elements nested deeper than 100 levels");
}

TEST_CASE("xml guard gives the line of the element that is nested too deep", "[robot][xml]") {
  REQUIRE_THROWS_WITH(scan("<a>\n<b>\r\n<c>\r<d>\n\n<e/></d></c></b></a>", 4),
                      "t.xml:6: XML elements nested deeper than 4 levels");
}

TEST_CASE("xml guard skips comments, CDATA, declarations, a DOCTYPE and quoted attribute values", "[robot][xml]") {
  const std::string deep = nested(200);
  const std::string text = "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!DOCTYPE robot [ ]>\n<!-- " + deep +
                           " -->\n<robot name=\"a > b &lt; " + deep + "\" other='x\"y'>" + "<![CDATA[" + deep +
                           "]]><link name=\"l\"/><?pi " + "?>text &#65; &#x42; &amp; &unknown;</robot>\n";
  REQUIRE_NOTHROW(scan(text, 2));
}

TEST_CASE("xml guard refuses NUL bytes and malformed UTF-8", "[robot][xml]") {
  REQUIRE_THROWS_WITH(scan(std::string("<a>\nx\0y</a>", 10)), "t.xml:2:2: XML error: NUL byte in the text");
  REQUIRE_THROWS_WITH(scan("<a>caf\xC3"), "t.xml:1:7: XML error: truncated UTF-8 sequence at the end of the text");
  REQUIRE_THROWS_WITH(scan("<a>\xC0\xAF</a>"), "t.xml:1:4: XML error: malformed UTF-8 sequence");
  REQUIRE_THROWS_WITH(scan("<a>\xED\xA0\x80</a>"), "t.xml:1:4: XML error: malformed UTF-8 sequence");
  REQUIRE_THROWS_WITH(scan("<a>\xFF</a>"), "t.xml:1:4: XML error: malformed UTF-8 sequence");
  REQUIRE_NOTHROW(scan("<a n=\"\xC3\xA9\">\xE2\x82\xAC \xF0\x9F\x98\x80</a>"));
}

TEST_CASE("xml guard refuses unterminated comments, CDATA sections, declarations and tags", "[robot][xml]") {
  REQUIRE_THROWS_WITH(scan("<a>\n<!-- never closed </a>"), "t.xml:2:1: XML error: unterminated comment");
  REQUIRE_THROWS_WITH(scan("<a><![CDATA[ x </a>"), "t.xml:1:4: XML error: unterminated CDATA section");
  REQUIRE_THROWS_WITH(scan("<?xml version=\"1.0\""), "t.xml:1:1: XML error: unterminated declaration");
  REQUIRE_THROWS_WITH(scan("<a b=\"1\""), Contains("unterminated tag <a"));
  REQUIRE_THROWS_WITH(scan("<a b=\"1>"), Contains("unterminated attribute value in tag <a"));
}

TEST_CASE("xml guard refuses malformed tags and attributes", "[robot][xml]") {
  REQUIRE_THROWS_WITH(scan("<a>< b/></a>"), "t.xml:1:4: XML error: malformed tag");
  REQUIRE_THROWS_WITH(scan("<a b=1/>"), Contains("attribute value in tag <a> is not quoted"));
  REQUIRE_THROWS_WITH(scan("<a b/>"), Contains("malformed attribute in tag <a"));
  REQUIRE_THROWS_WITH(scan("<a b=\"1\"c=\"2\"/>"), Contains("malformed tag <a"));
  REQUIRE_THROWS_WITH(scan("<a/ >"), Contains("malformed tag <a"));
  REQUIRE_THROWS_WITH(scan("<a></a></b>"), "t.xml:1:8: XML error: end tag </b> without a start tag");
  REQUIRE_THROWS_WITH(scan("<a></ a>"), Contains("malformed end tag"));
}

TEST_CASE("xml guard refuses malformed character references", "[robot][xml]") {
  for (const char* bad : {"&#;", "&#x;", "&#65", "&#x41 ;", "&#xZZ;", "&#0;", "&#x110000;", "&#xD800;",
                          "&#99999999999999999999;", "&#X41;"}) {
    CAPTURE(bad);
    REQUIRE_THROWS_WITH(scan(std::string("<a>") + bad + "</a>"), "t.xml:1:4: XML error: malformed character reference");
    REQUIRE_THROWS_WITH(scan(std::string("<a b=\"") + bad + "\"/>"), Contains("malformed character reference"));
  }
  REQUIRE_NOTHROW(scan("<a b=\"&#x10FFFF;&#9;\">&#1114111;</a>"));
}

TEST_CASE("xml guard refuses an element with more than 1000 attributes", "[robot][xml]") {
  std::string many = "<a";
  for (int i = 0; i < 1001; ++i) many += " a" + std::to_string(i) + "=\"1\"";
  REQUIRE_THROWS_WITH(scan(many + "/>"), "t.xml:1:1: XML error: element <a> has more than 1000 attributes");
  many.resize(many.rfind(' '));
  REQUIRE_NOTHROW(scan(many + "/>"));
}

TEST_CASE("xml guard refuses text outside the root element", "[robot][xml]") {
  // TinyXML would silently stop parsing at such text
  REQUIRE_THROWS_WITH(scan("<a/>\ntrailing"), "t.xml:2:1: XML error: text outside the root element");
  REQUIRE_THROWS_WITH(scan("junk<a/>"), "t.xml:1:1: XML error: text outside the root element");
  REQUIRE_NOTHROW(scan("  \n<a/>\n  <!-- after -->\n"));
}

TEST_CASE("xml guard refuses a DOCTYPE internal subset that TinyXML would cut short", "[robot][xml]") {
  // TinyXML ends <!DOCTYPE at the first '>' and would parse the rest of the subset as elements
  REQUIRE_THROWS_WITH(scan("<!DOCTYPE r [ <!ENTITY x \"y\"> " + nested(500) + " ]>\n<r/>"),
                      Contains("t.xml:1:1: XML error: <!DOCTYPE> internal subsets with markup declarations"));
}

TEST_CASE("robot file reader refuses a device without opening it for reading", "[robot][xml]") {
  REQUIRE_THROWS_WITH(robot::readRobotFile("/dev/null", 100), "/dev/null: is a character device, not a robot file");
}

TEST_CASE("robot file reader refuses a missing file, a directory and a FIFO, without blocking", "[robot][xml]") {
  TempDir dir;
  const std::string missing = (dir.path / "missing.urdf").string();
  REQUIRE_THROWS_WITH(robot::loadUrdfFile(missing), missing + ": no such file");
  REQUIRE_THROWS_WITH(robot::loadUrdfFile(dir.path.string()), dir.path.string() + ": is a directory, not a robot file");
  const std::string fifo = (dir.path / "pipe.urdf").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  REQUIRE_THROWS_WITH(robot::loadUrdfFile(fifo), fifo + ": is a FIFO, not a robot file");  // must not block
}

TEST_CASE("robot file reader refuses a file larger than the size limit", "[robot][xml]") {
  TempDir dir;
  const std::string path = dir.write("big.urdf", kOneLink);
  const auto size = std::to_string(fs::file_size(path));
  robot::UrdfLoadOptions options;
  options.max_bytes = 10;
  REQUIRE_THROWS_WITH(robot::loadUrdfFile(path, options),
                      path + ": file is " + size + " bytes, larger than the limit of 10 bytes");
  REQUIRE_THROWS_WITH(robot::loadUrdfString(kOneLink, "s", options),
                      "s: text is " + size + " bytes, larger than the limit of 10 bytes");
  REQUIRE(robot::loadUrdfFile(path).links().size() == 1);
}

TEST_CASE("xml guard refuses an '&' that starts no entity, which TinyXML would drop", "[robot][xml]") {
  CHECK_THROWS_WITH(scan("<robot name=\"r & co\">\n<link name=\"a\"/>\n</robot>\n"),
                    Contains("t.xml:1:") && Contains("'&' that starts no entity"));
  CHECK_THROWS_WITH(scan("<robot name=\"r\">\n<link name=\"a\"/>\nfish & chips\n</robot>\n"), Contains("t.xml:3:"));
  CHECK_NOTHROW(scan("<robot name=\"r &amp; co &lt;1&gt; &quot;q&quot; &apos;a&apos; &#38; &#x26;\"><link name=\"a\"/></robot>"));
  CHECK_NOTHROW(scan("<robot name=\"r\"><!-- fish & chips --><link name=\"a\"/><![CDATA[ & ]]></robot>"));
}

TEST_CASE("xml guard refuses an XML declaration anywhere but at the start of the file", "[robot][xml]") {
  CHECK_NOTHROW(scan("<?xml version=\"1.0\"?>\n" + kOneLink));
  CHECK_NOTHROW(scan("\xEF\xBB\xBF<?xml version=\"1.0\"?>\n" + kOneLink));
  CHECK_THROWS_WITH(scan("<?xml version=\"1.0\"?>\n<?xml version=\"1.0\"?>\n" + kOneLink),
                    Contains("t.xml:2:") && Contains("may only open the file"));
  CHECK_NOTHROW(scan("<?xml-stylesheet href=\"a\"?>\n" + kOneLink));  // another processing instruction
}
