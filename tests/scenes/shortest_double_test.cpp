#include "scenes/shortest_double.h"

#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

// the text, or "overrun" if anything past the room the function may use was touched
std::string shortest(double v) {
  char buf[scenes::kShortestDoubleBuffer + 8];
  std::memset(buf, '#', sizeof buf);
  const char* end = scenes::writeShortest(v, buf);
  for (std::size_t i = scenes::kShortestDoubleBuffer; i < sizeof buf; ++i)
    if (buf[i] != '#') return "overrun";
  if (end - buf > scenes::kShortestDoubleMaxChars) return "too long";
  return std::string(buf, static_cast<std::size_t>(end - buf));
}

std::string reference(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

double fromBits(std::uint64_t bits) {
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// the first value whose text differs from std::to_chars's, as "ours vs reference (bits)", or "" if none
std::string firstMismatch(const std::vector<double>& values) {
  for (const double v : values) {
    const std::string a = shortest(v), b = reference(v);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    if (a != b) return a + " vs " + b + " (bits " + std::to_string(bits) + ")";
  }
  return "";
}

}  // namespace

TEST_CASE("shortest double text matches std::to_chars on values a pose log holds", "[scenes][log]") {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), metres(-5.0, 5.0);
  std::vector<double> values;
  for (int i = 0; i < 300000; ++i) {
    values.push_back(unit(rng));
    values.push_back(metres(rng));
    values.push_back(unit(rng) * 1e-3);
  }
  CHECK(firstMismatch(values) == "");
}

TEST_CASE("shortest double text matches std::to_chars over every binary exponent", "[scenes][log]") {
  // random bit patterns, so that each of the 2046 exponents of normal doubles and both signs come up often
  std::mt19937_64 rng(7);
  std::vector<double> values;
  for (int i = 0; i < 600000; ++i) {
    const double v = fromBits(rng());
    if (std::isfinite(v)) values.push_back(v);
  }
  // and dense over the fast path's range, 1e-6 to 2^53
  std::uniform_int_distribution<std::uint64_t> fraction(0, (std::uint64_t{1} << 52) - 1);
  std::uniform_int_distribution<std::uint64_t> biased(1003, 1075);
  for (int i = 0; i < 600000; ++i) values.push_back(fromBits((biased(rng) << 52) | fraction(rng)));
  CHECK(firstMismatch(values) == "");
}

TEST_CASE("shortest double text matches std::to_chars on short decimals, integers and edge cases", "[scenes][log]") {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                0.2,
                                0.3,
                                1.0 / 3.0,
                                2.0 / 3.0,
                                1e-6,
                                1e-5,
                                1e-4,
                                1.5e-4,
                                0.00012345,
                                9007199254740991.0,
                                9007199254740992.0,
                                4503599627370495.5,
                                1e15,
                                1e16,
                                123456789.0,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::epsilon(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
  // decimals of few digits (what a scene file's timestep or a target writes), their neighbours, powers of two
  for (int digits = 1; digits <= 7; ++digits)
    for (int n = 1; n < 2000; n += 7)
      for (int scale = -8; scale <= 16; ++scale) {
        const double v = n * std::pow(10.0, scale - digits);
        values.push_back(v);
        values.push_back(std::nextafter(v, 0.0));
        values.push_back(std::nextafter(v, 1e300));
      }
  for (int e = -1074; e <= 1023; ++e) values.push_back(std::ldexp(1.0, e));
  // the log's times: steps times a timestep
  for (const double dt : {1.0 / 240.0, 1.0 / 1000.0, 0.002, 0.01})
    for (int step = 0; step < 5000; ++step) values.push_back(step * dt);
  CHECK(firstMismatch(values) == "");
}

TEST_CASE("shortest double text reads back as the same double", "[scenes][log]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const double v = unit(rng) * std::pow(10.0, static_cast<int>(rng() % 13) - 6);
    const std::string text = shortest(v);
    double back = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), back);
    REQUIRE(r.ec == std::errc());
    REQUIRE(r.ptr == text.data() + text.size());
    REQUIRE(back == v);
  }
}
