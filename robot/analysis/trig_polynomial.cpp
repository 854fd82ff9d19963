#include "robot/analysis/trig_polynomial.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace robot {
namespace {

using Kind = TrigPolynomial::Kind;
using Factor = TrigPolynomial::Factor;
using Monomial = TrigPolynomial::Monomial;

constexpr double kDropBelow = 1e-14;  // terms this small are rounding noise (cos(pi/2) = 6e-17 and the like)
constexpr double kSameCoefficient = 1e-9;

bool close(double a, double b) { return std::abs(a - b) <= kSameCoefficient * std::max(std::abs(a), std::abs(b)); }

// the sign that makes the first non-zero coefficient positive; 0 for the zero angle
int normalise(std::vector<int>& angle) {
  for (int c : angle) {
    if (c == 0) continue;
    if (c < 0)
      for (int& a : angle) a = -a;
    return c < 0 ? -1 : 1;
  }
  return 0;
}

Monomial multiplied(const Monomial& a, const Monomial& b) {
  Monomial out;
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
      out.push_back(a[i++]);
    } else if (i == a.size() || b[j].first < a[i].first) {
      out.push_back(b[j++]);
    } else {
      out.emplace_back(a[i].first, a[i].second + b[j].second);
      ++i, ++j;
    }
  }
  return out;
}

Monomial withFactor(const Monomial& m, const Factor& f) { return multiplied(m, Monomial{{f, 1}}); }

Monomial withoutFactor(Monomial m, const Factor& f) {
  for (auto it = m.begin(); it != m.end(); ++it)
    if (it->first == f) {
      if (--it->second == 0) m.erase(it);
      return m;
    }
  return m;
}

std::vector<int> combined(const std::vector<int>& a, const std::vector<int>& b, int sign) {
  std::vector<int> c(a.size());
  for (size_t i = 0; i < a.size(); ++i) c[i] = a[i] + sign * b[i];
  return c;
}

// the angle as "q1 + q2", "q1 - 2q3" (text) or "q_{1} + q_{2}" (LaTeX)
std::string angleText(const std::vector<int>& angle, bool latex) {
  std::string s;
  for (size_t i = 0; i < angle.size(); ++i) {
    const int c = angle[i];
    if (c == 0) continue;
    if (!s.empty())
      s += c < 0 ? " - " : " + ";
    else if (c < 0)
      s += "-";
    if (std::abs(c) != 1) s += std::to_string(std::abs(c));
    s += latex ? "q_{" + std::to_string(i + 1) + "}" : "q" + std::to_string(i + 1);
  }
  return s;
}

int variableCount(const std::vector<int>& angle) {
  return static_cast<int>(std::count_if(angle.begin(), angle.end(), [](int c) { return c != 0; }));
}

std::string factorText(const Factor& f, int power, bool latex) {
  const std::string a = angleText(f.angle, latex);
  if (f.kind == Kind::Value) {
    if (power == 1) return a;
    return latex ? a + "^{" + std::to_string(power) + "}" : a + "^" + std::to_string(power);
  }
  const char* name = f.kind == Kind::Sin ? "sin" : "cos";
  if (!latex) return std::string(name) + "(" + a + ")" + (power == 1 ? "" : "^" + std::to_string(power));
  const std::string p = power == 1 ? "" : "^{" + std::to_string(power) + "}";
  const bool bare = variableCount(f.angle) == 1 && a[0] == 'q';  // "\sin q_{1}", but "\sin(2q_{1})"
  return "\\" + std::string(name) + p + (bare ? " " + a : "(" + a + ")");
}

// |c| with at most `decimals` decimals, trailing zeros dropped
std::string magnitudeText(double c, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(c));
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

// sort key of a factor for printing: the fewer joints and the earlier they are, the sooner
std::tuple<int, std::vector<int>, int> printKey(const Factor& f) {
  std::vector<int> where;
  for (size_t i = 0; i < f.angle.size(); ++i)
    if (f.angle[i] != 0) where.push_back(static_cast<int>(i));
  return {static_cast<int>(where.size()), where, static_cast<int>(f.kind)};
}

}  // namespace

bool TrigPolynomial::Factor::operator<(const Factor& o) const {
  return std::tie(kind, angle) < std::tie(o.kind, o.angle);
}

TrigPolynomial TrigPolynomial::constant(double c) {
  TrigPolynomial p;
  p.add({}, c);
  return p;
}

