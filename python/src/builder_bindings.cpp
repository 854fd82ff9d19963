// The articulation builder in the style SAPIEN users know: a link builder per link with its parent; box, capsule,
// cylinder and sphere visuals and collisions at a pose with a colour; joint properties with type, limits, pose in
// parent and pose in child; build(). As in SAPIEN, capsules and cylinders lie along their pose's x axis (given by
// half_length) and a joint moves about or along its joint frame's x axis. It drives robot::ArticulationBuilder.
#include <cmath>
#include <limits>
#include <memory>

#include "python/src/bindings.h"
#include "robot/model/articulation_builder.h"

namespace pyrobosandbox {
namespace {

// a shape as a link builder collects it
struct ShapeSpec {
  bool visual = true;
  robot::Geometry geometry;
  robot::Pose X_LG;
  Eigen::Vector4d rgba = Eigen::Vector4d(0.8, 0.8, 0.8, 1.0);
  double density = 1000.0;  // kg/m^3, collisions
};

struct LinkSpec {
  std::string name;
  int parent = -1;  // index of the parent link builder, -1 for the root
  std::vector<ShapeSpec> shapes;
  bool has_joint = false;
  robot::BuilderJoint joint;
  std::optional<robot::Inertial> inertial;
};

struct PyArticulationBuilder;

// a handle on one link of a builder
struct PyLinkBuilder {
  std::shared_ptr<std::vector<LinkSpec>> links;
  int index = 0;
  LinkSpec& spec() const { return (*links)[static_cast<size_t>(index)]; }
};

struct PyArticulationBuilder {
  std::string name;
  std::shared_ptr<std::vector<LinkSpec>> links = std::make_shared<std::vector<LinkSpec>>();
};

// SAPIEN's capsules and cylinders lie along x; robot::Geometry's along z: turn the shape frame by Ry(pi/2), which
// takes z onto x
robot::Pose alongX(const robot::Pose& X) {
  robot::Pose turn;
  turn.R << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  return X * turn;
}

Eigen::Vector4d colour(const py::object& c) {
  const auto v = castArg<std::vector<double>>(c, "color", "3 or 4 numbers (r, g, b[, a])");
  if (v.size() != 3 && v.size() != 4)
    throw py::value_error("color: expected 3 or 4 values (r, g, b[, a]) in [0, 1], got " + std::to_string(v.size()));
  Eigen::Vector4d rgba(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0);
  if (!rgba.allFinite() || rgba.minCoeff() < 0 || rgba.maxCoeff() > 1)
    throw py::value_error("color: expected values in [0, 1]");
  return rgba;
}

double positive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v)) throw py::value_error(std::string(what) + ": expected a positive number");
  return v;
}

void addShape(const PyLinkBuilder& b, bool visual, robot::Geometry g, const robot::Pose& X, const py::object& color,
              double density) {
  ShapeSpec s;
  s.visual = visual;
  s.geometry = std::move(g);
  s.X_LG = X;
  if (visual) s.rgba = colour(color);
  s.density = positive(density, "density");
  b.spec().shapes.push_back(std::move(s));
}

robot::JointType jointType(const std::string& t, const std::vector<std::vector<double>>& limits) {
  const bool unlimited = limits.empty() || (std::isinf(limits[0][0]) && std::isinf(limits[0][1]));
  if (t == "fixed") return robot::JointType::Fixed;
  if (t == "prismatic") return robot::JointType::Prismatic;
  if (t == "continuous") return robot::JointType::Continuous;
  if (t == "revolute") return unlimited ? robot::JointType::Continuous : robot::JointType::Revolute;
  throw py::value_error("joint type: expected 'fixed', 'revolute', 'continuous' or 'prismatic', got '" + t + "'");
}

std::shared_ptr<PyModel> build(const PyArticulationBuilder& a) {
  robot::ArticulationBuilder b(a.name);
  const std::vector<LinkSpec>& links = *a.links;
  for (const LinkSpec& l : links) {
    b.addLink(l.name);
    double mass = 0.0, density = -1.0;
    for (const ShapeSpec& s : l.shapes) {
      if (s.visual) {
        b.addVisual(s.geometry, s.X_LG, s.rgba);
        continue;
      }
      b.addCollision(s.geometry, s.X_LG);
      if (density >= 0 && s.density != density)
        throw py::value_error("link '" + l.name + "': collisions of different densities; give the link its mass "
                              "with set_mass_and_inertia instead");
      density = s.density;
      mass += s.density * s.geometry.volume();
    }
    if (l.inertial)
      b.setMassAndInertia(l.inertial->mass, l.inertial->X_LI, l.inertial->I_I);
    else if (mass > 0)
      b.setSolidMass(mass);
  }
  for (const LinkSpec& l : links) {
    if (l.parent < 0) continue;
    robot::BuilderJoint j = l.joint;
    if (!l.has_joint) j.type = robot::JointType::Fixed;  // a child without joint properties is welded on
    if (j.name.empty()) j.name = l.name + "_joint";
    j.parent = links[static_cast<size_t>(l.parent)].name;
    j.child = l.name;
    b.addJoint(j);
  }
  return wrapModel(b.build());
}

}  // namespace

