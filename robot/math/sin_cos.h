// sin and cos of one angle together, branch-free for the joint angles forward kinematics meets.
#pragma once

#include <cmath>

namespace robot {
namespace sin_cos_detail {

// sinCos: x = n pi/2 + r with |r| <= pi/4, pi/2 split in three parts (Cody and Waite) so that n p1 and n p2 are
// exact for |n| < 2^20; then the Taylor series of sin r and cos r to r^17 and r^18, whose next terms are below
// 1e-19 there.
constexpr double kLargestReduced = 1e5;
constexpr double kTwoOverPi = 0.6366197723675814;
constexpr double kPiOver2Part1 = 0x1.921fb544p+0;       // the first 33 bits of pi/2
constexpr double kPiOver2Part2 = 0x1.0b4611a6p-34;      // the next 33 bits
constexpr double kPiOver2Part3 = 0x1.3198a2e037073p-69;  // the rest, rounded
constexpr double kRoundingShift = 0x1.8p52;             // adding and subtracting it rounds to an integer

}  // namespace sin_cos_detail

/// sin x and cos x together: within about two units in the last place (2e-16) of the exact values, without a
/// call into the maths library for |x| <= 1e5 (std::sin and std::cos beyond, and for infinities and NaN).
/// Inline, so that forwardKinematics's loop over the joints keeps it in registers.
inline void sinCos(double x, double& sin_x, double& cos_x) {
  using namespace sin_cos_detail;
  if (!(std::abs(x) <= kLargestReduced)) {  // large, infinite or NaN
    sin_x = std::sin(x);
    cos_x = std::cos(x);
    return;
  }
  const double n = (x * kTwoOverPi + kRoundingShift) - kRoundingShift;
  const double r = ((x - n * kPiOver2Part1) - n * kPiOver2Part2) - n * kPiOver2Part3;
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  // sin r = r + r z P(z) and cos r = 1 - z/2 + z^2 Q(z), P and Q of degree 7 by Estrin's scheme (short
  // dependency chains); their coefficients are (-1)^k / k!, k = 3, 5, ..., 17 and k = 4, 6, ..., 18
  const double p = ((-1.0 / 6 + z * (1.0 / 120)) + z2 * (-1.0 / 5040 + z * (1.0 / 362880))) +
                   z4 * ((-1.0 / 39916800 + z * (1.0 / 6227020800)) +
                         z2 * (-1.0 / 1307674368000 + z * (1.0 / 355687428096000)));
  const double q = ((1.0 / 24 + z * (-1.0 / 720)) + z2 * (1.0 / 40320 + z * (-1.0 / 3628800))) +
                   z4 * ((1.0 / 479001600 + z * (-1.0 / 87178291200)) +
                         z2 * (1.0 / 20922789888000 + z * (-1.0 / 6402373705728000)));
  const double sin_r = r + r * z * p, cos_r = (1.0 - 0.5 * z) + z2 * q;
  // the quadrant n mod 4 (two's complement keeps it right for negative n) swaps and negates them; selected by
  // exact products with 0 and 1 rather than by a branch, which random angles would mispredict
  const long quadrant = static_cast<long>(n);
  const double swap = static_cast<double>(quadrant & 1), keep = 1.0 - swap;
  const double sin_sign = static_cast<double>(1 - (quadrant & 2));
  const double cos_sign = static_cast<double>(1 - ((quadrant + 1) & 2));
  sin_x = sin_sign * (keep * sin_r + swap * cos_r);
  cos_x = cos_sign * (keep * cos_r + swap * sin_r);
}

}  // namespace robot
