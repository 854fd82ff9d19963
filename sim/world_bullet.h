// The Bullet objects behind a sim::World; private to sim/ (its .cpp files include it, its users do not).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "sim/world.h"

namespace sim {

/// Collision groups: free bodies collide with everything; the static geometry (a fixed base, the ground) with free
/// bodies, and the ground also with a floating-base robot; the robot's links with free and static bodies, and
/// with the ground when the base floats; never with each other.
constexpr int kFreeGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kStaticGroup = btBroadphaseProxy::StaticFilter;
constexpr int kRobotGroup = 1 << 6;
/// Static bodies (tables, shelves): they collide with free bodies and with the robot's links.
constexpr int kObstacleGroup = 1 << 7;

/// The user index of a collision object names it in contacts: a robot collider holds its body index (>= 0),
/// the ground kGroundUserIndex, free body i rigidBodyUserIndex(i).
constexpr int kGroundUserIndex = -1;
/// The user index of free body i (see kGroundUserIndex).
constexpr int rigidBodyUserIndex(int i) { return -2 - i; }

/// The Bullet shape of one piece of geometry, centred in its frame (cylinders and capsules along z); null for
/// meshes, which the simulator does not collide.
std::unique_ptr<btCollisionShape> makeCollisionShape(const robot::Geometry& g);

/// Throws SimError "body 'NAME': sizes must be positive numbers" unless every size of a body's primitive shape
/// (box edges; radius; cylinder and capsule length) is a positive finite number.
void checkBodySizes(const world::BodyDef& body);

/// The convex hull of a mesh geometry as a Bullet shape (margin 1 mm, as PyBullet gives its hulls), its points
/// read through `read` (convexHullPoints); null, with `why` saying so in a sentence naming `what`, when the mesh
/// was not found or cannot be read.
std::unique_ptr<btConvexHullShape> makeHullShape(const std::string& what, const robot::Geometry& g,
                                                 const MeshVertexReader& read, std::string& why);

/// Bullet's multibody constraint solver with its Jacobian buffers reserved ahead. Bullet appends every
/// constraint row's Jacobian (one number per degree of freedom) to one buffer whose resize reallocates to the exact
/// new size, so that filling the rows copies the buffer once per row: cubic in the joints of a chain (a
/// 1000-joint chain took 78 s for 10 steps). Reserved once for the rows a step has, it grows no more.
class ReservingSolver : public btMultiBodyConstraintSolver {
 public:
  /// Makes room for `values` Jacobian entries (rows x (degrees of freedom + 6)).
  void reserve(int values) {
    if (m_data.m_jacobians.capacity() >= values) return;
    m_data.m_jacobians.reserve(values);
    m_data.m_deltaVelocitiesUnitImpulse.reserve(values);
  }
};

// every Bullet object of the world, owned here and freed in reverse order of creation
struct World::Bullet {
  // small preallocated pools (Bullet's default is 4096 manifolds and algorithms, several megabytes zeroed per
  // world); they grow on demand, and one robot with a few bodies needs few
  static btDefaultCollisionConstructionInfo poolSizes() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 64;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
    return info;
  }
  btDefaultCollisionConfiguration collision_config{poolSizes()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  ReservingSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per body, index like plan bodies
  std::vector<bool> placeholder;  // per collider: it holds only the tiny stand-in of a body without geometry
  std::vector<std::vector<int>> child_links;  // per collider: the model link of each child of its compound
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<btMultiBodyJointMotor*> motors;  // per q index
  // per q index, null for an unlimited joint: the joint's limit, in the world only while the joint is at it (a
  // limit constraint gives Bullet rows only then, but allocates a Jacobian over every dof once it is in the world)
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits;
  std::vector<char> limit_active;
  std::vector<btMultiBodyJointMotor*> couplings;  // per MultibodyPlan::mimic_bodies: holds the mimic joint
  btAlignedObjectArray<btQuaternion> scratch_rot;
  btAlignedObjectArray<btVector3> scratch_pos;

  // the ground plane, if any, and the free rigid bodies with their shapes, in creation order
  std::unique_ptr<btCollisionShape> ground_shape;
  std::unique_ptr<btCollisionObject> ground;
  std::vector<std::unique_ptr<btCollisionShape>> body_shapes;
  std::vector<std::unique_ptr<btRigidBody>> rigid_bodies;

  ~Bullet() {
    for (auto& b : rigid_bodies) world.removeRigidBody(b.get());
    if (ground) world.removeCollisionObject(ground.get());
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (std::size_t i = 0; i < limits.size(); ++i)
      if (limit_active[i]) world.removeMultiBodyConstraint(limits[i].get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (body) world.removeMultiBody(body.get());
  }
};

}  // namespace sim
