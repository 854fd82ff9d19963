// Writes a model as URDF text that urdfdom and check_urdf accept.
#pragma once

#include <string>

#include "robot/model.h"

namespace robot {

/// The URDF of `model`, byte-for-byte reproducible: links then joints in model order, numbers in their shortest
/// round-trip form. URDF has no capsule, so a capsule is written as its exact equivalent, a cylinder and two
/// spheres at its ends (the loader fuses them back into one capsule).
std::string writeUrdf(const Model& model);

/// The shortest text that reads back as exactly `v` ("1.7", "1.5707963267948966"); -0 is written as 0.
std::string formatShortest(double v);

}  // namespace robot
