#include "sim/world.h"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include <LinearMath/btAlignedAllocator.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

#include "io/text_format.h"
#include "robot/dynamics/joint_inertia.h"
#include "robot/urdf/urdf_writer.h"
#include "sim/bullet_convert.h"
#include "sim/world_bullet.h"

namespace sim {

void* allocateForBullet(std::size_t bytes) {
  void* p = std::malloc(bytes);
  if (p == nullptr && bytes != 0) throw std::bad_alloc();
  return p;
}

namespace {

void freeForBullet(void* p) { std::free(p); }

// Bullet's allocator returns null when memory runs out and Bullet then writes through it; this one throws, so that
// out of memory is an error the front ends name. It is malloc's, so what was allocated before it is freed alike.
const bool kBulletAllocatorSet = (btAlignedAllocSetCustom(allocateForBullet, freeForBullet), true);

// the share of a motor's effort its speed limit keeps in reserve for braking (the rest covers gravity and the
// pull of the other joints)
constexpr double kBrakeShare = 0.5;
// the smallest speed clamp given to a motor, rad/s or m/s, so that the clamp stays positive
constexpr double kMinRhsClamp = 1e-12;

void checkConfig(const WorldConfig& c) {
  if (!(c.timestep >= kMinTimestep && c.timestep <= kMaxTimestep))
    throw SimError("timestep must be in [" + robot::formatNumber(kMinTimestep) + ", " +
                   robot::formatNumber(kMaxTimestep) + "] s, got " + io::formatShortest(c.timestep));
  if (!c.gravity.allFinite()) throw SimError("gravity must be three finite numbers");
  if (c.solver_iterations < 0)
    throw SimError("solver iterations must be at least 1 (0: the robot's default), got " +
                   std::to_string(c.solver_iterations));
  if (!(c.motor_kp > 0.0 && c.motor_kp <= 1.0)) throw SimError("motor kp must be in (0, 1]");
  if (!(c.motor_kd >= 0.0) || !std::isfinite(c.motor_kd)) throw SimError("motor kd must be >= 0");
  if (!(c.default_effort > 0.0) || !std::isfinite(c.default_effort)) throw SimError("default effort must be > 0");
  if (!c.X_WR.R.allFinite() || !c.X_WR.p.allFinite()) throw SimError("base pose must be finite");
  if (!std::isfinite(c.ground.height)) throw SimError("ground height must be a finite number");
  if (!(c.link_friction >= 0.0) || !std::isfinite(c.link_friction))
    throw SimError("link friction must be >= 0, got " + robot::formatNumber(c.link_friction));
  if (!(c.ground.friction >= 0.0) || !std::isfinite(c.ground.friction))
    throw SimError("ground friction must be >= 0, got " + robot::formatNumber(c.ground.friction));
  if (!(c.drive_bandwidth > 0.0) ||
      (c.drive == WorldConfig::Drive::ComputedTorque && !(c.drive_bandwidth * c.timestep <= 0.5)))
    throw SimError("drive bandwidth must be in (0, 0.5 / timestep] rad/s, got " +
                   robot::formatNumber(c.drive_bandwidth));
}

// the largest force or torque of a joint's motor, N or N m
double effortOf(const robot::Joint& j, const WorldConfig& c) { return j.effort > 0 ? j.effort : c.default_effort; }

}  // namespace

std::unique_ptr<btCollisionShape> makeCollisionShape(const robot::Geometry& g) {
  switch (g.type) {
    case robot::GeometryType::Box: return std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(0.5 * g.box_size)));
    case robot::GeometryType::Sphere: return std::make_unique<btSphereShape>(g.radius);
    case robot::GeometryType::Cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, 0.5 * g.length));
    case robot::GeometryType::Capsule: return std::make_unique<btCapsuleShapeZ>(g.radius, g.length);
    case robot::GeometryType::Mesh: return nullptr;
  }
  return nullptr;
}

