// The Python module's shared pieces: the model as Python holds it (with the workspaces its calls reuse), argument
// checks that raise ValueError with the CLI's messages, and the registration function of each part.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "robot/dynamics/dynamics.h"
#include "robot/kinematics/jacobian.h"
#include "robot/model/model.h"
#include "sim/collision_checker.h"

namespace scenes {
class SceneError;
}

namespace pyrobosandbox {

namespace py = pybind11;

/// A robot model as Python holds it: immutable and shared (worlds and renderers keep it alive), with the folder its
/// relative mesh names resolve against and the loader's warnings. The workspaces of FK, Jacobians and dynamics are
/// made on first use and reused, so repeated calls allocate only their results.
struct PyModel {
  std::shared_ptr<const robot::Model> model;
  std::string folder;                 ///< the URDF's folder ("" for built-in and built robots)
  std::string source;                 ///< the file or built-in name it came from ("" when built)
  std::vector<std::string> warnings;  ///< "FILE:LINE: warning: ..." as the CLI prints them
  std::vector<std::string> package_paths;  ///< the absolute folders package:// names were looked up in
  std::unique_ptr<robot::JacobianData> jacobian;
  std::unique_ptr<robot::DynamicsData> dynamics;

  /// The Jacobian workspace (with its FK results), made on first use.
  robot::JacobianData& jacobianData();
  /// The dynamics workspace, made on first use.
  robot::DynamicsData& dynamicsData();
};

/// A CollisionChecker as Python holds it: the checker, its model and its bodies (for naming pairs).
struct PyCollisionChecker {
  std::shared_ptr<PyModel> model;
  std::vector<world::BodyDef> bodies;
  std::unique_ptr<sim::CollisionChecker> checker;
  /// held by whoever uses the checker: rs.plan uses it without the GIL, another thread may call check meanwhile
  std::mutex busy;
};

/// A CollisionChecker of `model` (CollisionChecker's constructor in Python): bodies as dicts, a scene's bodies and
/// base, the SRDF beside the URDF unless `srdf` names one. @throws py::value_error and the located errors.
std::unique_ptr<PyCollisionChecker> makeCollisionChecker(const std::shared_ptr<PyModel>& model,
                                                         const py::object& bodies, const py::object& scene,
                                                         const py::object& base, bool self_collision, double margin,
                                                         const py::object& srdf, int sample_pairs, unsigned seed);

/// Wraps a built model.
std::shared_ptr<PyModel> wrapModel(robot::Model model, std::string folder = "", std::string source = "",
                                   std::vector<std::string> warnings = {},
                                   std::vector<std::string> package_paths = {});

/// Checks a vector of joint values q (rad or m; a floating joint's quaternion of norm 1): dof() finite values,
/// else ValueError "WHAT: expected N values, got M", naming the first non-finite one or the bad quaternion.
void checkJointVector(const robot::Model& model, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what);
/// Checks a vector of joint velocities, accelerations or torques: nv finite values (one per degree of freedom,
/// six per floating joint). @throws py::value_error "WHAT: expected N values, got M" or naming the value.
void checkVelocityVector(const robot::Model& model, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what);
/// The index of a link given by name or index, else ValueError naming it and the links there are.
int linkIndex(const robot::Model& model, const py::object& link);
/// A 3-vector from any sequence of three numbers, else ValueError "WHAT: expected 3 values, got N".
Eigen::Vector3d vector3(const py::object& v, const char* what);
/// The type of `obj` as a message names it: "None", "str", "list", "numpy.ndarray".
std::string typeName(const py::handle& obj);
/// `obj` as a T, else TypeError "WHAT: expected EXPECTED, got TYPE" (one line, naming the argument).
template <class T>
T castArg(const py::handle& obj, const char* what, const char* expected) {
  try {
    return obj.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(what) + ": expected " + expected + ", got " + typeName(obj));
  }
}
/// A pose argument: None is the identity, else a Pose, else TypeError "WHAT: expected a robosandbox.Pose or None".
robot::Pose poseArg(const py::handle& obj, const char* what);
/// The model a world or renderer is made of, else TypeError "WHAT: expected a robosandbox.Model, got None".
const std::shared_ptr<PyModel>& modelArg(const std::shared_ptr<PyModel>& model, const char* what);

void bindErrors(py::module_& m);
void bindPose(py::module_& m);
void bindModel(py::module_& m);
void bindBuilder(py::module_& m);
void bindKinematics(py::module_& m);
void bindInverseKinematics(py::module_& m);
void bindCollision(py::module_& m);
void bindPlanning(py::module_& m);
void bindSimulation(py::module_& m);
void bindRendering(py::module_& m);
void bindScenes(py::module_& m);
/// task_names, task_params, run_task.
void bindTasks(py::module_& m);
/// Controller and control_modes (python/src/control_bindings.cpp).
void bindControl(py::module_& m);

/// Raises RobotFileError (a ValueError with path, line, column and element) for an error of the robot file at
/// `path`, its place read from the error's fields.
[[noreturn]] void raiseRobotFileError(const robot::ModelError& e, const std::string& path);
/// The geometry of a free body given as World.add_body and Renderer's bodies take it: `shape` "box" (`size`, 3
/// edge lengths, m), "sphere", "cylinder" or "capsule" (`radius`, `length` along the body's z, m).
/// @throws py::value_error naming the shape or the size at fault.
robot::Geometry bodyGeometry(const std::string& shape, const py::object& size, double radius, double length);
/// Raises SimulationError (a RuntimeError) with `message`.
[[noreturn]] void raiseSimulationError(const std::string& message);
/// Raises SceneError (a ValueError with path, line, column and element) for a scene error, from its fields.
[[noreturn]] void raiseSceneError(const scenes::SceneError& e);

}  // namespace pyrobosandbox
