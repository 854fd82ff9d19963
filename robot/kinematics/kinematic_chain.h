// The serial chain from a model's root to one of its links: the joints on the way, and the link a command
// picks when none is named.
#pragma once

#include <string>
#include <vector>

#include "robot/model/model.h"

namespace robot {

/// The joints from the root link to `link`, root first (fixed joints included); empty for the root.
/// @throws ModelError if `link` is not a link index of the model.
std::vector<int> chainToLink(const Model& model, int link);
/// The movable joints of chainToLink(model, link), root first.
std::vector<int> movableChainToLink(const Model& model, int link);
/// The link a kinematics command reports when none is named: the link called "end_effector" if there is one,
/// else the last link in file order among those with the most movable joints between them and the root.
int defaultTipLink(const Model& model);
/// The index of the link named `name`. @throws ModelError "no link NAME in ROBOT (links: a, b, ...)".
int requireLink(const Model& model, const std::string& name);

}  // namespace robot
