#include "scenes/trajectory.h"

#include <algorithm>
#include <cassert>

namespace scenes {
namespace {

// the tangent (rate) at waypoint i of a Catmull-Rom spline through non-uniformly timed waypoints; zero at the ends
double tangent(const std::vector<Waypoint>& w, size_t i, Eigen::Index j) {
  if (i == 0 || i + 1 == w.size()) return 0.0;
  return (w[i + 1].q[j] - w[i - 1].q[j]) / (w[i + 1].time - w[i - 1].time);
}

}  // namespace

void sampleTrajectory(const std::vector<Waypoint>& w, Interpolation interpolation, double t,
                      Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) {
  sampleTrajectory(w, interpolation, t, q, qdot, nullptr);
}

void sampleTrajectory(const std::vector<Waypoint>& w, Interpolation interpolation, double t,
                      Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot,
                      Eigen::Ref<Eigen::VectorXd>* qddot) {
  assert(!w.empty() && q.size() == w.front().q.size() && qdot.size() == q.size());
  assert(!qddot || qddot->size() == q.size());
  if (qddot) qddot->setZero();
  if (t <= w.front().time || w.size() == 1) {
    q = w.front().q;
    qdot.setZero();
    return;
  }
  if (t >= w.back().time) {
    q = w.back().q;
    qdot.setZero();
    return;
  }
  // the segment [w[i], w[i + 1]] holding t
  const auto next = std::upper_bound(w.begin(), w.end(), t, [](double x, const Waypoint& p) { return x < p.time; });
  const size_t i = static_cast<size_t>(next - w.begin()) - 1;
  const double t0 = w[i].time, h = w[i + 1].time - t0, s = (t - t0) / h;
  if (interpolation == Interpolation::Linear) {
    q = w[i].q + s * (w[i + 1].q - w[i].q);
    qdot = (w[i + 1].q - w[i].q) / h;
    return;
  }
  // cubic Hermite basis on s in [0, 1] and its derivative
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -d00, d11 = 3 * s * s - 2 * s;
  const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -e00, e11 = 6 * s - 2;  // the second derivatives
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const double p0 = w[i].q[j], p1 = w[i + 1].q[j];
    const double m0 = tangent(w, i, j) * h, m1 = tangent(w, i + 1, j) * h;
    q[j] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
    qdot[j] = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h;
    if (qddot) (*qddot)[j] = (e00 * p0 + e10 * m0 + e01 * p1 + e11 * m1) / (h * h);
  }
}

}  // namespace scenes
