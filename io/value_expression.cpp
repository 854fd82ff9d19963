#include "io/value_expression.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace io {
namespace {

constexpr int kMaxNesting = 64;

// `text` in quotes, cut to 40 characters, so a message stays one short line
std::string quoted(const std::string& text) {
  return "'" + (text.size() > 40 ? text.substr(0, 37) + "..." : text) + "'";
}
constexpr double kPi = 3.14159265358979323846;

// recursive descent over the grammar in the header; `depth_` bounds the recursion on hostile input
class Evaluator {
 public:
  explicit Evaluator(const std::string& text) : text_(text) {}

  double run() {
    if (atEnd()) throw ExpressionError("no number given");
    const double v = expression();
    if (!atEnd()) throw ExpressionError("unexpected " + quoted(text_.substr(pos_)));
    if (!std::isfinite(v)) throw ExpressionError("the result is not a finite number");
    return v;
  }

 private:
  // skips spaces; true if nothing is left
  bool atEnd() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return pos_ >= text_.size();
  }
  bool accept(char c) {
    if (atEnd() || text_[pos_] != c) return false;
    ++pos_;
    return true;
  }
  bool acceptWord(const char* word, std::size_t length) {
    if (atEnd() || text_.compare(pos_, length, word) != 0) return false;
    pos_ += length;
    return true;
  }
  bool digitOrPoint(std::size_t i) const {
    return i < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[i])) || text_[i] == '.');
  }
  // true if a factor starts here, so that juxtaposition means a product
  bool factorAhead() {
    if (atEnd()) return false;
    return digitOrPoint(pos_) || text_[pos_] == '(' || text_.compare(pos_, 2, "pi") == 0 ||
           text_.compare(pos_, 4, "sqrt") == 0;
  }

  double expression() {
    double v = term();
    while (true) {
      if (accept('+')) {
        v += term();
      } else if (accept('-')) {
        v -= term();
      } else {
        return v;
      }
    }
  }

  double term() {
    double v = factor();
    while (true) {
      if (accept('*')) {
        v *= factor();
      } else if (accept('/')) {
        const double divisor = factor();
        if (divisor == 0.0) throw ExpressionError("division by zero");
        v /= divisor;
      } else if (factorAhead()) {
        v *= factor();
      } else {
        return v;
      }
    }
  }

  double factor() {
    if (++depth_ > kMaxNesting) throw ExpressionError("nested more than 64 levels deep");
    const double v = unnestedFactor();
    --depth_;
    return v;
  }

  double unnestedFactor() {
    if (atEnd()) throw ExpressionError("a number is missing at the end");
    if (accept('-')) return -factor();
    if (accept('+')) return factor();
    if (accept('(')) return parenthesised();
    if (acceptWord("pi", 2)) return kPi;
    if (acceptWord("sqrt", 4)) {
      const double radicand = accept('(') ? parenthesised() : decimal();
      if (radicand < 0.0) throw ExpressionError("square root of a negative number");
      return std::sqrt(radicand);
    }
    return decimal();
  }

  // after '(': an expression and its ')'
  double parenthesised() {
    const double v = expression();
    if (!accept(')')) throw ExpressionError("a ')' is missing");
    return v;
  }

  // digits and a point, then an optional exponent; strtod converts exactly that span (correctly rounded)
  double decimal() {
    if (atEnd()) throw ExpressionError("a number is missing at the end");
    std::size_t end = pos_;
    bool digits = false;
    while (digitOrPoint(end)) {
      digits = digits || text_[end] != '.';
      ++end;
    }
    if (!digits) throw ExpressionError("expected a number at " + quoted(text_.substr(pos_)));
    if (end < text_.size() && (text_[end] == 'e' || text_[end] == 'E')) {
      std::size_t k = end + 1;
      if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
      if (k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]))) {
        while (k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]))) ++k;
        end = k;
      }
    }
    const std::string span = text_.substr(pos_, end - pos_);
    char* stop = nullptr;
    const double v = std::strtod(span.c_str(), &stop);
    if (stop != span.c_str() + span.size()) throw ExpressionError("malformed number " + quoted(span));
    pos_ = end;
    return v;
  }

  const std::string& text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double evaluateValueExpression(const std::string& text) { return Evaluator(text).run(); }

}  // namespace io
