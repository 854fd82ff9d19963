// A robot link's contact material, as plain data: what Python's set_link_material and the tasks give, and what
// sim::World::setLinkMaterial applies to the link's collider.
#pragma once

namespace world {

/// How a robot link's collider touches other things. Bullet combines a contact's two sides' friction and
/// restitution by product, and its rolling and spinning friction as s_a mu_b + mu_a s_b (each side's rolling or
/// spinning coefficient times the other's Coulomb friction).
struct LinkMaterial {
  double friction = 0.5;           ///< Coulomb friction coefficient, >= 0
  double rolling_friction = 0.0;   ///< m, >= 0: the resisting torque over the normal force, against rolling
  double spinning_friction = 0.0;  ///< m, >= 0: the resisting torque over the normal force, about the normal
  double restitution = 0.0;        ///< coefficient of restitution, [0, 1]
};

}  // namespace world
