#include "robot/analysis/workspace.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <unordered_map>

#include "robot/kinematics/kinematic_chain.h"
#include "robot/kinematics/point_reacher.h"
#include "robot/kinematics/kinematics.h"

namespace robot {
namespace {

constexpr int kSeedsPerProbe = 3;
constexpr double kReached = 1e-7;  // metres: a probe this close to the point is reached

// the samples bucketed in cubes of side `cell`, to find a probe's nearest samples
class SampleGrid {
 public:
  SampleGrid(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin, double cell)
      : points_(points), origin_(origin), cell_(cell) {
    for (int i = 0; i < static_cast<int>(points.size()); ++i) cells_[key(index(points[i]))].push_back(i);
  }

  // up to n samples nearest to x among the 27 cubes around it, nearest first
  std::vector<int> nearest(const Eigen::Vector3d& x, int n) const {
    std::vector<std::pair<double, int>> found;
    const Eigen::Vector3i c = index(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (int i : it->second) found.emplace_back((points_[i] - x).squaredNorm(), i);
        }
    const size_t k = std::min(found.size(), static_cast<size_t>(n));
    std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(k), found.end());
    std::vector<int> out;
    for (size_t i = 0; i < k; ++i) out.push_back(found[i].second);
    return out;
  }

 private:
  Eigen::Vector3i index(const Eigen::Vector3d& x) const { return ((x - origin_) / cell_).array().floor().cast<int>(); }
  static std::int64_t key(const Eigen::Vector3i& c) {
    const auto part = [](int v) { return static_cast<std::int64_t>(v + (1 << 20)) & ((1 << 21) - 1); };
    return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
  }
  const std::vector<Eigen::Vector3d>& points_;
  Eigen::Vector3d origin_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace

double WorkspaceAxis::radius(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d d = p_W - point;
  return (d - d.dot(direction) * direction).norm();
}

WorkspaceAxis firstJointAxis(const Model& model, int link) {
  WorkspaceAxis axis;
  const std::vector<int> chain = movableChainToLink(model, link);
  if (chain.empty()) return axis;
  const Joint& j = model.joints()[chain.front()];
  const Pose X_WC = computeLinkPoses(model, Eigen::VectorXd::Zero(model.dof()))[j.child_link];
  axis.joint = chain.front();
  axis.point = X_WC.p;  // the child frame sits on the joint's axis
  axis.direction = (X_WC.R * j.axis).normalized();
  if (axis.direction.z() < 0) axis.direction = -axis.direction;
  return axis;
}

WorkspaceSamples sampleWorkspace(const Model& model, const WorkspaceDef& def) {
  model.requireOneValuePerJoint("the workspace");
  if (def.link < 0 || def.link >= static_cast<int>(model.links().size()))
    throw ModelError("link index " + std::to_string(def.link) + " out of range");
  if (def.samples < 1) throw ModelError("the number of samples must be at least 1");
  if (def.volume_probes < 0) throw ModelError("the number of volume probes must not be negative");
  const JointRanges ranges = def.ranges.lower.size() == 0 ? jointLimitRanges(model) : def.ranges;
  checkJointRanges(model, ranges);

  WorkspaceSamples out;
  out.axis = firstJointAxis(model, def.link);
  std::mt19937_64 rng(def.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = def.samples, dof = model.dof();
  Eigen::MatrixXd qs(dof, n);  // the sampled configurations, kept as seeds for the volume probes
  KinematicsData data(model);
  out.points.resize(static_cast<size_t>(n));
  for (int s = 0; s < n; ++s) {
    for (int i = 0; i < dof; ++i) qs(i, s) = ranges.lower[i] + unit(rng) * (ranges.upper[i] - ranges.lower[i]);
    forwardKinematics(model, qs.col(s), data);
    out.points[s] = data.X_WL[def.link] * def.p_LP;
    // a point or a chain so far out that its sums overflow (p_LP = 1e308 m) has no finite workspace to measure
    if (!out.points[s].allFinite())
      throw ModelError("the workspace of link '" + model.links()[static_cast<size_t>(def.link)].name +
                       "' is not finite: the point or the chain's joint origins overflow");
  }

  out.box_min = out.box_max = out.points.front();
  out.radius_min = out.height_min = std::numeric_limits<double>::infinity();
  out.radius_max = out.height_max = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : out.points) {
    out.box_min = out.box_min.cwiseMin(p);
    out.box_max = out.box_max.cwiseMax(p);
    const double r = out.axis.radius(p), h = out.axis.height(p);
    out.radius_min = std::min(out.radius_min, r);
    out.radius_max = std::max(out.radius_max, r);
    out.height_min = std::min(out.height_min, h);
    out.height_max = std::max(out.height_max, h);
  }

  // hit-or-miss volume in the grown box
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(0.01 * (out.box_max - out.box_min).norm());
  const Eigen::Vector3d lo = out.box_min - margin, extent = out.box_max - out.box_min + 2 * margin;
  out.probe_box_volume = extent.prod();
  if (!lo.allFinite() || !extent.allFinite() || !std::isfinite(out.probe_box_volume))
    throw ModelError("the workspace of link '" + model.links()[static_cast<size_t>(def.link)].name +
                     "' is not finite: its box spans more than a double holds");
  if (def.volume_probes == 0 || !(out.probe_box_volume > 0)) return out;
  // cubes holding about 8 samples where the workspace fills the box
  const SampleGrid grid(out.points, lo, 2.0 * std::cbrt(out.probe_box_volume / n));
  PointReacher reacher(model, def.link, def.p_LP, ranges);
  Eigen::VectorXd q(dof);
  out.probes = def.volume_probes;
  for (int k = 0; k < def.volume_probes; ++k) {
    const Eigen::Vector3d x = lo + extent.cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    for (int seed : grid.nearest(x, kSeedsPerProbe)) {
      q = qs.col(seed);
      if (reacher.solve(x, q, 1e-9) < kReached) {
        ++out.hits;
        break;
      }
    }
  }
  const double p = static_cast<double>(out.hits) / out.probes;
  out.volume = out.probe_box_volume * p;
  // the binomial spread, with the fraction pulled off 0 and 1 so that no count claims an exact volume
  const double pc = (out.hits + 0.5) / (out.probes + 1.0);
  out.volume_std = out.probe_box_volume * std::sqrt(pc * (1 - pc) / out.probes);
  return out;
}

}  // namespace robot
