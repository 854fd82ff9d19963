// Forward kinematics of every link and every link's Jacobian against orocos-KDL reading the same URDF files,
// over 1000 random configurations per robot (KDL is a test-only dependency).
#include <catch2/catch.hpp>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>
#include <string>

#include "../robot/model_samples.h"
#include "robot/jacobian.h"
#include "robot/urdf_loader.h"

namespace {

constexpr int kConfigurations = 1000;
constexpr double kTolerance = 1e-12;

// One link as KDL sees it: the chain from the root, its solvers, and where each chain joint is in our q.
struct KdlLink {
  int link = -1;
  KDL::Chain chain;
  std::vector<int> q_index;  // per KDL joint of the chain
};

struct Worst {
  double position = 0, rotation = 0, space = 0, body = 0;
};

Worst compareWithKdl(const std::string& file) {
  const robot::Model model = robot::loadUrdfFile(file);
  KDL::Tree tree;
  REQUIRE(kdl_parser::treeFromFile(file, tree));
  const std::string root = model.links()[model.rootLink()].name;
  std::vector<KdlLink> links;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    if (l == model.rootLink()) continue;
    KdlLink k;
    k.link = l;
    REQUIRE(tree.getChain(root, model.links()[l].name, k.chain));
    for (const KDL::Segment& s : k.chain.segments) {
      if (s.getJoint().getType() == KDL::Joint::None) continue;
      const int j = model.findJoint(s.getJoint().getName());
      REQUIRE(j >= 0);
      k.q_index.push_back(model.joints()[j].q_index);
    }
    REQUIRE(static_cast<int>(k.q_index.size()) == static_cast<int>(k.chain.getNrOfJoints()));
    links.push_back(std::move(k));
  }

  std::mt19937 rng(2024);
  robot::JacobianData data(model);
  robot::Matrix6Xd J(6, model.dof());
  Worst worst;
  for (int n = 0; n < kConfigurations; ++n) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    robot::updateKinematics(model, q, data);
    for (const KdlLink& k : links) {
      KDL::JntArray qk(k.chain.getNrOfJoints());
      for (size_t i = 0; i < k.q_index.size(); ++i) qk(static_cast<unsigned>(i)) = q[k.q_index[i]];
      KDL::Frame F;
      REQUIRE(KDL::ChainFkSolverPos_recursive(k.chain).JntToCart(qk, F) >= 0);
      const robot::Pose& X = data.kinematics.X_WL[k.link];
      const Eigen::Matrix3d R_kdl = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(F.M.data);
      const Eigen::Vector3d p_kdl(F.p.x(), F.p.y(), F.p.z());
      worst.position = std::max(worst.position, (X.p - p_kdl).cwiseAbs().maxCoeff());
      worst.rotation = std::max(worst.rotation, (X.R - R_kdl).cwiseAbs().maxCoeff());

      // KDL's Jacobian: [v; w] in the base frame, v the velocity of the tip's origin
      KDL::Jacobian jac(k.chain.getNrOfJoints());
      REQUIRE(KDL::ChainJntToJacSolver(k.chain).JntToJac(qk, jac) >= 0);
      robot::Matrix6Xd tip = robot::Matrix6Xd::Zero(6, model.dof());
      for (size_t i = 0; i < k.q_index.size(); ++i)
        for (int r = 0; r < 6; ++r) tip(r, k.q_index[i]) += jac(static_cast<unsigned>(r), static_cast<unsigned>(i));
      robot::Matrix6Xd space(6, model.dof()), body(6, model.dof());
      for (int c = 0; c < model.dof(); ++c) {
        const Eigen::Vector3d v = tip.col(c).head<3>(), w = tip.col(c).tail<3>();
        space.col(c) << v - w.cross(X.p), w;  // the velocity of the body point at the world origin
        body.col(c) << X.R.transpose() * v, X.R.transpose() * w;
      }
      robot::linkJacobian(model, data, k.link, robot::TwistFrame::Space, J);
      worst.space = std::max(worst.space, (J - space).cwiseAbs().maxCoeff());
      robot::linkJacobian(model, data, k.link, robot::TwistFrame::Body, J);
      worst.body = std::max(worst.body, (J - body).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

void check(const std::string& name) {
  const Worst w = compareWithKdl(ROBOSANDBOX_ASSETS_DIR "/" + name + ".urdf");
  INFO(name << ": largest differences: position " << w.position << " m, rotation " << w.rotation << ", space Jacobian "
            << w.space << ", body Jacobian " << w.body);
  CHECK(w.position <= kTolerance);
  CHECK(w.rotation <= kTolerance);
  CHECK(w.space <= kTolerance);
  CHECK(w.body <= kTolerance);
}

}  // namespace

TEST_CASE("forward kinematics and jacobians of every toy-arm link match KDL at 1000 configurations",
          "[kdl][kinematics][jacobian]") {
  check("toy_arm");
}

TEST_CASE("forward kinematics and jacobians of every link of the 7-DoF arm match KDL at 1000 configurations",
          "[kdl][kinematics][jacobian]") {
  check("seven_dof_arm");
}

TEST_CASE("forward kinematics and jacobians of every link of the branched toy car match KDL at 1000 configurations",
          "[kdl][kinematics][jacobian]") {
  check("toy_car");
}