World::World(const robot::Model& model, const WorldConfig& config)
    : model_(model), config_(config), bt_(std::make_unique<Bullet>()) {
  assert(kBulletAllocatorSet);
  checkConfig(config_);
  if (config_.solver_iterations == 0) config_.solver_iterations = defaultSolverIterations(model_);
  if (model_.hasFloatingJoints()) {
    try {
      model_.requireOneValuePerJoint("the simulation");
    } catch (const robot::ModelError& e) {
      throw SimError(e.what());
    }
  }
  computed_torque_ = config_.drive == WorldConfig::Drive::ComputedTorque && config_.joint_motors;
  if (computed_torque_ && (!config_.fixed_base || !model_.mimicJoints().empty()))
    throw SimError("the computed-torque drive takes a fixed base without mimic joints");
  for (const robot::Link& l : model_.links())
    if (l.inertial && robot::triangleInequalityViolation(l.inertial->I_I))
      throw SimError("link '" + l.name + "'" +
                     ": its inertia violates the triangle inequality (a principal moment above the sum of the other "
                     "two), which no rigid body does: it cannot be simulated");
  if (config_.inertial_override.link >= static_cast<int>(model_.links().size()))
    throw SimError("inertial_override.link: expected -1 or a link index below " +
                   std::to_string(model_.links().size()) + ", got " + std::to_string(config_.inertial_override.link));
  plan_ = config_.inertial_override.link >= 0
              ? planMultibody(model_, config_.inertial_override.link, &config_.inertial_override.inertial)
              : planMultibody(model_);
  warnings_.insert(warnings_.end(), plan_.warnings.begin(), plan_.warnings.end());
  const int n_links = static_cast<int>(plan_.bodies.size()) - 1;
  btMultiBodyDynamicsWorld& world = bt_->world;
  world.setGravity(toBt(config_.gravity));
  world.getSolverInfo().m_numIterations = config_.solver_iterations;

  // the multibody: the base and one Bullet link per moving body, set up in Bullet's centre-of-mass frames
  const BodyPlan& base = plan_.bodies[0];
  const bool floating = !config_.fixed_base;
  if (floating && !(base.mass > 0.0))
    throw SimError("a floating base needs mass: root link '" + model_.links()[base.lead_link].name +
                   "' and the links fixed to it have none");
  bt_->body = std::make_unique<btMultiBody>(n_links, base.mass, toBt(base.principal_inertia), !floating, false);
  btMultiBody& mb = *bt_->body;
  mb.setBaseWorldTransform(toBt(config_.X_WR * base.X_BC));
  for (int i = 0; i < n_links; ++i) {
    const BodyPlan& b = plan_.bodies[i + 1];
    const BodyPlan& parent = plan_.bodies[b.parent_body];
    const robot::Joint& j = model_.joints()[b.joint];
    const robot::Pose X_PcJ = parent.X_BC.inverse() * b.X_PJ;  // joint frame in the parent's COM frame
    const robot::Pose X_CcJ = b.X_BC.inverse();                // joint frame (= child frame at q = 0) in COM frame
    const btQuaternion rot_parent_to_this = toBtQuaternion(X_CcJ.R * X_PcJ.R.transpose());
    const btVector3 axis = toBt(Eigen::Vector3d(X_CcJ.R * j.axis));
    const btVector3 pivot_in_parent = toBt(X_PcJ.p);
    const btVector3 pivot_to_com = toBt(Eigen::Vector3d(-X_CcJ.p));
    if (j.type == robot::JointType::Prismatic)
      mb.setupPrismatic(i, b.mass, toBt(b.principal_inertia), b.parent_body - 1, rot_parent_to_this, axis,
                        pivot_in_parent, pivot_to_com, true);
    else
      mb.setupRevolute(i, b.mass, toBt(b.principal_inertia), b.parent_body - 1, rot_parent_to_this, axis,
                       pivot_in_parent, pivot_to_com, true);
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setHasSelfCollision(false);
  mb.setCanSleep(false);
  // Bullet clamps every joint's speed to 100 (rad/s or m/s) by default: a joint allowed to move faster is not held
  speed_cap_ = jointSpeedCap(model_);
  mb.setMaxCoordinateVelocity(speed_cap_);
  world.addMultiBody(&mb);

  // colliders: one compound per body; a body without collision geometry gets a tiny collider that touches
  // nothing, because Bullet only solves a joint motor whose links are in a simulation island
  bt_->scratch_rot.resize(n_links + 1);
  bt_->scratch_pos.resize(n_links + 1);
  mb.forwardKinematics(bt_->scratch_rot, bt_->scratch_pos);
  for (int bi = 0; bi <= n_links; ++bi) {
    auto compound = std::make_unique<btCompoundShape>();
    std::vector<int> child_links;  // the link of each child shape, for naming contacts
    for (size_t li = 0; li < plan_.links.size(); ++li) {
      if (plan_.links[li].body != bi) continue;
      const std::vector<robot::Shape>& collisions = model_.links()[li].collisions;
      for (size_t si = 0; si < collisions.size(); ++si) {
        const robot::Shape& s = collisions[si];
        std::unique_ptr<btCollisionShape> shape;
        if (s.geometry.type == robot::GeometryType::Mesh) {
          std::string why;
          shape = meshCollisionShape("link '" + model_.links()[li].name + "' collision " + std::to_string(si),
                                     s.geometry, why);
          if (!shape) {
            warnings_.push_back(why);
            ++collision_shapes_.left_out;
            continue;
          }
        } else {
          shape = makeCollisionShape(s.geometry);
          ++collision_shapes_.primitives;
        }
        compound->addChildShape(toBt(plan_.links[li].X_CL * s.X_LG), shape.get());
        child_links.push_back(static_cast<int>(li));
        bt_->shapes.push_back(std::move(shape));
      }
    }
    const bool placeholder = compound->getNumChildShapes() == 0;
    if (placeholder) {
      auto dot = std::make_unique<btSphereShape>(1e-3);
      compound->addChildShape(btTransform::getIdentity(), dot.get());
      child_links.push_back(plan_.bodies[bi].lead_link);
      bt_->shapes.push_back(std::move(dot));
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, bi - 1);
    col->setUserIndex(bi);  // names the collider in contacts (world_bullet.h)
    col->setCollisionShape(compound.get());
    bt_->shapes.push_back(std::move(compound));
    const btTransform X = bi == 0 ? mb.getBaseWorldTransform() : mb.getLink(bi - 1).m_cachedWorldTransform;
    col->setWorldTransform(X);
    col->setInterpolationWorldTransform(X);
    // the robot touches free bodies, not itself; a floating-base robot also the ground
    const int group = bi == 0 && !floating ? kStaticGroup : kRobotGroup;
    const int mask = placeholder ? 0 : (floating ? kFreeGroup | kStaticGroup : kFreeGroup) | kObstacleGroup;
    col->setFriction(config_.link_friction);
    world.addCollisionObject(col.get(), group, mask);
    if (bi == 0)
      mb.setBaseCollider(col.get());
    else
      mb.getLink(bi - 1).m_collider = col.get();
    bt_->colliders.push_back(std::move(col));
    bt_->placeholder.push_back(placeholder);
    bt_->child_links.push_back(std::move(child_links));
  }

  // joint limits and motors, one each per movable joint
  bt_->motors.assign(model_.dof(), nullptr);
  bt_->limits.resize(model_.dof());
  bt_->limit_active.assign(model_.dof(), 0);
  for (int qi = 0; qi < model_.dof(); ++qi) {
    const int link = plan_.body_of_q[qi] - 1;
    const robot::Joint& j = model_.joints()[model_.movableJoints()[qi]];
    if (j.limited()) bt_->limits[qi] = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, link, j.lower, j.upper);
    if (!config_.joint_motors || computed_torque_) continue;
    const double effort = effortOf(j, config_);
    auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, link, 0.0, effort * config_.timestep);
    motor->setPositionTarget(0.0, config_.motor_kp);
    motor->setVelocityTarget(0.0, config_.motor_kd);
    world.addMultiBodyConstraint(motor.get());
    bt_->motors[qi] = motor.get();
    bt_->constraints.push_back(std::move(motor));
  }

  // mimic joints: a motor on each, with no bound on its impulse (a coupling is a rigid linkage, not an actuator),
  // holds it at multiplier x its leader + offset, whatever drives the leader
  for (int body : plan_.mimic_bodies) {
    auto coupling = std::make_unique<btMultiBodyJointMotor>(&mb, body - 1, 0.0, SIMD_INFINITY);
    world.addMultiBodyConstraint(coupling.get());
    bt_->couplings.push_back(coupling.get());
    bt_->constraints.push_back(std::move(coupling));
  }
  holdMimicJoints();

  targets_ = Eigen::VectorXd::Zero(model_.dof());
  ref_speed_ = Eigen::VectorXd::Zero(model_.dof());
  motor_mode_.assign(model_.dof(), MotorMode::Position);
  drives_.assign(model_.dof(), DriveProperty{});
  pd_velocity_ = Eigen::VectorXd::Zero(model_.dof());
  pd_applied_ = Eigen::VectorXd::Zero(model_.dof());
  qf_ = Eigen::VectorXd::Zero(model_.dof());
  brake_accel_ = Eigen::VectorXd::Zero(model_.dof());
  planBraking(targets_);
  if ((config_.feed_forward || computed_torque_) && config_.joint_motors && config_.fixed_base && model_.dof() > 0) {
    // what Bullet holds for the model, so that the torques are those of the simulated bodies
    ff_ = std::make_unique<robot::DynamicsData>(model_, false);  // inverse dynamics only
    ff_->X_WR = config_.X_WR;
    ff_->gravity_W = config_.gravity;
    ff_q_ = ff_qd_ = ff_qdd_ref_ = ff_applied_ = ct_qdd_ = Eigen::VectorXd::Zero(model_.dof());
    ff_effort_.resize(model_.dof());
    for (int qi = 0; qi < model_.dof(); ++qi)
      ff_effort_[qi] = effortOf(model_.joints()[model_.movableJoints()[qi]], config_);
  }
  X_WC_.resize(plan_.bodies.size());
  X_WL_.resize(plan_.links.size());
  readLinkPoses();
  addGround();
}

