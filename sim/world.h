// A Bullet world holding one robot as a btMultiBody (fixed or floating base), stepped headlessly; link poses read back in
// the same Pose type that robot/ computes, so simulation and analytic model compare directly.
#pragma once

#include <cassert>
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh_file.h"
#include "robot/dynamics/dynamics.h"
#include "robot/model/model.h"
#include "robot/math/spatial.h"
#include "sim/body_plan.h"
#include "world/body_def.h"
#include "world/drive_property.h"
#include "world/link_material.h"
#include "world/world_settings.h"
#include "sim/convex_hull.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btCollisionShape;

namespace sim {

using world::kMaxBodyOverlaps;
using world::kMaxTimestep;
using world::kMinTimestep;
/// The most free rigid bodies a world holds (world::kMaxBodies).
inline constexpr int kMaxRigidBodies = world::kMaxBodies;

/// Bullet's allocator while this library is linked: malloc, throwing std::bad_alloc where it returns null (Bullet's
/// own returns null and crashes on it). A step that runs out of memory throws std::bad_alloc, the one exception of
/// a step.
void* allocateForBullet(std::size_t bytes);

/// Settings of a world, with defaults; checked once when the world is created: the world's settings and what
/// only the simulation needs (its joint motors, where the robot is, how meshes are read).
struct WorldConfig : world::WorldSettings {
  using Drive = world::Drive;
  double motor_kp = 1.0;             ///< position gain of the joint motors (Bullet's, dimensionless, (0, 1])
  double motor_kd = 1.0;             ///< velocity gain of the joint motors (dimensionless, >= 0)
  double default_effort = 1000.0;    ///< N or N m for joints whose URDF effort is 0 (unlimited)
  bool joint_motors = true;          ///< false: no motors, the joints move passively
  /// true: each motor asks for no more speed than its joint's URDF velocity limit, nor more than it can brake
  /// from, with half its effort, before the target (so saturated motors arrive without overshoot)
  bool motor_speed_limits = true;
  robot::Pose X_WR;                  ///< the root link in the world (for a floating base: its initial pose)
  /// Reads the vertices of collision meshes, each simulated as its convex hull (mesh/: assimp); unset: collision
  /// meshes are left out, with a warning
  MeshVertexReader mesh_vertices = &mesh::readMeshVertices;
  /// For testing the dynamics check: an inertial handed to Bullet for one link instead of the model's (an import
  /// mistake made on purpose); link -1 (the default) hands every link its own.
  struct InertialOverride {
    int link = -1;             ///< index into Model::links()
    robot::Inertial inertial;  ///< what Bullet gets for it
  } inertial_override;
};

/// What the robot's collision geometry became in the simulation.
struct CollisionShapes {
  int primitives = 0;   ///< boxes, spheres, cylinders and capsules
  int mesh_hulls = 0;   ///< meshes simulated as convex hulls
  int hull_points = 0;  ///< the vertices of those hulls, all together
  int left_out = 0;     ///< shapes not simulated (each with a warning)
};

/// The solver iterations a world of `model` takes when its settings give none (0): 50 per movable joint on the
/// longest chain from the root, 50 to 1000. With 50 in all, a 7-joint arm under gravity keeps a steady error of
/// 1e-6 to 1e-5 (the panda 9.8e-7 m, 2.9e-6 rad at one pose).
int defaultSolverIterations(const robot::Model& model);

/// Bullet's joint speed cap for `model`, rad/s or m/s: 100 (Bullet's default), or the fastest joint's velocity
/// limit where that is higher (so that no joint is held below its own limit).
double jointSpeedCap(const robot::Model& model);

/// Thrown for an invalid world configuration or a model the simulator cannot take.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a joint motor is driven: to a position target (the default), at a velocity, not at all, or by the joint's
/// own spring-damper drive (World::setDriveProperty; Bullet's motor is then off).
enum class MotorMode : unsigned char { Position, Velocity, Free, Pd };

/// A joint's spring-damper drive (world::DriveProperty): SAPIEN's set_drive_property. The spring and damper are
/// integrated implicitly over the inertia the joint moves by itself (robot::eachJointInertia), so that no
/// stiffness makes the step unstable; a single joint follows the continuous law to first order in the timestep.
/// The mimic joints of a driven leader get the same drive, aimed at multiplier x the leader's targets + offset,
/// in place of their rigid coupling: the two fingers of a gripper each press with up to force_limit.
using world::DriveProperty;

/// A free body's velocity, world frame.
struct BodyVelocity {
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  ///< of its centre of mass, m/s
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  ///< angular, rad/s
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

/// One side of a contact: a robot link, a free body or the ground plane.
struct ContactSide {
  enum class Kind : unsigned char { Link, Body, Ground };
  Kind kind = Kind::Ground;
  int index = -1;  ///< into Model::links() for a link, World::rigidBodies() for a body; -1 for the ground
};

/// One contact point of the last step, as Bullet's solver resolved it. The two sides are ordered as the pose log
/// lists them: links first (by index), then free bodies, the ground last.
struct ContactPoint {
  ContactSide a, b;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< m, world frame: midway between the two surfaces' points
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  ///< unit normal, world frame, from b towards a: the
                                                   ///< direction in which the normal force pushes a
  double normal_force = 0.0;    ///< N, >= 0: the solver's normal impulse over the timestep
  double friction_force = 0.0;  ///< N, >= 0: the magnitude of the friction force in the tangent plane
  double distance = 0.0;        ///< m, separation of the surfaces (negative: they overlap)
};

/// One robot in a Bullet world (float64 Bullet). Joint values are the model's configuration vector q; a floating
/// base's pose is state besides q (read it with basePose()).
class World {
 public:
  /// Builds the multibody of `model` (kept by reference: it must outlive the world), with joint limits, one
  /// position motor per movable joint (holding q = 0 at first), colliders and gravity.
  /// @throws SimError for a bad config, a massless floating base or an inertia no rigid body has (the triangle
  /// inequality); robot::ModelError for a model that cannot be simulated.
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
  /// What the robot's collision geometry became in the simulation.
  const CollisionShapes& collisionShapes() const { return collision_shapes_; }
  /// The contact points Bullet's collision detection found in the last step, between any two colliders
  /// (robot links, free bodies, the ground), touching or within Bullet's contact margin.
  int contactPointCount() const;
  /// Every contact point of the last step (those contactPointCount() counts), with the forces the solver applied;
  /// `out` is cleared first and allocates only when it grows.
  void readContacts(std::vector<ContactPoint>& out) const;
  /// Each body's mass properties as handed to Bullet (its mass and principal moments read back from the
  /// btMultiBody, its centre-of-mass frame as placed), parents first: what robot::bodyInertials gives for the model.
  std::vector<robot::BodyInertial> bodyInertials() const;

