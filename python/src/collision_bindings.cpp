// CollisionChecker: a Model's configurations checked against themselves and a few bodies (or a scene's), without a
// simulation, through sim::CollisionChecker.
#include <memory>

#include "python/src/bindings.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/kinematics/lowest_point.h"
#include "robot/urdf/srdf_reader.h"
#include "scenes/scene_loader.h"
#include "sim/collision_checker.h"
#include "sim/world.h"

namespace pyrobosandbox {
namespace {

// a body given as a dict: name, shape, size, radius, length, pose (as World.add_body takes them)
world::BodyDef bodyOf(const py::handle& item, std::size_t index) {
  const std::string what = "bodies[" + std::to_string(index) + "]";
  if (!py::isinstance<py::dict>(item)) throw py::type_error(what + ": expected a dict, got " + typeName(item));
  const py::dict d = py::reinterpret_borrow<py::dict>(item);
  for (const auto& [key, value] : d) {
    (void)value;
    const std::string k = py::str(key);
    if (k != "name" && k != "shape" && k != "size" && k != "radius" && k != "length" && k != "pose")
      throw py::value_error(what + ": unknown key '" + k + "' (keys: name, shape, size, radius, length, pose)");
  }
  world::BodyDef b;
  b.name = d.contains("name") ? py::str(d["name"]).cast<std::string>() : "body" + std::to_string(index);
  b.geometry = bodyGeometry(d.contains("shape") ? py::str(d["shape"]).cast<std::string>() : "box",
                            d.contains("size") ? py::object(d["size"]) : py::cast(std::vector<double>{0.2, 0.2, 0.2}),
                            d.contains("radius") ? d["radius"].cast<double>() : 0.1,
                            d.contains("length") ? d["length"].cast<double>() : 0.2);
  b.X_WB = d.contains("pose") ? poseArg(d["pose"], (what + " pose").c_str()) : robot::Pose{};
  b.is_static = true;
  return b;
}

py::dict pairDict(const PyCollisionChecker& c, const sim::CollisionPair& p) {
  const auto name = [&](const sim::CollisionSide& s) {
    return s.kind == sim::CollisionSide::Kind::Link
               ? c.model->model->links()[static_cast<std::size_t>(s.index)].name
               : "body/" + c.bodies[static_cast<std::size_t>(s.index)].name;
  };
  py::dict d;
  d["a"] = name(p.a);
  d["b"] = name(p.b);
  d["distance"] = p.distance;
  d["point"] = Eigen::Vector3d(p.p_W);
  d["normal"] = Eigen::Vector3d(p.n_W);
  return d;
}

}  // namespace

std::unique_ptr<PyCollisionChecker> makeCollisionChecker(const std::shared_ptr<PyModel>& model,
                                                         const py::object& bodies, const py::object& scene,
                                                         const py::object& base, bool self_collision, double margin,
                                                         const py::object& srdf, int sample_pairs, unsigned seed) {
             auto c = std::make_unique<PyCollisionChecker>();
             c->model = modelArg(model, "model");
             const robot::Model& mdl = *c->model->model;
             sim::CollisionCheckDef def;
             def.X_WR = poseArg(base, "base");
             if (!scene.is_none()) {
               scenes::SceneDef s;
               try {
                 s = scenes::loadSceneFile(py::str(scene).cast<std::string>());
               } catch (const scenes::SceneError& e) {
                 raiseSceneError(e);
               }
               c->bodies = s.bodies;
               if (base.is_none())
                 def.X_WR = s.base_auto ? robot::liftOntoGround(mdl, s.X_WR, Eigen::VectorXd::Zero(mdl.dof()),
                                                                s.world.ground.height, &mesh::readMeshVertices)
                                        : s.X_WR;
             }
             if (!bodies.is_none()) {
               std::size_t i = 0;
               for (const py::handle item : bodies) c->bodies.push_back(bodyOf(item, i++));
             }
             def.bodies = c->bodies;
             def.self = self_collision;
             def.margin = margin;
             def.sample_pairs = sample_pairs;
             def.sample_seed = seed;
             std::string srdf_path;
             if (srdf.is_none()) {
               if (!c->model->source.empty() && !robot::findBuiltinRobot(c->model->source))
                 srdf_path = robot::findSrdfBeside(c->model->source);
             } else {
               srdf_path = py::str(srdf).cast<std::string>();
             }
             try {
               if (!srdf_path.empty()) def.disabled = robot::readSrdfDisabledCollisions(srdf_path, mdl);
             } catch (const robot::ModelError& e) {
               raiseRobotFileError(e, srdf_path);
             }
             try {
               c->checker = std::make_unique<sim::CollisionChecker>(mdl, def);
             } catch (const sim::SimError& e) {
               throw py::value_error(e.what());
             }
               return c;
}

void bindCollision(py::module_& m) {
  py::class_<PyCollisionChecker>(
      m, "CollisionChecker",
      "Checks configurations of a Model for collisions with itself and with bodies, without simulating, on the "
      "simulation's colliders (primitives, mesh convex hulls).")
      .def(py::init(&makeCollisionChecker),
           py::arg("model"), py::arg("bodies") = py::none(), py::arg("scene") = py::none(),
           py::arg("base") = py::none(), py::arg("self_collision") = true, py::arg("margin") = 0.0,
           py::arg("srdf") = py::none(), py::arg("sample_pairs") = 10000, py::arg("seed") = 0u,
           "bodies: dicts of name, shape ('box', 'sphere', 'cylinder', 'capsule'), size, radius, length and pose, "
           "as World.add_body takes them; scene: a scene file whose bodies and base are added; base: the root's "
           "Pose; margin: m (0 to 0.01), pairs closer count; srdf: a MoveIt SRDF whose <disable_collisions> are "
           "left out (default: the one beside the URDF); sample_pairs: random configurations that find the pairs "
           "never or always colliding, left out too.")
      .def(
          "check",
          [](PyCollisionChecker& c, const Eigen::VectorXd& q) {
            checkJointVector(*c.model->model, q, "q");
            std::vector<sim::CollisionPair> pairs;
            {
              py::gil_scoped_release release;  // a plan on another thread may hold the checker
              std::lock_guard<std::mutex> lock(c.busy);
              pairs = c.checker->check(q);
            }
            py::list out;
            for (const sim::CollisionPair& p : pairs) out.append(pairDict(c, p));
            return out;
          },
          py::arg("q"),
          "Every pair closer than the margin at q, once each at its deepest point: dicts of a, b (link names, "
          "'body/NAME' for a body), distance (m, negative when overlapping), point and normal (world frame).")
      .def(
          "in_collision",
          [](PyCollisionChecker& c, const Eigen::VectorXd& q) {
            checkJointVector(*c.model->model, q, "q");
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(c.busy);
            return c.checker->inCollision(q);
          },
          py::arg("q"), "Whether any pair collides at q.")
      .def_property_readonly(
          "disabled_pairs",
          [](const PyCollisionChecker& c) {
            py::list out;
            for (const robot::DisabledCollision& d : c.checker->disabledPairs())
              out.append(py::make_tuple(d.link1, d.link2, d.reason));
            return out;
          },
          "The link pairs left out, as (link1, link2, reason): 'Adjacent', 'Rigid', an SRDF's reasons, 'Never', "
          "'Always'.")
      .def_property_readonly("warnings", [](const PyCollisionChecker& c) { return c.checker->warnings(); },
                             "What was left out (meshes that could not be read).");
}

}  // namespace pyrobosandbox