World::~World() = default;

std::vector<robot::BodyInertial> World::bodyInertials() const {
  std::vector<robot::BodyInertial> out;
  const btMultiBody& mb = *bt_->body;
  for (std::size_t bi = 0; bi < plan_.bodies.size(); ++bi) {
    const BodyPlan& b = plan_.bodies[bi];
    const int link = static_cast<int>(bi) - 1;  // Bullet's link index; -1 is the base
    const btVector3 I = link < 0 ? mb.getBaseInertia() : mb.getLinkInertia(link);
    robot::BodyInertial r;
    r.link = b.lead_link;
    r.mass = link < 0 ? mb.getBaseMass() : mb.getLinkMass(link);
    r.com = b.X_BC.p;
    r.I_com = b.X_BC.R * Eigen::Vector3d(I.x(), I.y(), I.z()).asDiagonal() * b.X_BC.R.transpose();
    out.push_back(r);
  }
  return out;
}

int World::contactPointCount() const {
  int n = 0;
  btCollisionDispatcher& dispatcher = bt_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m)
    n += dispatcher.getManifoldByIndexInternal(m)->getNumContacts();
  return n;
}

int defaultSolverIterations(const robot::Model& model) {
  std::vector<int> depth(model.links().size(), 0);
  int deepest = 0;
  for (int ji : model.traversal()) {
    const robot::Joint& j = model.joints()[ji];
    depth[j.child_link] = depth[j.parent_link] + (j.movable() ? 1 : 0);
    deepest = std::max(deepest, depth[j.child_link]);
  }
  return std::clamp(50 * deepest, 50, 1000);
}

