// The dynamics check: the joint accelerations Bullet applies in each step against the model's forward dynamics
// (robot/dynamics/dynamics.h) at the step's start, for a robot whose motors are off. A wrong inertia in the simulation (an
// import mistake: a centre of mass or an inertia frame misplaced) shows here while every kinematic check passes.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "robot/dynamics/dynamics.h"
#include "robot/model/model.h"
#include "sim/world.h"

namespace sim {

/// Compares a world's steps with the model's dynamics. Build it for the world's model and configuration; call
/// before() ahead of each World::step and after() behind it. Allocates nothing per step.
class DynamicsCheck {
 public:
  /// For a robot without mimic joints (Bullet holds mimic joints by constraints), fixed or floating (then the
  /// base's angular acceleration and its centre of mass's acceleration are compared too, with
  /// robot/dynamics/floating_dynamics.h); otherwise applies() is false and the calls do nothing.
  DynamicsCheck(const robot::Model& model, const WorldConfig& config);

  /// Whether the robot is one the check compares.
  bool applies() const { return data_ != nullptr; }
  /// Reads the joint state the coming step starts from.
  void before(const World& world);
  /// Compares the step just taken, unless it had contact points or a joint within reach of a limit (constraint
  /// forces the model does not have).
  void after(const World& world);

  /// The largest relative mismatch, |(qd[k+1] - qd[k]) / dt - qdd_model| / max(1, |qdd_model|), over the steps
  /// compared (for a floating base qd also holds the base's angular velocity and the velocity of its centre of
  /// mass, in the world frame); NaN once a step was not finite; -1 before any step was compared.
  double error() const { return error_; }
  /// The steps compared.
  long steps() const { return steps_; }
  /// Sets the relative mismatch above which a step disagrees (for firstDisagreement); none by default.
  void setTolerance(double tolerance) { tolerance_ = tolerance; }
  /// Where the first step over the tolerance disagreed: "step 17 (0.0708 s), joint 'elbow': mismatch 0.02" (the
  /// joint whose acceleration differs most there, or the base's angular or linear acceleration); empty while none
  /// has.
  const std::string& firstDisagreement() const { return first_; }
  /// The joints that reached Bullet's joint speed cap (World::speedCap), with the first step each did there:
  /// "joint 'j' reached Bullet's joint speed cap of 100 rad/s at step 240"; those steps are not compared (Bullet
  /// clamps the speed, which the model does not).
  const std::vector<std::string>& speedCapped() const { return capped_; }
  /// The links (with inertials) of the bodies whose mass properties in Bullet differ from those the URDF's
  /// inertials combine to (robot::bodyInertials against World::bodyInertials), to name what a failed check found.
  std::vector<std::string> suspects(const World& world) const;

 private:
  const robot::Model& model_;
  double dt_;
  std::unique_ptr<robot::DynamicsData> data_;
  Eigen::VectorXd q0_, qd0_, q1_, qd1_, zero_;
  bool floating_ = false;
  Eigen::Vector3d com_R_ = Eigen::Vector3d::Zero();  // the root body's centre of mass in the root frame, m
  robot::Pose X_WR0_;                                // the base at the step's start
  robot::Vector6d V0_ = robot::Vector6d::Zero();     // its twist there
  // the world-frame angular velocity of the base and the velocity of its centre of mass
  void baseVelocities(const robot::Pose& X_WR, const robot::Vector6d& V_R, Eigen::Vector3d& w_W,
                      Eigen::Vector3d& v_com_W) const;
  double error_ = -1;
  long steps_ = 0;
  long calls_ = 0;  // steps taken (after() calls)
  double tolerance_ = std::numeric_limits<double>::infinity();
  std::string first_;
  std::vector<std::string> capped_;
  std::vector<bool> capped_joint_;
  bool base_capped_ = false;
};

}  // namespace sim
