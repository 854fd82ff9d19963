// A Bullet world holding one robot as a fixed-base btMultiBody, stepped headlessly; link poses read back in
// the same Pose type that robot/ computes, so simulation and analytic model compare directly.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "robot/model.h"
#include "sim/body_plan.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace sim {

/// Settings of a world, with defaults; checked once when the world is created.
struct WorldConfig {
  double timestep = 1.0 / 240.0;                            ///< s, > 0
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< m/s^2, in the world frame
  int solver_iterations = 50;                               ///< constraint solver iterations, >= 1
  double motor_kp = 1.0;             ///< position gain of the joint motors (Bullet's, dimensionless, (0, 1])
  double motor_kd = 1.0;             ///< velocity gain of the joint motors (dimensionless, >= 0)
  double default_effort = 1000.0;    ///< N or N m for joints whose URDF effort is 0 (unlimited)
  bool joint_motors = true;          ///< false: no motors, the joints move passively
  /// true: each motor asks for no more speed than its joint's URDF velocity limit, nor more than it can brake
  /// from, with half its effort, before the target (so saturated motors arrive without overshoot)
  bool motor_speed_limits = true;
  robot::Pose X_WR;                  ///< the fixed base's root link in the world
};

/// Thrown for an invalid world configuration or a model the simulator cannot take.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What one step reports; the step itself never throws.
enum class StepStatus { Ok, NonFinite };

/// How a drive to a configuration ended.
struct DriveResult {
  bool settled = false;     ///< true if every joint came within the tolerance and stopped before the time ran out
  int steps = 0;            ///< steps taken
  double settle_time = 0;   ///< s of simulated time until settled (the time run if not settled)
  double max_error = 0;     ///< largest |q - target| at the end, rad or m
};

/// One robot in a Bullet world (float64 Bullet). Joint values are the model's configuration vector q.
class World {
 public:
  /// Builds the multibody of `model` (kept by reference: it must outlive the world), with joint limits, one
  /// position motor per movable joint (holding q = 0 at first), colliders and gravity.
  /// @throws SimError for a bad config; robot::ModelError for a model that cannot be simulated.
  explicit World(const robot::Model& model, const WorldConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The model simulated.
  const robot::Model& model() const { return model_; }
  /// The configuration used.
  const WorldConfig& config() const { return config_; }
  /// Notes about parts of the model the simulator approximates or leaves out (for example mesh colliders).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Sets the joints to q with zero velocity, kinematically (SAPIEN's set_qpos), and points the motors at q.
  /// Allocates nothing.
  /// @throws robot::ModelError if q has the wrong size, a non-finite value or a value outside a limit.
  void setConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Points the joint motors at q (the joints then move there as the world steps). Checked like setConfiguration.
  /// Allocates (it sizes up the inertia each motor moves on the way to q).
  void setMotorTargets(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Advances the world by one timestep. Never throws.
  StepStatus step();
  /// Drives the joints to q with the motors, under gravity, stepping until every joint is within `tolerance`
  /// (rad or m) of q and slower than `tolerance` per second, or until `max_time` seconds have been simulated.
  DriveResult driveTo(const Eigen::Ref<const Eigen::VectorXd>& q, double max_time = 2.0, double tolerance = 1e-9);

  /// Reads every link frame back from Bullet, X_WL indexed like Model::links(). Allocates nothing.
  const std::vector<robot::Pose>& readLinkPoses();
  /// The current joint positions, rad or m, in q order.
  Eigen::VectorXd jointPositions() const;
  /// The current joint velocities, rad/s or m/s, in q order.
  Eigen::VectorXd jointVelocities() const;
  /// Simulated time since creation, s.
  double time() const { return time_; }

  /// The underlying Bullet objects, for benchmarks and tests.
  btMultiBody* multibody();
  btMultiBodyDynamicsWorld* dynamicsWorld();

 private:
  struct Bullet;
  // sets brake_accel_ for a drive from the current joint positions to q
  void planBraking(const Eigen::VectorXd& q);
  const robot::Model& model_;
  WorldConfig config_;
  MultibodyPlan plan_;
  std::unique_ptr<Bullet> bt_;
  std::vector<robot::Pose> X_WC_;  // per body: centre-of-mass frame in the world
  std::vector<robot::Pose> X_WL_;  // per link
  std::vector<std::string> warnings_;
  Eigen::VectorXd targets_;      // motor position targets, q order
  Eigen::VectorXd brake_accel_;  // per joint: deceleration the motor can count on, rad/s^2 or m/s^2
  double time_ = 0.0;
};

}  // namespace sim
