// Model::create: the one place a robot definition is validated.
#include "robot/model/model.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace robot {
namespace {

bool finite(const Pose& X) { return X.R.allFinite() && X.p.allFinite(); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void checkShape(const std::string& where, const Shape& s) {
  if (!finite(s.X_LG)) throw ModelError(where + ": origin has a non-finite number");
  const Geometry& g = s.geometry;
  switch (g.type) {
    case GeometryType::Box:
      if (!g.box_size.allFinite() || (g.box_size.array() <= 0).any())
        throw ModelError(where + ": box size must be three positive numbers");
      break;
    case GeometryType::Sphere:
      if (!std::isfinite(g.radius) || g.radius <= 0) throw ModelError(where + ": sphere radius must be positive");
      break;
    case GeometryType::Cylinder:
    case GeometryType::Capsule:
      if (!std::isfinite(g.radius) || g.radius <= 0 || !std::isfinite(g.length) || g.length < 0 ||
          (g.type == GeometryType::Cylinder && g.length == 0))
        throw ModelError(where + ": radius and length must be positive");
      break;
    case GeometryType::Mesh:
      if (g.mesh_filename.empty()) throw ModelError(where + ": mesh has no filename");
      if (!g.mesh_scale.allFinite()) throw ModelError(where + ": mesh scale has a non-finite number");
      break;
  }
  if (s.rgba && (!s.rgba->allFinite() || (s.rgba->array() < 0).any() || (s.rgba->array() > 1).any()))
    throw ModelError(where + ": colour must be four numbers in [0, 1]");
}

void checkLink(const LinkDef& l) {
  const std::string where = "link " + quoted(l.name);
  if (l.inertial) {
    const Inertial& in = *l.inertial;
    if (!std::isfinite(in.mass) || !finite(in.X_LI) || !in.I_I.allFinite())
      throw ModelError(where + ": inertial has a non-finite number");
    if (in.mass < 0) throw ModelError(where + ": negative mass " + std::to_string(in.mass));
    if ((in.I_I - in.I_I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + in.I_I.cwiseAbs().maxCoeff()))
      throw ModelError(where + ": inertia tensor is not symmetric");
    // a body's principal moments are never negative (zero for a massless link)
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.I_I, Eigen::EigenvaluesOnly)
                                .eigenvalues()
                                .minCoeff();
    if (smallest < -1e-9 * (1.0 + in.I_I.cwiseAbs().maxCoeff()))
      throw ModelError(where + ": inertia tensor has a negative principal moment (" + formatNumber(smallest) +
                       " kg m^2), which no body has");
  }
  for (size_t i = 0; i < l.visuals.size(); ++i) checkShape(where + " visual " + std::to_string(i), l.visuals[i]);
  for (size_t i = 0; i < l.collisions.size(); ++i)
    checkShape(where + " collision " + std::to_string(i), l.collisions[i]);
}

void checkJoint(JointDef& j) {
  const std::string where = "joint " + quoted(j.name);
  if (!finite(j.X_PJ)) throw ModelError(where + ": origin has a non-finite number");
  if (!j.axis.allFinite() || !std::isfinite(j.lower) || !std::isfinite(j.upper) || !std::isfinite(j.effort) ||
      !std::isfinite(j.velocity) || !std::isfinite(j.damping))
    throw ModelError(where + ": a non-finite number in its axis, limits or dynamics");
  if (j.type == JointType::Fixed) return;
  if (j.type == JointType::Floating) {  // no axis and no limits: it moves its child freely
    j.axis = Eigen::Vector3d::UnitX();
    j.lower = j.upper = 0.0;
    if (j.mimic) throw ModelError(where + ": a floating joint cannot mimic another");
    if (j.effort < 0 || j.velocity < 0 || j.damping < 0)
      throw ModelError(where + ": effort, velocity and damping must not be negative");
    return;
  }
  const double n = j.axis.stableNorm();  // no overflow for components near the largest double
  if (n < 1e-12) throw ModelError(where + ": axis is zero");
  j.axis /= n;
  if (j.type == JointType::Continuous) {
    j.lower = j.upper = 0.0;
  } else if (j.lower > j.upper) {
    throw ModelError(where + ": lower limit " + formatNumber(j.lower) + " is above upper limit " +
                     formatNumber(j.upper));
  }
  if (j.effort < 0 || j.velocity < 0 || j.damping < 0)
    throw ModelError(where + ": effort, velocity and damping must not be negative");
}

const char* planarPartName(PlanarPart part) {
  switch (part) {
    case PlanarPart::X: return "x";
    case PlanarPart::Y: return "y";
    case PlanarPart::Yaw: return "yaw";
  }
  return "?";
}

bool sameMimic(const std::optional<Mimic>& a, const std::optional<Mimic>& b) {
  return a.has_value() == b.has_value() &&
         (!a || (a->joint == b->joint && a->multiplier == b->multiplier && a->offset == b->offset));
}

bool isIdentity(const Pose& X) { return X.R == Eigen::Matrix3d::Identity() && X.p.isZero(0.0); }

// Joints marked as parts of planar joints (JointDef::planar): each planar joint's three parts consecutive, chained
// parent to child through two massless, shapeless links that carry nothing else, as the URDF loader reads one.
void checkPlanarJoints(const std::vector<Link>& links, const std::vector<Joint>& joints,
                       const std::unordered_map<std::string, int>& joint_index) {
  std::unordered_map<std::string, int> planar_names;
  for (size_t ji = 0; ji < joints.size(); ++ji) {
    const Joint& x = joints[ji];
    if (!x.planar) continue;
    const std::string& name = x.planar->joint;
    const std::string where = "joint " + quoted(x.name) + ": part " + planarPartName(x.planar->part) +
                              " of planar joint " + quoted(name);
    if (name.empty()) throw ModelError("joint " + quoted(x.name) + ": part of a planar joint with an empty name");
    if (x.planar->part != PlanarPart::X) throw ModelError(where + ", but not after its part x");
    if (!planar_names.emplace(name, static_cast<int>(ji)).second)
      throw ModelError(where + ", but joints " + quoted(joints[planar_names[name]].name) + " and " +
                       quoted(x.name) + " are both its part x");
    if (joint_index.count(name)) throw ModelError(where + ", but the robot has a joint of that name");
    const PlanarPart next[2] = {PlanarPart::Y, PlanarPart::Yaw};
    for (size_t k = 1; k <= 2; ++k) {
      const Joint* j = ji + k < joints.size() ? &joints[ji + k] : nullptr;
      if (!j || !j->planar || j->planar->joint != name || j->planar->part != next[k - 1])
        throw ModelError(where + ", but its part " + planarPartName(next[k - 1]) + " does not follow it");
    }
    const Joint& y = joints[ji + 1];
    const Joint& yaw = joints[ji + 2];
    if (x.type != JointType::Prismatic || y.type != JointType::Prismatic || yaw.type != JointType::Continuous)
      throw ModelError(where + ", but its parts are not prismatic, prismatic and continuous");
    if (y.parent_link != x.child_link || yaw.parent_link != y.child_link)
      throw ModelError(where + ", but its parts are not each the child of the one before");
    if (!isIdentity(y.X_PJ) || !isIdentity(yaw.X_PJ))
      throw ModelError(where + ", but its parts y and yaw are not at the identity origin");
    // axes unit (checkJoint normalised them): x and y span the plane normal to yaw's, y = normal x x
    if (std::abs(x.axis.dot(yaw.axis)) > 1e-9 || (y.axis - yaw.axis.cross(x.axis)).norm() > 1e-9)
      throw ModelError(where + ", but its axes are not x, normal x x and the normal of a plane");
    for (const Joint* p : {&x, &y})
      if (p->lower != -kPlanarTravel || p->upper != kPlanarTravel)
        throw ModelError(where + ", but its part " + planarPartName(p->planar->part) + "'s limits are not +-" +
                         formatNumber(kPlanarTravel));
    for (const Joint* p : {&y, &yaw})
      if (p->effort != x.effort || p->velocity != x.velocity || p->damping != x.damping ||
          !sameMimic(p->mimic, x.mimic))
        throw ModelError(where + ", but its parts differ in effort, velocity, damping or mimic");
    for (const Joint* p : {&x, &y}) {
      const Link& l = links[static_cast<size_t>(p->child_link)];
      const bool massless = !l.inertial || (l.inertial->mass == 0.0 && l.inertial->I_I.isZero(0.0));
      if (!massless || !l.visuals.empty() || !l.collisions.empty() || l.child_joints.size() != 1)
        throw ModelError(where + ", but link " + quoted(l.name) +
                         " between its parts has mass, shapes or other joints");
    }
    ji += 2;
  }
}

}  // namespace

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
    case JointType::Floating: return "floating";
  }
  return "?";
}