double jointSpeedCap(const robot::Model& model) {
  double cap = 100.0;
  for (const robot::Joint& j : model.joints())
    if (j.movable()) cap = std::max(cap, j.velocity);
  return cap;
}

double World::jointEffort(int qi) const {
  checkedJoint(qi);
  btMultiBodyJointMotor* motor = bt_->motors[qi];  // getAppliedImpulse is not const in Bullet
  const double ff = (ff_ ? ff_applied_[qi] : 0.0) + pd_applied_[qi] + qf_[qi];
  return (motor && config_.joint_motors && stepped_ ? motor->getAppliedImpulse(0) / config_.timestep : 0.0) + ff;
}

double World::motorLoad(int qi) const {
  const robot::Joint& j = checkedJoint(qi);
  btMultiBodyJointMotor* motor = bt_->motors[qi];
  if (!motor || !stepped_) return 0.0;
  return std::min(1.0, std::abs(motor->getAppliedImpulse(0)) / (effortOf(j, config_) * config_.timestep));
}

std::unique_ptr<btConvexHullShape> makeHullShape(const std::string& what, const robot::Geometry& g,
                                                 const MeshVertexReader& read, std::string& why) {
  const std::string mesh = what + ": mesh '" + g.mesh_filename + "'";
  if (g.mesh_path.empty()) {
    why = mesh + " was not found" + (g.mesh_missing.empty() ? "" : " (" + g.mesh_missing + ")") +
          "; left out of the simulation";
    return nullptr;
  }
  if (!read) {
    why = mesh + ": no mesh reader was given; left out of the simulation";
    return nullptr;
  }
  try {
    const auto hull = convexHullPoints(g.mesh_path, g.mesh_scale, read);
    auto shape = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector3d& p : *hull) shape->addPoint(btVector3(p.x(), p.y(), p.z()), false);
    shape->recalcLocalAabb();
    shape->setMargin(0.001);  // m, as PyBullet gives its mesh hulls
    return shape;
  } catch (const std::exception& e) {
    why = mesh + " cannot be read (" + std::string(e.what()) + "); left out of the simulation";
    return nullptr;
  }
}

std::unique_ptr<btCollisionShape> World::meshCollisionShape(const std::string& what, const robot::Geometry& g,
                                                            std::string& why) {
  std::unique_ptr<btConvexHullShape> shape = makeHullShape(what, g, config_.mesh_vertices, why);
  if (shape) {
    ++collision_shapes_.mesh_hulls;
    collision_shapes_.hull_points += shape->getNumPoints();
  }
  return shape;
}

