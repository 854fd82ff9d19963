// Inertials assumed for the links of kinematics-only robots (no <inertial>) so that they can be simulated: from
// their geometry at a uniform density, as MuJoCo's compiler infers them (inertiafromgeom), or PyBullet's default
// where a link has no geometry.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace robot {

/// The density a solid is assumed to have, kg/m^3 (water's, MuJoCo's default).
constexpr double kAssumedDensity = 1000.0;
/// PyBullet's mass for a link that has no <inertial>, kg; its inertia is kPyBulletDefaultMoment about each axis.
constexpr double kPyBulletDefaultMass = 1.0;
/// PyBullet's principal moments for such a link, kg m^2.
constexpr double kPyBulletDefaultMoment = 1.0;

/// The solid of a mesh: its inertial at unit density (kg/m^3), in the geometry frame G (so mass is the volume,
/// m^3), or nothing when it cannot be read or spans no volume. Given by a layer that reads meshes (sim/).
using MeshSolid = std::function<std::optional<Inertial>(const Geometry& mesh)>;

/// The links that need an assumed inertial to be simulated: links without <inertial> whose welded group (the
/// links joined to them by fixed joints) moves on a joint, or is the root of a `floating_base`, and has no link with
/// an <inertial> of its own; unless the group has no shape and carries mass below it (a massless frame that carries
/// mass is simulated as a small part of that mass). In Model::links() order.
std::vector<int> linksNeedingInertials(const Model& model, bool floating_base = false);

/// What was assumed for one link.
struct AssumedInertial {
  std::string link;    ///< the link's name
  double mass = 0.0;   ///< kg
  /// Where it came from.
  enum class Source { Collision, Visual, PyBulletDefault } source = Source::Collision;
};

/// `model` with an inertial for each link of linksNeedingInertials(model, floating_base): the uniform solid (kAssumedDensity) of its
/// collision shapes, else of its visual shapes (meshes through `mesh_solid`, which may be empty); or PyBullet's
/// default where it has no shape with a volume. What was assumed goes to `assumed` (if given), in link order. The
/// model itself when no link needs one.
Model withAssumedInertials(const Model& model, const MeshSolid& mesh_solid,
                           std::vector<AssumedInertial>* assumed = nullptr, bool floating_base = false);

}  // namespace robot
