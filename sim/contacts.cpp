// The contact points of a world's last step, named by link, free body or ground, with the solver's forces.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sim/bullet_convert.h"
#include "sim/world_bullet.h"

namespace sim {

namespace {

// the order of the pose log: links by index, then free bodies, then the ground
int rank(const ContactSide& s, int n_links) {
  switch (s.kind) {
    case ContactSide::Kind::Link: return s.index;
    case ContactSide::Kind::Body: return n_links + s.index;
    case ContactSide::Kind::Ground: break;
  }
  return std::numeric_limits<int>::max();
}

}  // namespace

void World::readContacts(std::vector<ContactPoint>& out) const {
  out.clear();
  const int n_links = static_cast<int>(model_.links().size());
  // the side a collision object and its child shape `child` stand for
  const auto side = [&](const btCollisionObject* o, int child) {
    const int id = o->getUserIndex();
    if (id >= 0) {
      const std::vector<int>& links = bt_->child_links[id];
      const int li = child >= 0 && child < static_cast<int>(links.size()) ? links[child] : links.front();
      return ContactSide{ContactSide::Kind::Link, li};
    }
    if (id == kGroundUserIndex) return ContactSide{ContactSide::Kind::Ground, -1};
    return ContactSide{ContactSide::Kind::Body, -2 - id};
  };
  btCollisionDispatcher& dispatcher = bt_->dispatcher;
  const double dt = config_.timestep;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    for (int k = 0; k < manifold->getNumContacts(); ++k) {
      const btManifoldPoint& pt = manifold->getContactPoint(k);
      ContactPoint c;
      c.a = side(manifold->getBody0(), pt.m_index0);
      c.b = side(manifold->getBody1(), pt.m_index1);
      c.p_W = 0.5 * (fromBt(pt.getPositionWorldOnA()) + fromBt(pt.getPositionWorldOnB()));
      c.n_W = fromBt(pt.m_normalWorldOnB);  // Bullet's normal points from body 1 towards body 0
      if (rank(c.b, n_links) < rank(c.a, n_links)) {
        std::swap(c.a, c.b);
        c.n_W = -c.n_W;
      }
      c.normal_force = std::max(0.0, static_cast<double>(pt.getAppliedImpulse())) / dt;
      c.friction_force = std::hypot(static_cast<double>(pt.m_appliedImpulseLateral1),
                                    static_cast<double>(pt.m_appliedImpulseLateral2)) / dt;
      c.distance = pt.getDistance();
      out.push_back(c);
    }
  }
}

}  // namespace sim