Model Model::create(ModelDef def) {
  Model m;
  if (def.name.empty()) throw ModelError("robot has an empty name");
  if (def.links.empty()) throw ModelError("robot " + quoted(def.name) + " has no links");
  m.name_ = def.name;

  // links: names unique and non-empty, numbers valid
  std::unordered_map<std::string, int> link_index;
  for (LinkDef& l : def.links) {
    if (l.name.empty()) throw ModelError("a link has an empty name");
    checkLink(l);
    if (!link_index.emplace(l.name, static_cast<int>(m.links_.size())).second)
      throw ModelError("link " + quoted(l.name) + " is declared twice");
    Link link;
    static_cast<LinkDef&>(link) = std::move(l);
    m.links_.push_back(std::move(link));
  }

  // joints: names unique, links exist, one parent per link
  std::unordered_map<std::string, int> joint_index;
  for (JointDef& jd : def.joints) {
    if (jd.name.empty()) throw ModelError("a joint has an empty name");
    const std::string where = "joint " + quoted(jd.name);
    checkJoint(jd);
    const int ji = static_cast<int>(m.joints_.size());
    if (!joint_index.emplace(jd.name, ji).second) throw ModelError(where + " is declared twice");
    const auto parent = link_index.find(jd.parent);
    const auto child = link_index.find(jd.child);
    if (parent == link_index.end()) throw ModelError(where + ": parent link " + quoted(jd.parent) + " does not exist");
    if (child == link_index.end()) throw ModelError(where + ": child link " + quoted(jd.child) + " does not exist");
    if (parent->second == child->second) throw ModelError(where + ": link " + quoted(jd.child) + " is its own parent");
    Link& c = m.links_[child->second];
    if (c.parent_joint >= 0)
      throw ModelError("link " + quoted(c.name) + " has two parents: joints " +
                       quoted(def.joints[c.parent_joint].name) + " and " + quoted(jd.name));
    c.parent_joint = ji;
    m.links_[parent->second].child_joints.push_back(ji);
    Joint j;
    static_cast<JointDef&>(j) = jd;
    j.parent_link = parent->second;
    j.child_link = child->second;
    if (j.movable() && !j.mimic) {
      j.q_index = m.nq_;
      j.v_index = m.nv_;
      m.nq_ += j.nq();
      m.nv_ += j.nv();
      m.q_joint_.insert(m.q_joint_.end(), static_cast<std::size_t>(j.nq()), ji);
      m.movable_.push_back(ji);
    } else if (j.mimic) {
      if (!j.movable()) throw ModelError(where + ": a fixed joint cannot mimic another");
      if (!std::isfinite(j.mimic->multiplier) || !std::isfinite(j.mimic->offset))
        throw ModelError(where + ": mimic multiplier and offset must be finite numbers");
      m.mimic_.push_back(ji);
    }
    m.joints_.push_back(std::move(j));
  }
  checkPlanarJoints(m.links_, m.joints_, joint_index);
  // mimic joints: each follows an independent joint, through any chain of mimics
  for (int ji : m.mimic_) {
    Joint& j = m.joints_[ji];
    const std::string where = "joint " + quoted(j.name);
    double scale = 1.0, offset = 0.0;
    int at = ji;
    for (size_t hops = 0; m.joints_[at].mimic; ++hops) {
      const Mimic& mi = *m.joints_[at].mimic;
      const auto leader = joint_index.find(mi.joint);
      if (leader == joint_index.end())
        throw ModelError(where + ": mimics joint " + quoted(mi.joint) + ", which the robot does not have");
      if (hops > m.mimic_.size()) throw ModelError(where + ": its mimic joints form a cycle");
      offset = scale * mi.offset + offset;  // v_at = mult * v_leader + off, composed from the follower down
      scale *= mi.multiplier;
      at = leader->second;
      if (!m.joints_[at].movable()) throw ModelError(where + ": mimics fixed joint " + quoted(mi.joint));
      if (m.joints_[at].type == JointType::Floating)
        throw ModelError(where + ": mimics floating joint " + quoted(mi.joint) + ", which has no single value");
    }
    j.leader = at;
    j.q_index = m.joints_[at].q_index;
    j.v_index = m.joints_[at].v_index;
    j.q_scale = scale;
    j.q_offset = offset;
  }
  // every joint's range in q order; unlimited joints take all finite values
  m.q_lower_.resize(m.dof());
  m.q_upper_.resize(m.dof());
  for (int qi = 0; qi < m.dof(); ++qi) {
    const Joint& j = m.joints_[static_cast<std::size_t>(m.qJoint(qi))];
    m.q_lower_[qi] = j.limited() ? j.lower : -std::numeric_limits<double>::max();
    m.q_upper_[qi] = j.limited() ? j.upper : std::numeric_limits<double>::max();
  }

  // exactly one root, and every link reachable from it (else there is a cycle)
  for (int i = 0; i < static_cast<int>(m.links_.size()); ++i) {
    if (m.links_[i].parent_joint >= 0) continue;
    if (m.root_ >= 0)
      throw ModelError("links " + quoted(m.links_[m.root_].name) + " and " + quoted(m.links_[i].name) +
                       " both have no parent; a robot has one root link");
    m.root_ = i;
  }
  if (m.root_ < 0) throw ModelError("every link has a parent: the joints form a cycle");
  std::vector<int> stack{m.root_};
  std::vector<bool> seen(m.links_.size(), false);
  seen[m.root_] = true;
  while (!stack.empty()) {
    const int li = stack.back();
    stack.pop_back();
    const auto& children = m.links_[li].child_joints;
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      m.traversal_.push_back(*it);
      const int c = m.joints_[*it].child_link;
      seen[c] = true;
      stack.push_back(c);
    }
  }
  for (size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) throw ModelError("link " + quoted(m.links_[i].name) + " is part of a kinematic cycle");
  return m;
}

