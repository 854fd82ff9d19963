// Writes a model as URDF text that urdfdom and check_urdf accept.
#pragma once

#include <string>

#include "robot/model/model.h"

namespace robot {

/// The URDF of `model`, byte-for-byte reproducible: links then joints in model order, numbers in their shortest
/// round-trip form. URDF has no capsule, so a capsule is written as its exact equivalent, a cylinder and two
/// spheres at its ends (the loader fuses them back into one capsule). Every coloured visual defines its material in
/// place, under its own material name or, if it has none, "<link>_visual<i>" (i its index in the link's visuals,
/// suffixed "_2", "_3", ... if that name is taken), as readers resolve materials by name across the file; a visual
/// without a colour gets no <material> element, as URDF has no material without a colour or texture. Collisions
/// carry no material. The three joints a planar joint is made of (JointDef::planar) are written as that one
/// `planar` joint, without the links between them (the loader reads it back as the same three).
std::string writeUrdf(const Model& model);


}  // namespace robot
