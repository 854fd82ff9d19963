#include "plan/time_parameterization.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace plan {
namespace {

constexpr int kChecksPerSegment = 16;  // samples a segment's velocity and acceleration are checked at

// the time of the fastest rest-to-rest trapezoidal move over `d` (per joint) within v and a
double trapezoidTime(const Eigen::VectorXd& d, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  double t = 0;
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    const double x = std::abs(d[i]);
    const double ti = x < v[i] * v[i] / a[i] ? 2.0 * std::sqrt(x / a[i]) : x / v[i] + v[i] / a[i];
    t = std::max(t, ti);
  }
  return t;
}

// position, velocity and acceleration of the cubic Hermite segment from (p0, m0) to (p1, m1) over time h at
// s = t / h in [0, 1]
void hermite(const Eigen::VectorXd& p0, const Eigen::VectorXd& m0, const Eigen::VectorXd& p1,
             const Eigen::VectorXd& m1, double h, double s, Eigen::VectorXd& q, Eigen::VectorXd& qd,
             Eigen::VectorXd& qdd) {
  const double s2 = s * s, s3 = s2 * s;
  q = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
  qd = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * h * m0 + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * h * m1) / h;
  qdd = ((12 * s - 6) * p0 + (6 * s - 4) * h * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * h * m1) / (h * h);
}

TimedPath linearPath(const std::vector<Eigen::VectorXd>& w, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                     double dt) {
  TimedPath out;
  double t0 = 0;
  out.times.push_back(0);
  out.q.push_back(w.front());
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const Eigen::VectorXd d = w[k + 1] - w[k];
    // one trapezoid in the path parameter u in [0, 1], its speed and acceleration what the tightest joint allows
    double u_v = std::numeric_limits<double>::infinity(), u_a = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < d.size(); ++i)
      if (d[i] != 0) {
        u_v = std::min(u_v, v[i] / std::abs(d[i]));
        u_a = std::min(u_a, a[i] / std::abs(d[i]));
      }
    if (!std::isfinite(u_a)) continue;  // the same waypoint twice
    const bool cruises = u_v * u_v / u_a < 1.0;
    const double ramp = cruises ? u_v / u_a : std::sqrt(1.0 / u_a);  // s of accelerating
    const double T = cruises ? 1.0 / u_v + ramp : 2.0 * ramp;        // s
    const double peak = ramp * u_a;                                   // 1/s: top speed of u
    const auto u = [&](double t) {
      if (t < ramp) return 0.5 * u_a * t * t;
      if (t > T - ramp) return 1.0 - 0.5 * u_a * (T - t) * (T - t);
      return 0.5 * u_a * ramp * ramp + peak * (t - ramp);
    };
    out.peak_velocity_ratio = std::max(out.peak_velocity_ratio, (peak * d.cwiseAbs().cwiseQuotient(v)).maxCoeff());
    out.peak_acceleration_ratio = std::max(out.peak_acceleration_ratio, (u_a * d.cwiseAbs().cwiseQuotient(a)).maxCoeff());
    for (long j = 1; j * dt < T - 1e-9; ++j) {
      const double t = j * dt;
      out.times.push_back(t0 + t);
      out.q.push_back(w[k] + std::clamp(u(t), 0.0, 1.0) * d);
    }
    t0 += T;
    out.times.push_back(t0);
    out.q.push_back(w[k + 1]);
  }
  out.duration = t0;
  return out;
}

}  // namespace

TimedPath timePath(const std::vector<Eigen::VectorXd>& waypoints, const Eigen::VectorXd& velocity,
                   const Eigen::VectorXd& acceleration, double dt, bool linear) {
  assert(!waypoints.empty() && dt > 0);
  assert((velocity.array() > 0).all() && (acceleration.array() > 0).all());
  if (linear || waypoints.size() < 2) return linearPath(waypoints, velocity, acceleration, dt);
  const std::size_t n = waypoints.size();
  std::vector<double> h(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
    h[k] = std::max(1e-3, trapezoidTime(waypoints[k + 1] - waypoints[k], velocity, acceleration));
  const Eigen::Index dof = waypoints.front().size();
  Eigen::VectorXd q(dof), qd(dof), qdd(dof);
  std::vector<Eigen::VectorXd> m(n, Eigen::VectorXd::Zero(dof));
  double peak_v = 0, peak_a = 0;
  for (int pass = 0; pass < 30; ++pass) {
    // interior velocities: the chord through the neighbours over their time (Catmull-Rom), zero at the ends
    for (std::size_t k = 1; k + 1 < n; ++k) m[k] = (waypoints[k + 1] - waypoints[k - 1]) / (h[k - 1] + h[k]);
    peak_v = peak_a = 0;
    for (std::size_t k = 0; k + 1 < n; ++k)
      for (int j = 0; j <= kChecksPerSegment; ++j) {
        hermite(waypoints[k], m[k], waypoints[k + 1], m[k + 1], h[k], static_cast<double>(j) / kChecksPerSegment, q,
                qd, qdd);
        peak_v = std::max(peak_v, qd.cwiseAbs().cwiseQuotient(velocity).maxCoeff());
        peak_a = std::max(peak_a, qdd.cwiseAbs().cwiseQuotient(acceleration).maxCoeff());
      }
    // stretching every time by r scales velocities by 1/r and accelerations by 1/r^2
    const double r = std::max(peak_v, std::sqrt(peak_a));
    if (r <= 1.0) break;
    for (double& hk : h) hk *= r * 1.0001;
  }
  TimedPath out;
  out.peak_velocity_ratio = peak_v;
  out.peak_acceleration_ratio = peak_a;
  double t0 = 0;
  out.times.push_back(0);
  out.q.push_back(waypoints.front());
  for (std::size_t k = 0; k + 1 < n; ++k) {
    for (long j = 1; j * dt < h[k] - 1e-9; ++j) {
      const double t = j * dt;
      hermite(waypoints[k], m[k], waypoints[k + 1], m[k + 1], h[k], t / h[k], q, qd, qdd);
      out.times.push_back(t0 + t);
      out.q.push_back(q);
    }
    t0 += h[k];
    out.times.push_back(t0);
    out.q.push_back(waypoints[k + 1]);
  }
  out.duration = t0;
  return out;
}

}  // namespace plan
