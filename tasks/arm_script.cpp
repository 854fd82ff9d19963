#include "tasks/arm_script.h"

#include <cmath>

namespace tasks {

robot::Pose topDownGrasp(const Eigen::Vector3d& p_W, double yaw) {
  const Eigen::Quaterniond R = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) *
                               Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  return robot::Pose::fromQuaternion(R, p_W);
}

std::vector<TaskParam> withEpisodeParams(std::vector<TaskParam> params) {
  params.push_back({"grip_force", 20.0, "N", "each finger's force limit", 1.0, 200.0});
  params.push_back({"timestep", 1.0 / 240.0, "s", "the simulation's timestep", 1e-4, 0.01});
  // a task needs the joints within millimetres, not the 1e-9 of the robot's default (400 for the panda, 5x the
  // cost of a step); a grasped cube slips 0.02 mm over 2 s with 50
  params.push_back({"solver_iterations", 50, "", "the constraint solver's iterations per step", 1, 1000});
  return params;
}

std::unique_ptr<sim::World> episodeWorld(const TaskRobot& robot, const TaskParams& params) {
  sim::WorldConfig config;
  config.timestep = params["timestep"];
  config.solver_iterations = static_cast<int>(std::lround(params["solver_iterations"]));
  config.ground.enabled = true;
  auto world = std::make_unique<sim::World>(*robot.model, config);
  Eigen::VectorXd start = robot.home;
  start[robot.finger] = kFingerOpen;
  world->setConfiguration(start);
  sim::DriveProperty gripper;
  gripper.stiffness = 1e4;  // N/m: closed on an object, the drive presses with its force limit
  gripper.damping = 50.0;   // N s/m
  gripper.force_limit = params["grip_force"];
  world->setDriveProperty(robot.finger, gripper);
  return world;
}

world::BodyDef boxBody(const std::string& name, const Eigen::Vector3d& half, double mass, double friction,
                       const robot::Pose& X_WB) {
  world::BodyDef box;
  box.name = name;
  box.geometry = robot::Geometry::box(2.0 * half);
  box.mass = mass;
  box.friction = friction;
  box.X_WB = X_WB;
  box.rgba = Eigen::Vector4d(0.85, 0.2, 0.2, 1.0);
  return box;
}

world::BodyDef groundSlab() {
  robot::Pose X_WS;
  X_WS.p = Eigen::Vector3d(0, 0, -0.02);
  world::BodyDef slab = boxBody("ground", Eigen::Vector3d(2.0, 2.0, 0.01), 1.0, 0.5, X_WS);
  slab.is_static = true;
  return slab;
}

ArmScript::ArmScript(const TaskRobot& robot, sim::World& world, std::function<void()> judge, EpisodeLog* log)
    : robot_(robot), world_(world), judge_(std::move(judge)), ik_(*robot.model, robot.tool_link),
      target_(world.jointPositions()), step_target_(target_), log_(log) {
  if (log_) log_->record(world_, 0, step_target_);
}

ArmScript::~ArmScript() {
  if (log_) log_->end(world_, steps_, step_target_);
}

bool ArmScript::reach(const robot::Pose& X_WT, const Eigen::VectorXd& seed, Eigen::VectorXd& q) {
  q = seed;
  return ik_.solve(X_WT, q).converged;
}

void ArmScript::stepTo(const Eigen::VectorXd& q) {
  world_.setMotorTargets(q);
  diverged_ = world_.step() != sim::StepStatus::Ok;
  ++steps_;
  step_target_ = q;
  if (!diverged_) judge_();
  if (log_) log_->record(world_, steps_, step_target_);
}

void ArmScript::move(const Eigen::VectorXd& to, double seconds, double width) {
  const double h = world_.config().timestep;
  const int n = std::max(1, static_cast<int>(std::lround(seconds / h)));
  const Eigen::VectorXd from = target_;
  Eigen::VectorXd q(from.size());
  for (int k = 1; k <= n && !diverged_; ++k) {
    const double s = 0.5 - 0.5 * std::cos(M_PI * k / n);
    q = from + (to - from) * s;
    q[robot_.finger] = width;
    stepTo(q);
  }
  target_ = to;
}

void ArmScript::follow(const plan::TimedPath& path, double width) {
  if (path.q.empty()) return;
  const double h = world_.config().timestep;
  const int n = std::max(1, static_cast<int>(std::ceil(path.duration / h - 1e-9)));
  Eigen::VectorXd q(target_.size());
  std::size_t i = 0;  // the sample at or before the step's time
  for (int k = 1; k <= n && !diverged_; ++k) {
    const double t = std::min(k * h, path.duration);
    while (i + 1 < path.times.size() && path.times[i + 1] <= t) ++i;
    if (i + 1 < path.times.size()) {
      const double s = (t - path.times[i]) / (path.times[i + 1] - path.times[i]);
      q = path.q[i] + (path.q[i + 1] - path.q[i]) * s;
    } else {
      q = path.q.back();
    }
    q[robot_.finger] = width;
    stepTo(q);
  }
  target_ = path.q.back();
}

double ArmScript::grasp(const Eigen::VectorXd& above, const Eigen::VectorXd& down) {
  move(above, 1.2, kFingerOpen);
  move(down, 0.8, kFingerOpen);
  hold(0.5, 0.0);  // close
  return fingerWidth();
}

robot::Pose ArmScript::toolPose() { return world_.readLinkPoses()[static_cast<std::size_t>(robot_.tool_link)]; }

std::string divergedFailure(const sim::World& world) { return "the simulation diverged: " + world.divergence(); }

}  // namespace tasks
