// The robot model: an immutable tree of links joined by joints, built once from a plain definition.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/located_error.h"
#include "robot/math/pose.h"

namespace robot {

/// Thrown for an invalid model definition or robot file; the message names the element at fault, and for a
/// robot file location() holds the file, line and column.
class ModelError : public io::LocatedError {
 public:
  using io::LocatedError::LocatedError;
};

/// The primitive kinds of geometry a link can carry.
enum class GeometryType { Box, Cylinder, Sphere, Capsule, Mesh };

/// One piece of geometry in its own frame G. Cylinders and capsules are along G's z axis, centred at G.
struct Geometry {
  GeometryType type = GeometryType::Box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Ones();  ///< Box: full edge lengths along x, y, z, metres
  double radius = 0.0;                                 ///< Cylinder, Sphere, Capsule: radius, metres
  double length = 0.0;  ///< Cylinder, Capsule: length of the cylindrical part along z, metres
  std::string mesh_filename;                             ///< Mesh: the file name as written in the URDF
  std::string mesh_path;     ///< Mesh: the file it resolved to when loaded (absolute); empty if not resolved
  std::string mesh_missing;  ///< Mesh not found when loaded: why, with every place looked in
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  ///< Mesh: scale per axis

  /// A box with full edge lengths (x, y, z), metres.
  static Geometry box(const Eigen::Vector3d& size);
  /// A cylinder along z of the given radius and length, metres.
  static Geometry cylinder(double radius, double length);
  /// A sphere of the given radius, metres.
  static Geometry sphere(double radius);
  /// A capsule along z: a cylinder of `length` capped by two hemispheres of `radius`, metres.
  static Geometry capsule(double radius, double length);
  /// The enclosed volume, m^3 (0 for meshes).
  double volume() const;
  /// The inertia tensor about the centroid, in frame G, of a uniform solid of this shape and `mass` kg.
  Eigen::Matrix3d solidInertia(double mass) const;
  /// The radius of the smallest sphere about G's origin that holds the shape, metres (0 for meshes).
  double boundingRadius() const;
};

/// Whether the bounding spheres of shape a at p_Wa and shape b at p_Wb (their G origins, metres) overlap: a cheap
/// bound that counts every pair of shapes that may be in contact (and some that are not).
bool boundsOverlap(const Geometry& a, const Eigen::Vector3d& p_Wa, const Geometry& b, const Eigen::Vector3d& p_Wb);

/// A visual or collision element of a link: a geometry at X_LG in the link frame L.
struct Shape {
  std::string name;               ///< optional name (URDF visual/collision name attribute)
  Pose X_LG;                      ///< geometry frame in the link frame
  Geometry geometry;
  std::optional<Eigen::Vector4d> rgba;  ///< colour, each channel in [0, 1] (visuals only)
  std::string material;                 ///< material name, if any
  std::string texture_filename;  ///< the material's <texture filename>, as written in the URDF (visuals only)
  std::string texture_path;      ///< the image file it resolved to when loaded (absolute); empty if none or missing
};

/// Mass properties of a link.
struct Inertial {
  double mass = 0.0;                                ///< kg
  Pose X_LI;                                        ///< inertial frame I in the link frame; its origin is the COM
  Eigen::Matrix3d I_I = Eigen::Matrix3d::Zero();    ///< inertia about the COM, expressed in I, kg m^2
};

/// The principal moments of I (kg m^2, ascending) when they violate the triangle inequality that every rigid body's
/// satisfy (the largest at most the sum of the other two, within 1e-6 of the largest), else nothing.
std::optional<Eigen::Vector3d> triangleInequalityViolation(const Eigen::Matrix3d& I);

/// A link definition. Its frame L is the frame of its parent joint (the URDF convention).
struct LinkDef {
  std::string name;
  std::optional<Inertial> inertial;  ///< absent: a massless frame
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
};

/// The kinds of joints. A floating joint moves its child freely: 7 values of q (x, y, z in metres, then the unit
/// quaternion qw, qx, qy, qz of the rotation), 6 of velocity (the child's body twist relative to the parent,
/// [v; w] in the child frame: m/s, rad/s).
enum class JointType { Revolute, Continuous, Prismatic, Fixed, Floating };

/// The URDF spelling of a joint type ("revolute", ...).
const char* jointTypeName(JointType type);

/// A joint that follows another instead of being a value of q: its value is multiplier × the leader's + offset.
struct Mimic {
  std::string joint;        ///< the leader joint's name
  double multiplier = 1.0;  ///< the follower's value per unit of the leader's (rad or m per rad or m)
  double offset = 0.0;      ///< the follower's value when the leader's is 0, rad or m
};

/// The extent of travel of each prismatic part of a planar joint, +-kPlanarTravel m: a planar joint has no limit.
inline constexpr double kPlanarTravel = 1e6;

/// Which of the three joints a planar joint is made of (see JointDef::planar).
enum class PlanarPart { X, Y, Yaw };

/// Marks a joint as one part of a planar joint: motion in the plane normal to an axis, three values in q.
struct PlanarOf {
  std::string joint;                ///< the planar joint's name (as a URDF writes it)
  PlanarPart part = PlanarPart::X;  ///< which of its three joints this is
};

/// A joint definition: the child link's frame C sits at X_PJ(q) in the parent link's frame P.
/// At q = 0 the child frame equals the joint frame J; revolute joints rotate C about `axis` by q radians,
/// prismatic joints translate C along `axis` by q metres; `axis` is expressed in J.
struct JointDef {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent;                                 ///< parent link name
  std::string child;                                  ///< child link name
  Pose X_PJ;                                          ///< joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();    ///< unit axis in the joint frame
  double lower = 0.0;     ///< lower limit, rad or m (revolute, prismatic)
  double upper = 0.0;     ///< upper limit, rad or m (revolute, prismatic)
  double effort = 0.0;    ///< largest joint force or torque, N or N m (0: unlimited)
  double velocity = 0.0;  ///< largest joint speed, rad/s or m/s (0: unlimited)
  double damping = 0.0;   ///< viscous damping, N s/m or N m s/rad
  std::optional<Mimic> mimic;  ///< set for a movable joint coupled to another (URDF <mimic>)
  /// Set on the three joints a planar joint is made of, so that it can be written back as one. In declaration
  /// order, one after the other: X, prismatic along the plane's first axis, at the planar joint's origin; Y,
  /// prismatic along the second (the normal x the first), on X's child at the identity origin; Yaw, continuous
  /// about the plane's normal, on Y's child at the identity origin, to the planar joint's child. X and Y travel
  /// +-kPlanarTravel; all three have the same effort, velocity, damping and mimic; X's and Y's children are
  /// massless links with no shapes and no other joints. Model::create checks all of this.
  std::optional<PlanarOf> planar = std::nullopt;
};

/// A whole robot definition, links and joints in the order they were declared.
struct ModelDef {
  std::string name;
  std::vector<LinkDef> links;
  std::vector<JointDef> joints;
};

/// A link of a built model, with its place in the tree.
struct Link : LinkDef {
  int parent_joint = -1;          ///< index of the joint whose child this is; -1 for the root
  std::vector<int> child_joints;  ///< joints whose parent this is, in declaration order
};

/// A joint of a built model, with resolved link indices.
struct Joint : JointDef {
  int parent_link = -1;  ///< index into Model::links()
  int child_link = -1;   ///< index into Model::links()
  /// index into the configuration vector q (a floating joint's first of 7); -1 for fixed joints; a mimic joint's
  /// is its leader's
  int q_index = -1;
  /// index into the velocity vector and the Jacobians' columns (a floating joint's first of 6); -1 for fixed
  /// joints; a mimic joint's is its leader's. Equal to q_index in a model without floating joints.
  int v_index = -1;
  int leader = -1;        ///< for a mimic joint, the independent joint it follows (chains of mimics resolved)
  double q_scale = 1.0;   ///< the joint's value is q_scale * q[q_index] + q_offset (1 and 0 unless it mimics)
  double q_offset = 0.0;  ///< rad or m
  /// True for a mimic joint: moved through its leader's value of q, not a value of q itself.
  bool mimics() const { return leader >= 0; }
  /// The joint's value (rad or m) at the configuration q; for joints with one value (not floating).
  double valueAt(const Eigen::Ref<const Eigen::VectorXd>& q) const { return q_scale * q[q_index] + q_offset; }
  /// True for joints that have a degree of freedom (revolute, continuous, prismatic, floating).
  bool movable() const { return type != JointType::Fixed; }
  /// The number of values the joint has in q: 7 for floating joints, 1 for the other movable ones, 0 if fixed.
  int nq() const { return type == JointType::Floating ? 7 : movable() ? 1 : 0; }
  /// The number of values the joint has in the velocity: 6 for floating joints, else as nq().
  int nv() const { return type == JointType::Floating ? 6 : movable() ? 1 : 0; }
  /// True for joints with a position limit (revolute, prismatic).
  bool limited() const { return type == JointType::Revolute || type == JointType::Prismatic; }
};

/// An immutable robot: a tree of links rooted at one link, joints in declaration order.
/// The configuration vector q holds the values of every movable joint that mimics no other, in declaration order
/// (one each, seven for a floating joint); a mimic joint's value follows its leader's. The velocity vector holds
/// one value per degree of freedom (six for a floating joint); without floating joints it is ordered like q.
class Model {
 public:
  /// Validates a definition and builds the model.
  /// @throws ModelError naming the link or joint at fault: empty or duplicate names, a joint whose parent or
  /// child link is missing, a link with two parents, a cycle, no or several roots, a zero axis, lower > upper,
  /// a non-finite number, a negative mass, an invalid geometry, joints marked as the parts of a planar joint that
  /// do not make one (see JointDef::planar).
  static Model create(ModelDef def);

