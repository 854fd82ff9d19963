// Props: free bodies the renderer draws beside the robot (crates, balls, cans of a scene), as plain data. The
// renderer takes their shapes once, when it is created, and their poses with every frame, so that it never sees
// the simulator (MuJoCo's split of a model from the state it is drawn in).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace render {

/// One free body to draw: a shape in its own frame B (cylinders and capsules along B's z, centred at B) and a
/// colour. Its pose X_WB, frame B in the world, is given per frame.
struct PropDef {
  std::string name;  ///< named in the camera JSON's "labels" map; need not be unique
  /// box, sphere, cylinder or capsule; a mesh is read like a link's (against RenderOptions::robot_folder)
  robot::Geometry geometry = robot::Geometry::box(Eigen::Vector3d(0.2, 0.2, 0.2));
  Eigen::Vector4d rgba = Eigen::Vector4d(0.8, 0.8, 0.8, 1.0);  ///< colour, each channel in [0, 1]; alpha ignored
};

/// The segmentation label of prop `index` (0-based, in the order given to the Renderer) of a model with
/// `link_count` links: the props follow the links, so link L has L + 1 and prop i has link_count + 1 + i.
inline int propLabel(int link_count, int index) { return link_count + 1 + index; }

}  // namespace render