TrigPolynomial TrigPolynomial::sinOf(int i, int dof) {
  std::vector<int> a(dof, 0);
  a[i] = 1;
  TrigPolynomial p;
  p.add({{Factor{Kind::Sin, a}, 1}}, 1.0);
  return p;
}

TrigPolynomial TrigPolynomial::cosOf(int i, int dof) {
  std::vector<int> a(dof, 0);
  a[i] = 1;
  TrigPolynomial p;
  p.add({{Factor{Kind::Cos, a}, 1}}, 1.0);
  return p;
}

TrigPolynomial TrigPolynomial::valueOf(int i, int dof) {
  std::vector<int> a(dof, 0);
  a[i] = 1;
  TrigPolynomial p;
  p.add({{Factor{Kind::Value, a}, 1}}, 1.0);
  return p;
}

void TrigPolynomial::add(const Monomial& m, double c) {
  if (c == 0.0) return;
  auto [it, inserted] = terms_.emplace(m, c);
  if (!inserted) {
    it->second += c;
    if (it->second == 0.0) terms_.erase(it);
  }
}

TrigPolynomial TrigPolynomial::operator+(const TrigPolynomial& o) const {
  TrigPolynomial p = *this;
  for (const auto& [m, c] : o.terms_) p.add(m, c);
  return p;
}

TrigPolynomial TrigPolynomial::operator*(const TrigPolynomial& o) const {
  TrigPolynomial p;
  for (const auto& [ma, ca] : terms_)
    for (const auto& [mb, cb] : o.terms_) p.add(multiplied(ma, mb), ca * cb);
  return p;
}

TrigPolynomial TrigPolynomial::scaled(double c) const {
  TrigPolynomial p;
  for (const auto& [m, k] : terms_) p.add(m, c * k);
  return p;
}

void TrigPolynomial::simplify() {
  for (int pass = 0; pass < 100000; ++pass) {
    for (auto it = terms_.begin(); it != terms_.end();)
      it = std::abs(it->second) < kDropBelow ? terms_.erase(it) : ++it;
    if (!rewriteOnce()) return;
  }
}

bool TrigPolynomial::rewriteOnce() {
  // replaces the terms m (coefficient k1) and partner (k2) by k1 * result and the remainder (k2 - expect * k1)
  // on partner; result is `kind` of `angle` times rest, with the sign the normalised angle brings
  auto merge = [this](const Monomial& m, double k1, const Monomial& partner, double remainder, const Monomial& rest,
                      Kind kind, std::vector<int> angle) {
    terms_.erase(m);
    terms_[partner] = remainder;
    if (remainder == 0.0) terms_.erase(partner);
    const int sign = normalise(angle);
    if (sign == 0) {  // the zero angle: cos 0 = 1, sin 0 = 0
      if (kind == Kind::Cos) add(rest, k1);
      return;
    }
    add(withFactor(rest, Factor{kind, angle}), kind == Kind::Sin ? sign * k1 : k1);
  };
  for (const auto& [m_ref, k1] : terms_) {
    const Monomial m = m_ref;  // copies: the map changes below
    for (size_t i = 0; i < m.size(); ++i) {
      const Factor A = m[i].first;
      if (A.kind == Kind::Value) continue;
      const Factor A_other{A.kind == Kind::Sin ? Kind::Cos : Kind::Sin, A.angle};
      if (m[i].second >= 2) {
        // k M A^2 + k M A'^2 = k M;  k M - k M A^2 = k M A'^2
        const Monomial rest = withoutFactor(withoutFactor(m, A), A);
        const Monomial swapped = withFactor(withFactor(rest, A_other), A_other);
        if (auto it = terms_.find(swapped); it != terms_.end() && close(it->second, k1)) {
          const double k2 = it->second, k = k1;
          terms_.erase(m);
          terms_[swapped] = k2 - k;
          if (k2 - k == 0.0) terms_.erase(swapped);
          add(rest, k);
          return true;
        }
        if (auto it = terms_.find(rest); it != terms_.end() && close(it->second, -k1)) {
          const double k0 = it->second, k = k1;
          terms_.erase(m);
          terms_[rest] = k0 + k;
          if (k0 + k == 0.0) terms_.erase(rest);
          add(swapped, k0);
          return true;
        }
      }
      for (size_t j = 0; j < m.size(); ++j) {
        const Factor B = m[j].first;
        if (j == i || B.kind == Kind::Value || B.angle == A.angle) continue;
        const Monomial rest = withoutFactor(withoutFactor(m, A), B);
        const Factor B_other{B.kind == Kind::Sin ? Kind::Cos : Kind::Sin, B.angle};
        const Monomial partner = withFactor(withFactor(rest, A_other), B_other);
        auto it = terms_.find(partner);
        if (it == terms_.end()) continue;
        const double k2 = it->second, k = k1;
        if (A.kind == Kind::Cos && B.kind == Kind::Cos) {
          // k cos a cos b - k sin a sin b = k cos(a + b);  k cos a cos b + k sin a sin b = k cos(a - b)
          if (close(k2, -k)) {
            merge(m, k, partner, k2 + k, rest, Kind::Cos, combined(A.angle, B.angle, 1));
            return true;
          }
          if (close(k2, k)) {
            merge(m, k, partner, k2 - k, rest, Kind::Cos, combined(A.angle, B.angle, -1));
            return true;
          }
        } else if (A.kind == Kind::Sin && B.kind == Kind::Cos) {
          // k sin a cos b + k cos a sin b = k sin(a + b);  k sin a cos b - k cos a sin b = k sin(a - b)
          if (close(k2, k)) {
            merge(m, k, partner, k2 - k, rest, Kind::Sin, combined(A.angle, B.angle, 1));
            return true;
          }
          if (close(k2, -k)) {
            merge(m, k, partner, k2 + k, rest, Kind::Sin, combined(A.angle, B.angle, -1));
            return true;
          }
        }
      }
    }
  }
  return false;
}

