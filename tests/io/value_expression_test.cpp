#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "io/value_expression.h"

using io::evaluateValueExpression;

namespace {

// the reason evaluateValueExpression gives for refusing `text`, or "accepted"
std::string reason(const std::string& text) {
  try {
    evaluateValueExpression(text);
    return "accepted";
  } catch (const io::ExpressionError& e) {
    return e.what();
  }
}

}  // namespace

TEST_CASE("value expressions read decimals exactly as strtod does", "[io][value]") {
  CHECK(evaluateValueExpression("0.7") == 0.7);
  CHECK(evaluateValueExpression("0.004166666666666667") == 0.004166666666666667);
  CHECK(evaluateValueExpression(".5") == 0.5);
  CHECK(evaluateValueExpression("1e-6") == 1e-6);
  CHECK(evaluateValueExpression("2.5E+3") == 2500.0);
  CHECK(evaluateValueExpression("  -0.3 ") == -0.3);
}

TEST_CASE("value expressions evaluate pi, sqrt, products, quotients, signs and sums", "[io][value]") {
  CHECK(evaluateValueExpression("pi") == M_PI);
  CHECK(evaluateValueExpression("pi/4") == M_PI / 4);
  CHECK(evaluateValueExpression("0.1pi") == 0.1 * M_PI);
  CHECK(evaluateValueExpression("1.25pi") == 1.25 * M_PI);
  CHECK(evaluateValueExpression("-pi/6") == -M_PI / 6);
  CHECK(evaluateValueExpression("2*pi/3") == 2 * M_PI / 3);
  CHECK(evaluateValueExpression("1/sqrt2") == 1 / std::sqrt(2.0));
  CHECK(evaluateValueExpression("sqrt(3)/2") == std::sqrt(3.0) / 2);
  CHECK(evaluateValueExpression("2sqrt2") == 2 * std::sqrt(2.0));
  CHECK(evaluateValueExpression("pi/2 - 0.1") == M_PI / 2 - 0.1);
  CHECK(evaluateValueExpression("1/240") == 1.0 / 240.0);
  CHECK(evaluateValueExpression("(1 + 2) * 3") == 9.0);
  CHECK(evaluateValueExpression("--1") == 1.0);
}

TEST_CASE("value expressions refuse malformed text with the reason", "[io][value]") {
  CHECK(reason("") == "no number given");
  CHECK(reason("abc") == "expected a number at 'abc'");
  CHECK(reason("1.2.3") == "malformed number '1.2.3'");
  CHECK(reason("pi/") == "a number is missing at the end");
  CHECK(reason("(pi") == "a ')' is missing");
  CHECK(reason("2 pie") == "unexpected 'e'");
  CHECK(reason("1/0") == "division by zero");
  CHECK(reason("sqrt(-1)") == "square root of a negative number");
  CHECK(reason("1e999") == "the result is not a finite number");
  CHECK(reason("nan") == "expected a number at 'nan'");
  CHECK(reason("inf") == "expected a number at 'inf'");
  CHECK(reason("0x10") == "unexpected 'x10'");
}

TEST_CASE("value expressions refuse nesting deeper than 64 instead of overflowing the stack", "[io][value]") {
  CHECK(evaluateValueExpression(std::string(60, '(') + "1" + std::string(60, ')')) == 1.0);
  CHECK(reason(std::string(100000, '(') + "1") == "nested more than 64 levels deep");
  CHECK(reason(std::string(100000, '-') + "1") == "nested more than 64 levels deep");
}