void World::holdMimicJoints() {
  btMultiBody& mb = *bt_->body;
  for (size_t k = 0; k < plan_.mimic_bodies.size(); ++k) {
    const robot::Joint& j = model_.joints()[plan_.bodies[plan_.mimic_bodies[k]].joint];
    const int leader = plan_.body_of_q[j.q_index] - 1;
    bt_->couplings[k]->setPositionTarget(j.q_scale * mb.getJointPos(leader) + j.q_offset, 1.0);
    bt_->couplings[k]->setVelocityTarget(j.q_scale * mb.getJointVel(leader), 1.0);
  }
}

void World::placeMimicJoints() {
  btMultiBody& mb = *bt_->body;
  for (int body : plan_.mimic_bodies) {
    const robot::Joint& j = model_.joints()[plan_.bodies[body].joint];
    const int leader = plan_.body_of_q[j.q_index] - 1;
    mb.setJointPos(body - 1, j.q_scale * mb.getJointPos(leader) + j.q_offset);
    mb.setJointVel(body - 1, j.q_scale * mb.getJointVel(leader));
  }
}

btMultiBody* World::multibody() { return bt_->body.get(); }
btMultiBodyDynamicsWorld* World::dynamicsWorld() { return &bt_->world; }

void World::setMotorTargets(const Eigen::Ref<const Eigen::VectorXd>& q) {
  model_.checkConfiguration(q);
  targets_ = q;
  ref_speed_.setZero();
  if (ff_) ff_qdd_ref_.setZero();  // a hold or a drive: the feed-forward asks for no acceleration
  holdPositions();
  planBraking(q);
}

void World::holdPositions() {
  for (int qi = 0; qi < model_.dof(); ++qi) {
    if (motor_mode_[qi] == MotorMode::Pd) {  // a spring-damper drive keeps its spring, aimed at the new target
      pd_velocity_[qi] = 0.0;
      continue;
    }
    if (!bt_->motors[qi]) continue;
    if (motor_mode_[qi] != MotorMode::Position) {
      const robot::Joint& j = model_.joints()[model_.movableJoints()[qi]];
      bt_->motors[qi]->setMaxAppliedImpulse(effortOf(j, config_) * config_.timestep);
      motor_mode_[qi] = MotorMode::Position;
    }
    bt_->motors[qi]->setPositionTarget(targets_[qi], config_.motor_kp);
    bt_->motors[qi]->setVelocityTarget(0.0, config_.motor_kd);
  }
}

const robot::Joint& World::checkedJoint(int qi) const {
  if (qi < 0 || qi >= model_.dof())
    throw robot::ModelError("joint index: expected 0 to " + std::to_string(model_.dof() - 1) + ", got " +
                            std::to_string(qi));
  return model_.joints()[model_.movableJoints()[qi]];
}

void World::releaseMotor(int qi) {
  checkedJoint(qi);
  if (motor_mode_[qi] == MotorMode::Pd) {
    drives_[static_cast<std::size_t>(qi)] = DriveProperty{};
    pd_applied_[qi] = 0.0;
    setMimicCouplings(qi, true);
  }
  motor_mode_[qi] = MotorMode::Free;
  any_drive_ = std::find(motor_mode_.begin(), motor_mode_.end(), MotorMode::Pd) != motor_mode_.end();
  if (bt_->motors[qi]) bt_->motors[qi]->setMaxAppliedImpulse(0.0);
}

void World::setMotorVelocity(int qi, double velocity) {
  const robot::Joint& j = checkedJoint(qi);
  if (!std::isfinite(velocity))
    throw robot::ModelError("joint '" + j.name + "': the motor velocity must be a finite number");
  if (motor_mode_[qi] == MotorMode::Pd) {  // the drive's velocity target; its spring stays
    pd_velocity_[qi] = j.velocity > 0 ? std::clamp(velocity, -j.velocity, j.velocity) : velocity;
    return;
  }
  if (!bt_->motors[qi])
    throw SimError("joint '" + j.name + "': " +
                   (computed_torque_ ? "the computed-torque drive has no velocity mode" : "the world has no joint motors"));
  if (j.velocity > 0) velocity = std::clamp(velocity, -j.velocity, j.velocity);
  if (motor_mode_[qi] == MotorMode::Free)
    bt_->motors[qi]->setMaxAppliedImpulse(effortOf(j, config_) * config_.timestep);
  motor_mode_[qi] = MotorMode::Velocity;
  // no position gain: the motor's only aim is the velocity, its impulse bounded by the effort
  bt_->motors[qi]->setPositionTarget(0.0, 0.0);
  bt_->motors[qi]->setVelocityTarget(velocity, 1.0);
  bt_->motors[qi]->setRhsClamp(SIMD_INFINITY);
}