int Model::findLink(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::findJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

double Model::totalMass() const {
  double m = 0;
  for (const Link& l : links_)
    if (l.inertial) m += l.inertial->mass;
  return m;
}

double Model::rootBodyMass() const {
  double m = 0;
  std::vector<int> welded{root_};
  while (!welded.empty()) {
    const Link& l = links_[static_cast<std::size_t>(welded.back())];
    welded.pop_back();
    if (l.inertial) m += l.inertial->mass;
    for (int ji : l.child_joints)
      if (!joints_[static_cast<std::size_t>(ji)].movable()) welded.push_back(joints_[static_cast<std::size_t>(ji)].child_link);
  }
  return m;
}

void Model::checkConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != dof())
    throw ModelError("expected " + std::to_string(dof()) + " joint values, got " + std::to_string(q.size()));
  // the common case in one vectorised pass (a NaN fails both comparisons); the loop below finds the culprit
  if (((q.array() >= q_lower_.array()) && (q.array() <= q_upper_.array())).all()) {
    if (hasFloatingJoints()) checkQuaternions(q);
    return;
  }
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joints_[static_cast<std::size_t>(qJoint(i))];
    if (!std::isfinite(q[i])) throw ModelError("joint " + quoted(j.name) + ": value is not a finite number");
    if (j.limited() && (q[i] < j.lower || q[i] > j.upper))
      throw ModelError("joint " + quoted(j.name) + ": value " + formatNumber(q[i]) + " is outside its limits [" +
                       formatNumber(j.lower) + ", " + formatNumber(j.upper) + "]");
  }
}

