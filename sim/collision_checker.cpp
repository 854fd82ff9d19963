#include "sim/collision_checker.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <random>

#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_writer.h"
#include "sim/bullet_convert.h"
#include "sim/world.h"
#include "sim/world_bullet.h"

namespace sim {
namespace {

constexpr double kMaxMargin = 0.01;       // m: within Bullet's contact breaking threshold (0.02 m)
constexpr double kAlwaysFraction = 0.95;
constexpr int kSimpleBroadphaseObjects = 64;  // the most objects tested pair by pair (see Bullet's constructor)

// the collision objects a checker makes: one per collision shape of the model, one per body
int objectCount(const robot::Model& model, const CollisionCheckDef& def) {
  std::size_t n = def.bodies.size();
  for (const robot::Link& l : model.links()) n += l.collisions.size();
  return static_cast<int>(std::min<std::size_t>(n, 1u << 30));
}  // of the samples, for a pair to count as always colliding

// a collision object's user index: a link's index (>= 0), or -1 - i for body i
int bodyUserIndex(int i) { return -1 - i; }

// the broadphase's filter: a pair of links only where allowed, a link and a body always, two bodies never
struct PairFilter : btOverlapFilterCallback {
  const std::vector<char>* allowed = nullptr;
  int links = 0;
  bool bodies = true;
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const int a = static_cast<const btCollisionObject*>(p0->m_clientObject)->getUserIndex();
    const int b = static_cast<const btCollisionObject*>(p1->m_clientObject)->getUserIndex();
    if (a < 0 && b < 0) return false;
    if (a < 0 || b < 0) return bodies;
    return (*allowed)[static_cast<std::size_t>(a * links + b)] != 0;
  }
};

// A collision world whose bounding boxes grow by the checker's margin only, not by Bullet's 2 cm contact
// threshold, so that fewer pairs reach the narrow phase, and in which only the robot's objects move.
class CheckerWorld : public btCollisionWorld {
 public:
  using btCollisionWorld::btCollisionWorld;
  std::vector<btCollisionObject*> moving;  // the robot's objects, whose boxes are updated on every check
  double margin = 0;                       // m
  void updateAabbs() override {
    const btVector3 grow(margin, margin, margin);
    for (btCollisionObject* object : moving) {
      btVector3 lo, hi;
      object->getCollisionShape()->getAabb(object->getWorldTransform(), lo, hi);
      getBroadphase()->setAabb(object->getBroadphaseHandle(), lo - grow, hi + grow, getDispatcher());
    }
  }
};

// the sampled pairs of a robot, computed once per process for each robot text, sample count and seed
std::mutex g_sample_mutex;
std::map<std::string, std::vector<robot::DisabledCollision>>& sampleCache() {
  static std::map<std::string, std::vector<robot::DisabledCollision>> cache;
  return cache;
}

}  // namespace

struct CollisionChecker::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<CheckerWorld> world_ptr;
  CheckerWorld& world() { return *world_ptr; }
  PairFilter filter;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> links;   // one per collision shape of the robot
  std::vector<int> link_of;                                // the link of links[i]
  std::vector<robot::Pose> X_LG;                           // the pose of links[i]'s shape in its link
  std::vector<std::unique_ptr<btCollisionObject>> bodies;  // one per def body
  // a few dozen objects: every pair of boxes tested (Bullet's simple broadphase, 16.9 us a panda check against
  // Dbvt's 22.9 us); more: Bullet's dynamic trees, which scale
  Bullet(const robot::Model& model, int objects) : fk(model) {
    if (objects <= kSimpleBroadphaseObjects)
      broadphase = std::make_unique<btSimpleBroadphase>(objects + 1);
    else
      broadphase = std::make_unique<btDbvtBroadphase>();
    world_ptr = std::make_unique<CheckerWorld>(&dispatcher, broadphase.get(), &config);
  }
  robot::KinematicsData fk;
  // the objects leave the world before they are freed, also when the checker's constructor throws
  ~Bullet() {
    if (!world_ptr) return;
    while (world_ptr->getNumCollisionObjects() > 0)
      world_ptr->removeCollisionObject(world_ptr->getCollisionObjectArray()[0]);
  }
};