void World::trackMotorTargets(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qdot, const Eigen::VectorXd* qddot) {
  assert(q.size() == model_.dof() && qdot.size() == model_.dof());
  assert(!qddot || qddot->size() == model_.dof());
  if (ff_) {
    if (qddot)
      ff_qdd_ref_ = *qddot;
    else
      ff_qdd_ref_.setZero();
  }
  for (int qi = 0; qi < model_.dof(); ++qi) {
    const robot::Joint& j = model_.joints()[model_.movableJoints()[qi]];
    if (motor_mode_[qi] == MotorMode::Pd) {
      targets_[qi] = j.limited() ? std::clamp(q[qi], j.lower, j.upper) : q[qi];
      pd_velocity_[qi] = qdot[qi];
      continue;
    }
    if (motor_mode_[qi] != MotorMode::Position) continue;
    targets_[qi] = j.limited() ? std::clamp(q[qi], j.lower, j.upper) : q[qi];
    // the step moves a joint by its velocity target times dt: with the reference's acceleration known, aim at
    // its mean velocity over the step, so that the joint lands on the reference at the step's end to second order
    const double v = qddot ? qdot[qi] + 0.5 * (*qddot)[qi] * config_.timestep : qdot[qi];
    ref_speed_[qi] = computed_torque_ ? qdot[qi] : v;
    if (!bt_->motors[qi]) continue;
    bt_->motors[qi]->setPositionTarget(targets_[qi], config_.motor_kp);
    bt_->motors[qi]->setVelocityTarget(v, config_.motor_kd);
  }
}

void World::setJointVelocities(const Eigen::Ref<const Eigen::VectorXd>& qdot) {
  if (qdot.size() != model_.dof())
    throw robot::ModelError("expected " + std::to_string(model_.dof()) + " joint velocities, got " +
                            std::to_string(qdot.size()));
  if (!qdot.allFinite()) throw robot::ModelError("joint velocities must be finite numbers");
  for (int qi = 0; qi < model_.dof(); ++qi) bt_->body->setJointVel(plan_.body_of_q[qi] - 1, qdot[qi]);
  placeMimicJoints();
}

void World::readJointState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const {
  assert(q.size() == model_.dof() && qdot.size() == model_.dof());
  for (int qi = 0; qi < model_.dof(); ++qi) {
    q[qi] = bt_->body->getJointPos(plan_.body_of_q[qi] - 1);
    qdot[qi] = bt_->body->getJointVel(plan_.body_of_q[qi] - 1);
  }
}

void World::planBraking(const Eigen::VectorXd& q) {
  // the largest inertia each joint moves on the straight path from here to q, sampled at five points
  const Eigen::VectorXd q0 = jointPositions();
  Eigen::VectorXd M = Eigen::VectorXd::Zero(model_.dof());
  for (int k = 0; k <= 4; ++k) M = M.cwiseMax(robot::jointInertias(model_, q0 + (q - q0) * (k / 4.0)));
  for (int qi = 0; qi < model_.dof(); ++qi) {
    const robot::Joint& j = model_.joints()[model_.movableJoints()[qi]];
    const double effort = effortOf(j, config_);
    brake_accel_[qi] = M[qi] > 0 ? kBrakeShare * effort / M[qi] : std::numeric_limits<double>::infinity();
  }
}

void World::setConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) {
  model_.checkConfiguration(q);
  // the motors hold q; they are already there, so no braking plan is needed (and nothing is allocated)
  targets_ = q;
  holdPositions();
  btMultiBody& mb = *bt_->body;
  for (int qi = 0; qi < model_.dof(); ++qi) {
    const int link = plan_.body_of_q[qi] - 1;
    mb.setJointPos(link, q[qi]);
    mb.setJointVel(link, 0.0);
  }
  placeMimicJoints();
  // the colliders' world transforms, which readback and the next step's collision detection use
  mb.updateCollisionObjectWorldTransforms(bt_->scratch_rot, bt_->scratch_pos);
}

void World::applyFeedForward() {
  btMultiBody& mb = *bt_->body;
  readJointState(ff_q_, ff_qd_);
  robot::inverseDynamics(model_, *ff_, ff_q_, ff_qd_, ff_qdd_ref_);
  const Eigen::VectorXd& tau = ff_->tau_joint;  // per joint: a mimic joint's own share stays on its own body
  for (int qi = 0; qi < model_.dof(); ++qi) {
    ff_applied_[qi] = 0.0;
    if (motor_mode_[qi] != MotorMode::Position) continue;  // a velocity motor or a free joint gets nothing
    const int ji = model_.movableJoints()[qi];
    const double t = std::clamp(tau[ji], -ff_effort_[qi], ff_effort_[qi]);
    if (!std::isfinite(t)) continue;
    mb.addJointTorque(plan_.body_of_q[qi] - 1, t);
    ff_applied_[qi] = t;
  }
  for (int bi : plan_.mimic_bodies) {
    const int ji = plan_.bodies[bi].joint;
    const double effort = effortOf(model_.joints()[ji], config_);
    const double t = std::clamp(tau[ji], -effort, effort);
    if (std::isfinite(t)) mb.addJointTorque(bi - 1, t);
  }
}

