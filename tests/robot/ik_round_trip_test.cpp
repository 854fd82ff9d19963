// Inverse kinematics round trips on every robot file under ../shared/robots (where present) and assets/: the
// deepest link's pose at random in-limit configurations is reached again, inside the limits, from the zero seed;
// robots with floating or planar joints are refused with a message.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "model_samples.h"
#include "robot/builtin/toy_arm.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "robot/kinematics/kinematic_chain.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"

using Catch::Matchers::Contains;

namespace {

std::vector<std::string> robotFiles() {
  std::vector<std::string> files;
  for (const std::string& root : {std::string(ROBOSANDBOX_SOURCE_DIR "/../shared/robots"),
                                  std::string(ROBOSANDBOX_ASSETS_DIR)}) {
    std::error_code ec;
    if (!std::filesystem::is_directory(root, ec)) continue;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root, ec))
      if (e.path().extension() == ".urdf") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool withinLimits(const robot::Model& model, const Eigen::VectorXd& q) {
  for (int ji : model.movableJoints()) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    if (j.limited() && !j.mimics() && (q[j.q_index] < j.lower - 1e-12 || q[j.q_index] > j.upper + 1e-12))
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("inverse kinematics reaches again the tip pose of every robot at random configurations", "[robot][ik]") {
  std::vector<std::pair<std::string, robot::Model>> robots;
  robots.emplace_back("toy_arm", robot::toyArmModel());
  for (const std::string& f : robotFiles()) robots.emplace_back(f, robot::loadUrdfFile(f));
  REQUIRE(robots.size() >= 4);
  int solved_robots = 0;
  for (const auto& [name, model] : robots) {
    INFO(name);
    const int tip = robot::defaultTipLink(model);
    bool free = false;
    for (const robot::Joint& j : model.joints()) free = free || j.type == robot::JointType::Floating || j.planar;
    if (free) {
      CHECK_THROWS_WITH(robot::InverseKinematics(model, tip), Contains("solve for the arm with its base placed"));
      continue;
    }
    robot::InverseKinematics ik(model, tip);
    std::mt19937 rng(1);
    int converged = 0;
    const int targets = 30;
    for (int k = 0; k < targets; ++k) {
      const Eigen::VectorXd q_goal = test_models::randomConfiguration(model, rng);
      const robot::Pose X = robot::computeLinkPoses(model, q_goal)[static_cast<std::size_t>(tip)];
      Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
      const robot::IkResult r = ik.solve(X, q);
      CHECK(withinLimits(model, q));
      const robot::Pose reached = robot::computeLinkPoses(model, q)[static_cast<std::size_t>(tip)];
      // a success is never wrong: the answer's own pose is at the target
      if (r.converged) {
        ++converged;
        CHECK(robot::translationDistance(reached, X) <= 1e-6);
        CHECK(robot::rotationDistance(reached, X) <= 1e-6);
      } else {
        CHECK(r.position_error + r.rotation_error > 1e-6);
      }
    }
    CHECK(converged >= targets - 1);
    ++solved_robots;
  }
  CHECK(solved_robots >= 3);
}
