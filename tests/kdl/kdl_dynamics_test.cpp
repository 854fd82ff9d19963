// Inverse dynamics, the mass matrix, gravity and Coriolis torques against orocos-KDL's recursive Newton-Euler
// over the same URDF files (KDL's tree solver: the arms branch at fixed joints, the toy car at its axles), at
// 1000 random states per robot; forward dynamics against the mass matrix and KDL's torques.
#include <catch2/catch.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "../robot/model_samples.h"
#include "mimic_gripper.h"
#include "robot/dynamics/dynamics.h"
#include "robot/urdf/urdf_loader.h"

namespace {

constexpr int kStates = 1000;
constexpr double kRelative = 1e-10;

std::string asset(const std::string& name) {
  std::ifstream in(ROBOSANDBOX_ASSETS_DIR "/" + name + ".urdf");
  REQUIRE(in);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// KDL's tree solver, with the map from KDL's joint numbers to the model's joints
struct KdlTree {
  KDL::Tree tree;
  std::vector<int> joint_of;  // per KDL joint number: our joint
};

KdlTree kdlTree(const robot::Model& model, const std::string& urdf) {
  KdlTree k;
  REQUIRE(kdl_parser::treeFromString(urdf, k.tree));
  k.joint_of.assign(k.tree.getNrOfJoints(), -1);
  for (const auto& [name, element] : k.tree.getSegments()) {
    const KDL::Segment& s = GetTreeElementSegment(element);
    if (s.getJoint().getType() == KDL::Joint::None) continue;
    const int j = model.findJoint(s.getJoint().getName());
    REQUIRE(j >= 0);
    k.joint_of[GetTreeElementQNr(element)] = j;
  }
  return k;
}

// KDL's torques for the model's (q, qd, qdd), mapped back to the model's values of q: a mimic joint's torque goes
// to its leader through its multiplier
Eigen::VectorXd kdlTorques(const robot::Model& model, const KdlTree& k, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity) {
  const unsigned n = k.tree.getNrOfJoints();
  KDL::JntArray jq(n), jqd(n), jqdd(n), tau(n);
  for (unsigned i = 0; i < n; ++i) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(k.joint_of[i])];
    jq(i) = j.valueAt(q);
    jqd(i) = j.q_scale * qd[j.q_index];
    jqdd(i) = j.q_scale * qdd[j.q_index];
  }
  KDL::TreeIdSolver_RNE solver(k.tree, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  REQUIRE(solver.CartToJnt(jq, jqd, jqdd, KDL::WrenchMap(), tau) >= 0);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(model.dof());
  for (unsigned i = 0; i < n; ++i) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(k.joint_of[i])];
    out[j.q_index] += j.q_scale * tau(i);
  }
  return out;
}

// |a - b| relative to the larger of |b| and 1 (torques of a few N m; near zero the difference itself)
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

void compareWithKdl(const std::string& name, const std::string& urdf) {
  const robot::Model model = robot::loadUrdfString(urdf, name + ".urdf");
  const KdlTree k = kdlTree(model, urdf);
  robot::DynamicsData data(model);
  const Eigen::Vector3d g = data.gravity_W;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = model.dof();
  double worst_tau = 0, worst_M = 0, worst_g = 0, worst_c = 0, worst_fd = 0, worst_sym = 0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    Eigen::VectorXd qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      qd[i] = normal(rng);
      qdd[i] = normal(rng);
    }
    worst_tau = std::max(worst_tau, relative(robot::inverseDynamics(model, data, q, qd, qdd),
                                             kdlTorques(model, k, q, qd, qdd, g)));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    worst_g = std::max(worst_g, relative(robot::gravityTorques(model, data, q), kdlTorques(model, k, q, zero, zero, g)));
    const Eigen::VectorXd g_kdl = kdlTorques(model, k, q, zero, zero, g);
    worst_c = std::max(worst_c, relative(robot::coriolisTorques(model, data, q, qd),
                                         kdlTorques(model, k, q, qd, zero, g) - g_kdl));
    Eigen::MatrixXd M_kdl(n, n);
    for (int i = 0; i < n; ++i)
      M_kdl.col(i) = kdlTorques(model, k, q, zero, Eigen::VectorXd::Unit(n, i), Eigen::Vector3d::Zero());
    const Eigen::MatrixXd& M = robot::massMatrix(model, data, q);
    worst_M = std::max(worst_M, relative(M, M_kdl));
    worst_sym = std::max(worst_sym, (M - M.transpose()).cwiseAbs().maxCoeff());
    REQUIRE(Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success);  // positive definite
    // forward dynamics undoes inverse dynamics
    const Eigen::VectorXd tau = robot::inverseDynamics(model, data, q, qd, qdd);
    worst_fd = std::max(worst_fd, relative(robot::forwardDynamics(model, data, q, qd, tau), qdd));
  }
  INFO(name << ": largest relative differences: tau " << worst_tau << ", M " << worst_M << ", g " << worst_g
            << ", C qd " << worst_c << ", ABA(RNEA) " << worst_fd << "; M asymmetry " << worst_sym);
  CHECK(worst_tau <= kRelative);
  CHECK(worst_M <= kRelative);
  CHECK(worst_g <= kRelative);
  CHECK(worst_c <= kRelative);
  CHECK(worst_sym == 0.0);
  CHECK(worst_fd <= 1e-9);
}

}  // namespace

