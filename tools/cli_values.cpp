#include "tools/cli_values.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "robot/kinematic_chain.h"
#include "robot/toy_arm.h"
#include "robot/urdf_loader.h"
#include "robot/urdf_writer.h"

namespace tools {
namespace {

// expr := term (('+' | '-') term)*
// term := factor (('*' | '/')? factor)*   (juxtaposition multiplies: "0.1pi")
// factor := ('+' | '-') factor | number | "pi" | "sqrt" (number | '(' expr ')') | '(' expr ')'
class ValueParser {
 public:
  ValueParser(const std::string& s, const std::string& what) : s_(s), what_(what) {}

  double parse() {
    const double v = expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_) + "'");
    if (!std::isfinite(v)) fail("not a finite number");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    const std::string shown = s_.size() <= 60 ? s_ : s_.substr(0, 57) + "...";
    throw UsageError(what_ + ": cannot read '" + shown + "' as a number: " + why);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool peek(char c) {
    skip();
    return i_ < s_.size() && s_[i_] == c;
  }
  bool startsFactor() {
    skip();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '(' || s_.compare(i_, 2, "pi") == 0 ||
           s_.compare(i_, 4, "sqrt") == 0;
  }
  double expr() {
    double v = term();
    while (true) {
      if (peek('+')) {
        ++i_;
        v += term();
      } else if (peek('-')) {
        ++i_;
        v -= term();
      } else {
        return v;
      }
    }
  }
  double term() {
    double v = factor();
    while (true) {
      if (peek('*')) {
        ++i_;
        v *= factor();
      } else if (peek('/')) {
        ++i_;
        const double d = factor();
        if (d == 0.0) fail("division by zero");
        v /= d;
      } else if (startsFactor()) {
        v *= factor();
      } else {
        return v;
      }
    }
  }
  double factor() {
    // signs and parentheses recurse: bound the depth so that no input can exhaust the stack
    struct DepthGuard {
      int& depth;
      explicit DepthGuard(int& d) : depth(++d) {}
      ~DepthGuard() { --depth; }
    } guard(depth_);
    if (depth_ > kMaxDepth) fail("nested more than " + std::to_string(kMaxDepth) + " levels deep");
    skip();
    if (i_ >= s_.size()) fail("a number is missing");
    if (s_[i_] == '-' || s_[i_] == '+') {
      const bool neg = s_[i_++] == '-';
      const double v = factor();
      return neg ? -v : v;
    }
    if (s_[i_] == '(') {
      ++i_;
      const double v = expr();
      if (!peek(')')) fail("a ')' is missing");
      ++i_;
      return v;
    }
    if (s_.compare(i_, 2, "pi") == 0) {
      i_ += 2;
      return M_PI;
    }
    if (s_.compare(i_, 4, "sqrt") == 0) {
      i_ += 4;
      const double v = peek('(') ? factor() : number();
      if (v < 0) fail("square root of a negative number");
      return std::sqrt(v);
    }
    return number();
  }
  double number() {
    skip();
    const char* start = s_.c_str() + i_;
    // digits and a decimal point, an optional exponent; no sign (handled by factor), no hex, no "nan"/"inf"
    size_t j = i_;
    while (j < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[j])) || s_[j] == '.')) ++j;
    if (j == i_) fail("a number is missing");
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
        j = k;
        while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
      }
    }
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end != s_.c_str() + j) fail("malformed number");
    i_ = j;
    return v;
  }

  const std::string& s_;
  const std::string& what_;
  size_t i_ = 0;
  int depth_ = 0;
  static constexpr int kMaxDepth = 64;
};

}  // namespace

double parseValue(const std::string& text, const std::string& what) { return ValueParser(text, what).parse(); }

Eigen::VectorXd parseValueList(const std::string& text, const std::string& what) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    values.push_back(parseValue(item, what + " value " + std::to_string(values.size() + 1)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Eigen::Vector3d parseVector3(const std::string& text, const std::string& what) {
  const Eigen::VectorXd v = parseValueList(text, what);
  if (v.size() != 3) throw UsageError(what + ": expected 3 values (x, y, z), got " + std::to_string(v.size()));
  return v;
}

int parseLink(const robot::Model& model, const std::string& name, const std::string& what) {
  if (name.empty()) return robot::defaultTipLink(model);
  try {
    return robot::requireLink(model, name);
  } catch (const robot::ModelError& e) {
    throw UsageError(what + ": " + e.what());
  }
}

std::vector<std::string> checkJointValues(const robot::Model& model, const Eigen::VectorXd& q) {
  std::vector<std::string> notes;
  try {
    model.checkConfiguration(q);
  } catch (const robot::ModelError& e) {
    if (q.size() != model.dof() || !q.allFinite()) throw;
    // every value is finite: only limits were broken; name each joint out of its range
    for (int i = 0; i < model.dof(); ++i) {
      Eigen::VectorXd one = q;
      for (int k = 0; k < model.dof(); ++k) {
        const robot::Joint& j = model.joints()[model.movableJoints()[k]];
        if (k != i) one[k] = j.limited() ? j.lower : 0.0;
      }
      try {
        model.checkConfiguration(one);
      } catch (const robot::ModelError& bad) {
        notes.push_back(bad.what());
      }
    }
  }
  return notes;
}

robot::Model loadRobot(const std::string& spec) {
  if (spec == "toy_arm") return robot::loadUrdfString(robot::writeUrdf(robot::toyArmModel()), "toy_arm.urdf");
  return robot::loadUrdfFile(spec);
}

}  // namespace tools
