// Inertials assumed for links without <inertial>: from geometry at a uniform density, or PyBullet's default.
#include "robot/model/assumed_inertials.h"

#include <cassert>
#include <cmath>

namespace robot {
namespace {

// The welded groups: each link's group is the link at the top of the chain of fixed joints above it.
std::vector<int> groupLeads(const Model& model) {
  std::vector<int> lead(model.links().size(), -1);
  lead[static_cast<std::size_t>(model.rootLink())] = model.rootLink();
  for (int ji : model.traversal()) {
    const Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    lead[static_cast<std::size_t>(j.child_link)] = j.movable() ? j.child_link : lead[static_cast<std::size_t>(j.parent_link)];
  }
  return lead;
}

// The uniform solid of `shapes` (in the link frame L) at kAssumedDensity; nothing if none has a volume.
std::optional<Inertial> solidOf(const std::vector<Shape>& shapes, const MeshSolid& mesh_solid) {
  struct Part {
    double mass;
    Eigen::Vector3d com_L;
    Eigen::Matrix3d I_L;  // about its own centre of mass, in L's axes
  };
  std::vector<Part> parts;
  for (const Shape& s : shapes) {
    std::optional<Inertial> unit;  // at unit density, in G
    if (s.geometry.type == GeometryType::Mesh) {
      if (mesh_solid && !s.geometry.mesh_path.empty()) unit = mesh_solid(s.geometry);
    } else if (s.geometry.volume() > 0) {
      unit = Inertial{s.geometry.volume(), Pose::identity(), s.geometry.solidInertia(s.geometry.volume())};
    }
    if (!unit || !(unit->mass > 0) || !std::isfinite(unit->mass)) continue;
    const Pose X_LI = s.X_LG * unit->X_LI;
    parts.push_back({kAssumedDensity * unit->mass, X_LI.p, kAssumedDensity * X_LI.R * unit->I_I * X_LI.R.transpose()});
  }
  if (parts.empty()) return std::nullopt;
  Inertial in;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Part& p : parts) in.mass += p.mass, moment += p.mass * p.com_L;
  const Eigen::Vector3d com = moment / in.mass;
  in.X_LI = Pose::translation(com);
  for (const Part& p : parts) {
    const Eigen::Vector3d d = p.com_L - com;
    in.I_I += p.I_L + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  in.I_I = 0.5 * (in.I_I + in.I_I.transpose()).eval();
  return in;
}

bool hasVolume(const Link& l) {
  for (const auto* shapes : {&l.collisions, &l.visuals})
    for (const Shape& s : *shapes)
      if (s.geometry.type == GeometryType::Mesh ? !s.geometry.mesh_path.empty() : s.geometry.volume() > 0) return true;
  return false;
}

}  // namespace

std::vector<int> linksNeedingInertials(const Model& model, bool floating_base) {
  const std::size_t n = model.links().size();
  const std::vector<int> lead = groupLeads(model);
  // per group (indexed by its lead link): an <inertial> in it, a shape with a volume in it
  // and a positive mass in it
  std::vector<bool> declared(n, false), massive(n, false), shaped(n, false), carries(n, false), assumed(n, false);
  for (std::size_t li = 0; li < n; ++li) {
    const auto g = static_cast<std::size_t>(lead[li]);
    const auto& in = model.links()[li].inertial;
    declared[g] = declared[g] || in.has_value();
    massive[g] = massive[g] || (in && in->mass > 0);
    shaped[g] = shaped[g] || hasVolume(model.links()[li]);
  }
  // children before parents: a group carries mass when a group below it has or gets some
  const std::vector<int>& order = model.traversal();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Joint& j = model.joints()[static_cast<std::size_t>(*it)];
    const auto child = static_cast<std::size_t>(lead[static_cast<std::size_t>(j.child_link)]);
    const auto parent = static_cast<std::size_t>(lead[static_cast<std::size_t>(j.parent_link)]);
    if (!j.movable()) continue;  // the same group
    assert(child == static_cast<std::size_t>(j.child_link));
    assumed[child] = !declared[child] && (shaped[child] || !carries[child]);
    carries[parent] = carries[parent] || assumed[child] || massive[child] || carries[child];
  }
  // a floating base needs mass of its own, whatever it carries
  const auto root = static_cast<std::size_t>(model.rootLink());
  if (floating_base) assumed[root] = !declared[root];
  std::vector<int> links;
  for (std::size_t li = 0; li < n; ++li) {
    const auto g = static_cast<std::size_t>(lead[li]);
    if (!assumed[g]) continue;
    // the links with shapes get the solid of their shapes; a group with none, its lead link PyBullet's default
    if (shaped[g] ? hasVolume(model.links()[li]) : li == g) links.push_back(static_cast<int>(li));
  }
  return links;
}

Model withAssumedInertials(const Model& model, const MeshSolid& mesh_solid, std::vector<AssumedInertial>* assumed,
                           bool floating_base) {
  const std::vector<int> links = linksNeedingInertials(model, floating_base);
  if (links.empty()) return model;
  ModelDef def;
  def.name = model.name();
  for (const Link& l : model.links()) def.links.push_back(l);  // the definition part, without the built tree
  for (const Joint& j : model.joints()) def.joints.push_back(j);
  for (int li : links) {
    LinkDef& l = def.links[static_cast<std::size_t>(li)];
    AssumedInertial::Source from = AssumedInertial::Source::Collision;
    std::optional<Inertial> in = solidOf(l.collisions, mesh_solid);
    if (!in) from = AssumedInertial::Source::Visual, in = solidOf(l.visuals, mesh_solid);
    if (!in) {
      from = AssumedInertial::Source::PyBulletDefault;
      in = Inertial{kPyBulletDefaultMass, Pose::identity(), kPyBulletDefaultMoment * Eigen::Matrix3d::Identity()};
    }
    l.inertial = in;
    if (assumed) assumed->push_back({l.name, in->mass, from});
  }
  return Model::create(std::move(def));
}

}  // namespace robot