TEST_CASE("inverse dynamics, mass matrix, gravity and Coriolis torques of the toy arm match KDL at 1000 states",
          "[kdl][dynamics]") {
  compareWithKdl("toy_arm", asset("toy_arm"));
}

TEST_CASE("inverse dynamics, mass matrix, gravity and Coriolis torques of the 7-DoF arm match KDL at 1000 states",
          "[kdl][dynamics]") {
  compareWithKdl("seven_dof_arm", asset("seven_dof_arm"));
}

TEST_CASE("inverse dynamics, mass matrix, gravity and Coriolis torques of the branched toy car match KDL at 1000 "
          "states",
          "[kdl][dynamics]") {
  compareWithKdl("toy_car", asset("toy_car"));
}

TEST_CASE("the 7-DoF arm's mass matrix, gravity and Coriolis torques match KDL's ChainDynParam on its tip chain",
          "[kdl][dynamics]") {
  const std::string urdf = asset("seven_dof_arm");
  const robot::Model model = robot::loadUrdfString(urdf, "seven_dof_arm.urdf");
  KDL::Tree tree;
  REQUIRE(kdl_parser::treeFromString(urdf, tree));
  // the arm is one chain, from its root to the deepest link (fixed links after the last joint included)
  int tip = 0, deepest = -1;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    int depth = 0;
    for (int j = model.links()[static_cast<std::size_t>(l)].parent_joint; j >= 0;
         j = model.links()[static_cast<std::size_t>(model.joints()[static_cast<std::size_t>(j)].parent_link)].parent_joint)
      ++depth;
    if (depth > deepest) deepest = depth, tip = l;
  }
  REQUIRE(deepest + 1 == static_cast<int>(model.links().size()));
  KDL::Chain chain;
  REQUIRE(tree.getChain(model.links()[static_cast<std::size_t>(model.rootLink())].name,
                        model.links()[static_cast<std::size_t>(tip)].name, chain));
  REQUIRE(static_cast<int>(chain.getNrOfJoints()) == model.dof());
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  robot::DynamicsData data(model);
  std::mt19937 rng(5);
  double worst = 0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    Eigen::VectorXd qd = Eigen::VectorXd::Random(model.dof());
    KDL::JntArray jq(chain.getNrOfJoints()), jqd(chain.getNrOfJoints()), grav(chain.getNrOfJoints()),
        cor(chain.getNrOfJoints());
    KDL::JntSpaceInertiaMatrix M(chain.getNrOfJoints());
    for (unsigned i = 0; i < chain.getNrOfJoints(); ++i) {
      jq(i) = q[i];
      jqd(i) = qd[i];
    }
    REQUIRE(dyn.JntToMass(jq, M) >= 0);
    REQUIRE(dyn.JntToGravity(jq, grav) >= 0);
    REQUIRE(dyn.JntToCoriolis(jq, jqd, cor) >= 0);
    worst = std::max(worst, relative(robot::massMatrix(model, data, q), M.data));
    worst = std::max(worst, relative(robot::gravityTorques(model, data, q), grav.data));
    worst = std::max(worst, relative(robot::coriolisTorques(model, data, q, qd), cor.data));
  }
  INFO("largest relative difference " << worst);
  CHECK(worst <= kRelative);
}

TEST_CASE("dynamics of a gripper with chained mimic joints match KDL on the expanded joints at 1000 states",
          "[kdl][dynamics][mimic]") {
  compareWithKdl("mimic_gripper", test_models::kMimicGripperUrdf);
}