CollisionChecker::CollisionChecker(const robot::Model& model, const CollisionCheckDef& def)
    : model_(model), def_(def), bt_(std::make_unique<Bullet>(model, objectCount(model, def))) {
  if (!(def.margin >= 0.0 && def.margin <= kMaxMargin))
    throw SimError("collision margin must be in [0, 0.01] m, got " + robot::formatNumber(def.margin));
  if (def.sample_pairs < 0) throw SimError("sample_pairs must be >= 0");
  for (const world::BodyDef& b : def.bodies) {
    const std::string where = "body '" + b.name + "'";
    if (b.geometry.type == robot::GeometryType::Mesh) throw SimError(where + ": meshes cannot be collision bodies");
    checkBodySizes(b);
    if (!b.X_WB.p.allFinite() || !b.X_WB.R.allFinite()) throw SimError(where + ": pose must be finite");
  }
  const int n = static_cast<int>(model.links().size());
  allowed_.assign(static_cast<std::size_t>(n * n), def.self ? 1 : 0);
  for (int i = 0; i < n; ++i) allowed_[static_cast<std::size_t>(i * n + i)] = 0;
  bt_->filter.allowed = &allowed_;
  bt_->filter.links = n;
  bt_->world().getPairCache()->setOverlapFilterCallback(&bt_->filter);
  // every pair's contact points kept out to Bullet's breaking threshold (0.02 m), not to a fraction of its size,
  // so that a margin counts near misses of small shapes too
  bt_->dispatcher.setDispatcherFlags(bt_->dispatcher.getDispatcherFlags() &
                                     ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
  bt_->fk.X_WR = def.X_WR;

  // the links' colliders: one object per shape (a compound would skip the children farther apart than their
  // bounding boxes, and so the near misses a margin counts)
  for (int li = 0; li < n; ++li) {
    const std::vector<robot::Shape>& collisions = model.links()[static_cast<std::size_t>(li)].collisions;
    for (std::size_t si = 0; si < collisions.size(); ++si) {
      const robot::Shape& s = collisions[si];
      std::unique_ptr<btCollisionShape> shape;
      if (s.geometry.type == robot::GeometryType::Mesh) {
        std::string why;
        shape = makeHullShape("link '" + model.links()[static_cast<std::size_t>(li)].name + "' collision " +
                                  std::to_string(si),
                              s.geometry, def.mesh_vertices, why);
        if (!shape) {
          warnings_.push_back(why);
          continue;
        }
      } else {
        shape = makeCollisionShape(s.geometry);
      }
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(shape.get());
      object->setUserIndex(li);
      bt_->shapes.push_back(std::move(shape));
      bt_->links.push_back(std::move(object));
      bt_->link_of.push_back(li);
      bt_->X_LG.push_back(s.X_LG);
    }
  }

  // pairs never checked: a link and the nearest ancestor with colliders (through links without), and links
  // with no movable joint between them
  has_shape_.assign(static_cast<std::size_t>(n), 0);
  for (int li : bt_->link_of) has_shape_[static_cast<std::size_t>(li)] = 1;
  const std::vector<char>& has_shape = has_shape_;
  std::vector<int> rigid(static_cast<std::size_t>(n));
  for (int li = 0; li < n; ++li) rigid[static_cast<std::size_t>(li)] = li;
  for (int ji : model.traversal()) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    if (!j.movable()) rigid[static_cast<std::size_t>(j.child_link)] = rigid[static_cast<std::size_t>(j.parent_link)];
  }
  std::vector<int> shaped;  // the links with colliders, once each
  for (int li = 0; li < n; ++li)
    if (has_shape[static_cast<std::size_t>(li)]) shaped.push_back(li);
  for (int li : shaped) {
    int up = li;
    while (model.links()[static_cast<std::size_t>(up)].parent_joint >= 0) {
      up = model.joints()[static_cast<std::size_t>(model.links()[static_cast<std::size_t>(up)].parent_joint)]
               .parent_link;
      if (has_shape[static_cast<std::size_t>(up)]) {
        disable(li, up, "Adjacent");
        break;
      }
    }
  }
  for (int a : shaped)
    for (int b : shaped)
      if (a < b && rigid[static_cast<std::size_t>(a)] == rigid[static_cast<std::size_t>(b)]) disable(a, b, "Rigid");
  for (const robot::DisabledCollision& d : def.disabled) {
    const int a = model.findLink(d.link1), b = model.findLink(d.link2);
    if (a < 0 || b < 0)
      throw SimError("disabled collision pair: no link '" + (a < 0 ? d.link1 : d.link2) + "' in " + model.name());
    disable(a, b, d.reason.empty() ? "User" : d.reason);
  }
  for (const auto& object : bt_->links) {
    bt_->world().addCollisionObject(object.get());
    bt_->world().moving.push_back(object.get());
  }
  bt_->world().margin = def.margin;
  if (def.self && def.sample_pairs > 0) samplePairs(def.sample_pairs, def.sample_seed);

  // the obstacles, where they are
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const world::BodyDef& b = def.bodies[bi];
    std::unique_ptr<btCollisionShape> shape = makeCollisionShape(b.geometry);  // checked above: a primitive
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(toBt(b.X_WB));
    object->setUserIndex(bodyUserIndex(static_cast<int>(bi)));
    // its box once, grown by the margin (CheckerWorld updates only the robot's)
    btVector3 lo, hi;
    shape->getAabb(object->getWorldTransform(), lo, hi);
    const btVector3 grow(def.margin, def.margin, def.margin);
    bt_->world().addCollisionObject(object.get());
    bt_->broadphase->setAabb(object->getBroadphaseHandle(), lo - grow, hi + grow, &bt_->dispatcher);
    bt_->shapes.push_back(std::move(shape));
    bt_->bodies.push_back(std::move(object));
  }
  pairs_.reserve(64);
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::disable(int a, int b, const std::string& reason) {
  const int n = static_cast<int>(model_.links().size());
  char& ab = allowed_[static_cast<std::size_t>(a * n + b)];
  if (!ab) return;  // already left out
  ab = 0;
  allowed_[static_cast<std::size_t>(b * n + a)] = 0;
  const auto& links = model_.links();
  disabled_.push_back(robot::DisabledCollision{links[static_cast<std::size_t>(std::min(a, b))].name,
                                               links[static_cast<std::size_t>(std::max(a, b))].name, reason});
}

