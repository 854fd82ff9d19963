#include "robot/model/articulation_builder.h"

#include <cmath>

namespace robot {
namespace {

bool isIdentity(const Pose& X) { return X.R.isIdentity(0.0) && X.p.isZero(0.0); }

}  // namespace

ArticulationBuilder::ArticulationBuilder(std::string robot_name) : name_(std::move(robot_name)) {}

LinkDef& ArticulationBuilder::current() {
  if (links_.empty()) throw ModelError("articulation builder: addLink must come before shapes and masses");
  return links_.back();
}

ArticulationBuilder& ArticulationBuilder::addLink(const std::string& name) {
  links_.push_back(LinkDef{name, std::nullopt, {}, {}});
  return *this;
}

ArticulationBuilder& ArticulationBuilder::addShape(const Geometry& geometry, const Pose& X_LG,
                                                   const Eigen::Vector4d& rgba) {
  LinkDef& l = current();
  Shape s{"", X_LG, geometry, rgba, l.name + "_color", "", ""};
  l.visuals.push_back(s);
  s.rgba.reset();
  s.material.clear();
  l.collisions.push_back(s);
  return *this;
}

ArticulationBuilder& ArticulationBuilder::addVisual(const Geometry& geometry, const Pose& X_LG,
                                                    const Eigen::Vector4d& rgba) {
  LinkDef& l = current();
  const std::string material = l.name + "_visual" + std::to_string(l.visuals.size());
  l.visuals.push_back(Shape{"", X_LG, geometry, rgba, material, "", ""});
  return *this;
}

ArticulationBuilder& ArticulationBuilder::addCollision(const Geometry& geometry, const Pose& X_LG) {
  current().collisions.push_back(Shape{"", X_LG, geometry, std::nullopt, "", "", ""});
  return *this;
}

ArticulationBuilder& ArticulationBuilder::setMassAndInertia(double mass, const Pose& X_LI, const Eigen::Matrix3d& I_I) {
  current().inertial = Inertial{mass, X_LI, I_I};
  return *this;
}

ArticulationBuilder& ArticulationBuilder::setSolidMass(double mass) {
  LinkDef& l = current();
  double volume = 0.0;
  for (const Shape& s : l.collisions) volume += s.geometry.volume();
  if (!(volume > 0.0)) throw ModelError("link '" + l.name + "': setSolidMass needs collision shapes with volume");
  // common centre of mass as a volume-weighted mean (exact for a single shape), then each shape's inertia
  // moved there (parallel-axis theorem)
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Shape& s : l.collisions) c += (s.geometry.volume() / volume) * s.X_LG.p;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const Shape& s : l.collisions) {
    const double m = mass * s.geometry.volume() / volume;
    const Eigen::Vector3d d = s.X_LG.p - c;
    I += s.X_LG.R * s.geometry.solidInertia(m) * s.X_LG.R.transpose() +
         m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  l.inertial = Inertial{mass, Pose::translation(c), 0.5 * (I + I.transpose())};
  return *this;
}

ArticulationBuilder& ArticulationBuilder::addJoint(const BuilderJoint& joint) {
  joints_.push_back(joint);
  return *this;
}

ModelDef ArticulationBuilder::definition() const {
  ModelDef def;
  def.name = name_;
  // helper frame links go just before the link they carry, so links stay in a readable parent-first order
  for (const LinkDef& l : links_) {
    for (const BuilderJoint& j : joints_)
      if (j.child == l.name && !isIdentity(j.X_CJ)) def.links.push_back(LinkDef{j.name + "_frame", {}, {}, {}});
    def.links.push_back(l);
  }
  for (const BuilderJoint& j : joints_) {
    JointDef jd{j.name, j.type, j.parent, j.child, j.X_PJ, j.axis, j.lower, j.upper, j.effort, j.velocity, j.damping, std::nullopt};
    if (isIdentity(j.X_CJ)) {
      def.joints.push_back(jd);
      continue;
    }
    const std::string frame = j.name + "_frame";
    jd.child = frame;
    def.joints.push_back(jd);
    JointDef offset;
    offset.name = j.name + "_offset";
    offset.type = JointType::Fixed;
    offset.parent = frame;
    offset.child = j.child;
    offset.X_PJ = j.X_CJ.inverse();
    def.joints.push_back(offset);
  }
  return def;
}

}  // namespace robot
