// Props: the free bodies (world::BodyDef) the renderer draws beside the robot (crates, balls, cans of a scene). The
// renderer takes their shapes once, when it is created, and their poses with every frame, so that it never sees
// the simulator (MuJoCo's split of a model from the state it is drawn in).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "world/body_def.h"

namespace render {

/// The segmentation label of prop `index` (0-based, in the order given to the Renderer) of a model with
/// `link_count` links: the props follow the links, so link L has L + 1 and prop i has link_count + 1 + i.
inline int propLabel(int link_count, int index) { return link_count + 1 + index; }

}  // namespace render
