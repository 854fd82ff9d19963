#include "robot/builtin/builtin_robots.h"

#include <map>
#include <memory>
#include <mutex>

#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

namespace robot {
namespace {

void toyArmPoses(const Eigen::VectorXd& q, std::vector<Pose>& X_WL) {
  const std::array<Pose, 7> X = toyArmClosedFormPoses(Eigen::Vector3d(q[0], q[1], q[2]));
  X_WL.assign(X.begin(), X.end());
}

// a robot's URDF and model, made on first use
struct Made {
  std::once_flag urdf_once, model_once;
  std::string urdf;
  std::unique_ptr<Model> model;
};

Made& madeFor(const BuiltinRobot& robot) {
  static std::mutex mutex;
  static std::map<const BuiltinRobot*, std::unique_ptr<Made>> made;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<Made>& m = made[&robot];
  if (!m) m = std::make_unique<Made>();
  return *m;
}

}  // namespace

const std::vector<BuiltinRobot>& builtinRobots() {
  static const std::vector<BuiltinRobot> robots = [] {
    BuiltinRobot toy;
    toy.name = "toy_arm";
    toy.summary = "the homework's arm: two revolute joints, one prismatic, an end effector with two pads";
    toy.build = toyArmModel;
    toy.closed_form.links.assign(kToyArmFigureLinks.begin(), kToyArmFigureLinks.end());
    toy.closed_form.poses = toyArmPoses;
    return std::vector<BuiltinRobot>{toy};
  }();
  return robots;
}

const BuiltinRobot* findBuiltinRobot(const std::string& name) {
  for (const BuiltinRobot& r : builtinRobots())
    if (r.name == name) return &r;
  return nullptr;
}

std::string builtinRobotNames() {
  std::string out;
  for (const BuiltinRobot& r : builtinRobots()) out += (out.empty() ? "" : ", ") + r.name;
  return out;
}

const std::string& builtinRobotUrdf(const BuiltinRobot& robot) {
  Made& m = madeFor(robot);
  std::call_once(m.urdf_once, [&] { m.urdf = writeUrdf(robot.build()); });
  return m.urdf;
}

const Model& builtinRobotModel(const BuiltinRobot& robot) {
  Made& m = madeFor(robot);
  std::call_once(m.model_once,
                 [&] { m.model = std::make_unique<Model>(loadUrdfString(builtinRobotUrdf(robot), robot.name + ".urdf")); });
  return *m.model;
}

}  // namespace robot
