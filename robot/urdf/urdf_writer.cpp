#include "robot/urdf/urdf_writer.h"

#include <charconv>
#include <set>
#include <sstream>
#include <vector>

#include "io/text_format.h"

namespace robot {
namespace {

// Text that can sit inside an XML comment: "--" is not allowed there.
std::string commentSafe(std::string text) {
  for (size_t i = text.find("--"); i != std::string::npos; i = text.find("--", i)) text[i + 1] = '_';
  return text;
}

std::string triple(const Eigen::Vector3d& v) {
  return io::formatShortest(v.x()) + " " + io::formatShortest(v.y()) + " " + io::formatShortest(v.z());
}

std::string origin(const Pose& X) {
  const Eigen::Vector3d rpy = rpyFromRotation(X.R);
  return "<origin xyz=\"" + triple(X.p) + "\" rpy=\"" + triple(rpy) + "\"/>";
}

void writeGeometry(std::ostringstream& out, const Geometry& g) {
  out << "      <geometry>";
  switch (g.type) {
    case GeometryType::Box: out << "<box size=\"" << triple(g.box_size) << "\"/>"; break;
    case GeometryType::Sphere: out << "<sphere radius=\"" << io::formatShortest(g.radius) << "\"/>"; break;
    case GeometryType::Cylinder:
    case GeometryType::Capsule:
      out << "<cylinder radius=\"" << io::formatShortest(g.radius) << "\" length=\"" << io::formatShortest(g.length)
          << "\"/>";
      break;
    case GeometryType::Mesh:
      out << "<mesh filename=\"" << io::escapeXml(g.mesh_filename) << "\" scale=\"" << triple(g.mesh_scale) << "\"/>";
      break;
  }
  out << "</geometry>\n";
}

// `material`: the name the visual's colour is defined under, or empty for no <material> element.
void writeElement(std::ostringstream& out, const char* tag, const Shape& s, const std::string& material,
                  const Pose& X_LG, const Geometry& g) {
  out << "    <" << tag;
  if (!s.name.empty()) out << " name=\"" << io::escapeXml(s.name) << "\"";
  out << ">\n      " << origin(X_LG) << "\n";
  writeGeometry(out, g);
  if (!material.empty()) {
    out << "      <material name=\"" << io::escapeXml(material) << "\">";
    if (s.rgba) {
      const Eigen::Vector4d& c = *s.rgba;
      out << "<color rgba=\"" << io::formatShortest(c[0]) << " " << io::formatShortest(c[1]) << " " << io::formatShortest(c[2])
          << " " << io::formatShortest(c[3]) << "\"/>";
    }
    if (!s.texture_filename.empty()) out << "<texture filename=\"" << io::escapeXml(s.texture_filename) << "\"/>";
    out << "</material>\n";
  }
  out << "    </" << tag << ">\n";
}

// a capsule becomes a cylinder plus spheres centred on the ends of its axis, all three with the same material; one
// of length 0 is a sphere
void writeShape(std::ostringstream& out, const char* tag, const Shape& s, const std::string& material = {}) {
  if (s.geometry.type == GeometryType::Capsule && s.geometry.length == 0) {
    writeElement(out, tag, s, material, s.X_LG, Geometry::sphere(s.geometry.radius));
    return;
  }
  writeElement(out, tag, s, material, s.X_LG, s.geometry);
  if (s.geometry.type != GeometryType::Capsule) return;
  const Geometry cap = Geometry::sphere(s.geometry.radius);
  for (double end : {0.5, -0.5}) {
    const Pose X_LS = s.X_LG * Pose::translation({0, 0, end * s.geometry.length});
    writeElement(out, tag, s, material, X_LS, cap);
  }
}

// The material name written for each visual of each link. urdfdom and the tools built on it resolve materials by
// name across the whole file, so an unnamed coloured visual gets a name of its own, "<link>_visual<i>" (made unique
// against every name in use). A visual without a colour or texture gets none: a material must define a colour or a texture,
// and a bare reference to one defined nowhere is refused.
std::vector<std::vector<std::string>> materialNames(const Model& model) {
  std::set<std::string> taken;
  for (const Link& l : model.links())
    for (const Shape& s : l.visuals)
      if ((s.rgba || !s.texture_filename.empty()) && !s.material.empty()) taken.insert(s.material);
  std::vector<std::vector<std::string>> names;
  for (const Link& l : model.links()) {
    std::vector<std::string>& link_names = names.emplace_back();
    for (size_t i = 0; i < l.visuals.size(); ++i) {
      const Shape& s = l.visuals[i];
      const bool defined = s.rgba || !s.texture_filename.empty();  // a colour or a texture to write
      if (!defined || !s.material.empty()) {
        link_names.push_back(defined ? s.material : std::string());
        continue;
      }
      const std::string base = l.name + "_visual" + std::to_string(i);
      std::string name = base;
      for (int k = 2; taken.count(name); ++k) name = base + "_" + std::to_string(k);
      taken.insert(name);
      link_names.push_back(name);
    }
  }
  return names;
}

// The links between the parts of planar joints (JointDef::planar), which a planar joint has no need of.
std::vector<bool> planarFrames(const Model& model) {
  std::vector<bool> frame(model.links().size(), false);
  for (const Joint& j : model.joints())
    if (j.planar && j.planar->part != PlanarPart::Yaw) frame[static_cast<size_t>(j.child_link)] = true;
  return frame;
}

// A movable joint's <limit> (when `limit`), <dynamics> and <mimic>.
void writeLimitAndDynamics(std::ostringstream& out, const Joint& j, bool limit) {
  if (limit) {
    out << "    <limit";
    if (j.limited()) out << " lower=\"" << io::formatShortest(j.lower) << "\" upper=\"" << io::formatShortest(j.upper) << "\"";
    out << " effort=\"" << io::formatShortest(j.effort) << "\" velocity=\"" << io::formatShortest(j.velocity) << "\"/>\n";
  }
  if (j.damping > 0) out << "    <dynamics damping=\"" << io::formatShortest(j.damping) << "\"/>\n";
  if (j.mimic)
    out << "    <mimic joint=\"" << io::escapeXml(j.mimic->joint) << "\" multiplier=\"" << io::formatShortest(j.mimic->multiplier)
        << "\" offset=\"" << io::formatShortest(j.mimic->offset) << "\"/>\n";
}

// A planar joint from its three parts (Model::create checked that they make one): x's parent and origin, yaw's
// child and axis (the plane's normal), and what the three share.
void writePlanarJoint(std::ostringstream& out, const Model& model, const Joint& x, const Joint& yaw) {
  out << "  <joint name=\"" << io::escapeXml(x.planar->joint) << "\" type=\"planar\">\n"
      << "    <parent link=\"" << io::escapeXml(model.links()[x.parent_link].name) << "\"/>\n"
      << "    <child link=\"" << io::escapeXml(model.links()[yaw.child_link].name) << "\"/>\n"
      << "    " << origin(x.X_PJ) << "\n"
      << "    <axis xyz=\"" << triple(yaw.axis) << "\"/>\n";
  writeLimitAndDynamics(out, yaw, yaw.effort > 0 || yaw.velocity > 0);  // a planar joint's limit: only these
  out << "  </joint>\n";
}

}  // namespace

std::string writeUrdf(const Model& model) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- generated by robosandbox; regenerate with: robosandbox urdf " << commentSafe(model.name()) << " -->\n"
      << "<!-- capsules are written as a cylinder plus two spheres; links named <joint>_frame are massless frames on\n"
      << "     a joint's axis, joined by a fixed <joint>_offset joint to the link whose frame is off the axis -->\n"
      << "<robot name=\"" << io::escapeXml(model.name()) << "\">\n";
  const std::vector<std::vector<std::string>> materials = materialNames(model);
  const std::vector<bool> planar_frames = planarFrames(model);
  for (size_t li = 0; li < model.links().size(); ++li) {
    if (planar_frames[li]) continue;
    const Link& l = model.links()[li];
    out << "  <link name=\"" << io::escapeXml(l.name) << "\">\n";
    if (l.inertial) {
      const Inertial& in = *l.inertial;
      const Eigen::Matrix3d& I = in.I_I;
      out << "    <inertial>\n      " << origin(in.X_LI) << "\n"
          << "      <mass value=\"" << io::formatShortest(in.mass) << "\"/>\n"
          << "      <inertia ixx=\"" << io::formatShortest(I(0, 0)) << "\" ixy=\"" << io::formatShortest(I(0, 1))
          << "\" ixz=\"" << io::formatShortest(I(0, 2)) << "\" iyy=\"" << io::formatShortest(I(1, 1)) << "\" iyz=\""
          << io::formatShortest(I(1, 2)) << "\" izz=\"" << io::formatShortest(I(2, 2)) << "\"/>\n"
          << "    </inertial>\n";
    }
    for (size_t i = 0; i < l.visuals.size(); ++i) writeShape(out, "visual", l.visuals[i], materials[li][i]);
    for (const Shape& s : l.collisions) writeShape(out, "collision", s);
    out << "  </link>\n";
  }
  for (size_t ji = 0; ji < model.joints().size(); ++ji) {
    const Joint& j = model.joints()[ji];
    if (j.planar) {  // parts x, y, yaw in this order
      if (j.planar->part == PlanarPart::X) writePlanarJoint(out, model, j, model.joints()[ji + 2]);
      continue;
    }
    out << "  <joint name=\"" << io::escapeXml(j.name) << "\" type=\"" << jointTypeName(j.type) << "\">\n"
        << "    <parent link=\"" << io::escapeXml(model.links()[j.parent_link].name) << "\"/>\n"
        << "    <child link=\"" << io::escapeXml(model.links()[j.child_link].name) << "\"/>\n"
        << "    " << origin(j.X_PJ) << "\n";
    if (j.type == JointType::Floating) {  // no axis and no position limits: effort and velocity only, if given
      writeLimitAndDynamics(out, j, j.effort > 0 || j.velocity > 0);
    } else if (j.movable()) {
      out << "    <axis xyz=\"" << triple(j.axis) << "\"/>\n";
      writeLimitAndDynamics(out, j, true);
    }
    out << "  </joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace robot