StepStatus World::step() {
  if (config_.joint_motors && config_.motor_speed_limits && !computed_torque_) {
    // a saturated motor that asks for the full step to the target overshoots: ask for no more speed than
    // sqrt(2 a |e|), from which deceleration a stops the joint at the target, nor more than the URDF limit
    const btMultiBody& mb = *bt_->body;
    for (int qi = 0; qi < model_.dof(); ++qi) {
      if (motor_mode_[qi] != MotorMode::Position) continue;
      const double e = targets_[qi] - mb.getJointPos(plan_.body_of_q[qi] - 1);
      const double v_limit = model_.joints()[model_.movableJoints()[qi]].velocity;
      // a tracked reference moves: the motor may also go at the reference's own speed
      double v = std::sqrt(2.0 * brake_accel_[qi] * std::abs(e)) + std::abs(ref_speed_[qi]);
      if (v_limit > 0) v = std::min(v, v_limit);
      bt_->motors[qi]->setRhsClamp(std::max(v, kMinRhsClamp));
    }
  }
  holdMimicJoints();
  if (any_drive_ || any_qf_) applyJointDrives();
  if (computed_torque_ && ff_)
    applyComputedTorque();
  else if (ff_)
    applyFeedForward();
  updateLimits();
  // the motors' and couplings' rows and the limits' (two each at most), each a Jacobian over every dof, twice over:
  // with room for one row per constraint the buffers still grew row by row (10 steps of a 1000-joint chain: 55 s,
  // against 1.2 s with twice the room)
  bt_->solver.reserve(static_cast<int>(2 * (bt_->constraints.size() + 2 * active_limits_) + 8) *
                      (bt_->body->getNumDofs() + 6));
  // Bullet is not exception-safe inside a step: a world whose step ran out of memory is not stepped again
  if (out_of_memory_) throw std::bad_alloc();
  try {
    bt_->world.stepSimulation(config_.timestep, 0, config_.timestep);
  } catch (const std::bad_alloc&) {
    out_of_memory_ = true;
    throw;
  }
  stepped_ = true;
  time_ += config_.timestep;
  return checkFinite();
}

void World::updateLimits() {
  // Bullet makes a limit's rows from the joint position at the step's start, and only where the joint is at or
  // past the limit; a joint within this margin of it has its constraint in the world, the others not (exactly
  // the same rows, without a dense Jacobian per limited joint)
  constexpr double kMargin = 1e-3;  // rad or m
  btMultiBody& mb = *bt_->body;
  for (int qi = 0; qi < model_.dof(); ++qi) {
    if (!bt_->limits[qi]) continue;
    const robot::Joint& j = model_.joints()[model_.movableJoints()[qi]];
    const double q = mb.getJointPos(plan_.body_of_q[qi] - 1);
    const bool near = !(q - j.lower > kMargin && j.upper - q > kMargin);  // NaN counts as near
    if (near == static_cast<bool>(bt_->limit_active[qi])) continue;
    if (near)
      bt_->world.addMultiBodyConstraint(bt_->limits[qi].get());
    else
      bt_->world.removeMultiBodyConstraint(bt_->limits[qi].get());
    bt_->limit_active[qi] = near;
    active_limits_ += near ? 1 : -1;
  }
}

StepStatus World::checkFinite() {
  const btMultiBody& mb = *bt_->body;
  for (int i = 0; i < mb.getNumLinks(); ++i)
    if (!std::isfinite(mb.getJointPos(i)) || !std::isfinite(mb.getJointVel(i))) {
      const int link = plan_.bodies[static_cast<std::size_t>(i + 1)].lead_link;
      return diverge("link '" + model_.links()[static_cast<std::size_t>(link)].name + "'");
    }
  // a NaN or infinity anywhere makes the sum one
  const auto finite = [](const btVector3& p, const btVector3& v, const btVector3& w) {
    return std::isfinite(p.x() + p.y() + p.z() + v.x() + v.y() + v.z() + w.x() + w.y() + w.z());
  };
  if (!config_.fixed_base) {
    const btQuaternion& r = mb.getWorldToBaseRot();
    if (!finite(mb.getBasePos(), mb.getBaseVel(), mb.getBaseOmega()) || !std::isfinite(r.x() + r.y() + r.z() + r.w()))
      return diverge("the floating base ('" + model_.links()[static_cast<std::size_t>(model_.rootLink())].name + "')");
  }
  for (std::size_t i = 0; i < bt_->rigid_bodies.size(); ++i) {
    const btRigidBody& b = *bt_->rigid_bodies[i];
    const btQuaternion r = b.getWorldTransform().getRotation();
    if (!finite(b.getWorldTransform().getOrigin(), b.getLinearVelocity(), b.getAngularVelocity()) ||
        !std::isfinite(r.x() + r.y() + r.z() + r.w()))
      return diverge("body '" + body_defs_[i].name + "'");
  }
  return StepStatus::Ok;
}

