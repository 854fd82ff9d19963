// Test inputs shared by the kinematics tests: random branched models with tilted axes and rotated joint frames,
// random configurations within limits, and derivatives of forward kinematics by central differences.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "robot/kinematics/kinematics.h"
#include "robot/model/model.h"
#include "robot/math/pose.h"

namespace test_models {

/// A random tree of `links` links: every joint type, axes in random directions, origins with random rpy and
/// offsets up to 0.5 m, limits wide enough to cover a full turn for half the revolute joints.
inline robot::Model randomTree(unsigned seed, int links = 9) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  robot::ModelDef d;
  d.name = "random_tree_" + std::to_string(seed);
  for (int i = 0; i < links; ++i) d.links.push_back(robot::LinkDef{"l" + std::to_string(i), {}, {}, {}});
  const robot::JointType types[] = {robot::JointType::Revolute, robot::JointType::Continuous,
                                    robot::JointType::Prismatic, robot::JointType::Revolute, robot::JointType::Fixed};
  for (int i = 1; i < links; ++i) {
    robot::JointDef j;
    j.name = "j" + std::to_string(i);
    j.type = types[rng() % 5];
    j.parent = "l" + std::to_string(rng() % i);  // any earlier link: a tree with branches
    j.child = "l" + std::to_string(i);
    j.X_PJ =
        robot::Pose::fromRpy({M_PI * u(rng), M_PI * u(rng), M_PI * u(rng)}, {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
    j.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    j.lower = j.type == robot::JointType::Prismatic ? -0.7 : -3.0;
    j.upper = j.type == robot::JointType::Prismatic ? 0.7 : 3.0;
    d.joints.push_back(j);
  }
  return robot::Model::create(d);
}

/// A configuration drawn uniformly within the joint limits; continuous joints in [-pi, pi].
inline Eigen::VectorXd randomConfiguration(const robot::Model& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const robot::Joint& j = model.joints()[model.movableJoints()[i]];
    const double lo = j.limited() ? j.lower : -M_PI, hi = j.limited() ? j.upper : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/// The derivatives dX_WL/dq_i of every link pose (rotation and translation), by central differences with a
/// step of 0.5. For a revolute joint the difference is divided by 2 sin(h) instead of 2 h: every entry of
/// every pose is affine in (cos q_i, sin q_i) (one rotation factor about a fixed axis), for which this quotient
/// is exact for any h; for a prismatic joint the entries are affine in q_i and 2 h is exact. What remains is
/// rounding, about 1e-15 for poses of a few metres.
struct PoseDerivative {
  Eigen::Matrix3d dR;
  Eigen::Vector3d dp;
};
inline std::vector<PoseDerivative> poseDerivatives(const robot::Model& model, const Eigen::VectorXd& q, int i) {
  constexpr double h = 0.5;
  const robot::Joint& j = model.joints()[model.movableJoints()[i]];
  const double denominator = j.type == robot::JointType::Prismatic ? 2 * h : 2 * std::sin(h);
  Eigen::VectorXd qp = q, qm = q;
  qp[i] += h;
  qm[i] -= h;
  const std::vector<robot::Pose> plus = robot::computeLinkPoses(model, qp), minus = robot::computeLinkPoses(model, qm);
  std::vector<PoseDerivative> d(plus.size());
  for (size_t l = 0; l < plus.size(); ++l) {
    d[l].dR = (plus[l].R - minus[l].R) / denominator;
    d[l].dp = (plus[l].p - minus[l].p) / denominator;
  }
  return d;
}

/// The vector of the skew-symmetric part of S.
inline Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

}  // namespace test_models
