// Forward kinematics of every link and every link's Jacobian against orocos-KDL reading the same URDF files,
// over 1000 random configurations per robot (KDL is a test-only dependency).
#include <catch2/catch.hpp>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "../robot/model_samples.h"
#include "mimic_gripper.h"
#include "robot/kinematics/jacobian.h"
#include "robot/urdf/urdf_loader.h"

namespace {

constexpr int kConfigurations = 1000;
constexpr double kTolerance = 1e-12;

// One link as KDL sees it: the chain from the root, its solvers, and where each chain joint is in our q.
struct KdlLink {
  int link = -1;
  KDL::Chain chain;
  std::vector<int> joint;  // per KDL joint of the chain: our joint (a mimic joint's value follows its leader's q)
};

struct Worst {
  double position = 0, rotation = 0, space = 0, body = 0;
};

Worst compareWithKdl(const std::string& urdf, const std::string& source) {
  const robot::Model model = robot::loadUrdfString(urdf, source);
  KDL::Tree tree;
  REQUIRE(kdl_parser::treeFromString(urdf, tree));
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
      k.joint.push_back(j);
    }
    REQUIRE(static_cast<int>(k.joint.size()) == static_cast<int>(k.chain.getNrOfJoints()));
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
      // KDL reads mimic joints as joints of their own: given the expanded q, every joint's value
      for (size_t i = 0; i < k.joint.size(); ++i) qk(static_cast<unsigned>(i)) = model.joints()[k.joint[i]].valueAt(q);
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
      for (size_t i = 0; i < k.joint.size(); ++i) {
        const robot::Joint& j = model.joints()[k.joint[i]];
        for (int r = 0; r < 6; ++r) tip(r, j.q_index) += j.q_scale * jac(static_cast<unsigned>(r), static_cast<unsigned>(i));
      }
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

void checkUrdf(const std::string& name, const std::string& urdf) {
  const Worst w = compareWithKdl(urdf, name + ".urdf");
  INFO(name << ": largest differences: position " << w.position << " m, rotation " << w.rotation << ", space Jacobian "
            << w.space << ", body Jacobian " << w.body);
  CHECK(w.position <= kTolerance);
  CHECK(w.rotation <= kTolerance);
  CHECK(w.space <= kTolerance);
  CHECK(w.body <= kTolerance);
}

void check(const std::string& name) {
  std::ifstream in(ROBOSANDBOX_ASSETS_DIR "/" + name + ".urdf");
  REQUIRE(in);
  checkUrdf(name, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

// A branched tree whose joints take every path of forward kinematics: quarter-turn origins (as DH-style arms
// write them) with axes along +-x, +-y, +-z, origins turned about the joint axis, a general origin with an oblique
// axis, and fixed and prismatic joints whose frames are quarter-turned, turned about one axis or turned generally.
std::string quarterTurnUrdf() {
  struct J {
    const char *type, *parent, *xyz, *rpy, *axis;
  };
  const J joints[] = {
      {"revolute", "base", "0 0 0.3", "0 0 0", "0 0 -1"},
      {"revolute", "l1", "0 0 0", "-1.5707963267948966 0 0", "0 0 1"},
      {"continuous", "l2", "0 -0.3 0", "1.5707963267948966 0 3.141592653589793", "0 -1 0"},
      {"revolute", "l3", "0.08 0 0", "0 1.5707963267948966 0", "-1 0 0"},
      {"revolute", "l4", "0 0.2 0.1", "1.5707963267948966 -1.5707963267948966 0", "0 1 0"},
      {"revolute", "l5", "0 0 0.1", "0.4 0 1.5707963267948966", "1 0 0"},
      {"prismatic", "l6", "0.1 0 0", "0 0 1.5707963267948966", "0 0 -1"},
      {"fixed", "l7", "0 0 0.1", "0 0 -0.7853981633974483", "1 0 0"},
      {"revolute", "l8", "0 0.05 0", "0.3 -0.2 0.1", "0.6 0 0.8"},
      {"fixed", "l9", "0 0 0.1", "3.141592653589793 0 1.5707963267948966", "1 0 0"},
      {"prismatic", "l2", "0.1 0.1 0", "0.3 0.2 0.1", "0 1 0"},
      {"revolute", "l11", "0 0 0.2", "0 -1.5707963267948966 0", "0 0 1"},
      {"fixed", "l12", "0.1 0 0", "0.5 0.6 0.7", "1 0 0"},
      {"prismatic", "l3", "0 0 0.1", "-1.5707963267948966 0 0", "1 0 0"},
  };
  std::string urdf = "<robot name=\"quarter_turns\">\n  <link name=\"base\"/>\n";
  int n = 0;
  for (const J& j : joints) {
    const std::string child = "l" + std::to_string(++n);
    urdf += "  <link name=\"" + child + "\"/>\n  <joint name=\"j" + std::to_string(n) + "\" type=\"" + j.type +
            "\">\n    <parent link=\"" + j.parent + "\"/>\n    <child link=\"" + child + "\"/>\n    <origin xyz=\"" +
            j.xyz + "\" rpy=\"" + j.rpy + "\"/>\n    <axis xyz=\"" + j.axis + "\"/>\n";
    if (std::string(j.type) == "revolute" || std::string(j.type) == "prismatic")
      urdf += "    <limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/>\n";
    urdf += "  </joint>\n";
  }
  return urdf + "</robot>\n";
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

TEST_CASE("forward kinematics and jacobians of quarter-turn joint origins with negative axes match KDL at 1000 "
          "configurations",
          "[kdl][kinematics][jacobian]") {
  checkUrdf("quarter_turns", quarterTurnUrdf());
}

TEST_CASE("forward kinematics and jacobians of mimic joints match KDL on the expanded q at 1000 configurations",
          "[kdl][kinematics][jacobian][mimic]") {
  checkUrdf("mimic_gripper", test_models::kMimicGripperUrdf);
}