void Model::checkQuaternions(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != dof())
    throw ModelError("expected " + std::to_string(dof()) + " joint values, got " + std::to_string(q.size()));
  for (int ji : movable_) {
    const Joint& j = joints_[static_cast<std::size_t>(ji)];
    if (j.type != JointType::Floating) continue;
    const double n = q.segment<4>(j.q_index + 3).norm();
    if (!(std::abs(n - 1.0) <= 1e-6)) {
      char text[32];  // enough digits to tell a norm just off 1 from 1
      std::snprintf(text, sizeof text, "%.9g", n);
      throw ModelError("joint " + quoted(j.name) + ": quaternion (qw, qx, qy, qz) has norm " + text +
                       ", expected 1 (within 1e-6)");
    }
  }
}

std::string Model::qName(int qi) const {
  const Joint& j = joints_[static_cast<std::size_t>(qJoint(qi))];
  if (j.type != JointType::Floating) return j.name;
  static const char* const parts[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  return j.name + "/" + parts[qi - j.q_index];
}

std::string Model::vName(int vi) const {
  for (int ji : movable_) {
    const Joint& j = joints_[static_cast<std::size_t>(ji)];
    if (vi < j.v_index || vi >= j.v_index + j.nv()) continue;
    if (j.type != JointType::Floating) return j.name;
    static const char* const parts[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    return j.name + "/" + parts[vi - j.v_index];
  }
  throw ModelError("velocity index " + std::to_string(vi) + " out of range: expected 0 to " +
                   std::to_string(nv_ - 1));
}

void Model::requireOneValuePerJoint(const std::string& what) const {
  for (int ji : movable_) {
    const Joint& j = joints_[static_cast<std::size_t>(ji)];
    if (j.type == JointType::Floating)
      throw ModelError(what + " does not support joint " + quoted(j.name) +
                       ", which is floating inside the tree (7 values of q, 6 velocities); only a floating joint "
                       "from an empty root link (a free base) is");
  }
}

Eigen::VectorXd Model::neutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
  for (int ji : movable_) {
    const Joint& j = joints_[static_cast<std::size_t>(ji)];
    if (j.type == JointType::Floating) q[j.q_index + 3] = 1.0;
  }
  return q;
}

std::optional<Eigen::Vector3d> triangleInequalityViolation(const Eigen::Matrix3d& I) {
  if (!I.allFinite()) return std::nullopt;
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
  if (m[2] <= 0.0) return std::nullopt;  // a massless or point-like body
  if (m[2] <= m[0] + m[1] + 1e-6 * m[2]) return std::nullopt;
  return m;
}

}  // namespace robot