  /// Sets the joints to q with zero velocity, kinematically (SAPIEN's set_qpos), and points the motors at q
  /// (every motor in position mode; a joint with a drive property keeps it, aimed at q). A floating base keeps its pose. Allocates nothing.
  /// @throws robot::ModelError if q has the wrong size, a non-finite value or a value outside a limit.
  void setConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Points the joint motors at q (the joints then move there as the world steps), every motor in position
  /// mode (a joint with a drive property keeps it, aimed at q). Checked like setConfiguration.
  /// Allocates (it sizes up the inertia each motor moves on the way to q).
  void setMotorTargets(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Points the motors at q with feed-forward joint velocity qdot (rad/s or m/s) along a trajectory, without
  /// re-planning their braking (see setMotorTargets, which a trajectory should be started with). Values outside
  /// a joint's limits are clamped to them; motors in velocity mode are left alone. Allocates nothing and never
  /// throws; q and qdot must have dof() values. `qddot`, if given (dof() values, rad/s^2 or m/s^2), is the
  /// reference's acceleration that the feed-forward torques include until the next call or setMotorTargets.
  void trackMotorTargets(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
                         const Eigen::VectorXd* qddot = nullptr);
  /// Puts the motor of joint `qi` (q index) in velocity mode: it drives the joint at `velocity` (rad/s or m/s,
  /// clamped to the URDF velocity limit when there is one) with at most its URDF effort, as a wheel motor does,
  /// until setMotorTargets or setConfiguration puts it back in position mode. Allocates nothing.
  /// @throws robot::ModelError "joint index: expected 0 to N-1, got M" or for a non-finite velocity; SimError
  /// when the world was made without motors.
  void setMotorVelocity(int qi, double velocity);
  /// Releases the motor of joint `qi`: the joint then moves freely (a free-rolling wheel, say) until
  /// setMotorTargets or setConfiguration takes hold of it again. Allocates nothing.
  /// @throws robot::ModelError for an index out of range.
  void releaseMotor(int qi);
  /// How much of its effort limit the motor of joint `qi` used in the last step: |impulse| / (effort x timestep),
  /// from 0 to 1 (0 without motors). @throws robot::ModelError for an index out of range.
  double motorLoad(int qi) const;
  /// The torque or force on joint qi in the last step from its motor and its feed-forward term together (N m or
  /// N; 0 with the motors off). The motor's share is its constraint impulse over the timestep.
  double jointEffort(int qi) const;
  /// Gives joint `qi` a spring-damper drive (SAPIEN's set_drive_property): its Bullet motor is switched off and
  /// the joint is driven, every step, toward its position target (the current one; setMotorTargets and
  /// setConfiguration set it) and velocity target (0; setMotorVelocity sets it). Allocates the drive's workspace
  /// on the first call.
  /// @throws robot::ModelError for an index outside q; SimError naming the joint for a negative or non-finite
  /// stiffness or damping, or a force limit that is not > 0.
  void setDriveProperty(int qi, const DriveProperty& drive);
  /// The drive property of joint `qi` (all zero while it has none).
  const DriveProperty& driveProperty(int qi) const { return drives_.at(static_cast<std::size_t>(qi)); }
  /// Sets the joint torques or forces added every step until changed (SAPIEN's set_qf), N m or N, q order.
  /// @throws robot::ModelError "expected N joint forces, got M" or for a non-finite value.
  void setJointForces(const Eigen::Ref<const Eigen::VectorXd>& qf);
  /// The joint torques or forces set by setJointForces (zero by default), q order.
  const Eigen::VectorXd& jointForces() const { return qf_; }
  /// Sets the contact material of link `li`'s collider (Model::links() index). Links welded by fixed joints share
  /// one collider, so the material applies to all of them. Takes effect at the next step.
  /// @throws SimError for an index out of range or a value out of its range, naming the link.
  void setLinkMaterial(int li, const world::LinkMaterial& material);
  /// The contact material of link `li`'s collider (WorldConfig::link_friction and zeros until set).
  /// @throws SimError for an index out of range.
  world::LinkMaterial linkMaterial(int li) const;
  /// How the motor of joint `qi` is driven now.
  MotorMode motorMode(int qi) const {
    assert(qi >= 0 && qi < static_cast<int>(motor_mode_.size()));
    return motor_mode_[qi];
  }
  /// Sets the joint velocities (rad/s or m/s, q order), keeping the positions.
  /// @throws robot::ModelError "expected N joint velocities, got M" or for a non-finite value.
  void setJointVelocities(const Eigen::Ref<const Eigen::VectorXd>& qdot);
  /// Writes the joint positions and velocities into q and qdot, which must have dof() entries. Allocates nothing.
  void readJointState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const;
  /// Advances the world by one timestep. Throws only std::bad_alloc, when memory runs out (then on every later
  /// call: Bullet's state is unknown). NonFinite when a joint, the floating base or a free body left the finite
  /// numbers (divergence() names it).
  StepStatus step();
  /// What went non-finite first, and when: "body 'crate' at 0.25 s", "link 'arm' at ...", "the floating base
  /// ('base') at ..."; empty while every state is finite.
  const std::string& divergence() const { return divergence_; }
  /// Drives the joints to q with the motors, under gravity, stepping until every joint is within `tolerance`
  /// (rad or m) of q and slower than `tolerance` per second, or until `max_time` seconds have been simulated.
  DriveResult driveTo(const Eigen::Ref<const Eigen::VectorXd>& q, double max_time = 2.0, double tolerance = 1e-9);

  /// Adds a free rigid body and returns its index (0, 1, ... in the order added).
  /// @throws SimError naming the body for a non-positive mass or size, a mesh, a non-finite number, a
  /// duplicate name, one body more than kMaxRigidBodies, or one overlapping pair more than kMaxBodyOverlaps.
  int addRigidBody(const world::BodyDef& def);
  /// Places free body `bi` at X_WB (its velocity kept). @throws SimError for a bad index or a non-finite pose.
  void setBodyPose(int bi, const robot::Pose& X_WB);
  /// Sets free body `bi`'s velocity: of its centre, m/s, and angular, rad/s, both in the world frame.
  /// @throws SimError for a bad index, a static body or a non-finite value.
  void setBodyVelocity(int bi, const Eigen::Vector3d& v_WB, const Eigen::Vector3d& w_WB);
  /// Free body `bi`'s velocity now (world frame). @throws SimError for a bad index.
  BodyVelocity bodyVelocity(int bi) const;
  /// Applies force f_W (N) at the world point p_W (m) and torque tau_W (N m) to free body `bi` for the next step
  /// only (world frame). A static body takes no force. @throws SimError for a bad index or a non-finite value.
  void applyBodyWrench(int bi, const Eigen::Vector3d& f_W, const Eigen::Vector3d& tau_W, const Eigen::Vector3d& p_W);
  /// The index of the free body named `name`, or -1.
  int bodyIndex(const std::string& name) const;
  /// The free bodies' definitions, in the order added.
  const std::vector<world::BodyDef>& rigidBodies() const { return body_defs_; }
  /// Reads every free body's pose back, X_WB indexed like rigidBodies(). Allocates nothing.
  const std::vector<robot::Pose>& readBodyPoses();

  /// The root link's pose in the world, X_WR: the base pose (constant for a fixed base).
  robot::Pose basePose() const;
  /// The root link's twist V_R = [v; w]: the velocity of its origin and its angular velocity, both in its own
  /// frame (m/s, rad/s; zero for a fixed base), as robot/dynamics/floating_dynamics.h takes it.
  robot::Vector6d baseTwist() const;
  /// Reads every link frame back from Bullet, X_WL indexed like Model::links(). Allocates nothing.
  const std::vector<robot::Pose>& readLinkPoses();
  /// The current joint positions, rad or m, in q order.
  Eigen::VectorXd jointPositions() const;
  /// The current joint velocities, rad/s or m/s, in q order.
  Eigen::VectorXd jointVelocities() const;
  /// Simulated time since creation, s.
  double time() const { return time_; }
  /// Bullet's cap on every joint's speed, rad/s or m/s: its default of 100, raised to the largest URDF velocity
  /// limit of the robot's joints.
  double speedCap() const { return speed_cap_; }

  /// The underlying Bullet objects, for benchmarks and tests.
  btMultiBody* multibody();
  btMultiBodyDynamicsWorld* dynamicsWorld();

 private:
  struct Bullet;
  // sets brake_accel_ for a drive from the current joint positions to q
  void planBraking(const Eigen::VectorXd& q);
  // puts every motor in position mode, aimed at targets_ with zero velocity
  void holdPositions();
  // aims each mimic joint's coupling motor at its leader's current position and velocity, as coupled
  void holdMimicJoints();
  // sets each mimic joint's position and velocity from its leader's
  void placeMimicJoints();
  // the q index checked, for the motor-mode setters
  const robot::Joint& checkedJoint(int qi) const;
  // the free body `bi`, checked (SimError for an index out of range)
  const world::BodyDef& checkedBody(int bi) const;
  // adds the ground plane of the config, if any
  void addGround();
  // the convex hull collider of a collision mesh, or null with `why` (a warning) when it cannot be made
  std::unique_ptr<btCollisionShape> meshCollisionShape(const std::string& what, const robot::Geometry& g,
                                                       std::string& why);
  const robot::Model& model_;
  WorldConfig config_;
  MultibodyPlan plan_;
  std::unique_ptr<Bullet> bt_;
  std::vector<robot::Pose> X_WC_;  // per body: centre-of-mass frame in the world
  std::vector<robot::Pose> X_WL_;  // per link
  std::vector<std::string> warnings_;
  CollisionShapes collision_shapes_;
  std::vector<world::BodyDef> body_defs_;
  std::vector<robot::Pose> X_WB_;  // per free body
  int body_overlaps_ = 0;
  bool out_of_memory_ = false;     // a step ran out of memory inside Bullet, whose state is then unknown
  double speed_cap_ = 100.0;       // Bullet's joint speed cap, rad/s or m/s (btMultiBody's maximum coordinate velocity)          // pairs of free bodies whose bounding spheres overlap where they were added
  Eigen::VectorXd targets_;      // motor position targets, q order
  Eigen::VectorXd ref_speed_;    // a tracked reference's velocity per joint (0 for a hold or a drive)
  Eigen::VectorXd brake_accel_;  // per joint: deceleration the motor can count on, rad/s^2 or m/s^2
  std::vector<MotorMode> motor_mode_;  // per joint
  // feed-forward torques: the model's dynamics, the joint state and the torques, per step (none: off)
  std::unique_ptr<robot::DynamicsData> ff_;
  Eigen::VectorXd ff_q_, ff_qd_, ff_qdd_ref_, ff_effort_;
  Eigen::VectorXd ff_applied_;  // the feed-forward torque of the last step, per joint (q order)
  void applyFeedForward();
  void updateLimits();                 // puts the limits of joints at them into the world, the others out
  int active_limits_ = 0;              // limits in the world now
  StepStatus checkFinite();            // after a step: every joint, the base and the free bodies finite
  StepStatus diverge(std::string what);  // records the first divergence
  std::string divergence_;
  bool computed_torque_ = false;  // config_.drive is ComputedTorque (and the motors are on)
  Eigen::VectorXd ct_qdd_;        // the computed-torque law's joint accelerations, per step
  void applyComputedTorque();     // sim/computed_torque.cpp
  // the spring-damper drives and the set joint forces (sim/joint_drives.cpp)
  std::vector<DriveProperty> drives_;         // per joint
  Eigen::VectorXd pd_velocity_;               // per joint: a drive's velocity target
  Eigen::VectorXd pd_applied_;                // per joint: the drive's torque of the last step
  Eigen::VectorXd qf_;                        // per joint: setJointForces
  bool any_drive_ = false, any_qf_ = false;
  std::unique_ptr<robot::DynamicsData> pd_;   // the drives' mass matrix and gravity torques
  Eigen::VectorXd pd_q_, pd_qd_, pd_inertia_;
  // two or more driven joints of a fixed base step implicitly together, over their block of the mass matrix
  std::vector<int> pd_joints_;                // the driven joints (q indices) of this step
  Eigen::MatrixXd pd_A_;                      // M_dd / h + h K + D over them
  Eigen::VectorXd pd_b_, pd_dv_;              // the explicit spring-damper torques; the velocity change
  Eigen::LLT<Eigen::MatrixXd> pd_llt_;
  void applyJointDrives();
  void setMimicCouplings(int qi, bool on);  // the rigid couplings of joint qi's mimic joints on or off
  double time_ = 0.0;
  bool stepped_ = false;  // Bullet sizes a motor's applied impulses in the first step: none to read before it
};

}  // namespace sim