void CollisionChecker::samplePairs(int samples, unsigned seed) {
  // what the sampling finds depends on the robot, the sampling, and which pairs and links it could see
  std::string key = robot::writeUrdf(model_) + "\n" + std::to_string(samples) + "/" + std::to_string(seed) + "/" +
                    std::to_string(def_.margin) + "\n";
  for (char c : allowed_) key += c ? '1' : '0';
  for (int li : bt_->link_of) key += "," + std::to_string(li);
  std::vector<robot::DisabledCollision> found;
  bool cached = false;
  {
    std::lock_guard<std::mutex> lock(g_sample_mutex);
    const auto it = sampleCache().find(key);
    if (it != sampleCache().end()) {
      found = it->second;
      cached = true;
    }
  }
  if (!cached) {
    const int n = static_cast<int>(model_.links().size());
    std::vector<int> count(static_cast<std::size_t>(n * n), 0);
    std::mt19937 rng(seed);
    Eigen::VectorXd q = model_.neutralConfiguration();
    for (int k = 0; k < samples; ++k) {
      for (int ji : model_.movableJoints()) {
        const robot::Joint& j = model_.joints()[static_cast<std::size_t>(ji)];
        if (j.type == robot::JointType::Floating) continue;  // a free joint moves its subtree rigidly
        const double lo = j.limited() ? j.lower : -M_PI, hi = j.limited() ? j.upper : M_PI;
        q[j.q_index] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      for (const CollisionPair& p : check(q)) ++count[static_cast<std::size_t>(p.a.index * n + p.b.index)];
    }
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (!has_shape_[static_cast<std::size_t>(a)] || !has_shape_[static_cast<std::size_t>(b)] || !allowed_[static_cast<std::size_t>(a * n + b)]) continue;
        const int c = count[static_cast<std::size_t>(a * n + b)];
        const auto& links = model_.links();
        if (c == 0 || c >= kAlwaysFraction * samples)
          found.push_back(robot::DisabledCollision{links[static_cast<std::size_t>(a)].name,
                                                   links[static_cast<std::size_t>(b)].name, c == 0 ? "Never" : "Always"});
      }
    std::lock_guard<std::mutex> lock(g_sample_mutex);
    sampleCache()[key] = found;
  }
  for (const robot::DisabledCollision& d : found) disable(model_.findLink(d.link1), model_.findLink(d.link2), d.reason);
  // the pairs already in the broadphase's cache: removed with their objects and found again without them
  for (const auto& object : bt_->links) bt_->world().removeCollisionObject(object.get());
  for (const auto& object : bt_->links) bt_->world().addCollisionObject(object.get());
}

