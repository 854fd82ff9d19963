#include "robot/model/collision_visuals.h"

namespace robot {

bool hasOnlyCollisions(const Model& model) {
  bool collisions = false;
  for (const Link& l : model.links()) {
    if (!l.visuals.empty()) return false;
    collisions = collisions || !l.collisions.empty();
  }
  return collisions;
}

Model withCollisionsAsVisuals(const Model& model) {
  ModelDef def;
  def.name = model.name();
  for (const Link& l : model.links()) {
    LinkDef link = l;  // the definition part, without the built tree
    link.visuals = l.collisions;
    def.links.push_back(std::move(link));
  }
  for (const Joint& j : model.joints()) def.joints.push_back(j);
  return Model::create(std::move(def));
}

}  // namespace robot
