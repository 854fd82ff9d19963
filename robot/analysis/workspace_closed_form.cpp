#include "robot/analysis/workspace_closed_form.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics/kinematic_chain.h"
#include "robot/kinematics/kinematics.h"

namespace robot {
namespace {

constexpr double kParallel = 1e-9;

bool revolute(const Joint& j) { return j.type == JointType::Revolute || j.type == JointType::Continuous; }

// does [a, b] contain t0 + 2 pi k for some integer k?
bool containsPeriodic(double a, double b, double t0) {
  const double k = std::ceil((a - t0) / (2 * M_PI));
  return t0 + 2 * M_PI * k <= b;
}

}  // namespace

double AnnularWorkspace::volume() const {
  return M_PI * (radius_max * radius_max - radius_min * radius_min) * (height_max - height_min);
}

bool AnnularWorkspace::contains(const Eigen::Vector3d& p_W, double tolerance) const {
  const double r = axis.radius(p_W), h = axis.height(p_W);
  return r >= radius_min - tolerance && r <= radius_max + tolerance && h >= height_min - tolerance &&
         h <= height_max + tolerance;
}

std::optional<AnnularWorkspace> annularWorkspace(const Model& model, const WorkspaceDef& def) {
  model.requireOneValuePerJoint("the workspace");
  if (def.link < 0 || def.link >= static_cast<int>(model.links().size()))
    throw ModelError("link index " + std::to_string(def.link) + " out of range");
  const JointRanges ranges = def.ranges.lower.size() == 0 ? jointLimitRanges(model) : def.ranges;
  checkJointRanges(model, ranges);
  const std::vector<int> chain = movableChainToLink(model, def.link);
  if (chain.size() != 3) return std::nullopt;
  const Joint &j1 = model.joints()[chain[0]], &j2 = model.joints()[chain[1]], &j3 = model.joints()[chain[2]];
  if (!revolute(j1) || !revolute(j2) || j3.type != JointType::Prismatic) return std::nullopt;
  if (ranges.upper[j1.q_index] - ranges.lower[j1.q_index] < 2 * M_PI - 1e-9) return std::nullopt;

  const std::vector<Pose> X = computeLinkPoses(model, Eigen::VectorXd::Zero(model.dof()));
  AnnularWorkspace w;
  w.axis = firstJointAxis(model, def.link);
  w.joints[0] = chain[0];
  w.joints[1] = chain[1];
  w.joints[2] = chain[2];
  const Eigen::Vector3d& u = w.axis.direction;
  const Eigen::Vector3d a2 = X[j2.child_link].R * j2.axis, a3 = X[j3.child_link].R * j3.axis;
  if (u.cross(a2).norm() > kParallel || u.cross(a3).norm() > kParallel) return std::nullopt;
  w.s2 = a2.dot(u) > 0 ? 1.0 : -1.0;
  w.s3 = a3.dot(u) > 0 ? 1.0 : -1.0;

  const auto across = [&u](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(u) * u); };
  const Eigen::Vector3d P0 = X[def.link] * def.p_LP;
  const Eigen::Vector3d d1 = across(X[j2.child_link].p - w.axis.point), e = across(P0 - X[j2.child_link].p);
  w.l1 = d1.norm();
  w.l2 = e.norm();
  w.phase = std::atan2(d1.cross(e).dot(u), d1.dot(e));
  w.h0 = w.axis.height(P0);

  // the range of cos(t) for t = phase + s2 q2 over q2's interval
  const double ta = w.phase + w.s2 * ranges.lower[j2.q_index], tb = w.phase + w.s2 * ranges.upper[j2.q_index];
  const double t_lo = std::min(ta, tb), t_hi = std::max(ta, tb);
  const double c_max = containsPeriodic(t_lo, t_hi, 0.0) ? 1.0 : std::max(std::cos(ta), std::cos(tb));
  const double c_min = containsPeriodic(t_lo, t_hi, M_PI) ? -1.0 : std::min(std::cos(ta), std::cos(tb));
  const auto r = [&w](double c) { return std::sqrt(std::max(0.0, w.l1 * w.l1 + w.l2 * w.l2 + 2 * w.l1 * w.l2 * c)); };
  w.radius_min = r(c_min);
  w.radius_max = r(c_max);
  const double ha = w.h0 + w.s3 * ranges.lower[j3.q_index], hb = w.h0 + w.s3 * ranges.upper[j3.q_index];
  w.height_min = std::min(ha, hb);
  w.height_max = std::max(ha, hb);
  return w;
}

}  // namespace robot
