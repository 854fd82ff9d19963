// The simulation: a robosandbox.World holds one Model in a Bullet world (sim::World), with SAPIEN-style state
// access (set_qpos, get_qpos, get_qvel), drive targets, free bodies, contacts and stepping with the GIL released.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>

#include "python/src/bindings.h"
#include "python/src/py_world.h"
#include "robot/model/assumed_inertials.h"
#include "mesh/mesh_file.h"
#include "sim/hull_solid.h"
#include "sim/world.h"

namespace pyrobosandbox {

int qIndex(const robot::Model& model, const py::object& joint) {
  if (py::isinstance<py::str>(joint)) {
    const std::string name = joint.cast<std::string>();
    for (int qi = 0; qi < model.dof(); ++qi)
      if (model.joints()[static_cast<size_t>(model.movableJoints()[static_cast<size_t>(qi)])].name == name) return qi;
    throw py::value_error("joint '" + name + "': not a joint of q");
  }
  if (PyIndex_Check(joint.ptr())) {  // int, numpy integers
    const long qi = py::int_(joint).cast<long>();
    if (qi < 0 || qi >= model.dof())
      throw py::value_error("joint index: expected 0 to " + std::to_string(model.dof() - 1) + ", got " +
                            std::to_string(qi));
    return static_cast<int>(qi);
  }
  throw py::type_error("joint: expected a joint name (str) or q index (int)");
}

namespace {



int bodyIndex(const sim::World& w, const py::object& body) {
  if (py::isinstance<py::str>(body)) {
    const std::string name = body.cast<std::string>();
    const int bi = w.bodyIndex(name);
    if (bi < 0) throw py::value_error("body '" + name + "': no free body of that name");
    return bi;
  }
  if (PyIndex_Check(body.ptr())) {
    const long bi = py::int_(body).cast<long>();
    if (bi < 0 || bi >= static_cast<long>(w.rigidBodies().size()))
      throw py::value_error("body index: expected 0 to " + std::to_string(w.rigidBodies().size()) + " - 1, got " +
                            std::to_string(bi));
    return static_cast<int>(bi);
  }
  throw py::type_error("body: expected a body name (str) or index (int)");
}

std::string sideName(const sim::World& w, const sim::ContactSide& s) {
  switch (s.kind) {
    case sim::ContactSide::Kind::Link: return w.model().links()[static_cast<size_t>(s.index)].name;
    case sim::ContactSide::Kind::Body: return "body/" + w.rigidBodies()[static_cast<size_t>(s.index)].name;
    case sim::ContactSide::Kind::Ground: break;
  }
  return "ground";
}


// every link's pose as Bullet has it, X_WL, by name
py::dict linkPoses(PyWorld& w) {
  sim::World& world = w.get();
  const std::vector<robot::Pose>& X = world.readLinkPoses();
  py::dict out;
  for (std::size_t i = 0; i < X.size(); ++i) out[py::str(world.model().links()[i].name)] = X[i];
  return out;
}

}  // namespace

robot::Geometry bodyGeometry(const std::string& shape, const py::object& size, double radius, double length) {
  if (shape == "box") {
    const Eigen::Vector3d s = vector3(size, "size");
    return robot::Geometry::box(s);
  }
  if (shape == "sphere") return robot::Geometry::sphere(radius);
  if (shape == "cylinder") return robot::Geometry::cylinder(radius, length);
  if (shape == "capsule") return robot::Geometry::capsule(radius, length);
  throw py::value_error("shape: expected 'box', 'sphere', 'cylinder' or 'capsule', got '" + shape + "'");
}

void bindSimulation(py::module_& m) {
  py::class_<PyWorld>(m, "World",
                      "One robot in a Bullet world (float64), stepped headlessly. q and its velocities are in the "
                      "Model's q order (rad or m); poses are in the world frame, metres.")
      .def(py::init([](std::shared_ptr<PyModel> model, double timestep, const py::object& gravity, bool fixed_base,
                       const py::object& ground, int solver_iterations, const py::object& base, bool feed_forward,
                       const std::string& drive, bool mesh_collisions) {
             sim::WorldConfig c;
             c.timestep = timestep;
             c.gravity = vector3(gravity, "gravity");
             c.fixed_base = fixed_base;
             c.solver_iterations = solver_iterations;
             c.X_WR = poseArg(base, "base");
             c.feed_forward = feed_forward;
             if (drive == "computed_torque")
               c.drive = sim::WorldConfig::Drive::ComputedTorque;
             else if (drive != "motors")
               throw py::value_error("drive: expected 'motors' or 'computed_torque', got '" + drive + "'");
             if (py::isinstance<py::bool_>(ground)) {
               c.ground.enabled = ground.cast<bool>();
             } else if (!ground.is_none()) {
               c.ground.enabled = true;
               c.ground.height = castArg<double>(ground, "ground", "True, False, None or a height in m");
             }
             if (!mesh_collisions) c.mesh_vertices = {};
             auto w = std::make_unique<PyWorld>();
             w->model = modelArg(model, "World: model");
             const robot::Model& given = *w->model->model;
             if (!robot::linksNeedingInertials(given, !fixed_base).empty())
               w->simulated = std::make_unique<robot::Model>(sim::withSimulatedInertials(
                   given, mesh_collisions ? sim::MeshVertexReader(&mesh::readMeshVertices) : sim::MeshVertexReader(),
                   w->assumed, !fixed_base));
             w->world = std::make_unique<sim::World>(w->simulated ? *w->simulated : given, c);
             return w;
           }),
           py::arg("model").none(false), py::arg("timestep") = 1.0 / 240.0, py::arg("gravity") = std::vector<double>{0, 0, -9.81},
           py::arg("fixed_base") = true, py::arg("ground") = py::none(), py::arg("solver_iterations") = 0,
           py::arg("base") = py::none(), py::arg("feed_forward") = true, py::arg("drive") = "motors",
           py::arg("mesh_collisions") = true,
           "A world with `model` in it. timestep in s; gravity in m/s^2 (world frame); fixed_base False makes the "
           "root a free-floating body; ground: None or False (none), True (z = 0) or a height in m; base: the root's "
           "Pose (a floating base's initial pose); solver_iterations 0 is the robot's default (50 per joint of its "
           "longest chain, as in scenes); feed_forward adds the model's gravity and Coriolis torques to the "
           "motors; drive 'motors' or 'computed_torque'; mesh_collisions simulates collision meshes as convex hulls. "
           "Raises ValueError for a bad setting or a model the simulator cannot take.")
      .def_property_readonly("model", [](const PyWorld& w) { return w.model; },
                             "The Model given (for links without <inertial> the simulation assumes some: warnings).")
      .def_property_readonly("time", [](PyWorld& w) { return w.get().time(); }, "Simulated time, s.")
      .def_property_readonly("timestep", [](PyWorld& w) { return w.get().config().timestep; }, "The timestep, s.")
      .def_property_readonly("warnings",
                             [](PyWorld& w) {
                               std::vector<std::string> all = w.assumed;
                               const std::vector<std::string>& sim = w.get().warnings();
                               all.insert(all.end(), sim.begin(), sim.end());
                               return all;
                             },
                             "What the simulation approximates or leaves out of the model: the inertials assumed "
                             "for moving links without <inertial> (a solid of their geometry at 1000 kg/m^3), then "
                             "what Bullet leaves out.")
      .def_property_readonly(
          "collision_shapes",
          [](PyWorld& w) {
            const sim::CollisionShapes& s = w.get().collisionShapes();
            py::dict d;
            d["primitives"] = s.primitives, d["mesh_hulls"] = s.mesh_hulls, d["hull_points"] = s.hull_points;
            d["left_out"] = s.left_out;
            return d;
          },
          "What the robot's collision geometry became: primitives, mesh_hulls, hull_points, left_out.")
      .def(
          "set_qpos", [](PyWorld& w, const Eigen::VectorXd& q) { w.get().setConfiguration(q); }, py::arg("q"),
          "Sets the joints to q with zero velocity and holds them there (the motors' targets become q). "
          "ValueError for a wrong size, a non-finite value or one outside a limit.")
      .def(
          "get_qpos", [](PyWorld& w) { return w.get().jointPositions(); }, "The joint positions, q order.")
      .def(
          "get_qvel", [](PyWorld& w) { return w.get().jointVelocities(); }, "The joint velocities, rad/s or m/s.")
      .def(
          "set_qvel", [](PyWorld& w, const Eigen::VectorXd& qd) { w.get().setJointVelocities(qd); }, py::arg("qvel"),
          "Sets the joint velocities, keeping the positions.")
      .def(
          "set_drive_target", [](PyWorld& w, const Eigen::VectorXd& q) { w.get().setMotorTargets(q); }, py::arg("q"),
          "Points every motor at position q (position mode); the joints move there as the world steps.")
      .def(
          "set_drive_velocity",
          [](PyWorld& w, const py::object& joint, double v) { w.get().setMotorVelocity(qIndex(w.get().model(), joint), v); },
          py::arg("joint"), py::arg("velocity"),
          "Drives one joint (name or q index) at `velocity` (rad/s or m/s) within its effort, as a wheel motor.")
      .def(
          "set_drive_property",
          [](PyWorld& w, const py::object& joint, double stiffness, double damping, double force_limit,
             bool gravity_compensation) {
            sim::DriveProperty d;
            d.stiffness = stiffness, d.damping = damping, d.force_limit = force_limit;
            d.gravity_compensation = gravity_compensation;
            w.get().setDriveProperty(qIndex(w.get().model(), joint), d);
          },
          py::arg("joint"), py::arg("stiffness"), py::arg("damping"),
          py::arg("force_limit") = std::numeric_limits<double>::infinity(), py::arg("gravity_compensation") = false,
          "Gives one joint (name or q index) SAPIEN's spring-damper drive: each step tau = stiffness (target - q) + "
          "damping (velocity target - qvel), plus its gravity torque when gravity_compensation, within "
          "+-force_limit (N m/rad, N m s/rad, N m; N/m, N s/m, N for a prismatic joint), integrated implicitly. "
          "set_drive_target and set_qpos set its target, set_drive_velocity its velocity target; release removes "
          "it. ValueError naming the joint for a negative stiffness or damping or a force limit <= 0.")
      .def(
          "set_link_material",
          [](PyWorld& w, const py::object& link, double friction, double rolling_friction, double spinning_friction,
             double restitution) {
            world::LinkMaterial m;
            m.friction = friction, m.rolling_friction = rolling_friction, m.spinning_friction = spinning_friction;
            m.restitution = restitution;
            w.get().setLinkMaterial(linkIndex(w.get().model(), link), m);
          },
          py::arg("link"), py::arg("friction") = 0.5, py::arg("rolling_friction") = 0.0,
          py::arg("spinning_friction") = 0.0, py::arg("restitution") = 0.0,
          "Sets the contact material of one link's collider (name or index; links welded by fixed joints share "
          "it): Coulomb friction, rolling and spinning friction (m: resisting torque over normal force) and "
          "restitution in [0, 1]. Bullet multiplies friction and restitution with the other side's, and adds rolling "
          "and spinning friction times the other side's friction. ValueError naming the link for a value out of "
          "range.")
      .def(
          "get_link_material",
          [](PyWorld& w, const py::object& link) {
            const world::LinkMaterial m = w.get().linkMaterial(linkIndex(w.get().model(), link));
            py::dict out;
            out["friction"] = m.friction, out["rolling_friction"] = m.rolling_friction;
            out["spinning_friction"] = m.spinning_friction, out["restitution"] = m.restitution;
            return out;
          },
          py::arg("link"), "A link's contact material: {friction, rolling_friction, spinning_friction, restitution}.")
      .def(
          "get_drive_property",
          [](PyWorld& w, const py::object& joint) {
            const sim::DriveProperty& d = w.get().driveProperty(qIndex(w.get().model(), joint));
            py::dict out;
            out["stiffness"] = d.stiffness, out["damping"] = d.damping, out["force_limit"] = d.force_limit;
            out["gravity_compensation"] = d.gravity_compensation;
            return out;
          },
          py::arg("joint"), "One joint's drive property as a dict (all zero while it has none).")
      .def(
          "set_qf", [](PyWorld& w, const Eigen::VectorXd& qf) { w.get().setJointForces(qf); }, py::arg("qf"),
          "Sets the joint torques or forces (N m or N, q order) added every step until changed: torque control "
          "(SAPIEN's set_qf). ValueError for a wrong size or a non-finite value.")
      .def(
          "get_qf", [](PyWorld& w) { return Eigen::VectorXd(w.get().jointForces()); },
          "The joint torques or forces set by set_qf, q order.")
      .def(
          "release", [](PyWorld& w, const py::object& joint) { w.get().releaseMotor(qIndex(w.get().model(), joint)); },
          py::arg("joint"), "Releases one joint's motor: it moves freely until the next target or set_qpos.")
      .def(
          "get_joint_efforts",
          [](PyWorld& w) {
            sim::World& world = w.get();
            Eigen::VectorXd e(world.model().dof());
            for (int qi = 0; qi < world.model().dof(); ++qi) e[qi] = world.jointEffort(qi);
            return e;
          },
          "The torque or force on each joint in the last step (motor and feed-forward), N m or N.")
      .def(
          "step",
          [](PyWorld& w, long n) {
            if (n < 0) throw py::value_error("n: expected a number of steps >= 0, got " + std::to_string(n));
            sim::World& world = w.get();
            bool diverged = false;
            // in blocks, so that Ctrl-C (Python's signal handlers run with the GIL) stops a long call between them
            constexpr long kBlock = 256;
            for (long done = 0; done < n && !diverged;) {
              const long block = std::min(kBlock, n - done);
              {
                PyWorld::Stepping busy(w.stepping);
                py::gil_scoped_release release;
                for (long k = 0; k < block && !diverged; ++k) diverged = world.step() != sim::StepStatus::Ok;
              }
              done += block;
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
            if (diverged) raiseSimulationError("the simulation diverged: " + world.divergence());
          },
          py::arg("n") = 1,
          "Advances the world by n timesteps, with the GIL released. Raises SimulationError when a state leaves the "
          "finite numbers (naming the body or link and the time).")
      .def(
          "drive_to",
          [](PyWorld& w, const Eigen::VectorXd& q, double max_time, double tolerance) {
            sim::World& world = w.get();
            world.model().checkConfiguration(q);
            sim::DriveResult r;
            {
              PyWorld::Stepping busy(w.stepping);
              py::gil_scoped_release release;
              r = world.driveTo(q, max_time, tolerance);
            }
            py::dict d;
            d["settled"] = r.settled, d["steps"] = r.steps, d["settle_time"] = r.settle_time;
            d["max_error"] = r.max_error;
            return d;
          },
          py::arg("q"), py::arg("max_time") = 2.0, py::arg("tolerance") = 1e-9,
          "Drives the joints to q under gravity until every joint is within `tolerance` and at rest, or max_time s "
          "pass: {settled, steps, settle_time, max_error}.")
      .def("link_poses", &linkPoses, "Every link's pose as Bullet has it, X_WL, as a dict name -> Pose.")
      .def("get_link_poses", &linkPoses, "The same as link_poses (SAPIEN's name).")
      .def_property_readonly("base_pose", [](PyWorld& w) { return w.get().basePose(); },
                             "The root link's pose in the world.")
      .def_property_readonly("base_twist", [](PyWorld& w) { return Eigen::Matrix<double, 6, 1>(w.get().baseTwist()); },
                             "The root's twist [v; w] in its own frame (m/s, rad/s; zero for a fixed base).")
      .def(
          "add_body",
          [](PyWorld& w, const std::string& name, const std::string& shape, const py::object& size, double radius,
             double length, double mass, const robot::Pose& pose, const py::object& velocity,
             const py::object& angular_velocity, double friction, double restitution, const py::object& color,
             bool is_static, double rolling_friction, double spinning_friction) {
            world::BodyDef d;
            d.is_static = is_static;
            d.name = name;
            d.geometry = bodyGeometry(shape, size, radius, length);
            d.mass = mass;
            d.X_WB = pose;
            d.v_WB = vector3(velocity, "velocity");
            d.w_WB = vector3(angular_velocity, "angular_velocity");
            d.friction = friction;
            d.restitution = restitution;
            d.rolling_friction = rolling_friction;
            d.spinning_friction = spinning_friction;
            const auto c = castArg<std::vector<double>>(color, "color", "3 or 4 numbers");
            if (c.size() != 3 && c.size() != 4) throw py::value_error("color: expected 3 or 4 values");
            d.rgba = Eigen::Vector4d(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0);
            return w.get().addRigidBody(d);
          },
          py::arg("name"), py::arg("shape") = "box", py::arg("size") = std::vector<double>{0.2, 0.2, 0.2},
          py::arg("radius") = 0.1, py::arg("length") = 0.2, py::arg("mass") = 1.0, py::arg("pose") = robot::Pose{},
          py::arg("velocity") = std::vector<double>{0, 0, 0}, py::arg("angular_velocity") = std::vector<double>{0, 0, 0},
          py::arg("friction") = 0.5, py::arg("restitution") = 0.0, py::arg("color") = std::vector<double>{0.8, 0.8, 0.8},
          py::arg("static") = false, py::arg("rolling_friction") = 0.0, py::arg("spinning_friction") = 0.0,
          "Adds a free rigid body of uniform density: shape 'box' (full edge lengths `size`, m), 'sphere' (radius), "
          "'cylinder' or 'capsule' (radius and length along z); mass kg; pose of its centre; initial velocity "
          "(m/s) and angular velocity (rad/s) in the world; friction (Coulomb), rolling_friction and "
          "spinning_friction (m: resisting torque over normal force); static: it never moves and has no mass (a "
          "table), and the robot's links collide with it. Returns its index.")
      .def(
          "set_body_pose",
          [](PyWorld& w, const py::object& body, const robot::Pose& pose) {
            w.get().setBodyPose(bodyIndex(w.get(), body), pose);
          },
          py::arg("body"), py::arg("pose"), "Places a free body (name or index) at `pose`, keeping its velocity.")
      .def(
          "get_body_velocity",
          [](PyWorld& w, const py::object& body) {
            const sim::BodyVelocity v = w.get().bodyVelocity(bodyIndex(w.get(), body));
            return py::make_tuple(v.v_WB, v.w_WB);
          },
          py::arg("body"), "A free body's (velocity of its centre m/s, angular velocity rad/s), world frame.")
      .def(
          "set_body_velocity",
          [](PyWorld& w, const py::object& body, const py::object& velocity, const py::object& angular_velocity) {
            w.get().setBodyVelocity(bodyIndex(w.get(), body), vector3(velocity, "velocity"),
                                    vector3(angular_velocity, "angular_velocity"));
          },
          py::arg("body"), py::arg("velocity"), py::arg("angular_velocity") = std::vector<double>{0, 0, 0},
          "Sets a free body's velocity (m/s) and angular velocity (rad/s), world frame.")
      .def(
          "apply_body_force",
          [](PyWorld& w, const py::object& body, const py::object& force, const py::object& torque,
             const py::object& point) {
            sim::World& world = w.get();
            const int bi = bodyIndex(world, body);
            const Eigen::Vector3d p = point.is_none() ? world.readBodyPoses()[static_cast<std::size_t>(bi)].p
                                                      : vector3(point, "point");
            world.applyBodyWrench(bi, vector3(force, "force"), vector3(torque, "torque"), p);
          },
          py::arg("body"), py::arg("force"), py::arg("torque") = std::vector<double>{0, 0, 0},
          py::arg("point") = py::none(),
          "Applies a force (N) at a world point (m; default its centre) and a torque (N m), world frame, to a free "
          "body for the next step only.")
      .def(
          "body_definitions",
          [](PyWorld& w) {
            py::list out;
            for (const world::BodyDef& b : w.get().rigidBodies()) {
              py::dict d;
              d["name"] = b.name;
              switch (b.geometry.type) {
                case robot::GeometryType::Box: d["shape"] = "box", d["size"] = b.geometry.box_size; break;
                case robot::GeometryType::Sphere: d["shape"] = "sphere"; break;
                case robot::GeometryType::Cylinder: d["shape"] = "cylinder"; break;
                case robot::GeometryType::Capsule: d["shape"] = "capsule"; break;
                case robot::GeometryType::Mesh: d["shape"] = "mesh"; break;
              }
              d["radius"] = b.geometry.radius, d["length"] = b.geometry.length;
              d["mass"] = b.mass, d["color"] = b.rgba;
              out.append(d);
            }
            return out;
          },
          "The free bodies as dicts (name, shape, size, radius, length, mass, color), as Renderer(bodies=...) "
          "takes them.")
      .def(
          "get_body_poses",
          [](PyWorld& w) {
            sim::World& world = w.get();
            const std::vector<robot::Pose>& X = world.readBodyPoses();
            py::dict out;
            for (std::size_t i = 0; i < X.size(); ++i) out[py::str(world.rigidBodies()[i].name)] = X[i];
            return out;
          },
          "Every free body's pose, as a dict name -> Pose.")
      .def(
          "get_contacts",
          [](PyWorld& w) {
            sim::World& world = w.get();
            std::vector<sim::ContactPoint> points;
            world.readContacts(points);
            py::list out;
            for (const sim::ContactPoint& c : points) {
              py::dict d;
              d["a"] = sideName(world, c.a), d["b"] = sideName(world, c.b);
              d["position"] = c.p_W, d["normal"] = c.n_W;
              d["normal_force"] = c.normal_force, d["friction_force"] = c.friction_force;
              d["distance"] = c.distance;
              out.append(d);
            }
            return out;
          },
          "The contact points of the last step as dicts: a and b (a link, 'body/NAME' or 'ground'), position and "
          "normal (from b towards a) in the world, normal_force and friction_force (N), distance (m).");
}

}  // namespace pyrobosandbox
