// Polynomials in sines and cosines of joint angles and in prismatic joint values: the entries of a chain's pose as
// closed-form expressions, with a small simplifier (angle sums and differences, sin^2 + cos^2 = 1) and printers
// for plain text and LaTeX. Variables are q1, q2, ... (1-based positions in the configuration vector q).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace robot {

/// A real polynomial whose unknowns are sin(a), cos(a) for integer combinations a of joint values, and joint
/// values themselves: sum over terms of coefficient * product of factors^powers. Immutable values; cheap to copy
/// for the small expressions of a pose.
class TrigPolynomial {
 public:
  /// What a factor is: the sine or cosine of an angle, or a joint value.
  enum class Kind { Sin, Cos, Value };
  /// One factor. For Sin and Cos, `angle` holds the integer coefficient of every q (size dof), the first
  /// non-zero one positive; for Value, `angle` is the unit vector of the one q it stands for.
  struct Factor {
    Kind kind = Kind::Value;
    std::vector<int> angle;
    bool operator<(const Factor& o) const;
    bool operator==(const Factor& o) const { return kind == o.kind && angle == o.angle; }
  };
  /// A product of factors with positive powers, sorted by factor; empty for the constant term.
  using Monomial = std::vector<std::pair<Factor, int>>;

  /// The zero polynomial.
  TrigPolynomial() = default;
  /// The constant c.
  static TrigPolynomial constant(double c);
  /// sin(q_i) among `dof` variables (0-based index i).
  static TrigPolynomial sinOf(int i, int dof);
  /// cos(q_i) among `dof` variables.
  static TrigPolynomial cosOf(int i, int dof);
  /// q_i itself among `dof` variables (a prismatic joint's value, metres).
  static TrigPolynomial valueOf(int i, int dof);

  /// Sum and product; the product expands every pair of terms.
  TrigPolynomial operator+(const TrigPolynomial& o) const;
  TrigPolynomial operator*(const TrigPolynomial& o) const;
  /// This polynomial times the number c.
  TrigPolynomial scaled(double c) const;

  /// Rewrites in place until nothing applies: drops terms below 1e-14 in magnitude; merges k M cos a cos b with
  /// -+k M sin a sin b into k M cos(a +- b) and k M sin a cos b with +-k M cos a sin b into k M sin(a +- b);
  /// merges k M sin^2 a + k M cos^2 a into k M, and k M - k M sin^2 a into k M cos^2 a (and the same for cos).
  /// Coefficients need only agree to 1e-9 relatively: what they differ by stays as a term, so the value is
  /// unchanged up to the dropped terms.
  void simplify();
  /// The coefficients rounded to `decimals` decimal places; terms that round to 0 are dropped.
  TrigPolynomial rounded(int decimals) const;

  /// The value at q (radians for angles, metres for prismatic values).
  double evaluate(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// True if there are no terms.
  bool isZero() const { return terms_.empty(); }
  /// The terms: monomial to coefficient.
  const std::map<Monomial, double>& terms() const { return terms_; }

  /// Plain text, e.g. "1.6 sin(q1) + 2 sin(q1 + q2)", "0.85 - q3", "0"; terms in the order of
  /// termsInPrintOrder, coefficients printed with at most `decimals` decimals.
  std::string text(int decimals = 6) const;
  /// LaTeX, e.g. "1.6 \sin q_{1} + 2 \sin(q_{1} + q_{2})".
  std::string latex(int decimals = 6) const;
  /// The terms from the simplest: the constant, then by degree, then by the joints the factors involve.
  std::vector<std::pair<Monomial, double>> termsInPrintOrder() const;

 private:
  void add(const Monomial& m, double c);
  bool rewriteOnce();
  std::map<Monomial, double> terms_;
};

}  // namespace robot
