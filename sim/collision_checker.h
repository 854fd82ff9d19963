// Collision checking of a robot configuration without stepping a simulation: the robot against itself and against
// a world's bodies, on the colliders the simulation uses (primitives, convex hulls of meshes), through Bullet's
// collision world. Link pairs that are adjacent, rigidly joined, or listed (an SRDF's <disable_collisions>, or
// pairs found by sampling to collide never or always, as MoveIt's setup assistant finds them) are left out.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh_file.h"
#include "robot/model/model.h"
#include "robot/urdf/srdf_reader.h"
#include "sim/convex_hull.h"
#include "world/body_def.h"

namespace sim {

/// What a collision checker checks. Plain data with defaults; the checker validates it once, when made.
struct CollisionCheckDef {
  robot::Pose X_WR;                     ///< the root link in the world
  std::vector<world::BodyDef> bodies;   ///< obstacles, at their X_WB (static or not: checked where they are)
  bool self = true;                     ///< check the robot's links against each other
  /// m, in [0, 0.01]: pairs closer than this count as colliding (0: touching or overlapping)
  double margin = 0.0;
  /// link pairs left out besides the adjacent and rigidly joined ones (an SRDF's, by name)
  std::vector<robot::DisabledCollision> disabled;
  /// random in-limit configurations sampled to find link pairs that collide in none of them ("Never") or in at
  /// least 95% of them ("Always"), which are then left out (0: no sampling)
  int sample_pairs = 0;
  unsigned sample_seed = 0;             ///< of the sampling: the same robot gives the same pairs
  /// reads collision mesh vertices (each mesh checked as its convex hull); unset: meshes left out, with a warning
  MeshVertexReader mesh_vertices = &mesh::readMeshVertices;
};

/// One side of a colliding pair.
struct CollisionSide {
  enum class Kind { Link, Body } kind = Kind::Link;
  int index = -1;  ///< the model's link index, or the def's body index
};

/// A pair closer than the margin at the configuration checked.
struct CollisionPair {
  CollisionSide a;         ///< always a link
  CollisionSide b;         ///< a link of higher index, or a body
  double distance = 0;     ///< m: the signed distance, negative when they overlap (minus the penetration depth)
  Eigen::Vector3d p_W;     ///< m, world frame: the deepest point on b
  Eigen::Vector3d n_W;     ///< the unit normal on b, pointing to a
};

/// Checks configurations of one model against one world. Preallocated: check and inCollision allocate nothing
/// once the pairs seen have been seen before. The model must outlive the checker; one checker per thread.
class CollisionChecker {
 public:
  /// @throws SimError for a body the simulation would refuse, a margin out of range or a disabled pair naming
  /// a link the model lacks; meshes that cannot be read are left out with a warning (warnings()).
  CollisionChecker(const robot::Model& model, const CollisionCheckDef& def);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  /// Every pair closer than the margin at q (dof values), one per pair (its deepest point), links before
  /// bodies, in index order. @throws robot::ModelError for a q of the wrong size.
  const std::vector<CollisionPair>& check(const Eigen::VectorXd& q);
  /// Whether any pair is closer than the margin at q.
  bool inCollision(const Eigen::VectorXd& q);
  /// The link pairs left out: adjacent ("Adjacent"), rigidly joined ("Rigid"), the def's, and the sampled
  /// ("Never", "Always"), each once.
  const std::vector<robot::DisabledCollision>& disabledPairs() const { return disabled_; }
  /// What the checker left out (meshes it could not read), one sentence each.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The model checked.
  const robot::Model& model() const { return model_; }

 private:
  struct Bullet;
  void disable(int a, int b, const std::string& reason);
  void samplePairs(int samples, unsigned seed);
  void place(const Eigen::VectorXd& q);

  const robot::Model& model_;
  CollisionCheckDef def_;
  std::unique_ptr<Bullet> bt_;
  std::vector<char> allowed_;    // links x links: 1 where the pair is checked
  std::vector<char> has_shape_;  // per link: 1 if it has colliders
  std::vector<robot::DisabledCollision> disabled_;
  std::vector<std::string> warnings_;
  std::vector<CollisionPair> pairs_;
};

}  // namespace sim