  /// The robot's name.
  const std::string& name() const { return name_; }
  /// All links, in declaration order; the root is links()[rootLink()].
  const std::vector<Link>& links() const { return links_; }
  /// All joints, in declaration order.
  const std::vector<Joint>& joints() const { return joints_; }
  /// The index of the root link.
  int rootLink() const { return root_; }
  /// Joint indices ordered so that every joint comes after the joint of its parent link.
  const std::vector<int>& traversal() const { return traversal_; }
  /// The independent movable joints' indices, in q order (mimic joints are not among them). Joint
  /// movableJoints()[i] owns q[i] unless the model has floating joints (see qJoint).
  const std::vector<int>& movableJoints() const { return movable_; }
  /// The joint that owns q[qi] (several entries of q belong to a floating joint).
  int qJoint(int qi) const { return q_joint_[static_cast<std::size_t>(qi)]; }
  /// The name of q[qi]: its joint's name, or for a floating joint's values NAME/x, NAME/y, NAME/z, NAME/qw, ...
  std::string qName(int qi) const;
  /// The names of the velocity entries: a joint's name, or NAME/vx, NAME/vy, NAME/vz, NAME/wx, ... when floating.
  std::string vName(int vi) const;
  /// True if some joint is floating (q then has more values than the velocity).
  bool hasFloatingJoints() const { return nq_ != nv_; }
  /// For the parts of the sandbox that take one value per joint (the simulation, dynamics, workspace, scenes):
  /// @throws ModelError "WHAT does not support joint 'J', which is floating inside the tree ..." if some joint is
  /// floating.
  void requireOneValuePerJoint(const std::string& what) const;
  /// Checks that every floating joint's quaternion in q (dof() values) has a norm within 1e-6 of 1.
  /// @throws ModelError "joint 'J': quaternion (qw, qx, qy, qz) has norm N, expected 1".
  void checkQuaternions(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// The configuration with every joint value 0 and every floating joint at the identity (qw = 1).
  Eigen::VectorXd neutralConfiguration() const;
  /// The mimic joints' indices, in declaration order.
  const std::vector<int>& mimicJoints() const { return mimic_; }
  /// The size of q (the number of degrees of freedom when no joint is floating).
  int dof() const { return nq_; }
  /// The size of q.
  int nq() const { return nq_; }
  /// The size of the velocity vector: the number of degrees of freedom, and the Jacobians' columns.
  int nv() const { return nv_; }
  /// The index of the link with this name, or -1.
  int findLink(const std::string& name) const;
  /// The index of the joint with this name, or -1.
  int findJoint(const std::string& name) const;
  /// The sum of all link masses, kg.
  double totalMass() const;
  /// The mass of the root link and of the links welded to it by fixed joints, kg: what moves as the root body
  /// of a floating base.
  double rootBodyMass() const;
  /// Checks that q has dof() finite values within the joint limits, and every floating joint a unit quaternion
  /// (norm within 1e-6 of 1; forward kinematics normalises it).
  /// @throws ModelError "expected N joint values, got M" or naming the joint whose value is out of range.
  void checkConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> traversal_;
  std::vector<int> movable_;
  std::vector<int> mimic_;
  std::vector<int> q_joint_;  // per q index: the joint owning it
  int nq_ = 0, nv_ = 0;
  Eigen::VectorXd q_lower_, q_upper_;  // per q index: the limits, or the largest finite range if unlimited
  int root_ = -1;
};

}  // namespace robot