TrigPolynomial TrigPolynomial::rounded(int decimals) const {
  const double scale = std::pow(10.0, decimals);
  TrigPolynomial p;
  for (const auto& [m, c] : terms_) {
    const double r = std::round(c * scale) / scale;
    if (r != 0.0) p.terms_.emplace(m, r);
  }
  return p;
}

double TrigPolynomial::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  double sum = 0.0;
  for (const auto& [m, c] : terms_) {
    double v = c;
    for (const auto& [f, power] : m) {
      double a = 0.0;
      for (size_t i = 0; i < f.angle.size(); ++i) a += f.angle[i] * q[static_cast<Eigen::Index>(i)];
      const double x = f.kind == Kind::Sin ? std::sin(a) : f.kind == Kind::Cos ? std::cos(a) : a;
      v *= std::pow(x, power);
    }
    sum += v;
  }
  return sum;
}

std::vector<std::pair<Monomial, double>> TrigPolynomial::termsInPrintOrder() const {
  using Key = std::pair<int, std::vector<std::tuple<int, std::vector<int>, int>>>;
  std::vector<std::pair<Key, std::pair<Monomial, double>>> keyed;
  for (const auto& [m, c] : terms_) {
    Key key{0, {}};
    for (const auto& [f, power] : m) {
      key.first += power;
      for (int p = 0; p < power; ++p) key.second.push_back(printKey(f));
    }
    std::sort(key.second.begin(), key.second.end());
    keyed.push_back({key, {m, c}});
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<Monomial, double>> out;
  for (auto& k : keyed) out.push_back(std::move(k.second));
  return out;
}

namespace {

std::string printed(const TrigPolynomial& poly, int decimals, bool latex) {
  const TrigPolynomial p = poly.rounded(decimals);
  if (p.isZero()) return "0";
  std::string s;
  for (const auto& [m, c] : p.termsInPrintOrder()) {
    s += s.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ");
    // factors in print order too: sin(q1) cos(q2), not cos(q2) sin(q1)
    std::vector<std::pair<Factor, int>> factors(m.begin(), m.end());
    std::sort(factors.begin(), factors.end(),
              [](const auto& a, const auto& b) { return printKey(a.first) < printKey(b.first); });
    const std::string magnitude = magnitudeText(c, decimals);
    std::string body;
    for (const auto& [f, power] : factors) body += (body.empty() ? "" : " ") + factorText(f, power, latex);
    if (body.empty())
      s += magnitude;
    else
      s += (magnitude == "1" ? "" : magnitude + " ") + body;
  }
  return s;
}

}  // namespace

std::string TrigPolynomial::text(int decimals) const { return printed(*this, decimals, false); }

std::string TrigPolynomial::latex(int decimals) const { return printed(*this, decimals, true); }

}  // namespace robot