void bindBuilder(py::module_& m) {
  py::class_<PyLinkBuilder>(m, "LinkBuilder",
                            "One link of an ArticulationBuilder: its shapes, its mass and the joint to its parent.")
      .def_property_readonly("name", [](const PyLinkBuilder& b) { return b.spec().name; }, "The link's name.")
      .def("set_name", [](PyLinkBuilder& b, const std::string& n) { b.spec().name = n; }, py::arg("name"),
           "Names the link.")
      .def("get_name", [](const PyLinkBuilder& b) { return b.spec().name; }, "The link's name.")
      .def("set_joint_name", [](PyLinkBuilder& b, const std::string& n) { b.spec().joint.name = n; }, py::arg("name"),
           "Names the joint to the parent (default: '<link>_joint').")
      .def(
          "set_joint_properties",
          [](PyLinkBuilder& b, const std::string& type, const std::vector<std::vector<double>>& limits,
             const robot::Pose& pose_in_parent, const robot::Pose& pose_in_child, double friction, double damping) {
            LinkSpec& l = b.spec();
            if (l.parent < 0) throw py::value_error("link '" + l.name + "': the root link has no joint");
            const robot::JointType t = jointType(type, limits);
            if (t == robot::JointType::Fixed ? !limits.empty() : limits.size() != 1 || limits[0].size() != 2)
              throw py::value_error("joint of link '" + l.name + "': limits: expected " +
                                    (t == robot::JointType::Fixed ? std::string("[] for a fixed joint")
                                                                  : "[[lower, upper]] for a " + type + " joint"));
            if (friction != 0) throw py::value_error("joint friction: not supported (expected 0)");
            if (!(damping >= 0) || !std::isfinite(damping)) throw py::value_error("damping: expected a number >= 0");
            robot::BuilderJoint& j = l.joint;
            j.type = t;
            j.X_PJ = pose_in_parent;
            j.X_CJ = pose_in_child;
            j.axis = Eigen::Vector3d::UnitX();
            j.lower = t == robot::JointType::Revolute || t == robot::JointType::Prismatic ? limits[0][0] : 0.0;
            j.upper = t == robot::JointType::Revolute || t == robot::JointType::Prismatic ? limits[0][1] : 0.0;
            j.damping = damping;
            l.has_joint = true;
          },
          py::arg("joint_type"), py::arg("limits"), py::arg("pose_in_parent") = robot::Pose{},
          py::arg("pose_in_child") = robot::Pose{}, py::arg("friction") = 0.0, py::arg("damping") = 0.0,
          "The joint to the parent: joint_type 'revolute' (limits [[lower, upper]] in rad; [[-inf, inf]] for none), "
          "'continuous', 'prismatic' (m) or 'fixed' (limits []); the joint frame at pose_in_parent in the parent "
          "link and at pose_in_child in this link; it turns about or slides along the joint frame's x axis. "
          "damping in N m s/rad or N s/m.")
      .def(
          "set_joint_limits",
          [](PyLinkBuilder& b, double effort, double velocity) {
            if (!(effort >= 0) || !(velocity >= 0)) throw py::value_error("effort and velocity: expected numbers >= 0");
            b.spec().joint.effort = effort, b.spec().joint.velocity = velocity;
          },
          py::arg("effort"), py::arg("velocity"), "The joint's largest effort (N m or N) and speed; 0: unlimited.")
      .def(
          "set_mass_and_inertia",
          [](PyLinkBuilder& b, double mass, const robot::Pose& cmass_local_pose, const py::object& inertia) {
            positive(mass, "mass");
            const Eigen::Vector3d I = vector3(inertia, "inertia");
            if (I.minCoeff() < 0) throw py::value_error("inertia: expected principal moments >= 0");
            b.spec().inertial = robot::Inertial{mass, cmass_local_pose, I.asDiagonal()};
          },
          py::arg("mass"), py::arg("cmass_local_pose"), py::arg("inertia"),
          "The link's mass (kg), its centre-of-mass frame in the link frame and the principal moments about it "
          "(kg m^2). Without it, the mass comes from the collisions' volumes and densities.")
      .def(
          "add_box_visual",
          [](PyLinkBuilder& b, const robot::Pose& pose, const py::object& half_size, const py::object& color) {
            const Eigen::Vector3d h = vector3(half_size, "half_size");
            if (h.minCoeff() <= 0) throw py::value_error("half_size: expected positive values");
            addShape(b, true, robot::Geometry::box(2 * h), pose, color, 1.0);
          },
          py::arg("pose") = robot::Pose{}, py::arg("half_size") = std::vector<double>{1, 1, 1},
          py::arg("color") = std::vector<double>{0.8, 0.8, 0.8}, "A box of half extents half_size (m) at pose.")
      .def(
          "add_box_collision",
          [](PyLinkBuilder& b, const robot::Pose& pose, const py::object& half_size, double density) {
            const Eigen::Vector3d h = vector3(half_size, "half_size");
            if (h.minCoeff() <= 0) throw py::value_error("half_size: expected positive values");
            addShape(b, false, robot::Geometry::box(2 * h), pose, py::none(), density);
          },
          py::arg("pose") = robot::Pose{}, py::arg("half_size") = std::vector<double>{1, 1, 1},
          py::arg("density") = 1000.0, "A box collision of half extents half_size (m); density in kg/m^3.")
      .def(
          "add_capsule_visual",
          [](PyLinkBuilder& b, const robot::Pose& pose, double radius, double half_length, const py::object& color) {
            addShape(b, true, robot::Geometry::capsule(positive(radius, "radius"), 2 * positive(half_length, "half_length")),
                     alongX(pose), color, 1.0);
          },
          py::arg("pose") = robot::Pose{}, py::arg("radius") = 1.0, py::arg("half_length") = 1.0,
          py::arg("color") = std::vector<double>{0.8, 0.8, 0.8},
          "A capsule along the pose's x axis: a cylinder of 2 half_length (m) capped by hemispheres of radius.")
      .def(
          "add_capsule_collision",
          [](PyLinkBuilder& b, const robot::Pose& pose, double radius, double half_length, double density) {
            addShape(b, false, robot::Geometry::capsule(positive(radius, "radius"), 2 * positive(half_length, "half_length")),
                     alongX(pose), py::none(), density);
          },
          py::arg("pose") = robot::Pose{}, py::arg("radius") = 1.0, py::arg("half_length") = 1.0,
          py::arg("density") = 1000.0, "A capsule collision along the pose's x axis.")
      .def(
          "add_cylinder_visual",
          [](PyLinkBuilder& b, const robot::Pose& pose, double radius, double half_length, const py::object& color) {
            addShape(b, true, robot::Geometry::cylinder(positive(radius, "radius"), 2 * positive(half_length, "half_length")),
                     alongX(pose), color, 1.0);
          },
          py::arg("pose") = robot::Pose{}, py::arg("radius") = 1.0, py::arg("half_length") = 1.0,
          py::arg("color") = std::vector<double>{0.8, 0.8, 0.8}, "A cylinder along the pose's x axis.")
      .def(
          "add_cylinder_collision",
          [](PyLinkBuilder& b, const robot::Pose& pose, double radius, double half_length, double density) {
            addShape(b, false, robot::Geometry::cylinder(positive(radius, "radius"), 2 * positive(half_length, "half_length")),
                     alongX(pose), py::none(), density);
          },
          py::arg("pose") = robot::Pose{}, py::arg("radius") = 1.0, py::arg("half_length") = 1.0,
          py::arg("density") = 1000.0, "A cylinder collision along the pose's x axis.")
      .def(
          "add_sphere_visual",
          [](PyLinkBuilder& b, const robot::Pose& pose, double radius, const py::object& color) {
            addShape(b, true, robot::Geometry::sphere(positive(radius, "radius")), pose, color, 1.0);
          },
          py::arg("pose") = robot::Pose{}, py::arg("radius") = 1.0,
          py::arg("color") = std::vector<double>{0.8, 0.8, 0.8}, "A sphere of radius (m) at pose.")
      .def(
          "add_sphere_collision",
          [](PyLinkBuilder& b, const robot::Pose& pose, double radius, double density) {
            addShape(b, false, robot::Geometry::sphere(positive(radius, "radius")), pose, py::none(), density);
          },
          py::arg("pose") = robot::Pose{}, py::arg("radius") = 1.0, py::arg("density") = 1000.0,
          "A sphere collision.");

  py::class_<PyArticulationBuilder>(m, "ArticulationBuilder",
                                    "Builds a Model link by link (SAPIEN's create_articulation_builder).")
      .def(py::init([](const std::string& name) { return PyArticulationBuilder{name}; }), py::arg("name") = "robot",
           "A builder of a robot called `name`.")
      .def(
          "create_link_builder",
          [](PyArticulationBuilder& a, const std::optional<PyLinkBuilder>& parent) {
            if (parent && parent->links != a.links) throw py::value_error("parent: a link of another builder");
            LinkSpec l;
            l.name = "link_" + std::to_string(a.links->size());
            l.parent = parent ? parent->index : -1;
            if (!parent)
              for (const LinkSpec& other : *a.links)
                if (other.parent < 0)
                  throw py::value_error("create_link_builder: the builder has a root link ('" + other.name +
                                        "') already; give the new link a parent");
            a.links->push_back(l);
            return PyLinkBuilder{a.links, static_cast<int>(a.links->size()) - 1};
          },
          py::arg("parent") = py::none(), "A new link, a child of `parent` (None: the root).")
      .def("build", &build,
           "Validates and builds the Model (ValueError naming the link or joint at fault). Links without "
           "set_mass_and_inertia get the mass of their collisions at their density.");
}

}  // namespace pyrobosandbox