void CollisionChecker::place(const Eigen::VectorXd& q) {
  robot::forwardKinematics(model_, q, bt_->fk);
  for (std::size_t i = 0; i < bt_->links.size(); ++i)
    bt_->links[i]->setWorldTransform(toBt(bt_->fk.X_WL[static_cast<std::size_t>(bt_->link_of[i])] * bt_->X_LG[i]));
  // points kept from the last configuration would be moved with their objects, not found anew
  btCollisionDispatcher& d = bt_->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) d.getManifoldByIndexInternal(m)->clearManifold();
  bt_->world().performDiscreteCollisionDetection();
}

const std::vector<CollisionPair>& CollisionChecker::check(const Eigen::VectorXd& q) {
  place(q);
  pairs_.clear();
  btCollisionDispatcher& d = bt_->dispatcher;
  const int n = static_cast<int>(model_.links().size());
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d.getManifoldByIndexInternal(m);
    int ia = manifold->getBody0()->getUserIndex(), ib = manifold->getBody1()->getUserIndex();
    bool flip = ia < 0 || (ib >= 0 && ib < ia);  // a link first, the lower link first
    if (flip) std::swap(ia, ib);
    if (ib >= 0 && !allowed_[static_cast<std::size_t>(ia * n + ib)]) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      const double distance = pt.getDistance();
      if (!(distance <= 0.0 || distance < def_.margin)) continue;
      CollisionPair p;
      p.a = {CollisionSide::Kind::Link, ia};
      p.b = ib >= 0 ? CollisionSide{CollisionSide::Kind::Link, ib} : CollisionSide{CollisionSide::Kind::Body, -1 - ib};
      p.distance = distance;
      // Bullet's normal points from body 1 to body 0; its point on body 1 is getPositionWorldOnB
      p.p_W = fromBt(flip ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      p.n_W = fromBt(flip ? -pt.m_normalWorldOnB : pt.m_normalWorldOnB);
      auto same = std::find_if(pairs_.begin(), pairs_.end(), [&](const CollisionPair& o) {
        return o.a.index == p.a.index && o.b.kind == p.b.kind && o.b.index == p.b.index;
      });
      if (same == pairs_.end()) pairs_.push_back(p);
      else if (p.distance < same->distance) *same = p;
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const CollisionPair& x, const CollisionPair& y) {
    if (x.a.index != y.a.index) return x.a.index < y.a.index;
    if (x.b.kind != y.b.kind) return x.b.kind == CollisionSide::Kind::Link;
    return x.b.index < y.b.index;
  });
  return pairs_;
}

bool CollisionChecker::inCollision(const Eigen::VectorXd& q) { return !check(q).empty(); }

}  // namespace sim
