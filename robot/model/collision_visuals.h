// Robots shipped with collision shapes and no visuals: a copy of the model that shows its collision shapes.
#pragma once

#include "robot/model/model.h"

namespace robot {

/// True when no link of `model` has a visual and at least one has a collision shape.
bool hasOnlyCollisions(const Model& model);

/// A copy of `model` in which every link's visuals are its collision shapes (in the default colour), for drawing
/// a robot that has no visuals; links, joints and inertials are unchanged.
Model withCollisionsAsVisuals(const Model& model);

}  // namespace robot
