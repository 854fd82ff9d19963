// The free rigid bodies and the ground plane of a World.
#include <cmath>

#include "sim/bullet_convert.h"
#include "sim/world_bullet.h"

namespace sim {
namespace {

void checkBody(const world::BodyDef& d, const std::vector<world::BodyDef>& existing) {
  const std::string where = "body '" + d.name + "'";
  if (d.name.empty()) throw SimError("a free body needs a name");
  if (existing.size() >= static_cast<std::size_t>(kMaxRigidBodies))
    throw SimError(where + ": a world holds at most " + std::to_string(kMaxRigidBodies) + " free bodies");
  for (const world::BodyDef& e : existing)
    if (e.name == d.name) throw SimError(where + ": the name is used twice");
  if (d.is_static && (!d.v_WB.isZero(0.0) || !d.w_WB.isZero(0.0)))
    throw SimError(where + ": a static body cannot move; its velocity must be zero");
  if (!d.is_static && (!(d.mass > 0.0) || !std::isfinite(d.mass)))
    throw SimError(where + ": mass must be positive, got " + robot::formatNumber(d.mass));
  if (d.geometry.type == robot::GeometryType::Mesh) throw SimError(where + ": meshes cannot be free bodies");
  checkBodySizes(d);
  if (!d.X_WB.R.allFinite() || !d.X_WB.p.allFinite() || !d.v_WB.allFinite() || !d.w_WB.allFinite())
    throw SimError(where + ": pose and velocity must be finite");
  if (!(d.friction >= 0.0) || !std::isfinite(d.friction)) throw SimError(where + ": friction must be >= 0");
  if (!(d.rolling_friction >= 0.0) || !std::isfinite(d.rolling_friction) || !(d.spinning_friction >= 0.0) ||
      !std::isfinite(d.spinning_friction))
    throw SimError(where + ": rolling and spinning friction must be >= 0");
  if (!(d.restitution >= 0.0 && d.restitution <= 1.0)) throw SimError(where + ": restitution must be in [0, 1]");
}

}  // namespace

void checkBodySizes(const world::BodyDef& d) {
  const robot::Geometry& g = d.geometry;
  const bool sized = g.type == robot::GeometryType::Box ? (g.box_size.array() > 0).all() && g.box_size.allFinite()
                                                        : g.radius > 0 && std::isfinite(g.radius) &&
                                                              (g.type == robot::GeometryType::Sphere ||
                                                               (g.length > 0 && std::isfinite(g.length)));
  if (!sized) throw SimError("body '" + d.name + "': sizes must be positive numbers");
}

void World::addGround() {
  if (!config_.ground.enabled) return;
  bt_->ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), config_.ground.height);
  bt_->ground = std::make_unique<btCollisionObject>();
  bt_->ground->setCollisionShape(bt_->ground_shape.get());
  bt_->ground->setFriction(config_.ground.friction);
  bt_->ground->setUserIndex(kGroundUserIndex);
  // a floating-base robot stands on the ground; a fixed one passes through it
  const int mask = config_.fixed_base ? kFreeGroup : kFreeGroup | kRobotGroup;
  bt_->world.addCollisionObject(bt_->ground.get(), kStaticGroup, mask);
}

int World::addRigidBody(const world::BodyDef& def) {
  checkBody(def, body_defs_);
  int overlaps = body_overlaps_;
  for (const world::BodyDef& e : body_defs_)
    overlaps += robot::boundsOverlap(def.geometry, def.X_WB.p, e.geometry, e.X_WB.p) ? 1 : 0;
  if (overlaps > kMaxBodyOverlaps)
    throw SimError("body '" + def.name + "': more than " + std::to_string(kMaxBodyOverlaps) +
                   " pairs of free bodies overlap where they start (each costs the first step a contact manifold)");
  std::unique_ptr<btCollisionShape> shape = makeCollisionShape(def.geometry);
  // Bullet's rigid bodies sit at their centre of mass with principal axes: for these shapes, the shape frame;
  // the exact solid inertia (Bullet's own approximates capsules and cylinders by boxes)
  // a static body: mass 0, which Bullet takes as immovable
  const double mass = def.is_static ? 0.0 : def.mass;
  const btVector3 inertia =
      def.is_static ? btVector3(0, 0, 0) : toBt(Eigen::Vector3d(def.geometry.solidInertia(def.mass).diagonal()));
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = toBt(def.X_WB);
  info.m_friction = def.friction;
  info.m_restitution = def.restitution;
  info.m_rollingFriction = def.rolling_friction;
  info.m_spinningFriction = def.spinning_friction;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearVelocity(toBt(def.v_WB));
  body->setAngularVelocity(toBt(def.w_WB));
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setUserIndex(rigidBodyUserIndex(static_cast<int>(body_defs_.size())));
  if (def.is_static)
    bt_->world.addRigidBody(body.get(), kObstacleGroup, kFreeGroup | kRobotGroup);
  else
    bt_->world.addRigidBody(body.get(), kFreeGroup, btBroadphaseProxy::AllFilter);
  bt_->body_shapes.push_back(std::move(shape));
  bt_->rigid_bodies.push_back(std::move(body));
  body_defs_.push_back(def);
  body_overlaps_ = overlaps;
  X_WB_.resize(body_defs_.size());
  return static_cast<int>(body_defs_.size()) - 1;
}