StepStatus World::diverge(std::string what) {
  if (divergence_.empty()) divergence_ = std::move(what) + " at " + robot::formatNumber(time_) + " s";
  return StepStatus::NonFinite;
}

DriveResult World::driveTo(const Eigen::Ref<const Eigen::VectorXd>& q, double max_time, double tolerance) {
  setMotorTargets(q);
  DriveResult r;
  const int max_steps = static_cast<int>(std::ceil(max_time / config_.timestep - 1e-9));
  const btMultiBody& mb = *bt_->body;
  for (r.steps = 0; r.steps < max_steps;) {
    if (step() != StepStatus::Ok) break;
    ++r.steps;
    double err = 0, speed = 0;
    for (int qi = 0; qi < model_.dof(); ++qi) {
      const int link = plan_.body_of_q[qi] - 1;
      err = std::max(err, std::abs(mb.getJointPos(link) - q[qi]));
      speed = std::max(speed, std::abs(mb.getJointVel(link)));
    }
    for (int body : plan_.mimic_bodies) {  // and every mimic joint where it follows to
      const robot::Joint& j = model_.joints()[plan_.bodies[body].joint];
      err = std::max(err, std::abs(mb.getJointPos(body - 1) - j.valueAt(q)));
      speed = std::max(speed, std::abs(mb.getJointVel(body - 1)));
    }
    r.max_error = err;
    if (err <= tolerance && speed <= tolerance) {
      r.settled = true;
      break;
    }
  }
  r.settle_time = r.steps * config_.timestep;
  return r;
}

const std::vector<robot::Pose>& World::readLinkPoses() {
  // Bullet keeps each body's state at its centre of mass, in its collider: X_WL = X_WC * X_CL
  for (size_t bi = 0; bi < X_WC_.size(); ++bi) X_WC_[bi] = fromBt(bt_->colliders[bi]->getWorldTransform());
  for (size_t li = 0; li < X_WL_.size(); ++li) {
    const LinkPlacement& l = plan_.links[li];
    const robot::Pose& X_WC = X_WC_[l.body];
    robot::Pose& X_WL = X_WL_[li];
    X_WL.p.noalias() = X_WC.R * l.X_CL.p;
    X_WL.p += X_WC.p;
    if (l.unrotated)
      X_WL.R = X_WC.R;
    else
      X_WL.R.noalias() = X_WC.R * l.X_CL.R;
  }
  return X_WL_;
}

robot::Pose World::basePose() const {
  return fromBt(bt_->colliders[0]->getWorldTransform()) * plan_.links[model_.rootLink()].X_CL;
}

robot::Vector6d World::baseTwist() const {
  robot::Vector6d V = robot::Vector6d::Zero();
  if (config_.fixed_base) return V;
  const btMultiBody& mb = *bt_->body;
  const robot::Pose X_WR = basePose();
  // Bullet keeps the velocity of the base's centre of mass and its angular velocity, in the world frame
  const Eigen::Vector3d w_W = fromBt(mb.getBaseOmega());
  const Eigen::Vector3d v_W = fromBt(mb.getBaseVel()) + w_W.cross(X_WR.p - fromBt(mb.getBasePos()));
  V.head<3>() = X_WR.R.transpose() * v_W;
  V.tail<3>() = X_WR.R.transpose() * w_W;
  return V;
}

Eigen::VectorXd World::jointPositions() const {
  Eigen::VectorXd q(model_.dof());
  for (int qi = 0; qi < model_.dof(); ++qi) q[qi] = bt_->body->getJointPos(plan_.body_of_q[qi] - 1);
  return q;
}

Eigen::VectorXd World::jointVelocities() const {
  Eigen::VectorXd v(model_.dof());
  for (int qi = 0; qi < model_.dof(); ++qi) v[qi] = bt_->body->getJointVel(plan_.body_of_q[qi] - 1);
  return v;
}

}  // namespace sim
