#include "bench_robots.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <iterator>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>
#include <stdexcept>

#include "bench_common.h"
#include "robot/urdf/urdf_loader.h"

namespace bench {
namespace {

BenchRobot makeRobot(const std::string& urdf, const std::string& tip) {
  robot::Model model = robot::loadUrdfString(urdf, tip + ".urdf");
  KDL::Tree tree;
  KDL::Chain chain;
  if (!kdl_parser::treeFromString(urdf, tree) || !tree.getChain(model.links()[model.rootLink()].name, tip, chain))
    throw std::runtime_error("KDL could not read the chain to " + tip);
  std::mt19937 rng(2026);
  std::vector<Eigen::VectorXd> qs(1024, Eigen::VectorXd(model.dof()));
  for (auto& q : qs)
    for (int i = 0; i < model.dof(); ++i) {
      const robot::Joint& j = model.joints()[model.movableJoints()[i]];
      q[i] = std::uniform_real_distribution<double>(j.limited() ? j.lower : -M_PI, j.limited() ? j.upper : M_PI)(rng);
    }
  const int tip_index = model.findLink(tip);
  return BenchRobot{std::move(model), tip_index, chain, std::move(qs)};
}

}  // namespace

const BenchRobot& toyArmRobot() {
  static const BenchRobot r = makeRobot(toyArmUrdf(), "right_pad");
  return r;
}

const BenchRobot& sevenDof() {
  static const BenchRobot r = [] {
    std::ifstream in(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return makeRobot(text, "end_effector");
  }();
  return r;
}

const BenchRobot* panda() {
  static const std::unique_ptr<BenchRobot> r = []() -> std::unique_ptr<BenchRobot> {
    const char* env = std::getenv("ROBOSANDBOX_PANDA_URDF");
    std::ifstream in(env ? std::string(env)
                         : std::string(ROBOSANDBOX_SOURCE_DIR
                                       "/../shared/robots/example-robot-data/robots/panda_description/urdf/panda.urdf"));
    if (!in) return nullptr;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::make_unique<BenchRobot>(makeRobot(text, "panda_hand"));
  }();
  return r.get();
}

const PandaWithMeshes* pandaWithMeshes() {
  static const std::unique_ptr<PandaWithMeshes> r = []() -> std::unique_ptr<PandaWithMeshes> {
    const std::string robots = ROBOSANDBOX_SOURCE_DIR "/../shared/robots";
    const std::string urdf = robots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
    if (!std::ifstream(urdf)) return nullptr;
    robot::UrdfLoadOptions load;
    load.packages.package_paths = {robots};
    robot::Model model = robot::loadUrdfFile(urdf, load);
    std::vector<robot::DisabledCollision> disabled =
        robot::readSrdfDisabledCollisions(robot::findSrdfBeside(urdf), model);
    return std::make_unique<PandaWithMeshes>(PandaWithMeshes{std::move(model), std::move(disabled)});
  }();
  return r.get();
}

world::BodyDef staticBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
  world::BodyDef b;
  b.name = name;
  b.is_static = true;
  b.geometry = robot::Geometry::box(size);
  b.X_WB.p = at;
  return b;
}

}  // namespace bench
