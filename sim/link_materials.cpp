// The contact materials of a World's robot links: friction, rolling and spinning friction and restitution on
// the collider of the body each link is welded to.
#include <cmath>

#include "sim/world_bullet.h"

namespace sim {
namespace {

bool nonNegative(double v) { return v >= 0.0 && std::isfinite(v); }

}  // namespace

void World::setLinkMaterial(int li, const world::LinkMaterial& m) {
  const int links = static_cast<int>(model_.links().size());
  if (li < 0 || li >= links)
    throw SimError("link index: expected 0 to " + std::to_string(links - 1) + ", got " + std::to_string(li));
  const std::string where = "link '" + model_.links()[static_cast<std::size_t>(li)].name + "'";
  if (!nonNegative(m.friction)) throw SimError(where + ": friction must be >= 0");
  if (!nonNegative(m.rolling_friction) || !nonNegative(m.spinning_friction))
    throw SimError(where + ": rolling and spinning friction must be >= 0");
  if (!(m.restitution >= 0.0 && m.restitution <= 1.0)) throw SimError(where + ": restitution must be in [0, 1]");
  btMultiBodyLinkCollider& col =
      *bt_->colliders[static_cast<std::size_t>(plan_.links[static_cast<std::size_t>(li)].body)];
  col.setFriction(m.friction);
  col.setRollingFriction(m.rolling_friction);
  col.setSpinningFriction(m.spinning_friction);
  col.setRestitution(m.restitution);
}

world::LinkMaterial World::linkMaterial(int li) const {
  const int links = static_cast<int>(model_.links().size());
  if (li < 0 || li >= links)
    throw SimError("link index: expected 0 to " + std::to_string(links - 1) + ", got " + std::to_string(li));
  const btMultiBodyLinkCollider& col =
      *bt_->colliders[static_cast<std::size_t>(plan_.links[static_cast<std::size_t>(li)].body)];
  world::LinkMaterial m;
  m.friction = col.getFriction();
  m.rolling_friction = col.getRollingFriction();
  m.spinning_friction = col.getSpinningFriction();
  m.restitution = col.getRestitution();
  return m;
}

}  // namespace sim