const world::BodyDef& World::checkedBody(int bi) const {
  if (bi < 0 || bi >= static_cast<int>(body_defs_.size()))
    throw SimError("body index: expected 0 to " + std::to_string(static_cast<int>(body_defs_.size()) - 1) +
                   ", got " + std::to_string(bi));
  return body_defs_[static_cast<std::size_t>(bi)];
}

void World::setBodyPose(int bi, const robot::Pose& X_WB) {
  const world::BodyDef& d = checkedBody(bi);
  if (!X_WB.R.allFinite() || !X_WB.p.allFinite()) throw SimError("body '" + d.name + "': the pose must be finite");
  btRigidBody& b = *bt_->rigid_bodies[static_cast<std::size_t>(bi)];
  b.setWorldTransform(toBt(X_WB));
  b.setInterpolationWorldTransform(b.getWorldTransform());
  if (d.is_static) bt_->world.updateSingleAabb(&b);
}

void World::setBodyVelocity(int bi, const Eigen::Vector3d& v_WB, const Eigen::Vector3d& w_WB) {
  const world::BodyDef& d = checkedBody(bi);
  if (d.is_static) throw SimError("body '" + d.name + "': a static body cannot move");
  if (!v_WB.allFinite() || !w_WB.allFinite()) throw SimError("body '" + d.name + "': the velocity must be finite");
  btRigidBody& b = *bt_->rigid_bodies[static_cast<std::size_t>(bi)];
  b.setLinearVelocity(toBt(v_WB));
  b.setAngularVelocity(toBt(w_WB));
}

BodyVelocity World::bodyVelocity(int bi) const {
  checkedBody(bi);
  const btRigidBody& b = *bt_->rigid_bodies[static_cast<std::size_t>(bi)];
  const btVector3 &v = b.getLinearVelocity(), &w = b.getAngularVelocity();
  return {Eigen::Vector3d(v.x(), v.y(), v.z()), Eigen::Vector3d(w.x(), w.y(), w.z())};
}

void World::applyBodyWrench(int bi, const Eigen::Vector3d& f_W, const Eigen::Vector3d& tau_W,
                            const Eigen::Vector3d& p_W) {
  const world::BodyDef& d = checkedBody(bi);
  if (!f_W.allFinite() || !tau_W.allFinite() || !p_W.allFinite())
    throw SimError("body '" + d.name + "': the force, torque and point must be finite");
  if (d.is_static) return;  // nothing moves it
  btRigidBody& b = *bt_->rigid_bodies[static_cast<std::size_t>(bi)];
  const Eigen::Vector3d r = p_W - fromBt(b.getWorldTransform()).p;  // from the centre of mass
  b.applyCentralForce(toBt(f_W));
  b.applyTorque(toBt(Eigen::Vector3d(tau_W + r.cross(f_W))));
}

int World::bodyIndex(const std::string& name) const {
  for (std::size_t i = 0; i < body_defs_.size(); ++i)
    if (body_defs_[i].name == name) return static_cast<int>(i);
  return -1;
}

const std::vector<robot::Pose>& World::readBodyPoses() {
  for (size_t i = 0; i < X_WB_.size(); ++i) X_WB_[i] = fromBt(bt_->rigid_bodies[i]->getWorldTransform());
  return X_WB_;
}

}  // namespace sim
