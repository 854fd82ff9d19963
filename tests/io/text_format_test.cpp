// The one number and string formatter: shortest round-trip doubles, JSON string literals, XML escapes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "io/located_error.h"
#include "io/text_format.h"

TEST_CASE("shortest doubles read back exactly and name zero, NaN and the infinities", "[io][text]") {
  CHECK(io::formatShortest(1.7) == "1.7");
  CHECK(io::formatShortest(M_PI / 2) == "1.5707963267948966");
  CHECK(io::formatShortest(1e-9) == "1e-09");
  CHECK(io::formatShortest(0.0) == "0");
  CHECK(io::formatShortest(-0.0) == "0");
  CHECK(io::formatShortest(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(io::formatShortest(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(io::formatShortest(-std::numeric_limits<double>::infinity()) == "-inf");
  for (const double v : {0.1, 1.0 / 3.0, -2.2250738585072014e-308, 1.7976931348623157e308, 5e-324}) {
    const std::string text = io::formatShortest(v);
    CHECK(text.size() <= io::kMaxShortestChars);
    CHECK(std::strtod(text.c_str(), nullptr) == v);
  }
}

TEST_CASE("JSON strings escape quotes, backslashes and control characters and keep UTF-8", "[io][text]") {
  std::string out = "x=";
  io::appendJsonString(out, "a\"b\\c\nd\te\r\x01 \xc3\xa9");
  CHECK(out == "x=\"a\\\"b\\\\c\\nd\\te\\r\\u0001 \xc3\xa9\"");
  // the worst case fits the room it is given
  const std::string controls(5, '\x1f');
  std::string worst;
  io::appendJsonString(worst, controls);
  CHECK(worst.size() == io::maxJsonStringChars(controls.size()));
}

TEST_CASE("XML escapes write the five reserved characters as entities", "[io][text]") {
  CHECK(io::escapeXml("a<b>&\"c\"'d'") == "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  CHECK(io::escapeXml("plain") == "plain");
}

TEST_CASE("a located error holds its place as fields and formats it once", "[io][error]") {
  const io::LocatedError e(io::Location{"scene.yaml", 4, 3, "timestep"}, "must be positive");
  CHECK(std::string(e.what()) == "scene.yaml:4:3: timestep: must be positive");
  CHECK(e.location().file == "scene.yaml");
  CHECK(e.location().line == 4);
  CHECK(e.location().column == 3);
  CHECK(e.location().element == "timestep");
  CHECK(e.message() == "must be positive");
  CHECK(io::formatLocated({"robot.urdf", 7, 0, ""}, "bad") == "robot.urdf:7: bad");
  CHECK(io::formatLocated({"robot.urdf", 0, 0, ""}, "bad") == "robot.urdf: bad");
  CHECK(io::formatLocated({"", 0, 0, ""}, "bad") == "bad");
}
