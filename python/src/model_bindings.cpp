// Robots: loading URDF files and built-in robots, and the Model's description (links, joints, q order, limits,
// mimic joints, mass) and its URDF.
#include <cmath>
#include <filesystem>
#include <limits>

#include "python/src/bindings.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"
#include "scenes/robot_source.h"

namespace pyrobosandbox {

robot::JacobianData& PyModel::jacobianData() {
  if (!jacobian) jacobian = std::make_unique<robot::JacobianData>(*model);
  return *jacobian;
}

robot::DynamicsData& PyModel::dynamicsData() {
  if (!dynamics) dynamics = std::make_unique<robot::DynamicsData>(*model);
  return *dynamics;
}

std::shared_ptr<PyModel> wrapModel(robot::Model model, std::string folder, std::string source,
                                   std::vector<std::string> warnings, std::vector<std::string> package_paths) {
  auto m = std::make_shared<PyModel>();
  m->model = std::make_shared<const robot::Model>(std::move(model));
  m->folder = std::move(folder);
  m->source = std::move(source);
  m->warnings = std::move(warnings);
  m->package_paths = std::move(package_paths);
  return m;
}

namespace {

// n finite values in v, else ValueError naming WHAT and, for a non-finite one, name(i)
template <class Name>
void checkSizeAndFinite(const Eigen::Ref<const Eigen::VectorXd>& v, int n, const char* what, Name name) {
  if (v.size() != n)
    throw py::value_error(std::string(what) + ": expected " + std::to_string(n) + " values, got " +
                          std::to_string(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw py::value_error(std::string(what) + "[" + std::to_string(i) + "] (joint '" + name(static_cast<int>(i)) +
                            "'): expected a finite value");
}

}  // namespace

void checkJointVector(const robot::Model& model, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) {
  checkSizeAndFinite(v, model.dof(), what, [&](int i) { return model.qName(i); });
  if (model.hasFloatingJoints()) {
    try {
      model.checkQuaternions(v);
    } catch (const robot::ModelError& e) {
      throw py::value_error(std::string(what) + ": " + e.what());
    }
  }
}

void checkVelocityVector(const robot::Model& model, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) {
  checkSizeAndFinite(v, model.nv(), what, [&](int i) { return model.vName(i); });
}

int linkIndex(const robot::Model& model, const py::object& link) {
  const int n = static_cast<int>(model.links().size());
  if (py::isinstance<py::str>(link)) {
    const std::string name = link.cast<std::string>();
    const int i = model.findLink(name);
    if (i < 0) {
      std::string names;
      for (const robot::Link& l : model.links()) names += (names.empty() ? "" : ", ") + l.name;
      throw py::value_error("link '" + name + "': no such link (the links are " + names + ")");
    }
    return i;
  }
  if (PyIndex_Check(link.ptr())) {  // int, numpy integers
    const long i = py::int_(link).cast<long>();
    if (i < 0 || i >= n)
      throw py::value_error("link index: expected 0 to " + std::to_string(n - 1) + ", got " + std::to_string(i));
    return static_cast<int>(i);
  }
  throw py::type_error("link: expected a link name (str) or index (int)");
}

namespace {

PyObject* g_robot_file_warning = nullptr;

// warnings go through Python's warnings module, once per message, as the CLI prints them once
void warnAll(const std::vector<std::string>& warnings) {
  py::module_ w = py::module_::import("warnings");
  py::object category = py::reinterpret_borrow<py::object>(g_robot_file_warning);
  for (const std::string& s : warnings) w.attr("warn")(s, category, 2);
}

std::shared_ptr<PyModel> loadUrdf(const std::string& path, const std::vector<std::string>& package_paths,
                                  bool strict) {
  if (scenes::isBuiltinRobot(path) && !std::filesystem::exists(path))
    throw py::value_error("load_urdf: '" + path + "' is a built-in robot, not a file: use robosandbox.builtin('" +
                          path + "')");
  std::vector<std::string> warnings;
  std::vector<std::string> packages;
  for (const std::string& p : package_paths) packages.push_back(std::filesystem::absolute(p).string());
  try {
    robot::Model model = scenes::loadSceneRobot(path, packages, strict, &warnings);
    auto m = wrapModel(std::move(model), std::filesystem::absolute(path).parent_path().string(), path, warnings,
                       packages);
    warnAll(warnings);
    return m;
  } catch (const robot::ModelError& e) {
    raiseRobotFileError(e, path);
  }
}

std::shared_ptr<PyModel> builtin(const std::string& name) {
  const robot::BuiltinRobot* b = robot::findBuiltinRobot(name);
  if (!b) throw py::value_error("builtin: no built-in robot '" + name + "' (there are " + robot::builtinRobotNames() + ")");
  return wrapModel(robot::builtinRobotModel(*b), "", name);
}

// a Model as pickle keeps it: its URDF (robot/urdf/urdf_writer.h round-trips it exactly) and where its mesh names resolve
py::tuple modelState(const PyModel& p) {
  return py::make_tuple(1, robot::writeUrdf(*p.model), p.folder, p.source, p.warnings, p.package_paths);
}

std::shared_ptr<PyModel> modelFromState(const py::tuple& t) {
  if (t.size() != 6 || !py::isinstance<py::int_>(t[0]) || t[0].cast<int>() != 1)
    throw py::value_error("Model: not a pickled robosandbox.Model of this version");
  const auto urdf = castArg<std::string>(t[1], "Model state: urdf", "a string");
  const auto folder = castArg<std::string>(t[2], "Model state: folder", "a string");
  const auto source = castArg<std::string>(t[3], "Model state: source", "a string");
  auto warnings = castArg<std::vector<std::string>>(t[4], "Model state: warnings", "a list of strings");
  auto packages = castArg<std::vector<std::string>>(t[5], "Model state: package_paths", "a list of strings");
  robot::UrdfLoadOptions options;
  options.folder = folder;
  options.packages.package_paths = packages;
  robot::Model model = robot::loadUrdfString(urdf, source.empty() ? "<pickled model>" : source, options);
  return wrapModel(std::move(model), folder, source, std::move(warnings), std::move(packages));
}

const robot::Joint& joint(const robot::Model& model, int qi) {
  return model.joints()[static_cast<size_t>(model.qJoint(qi))];
}

}  // namespace

void bindModel(py::module_& m) {
  {
    PyObject* w = PyErr_NewExceptionWithDoc("robosandbox.RobotFileWarning",
                                            "A problem in a robot file that the loader worked around, with the "
                                            "fallback it took ('FILE:LINE: warning: ...').",
                                            PyExc_UserWarning, nullptr);
    if (!w) throw py::error_already_set();
    g_robot_file_warning = w;  // kept for the process
    m.attr("RobotFileWarning") = py::reinterpret_borrow<py::object>(w);
  }
  py::class_<PyModel, std::shared_ptr<PyModel>> model(
      m, "Model",
      "An immutable robot: links joined by joints. q holds one value per movable joint that mimics no other, in the "
      "order of joint_names (rad or m); a mimic joint follows its leader.");
  model.def_property_readonly("name", [](const PyModel& p) { return p.model->name(); }, "The robot's name.")
      .def_property_readonly("dof", [](const PyModel& p) { return p.model->dof(); }, "The size of q.")
      .def_property_readonly("nv", [](const PyModel& p) { return p.model->nv(); },
                             "The number of joint velocities, the Jacobians' columns: dof less one per floating "
                             "joint (whose 7 values of q have 6 velocities).")
      .def_property_readonly(
          "link_names",
          [](const PyModel& p) {
            std::vector<std::string> names;
            for (const robot::Link& l : p.model->links()) names.push_back(l.name);
            return names;
          },
          "Every link's name, in declaration order (the order of fk_matrices and of the label images).")
      .def_property_readonly(
          "joint_names",
          [](const PyModel& p) {
            std::vector<std::string> names;
            for (int qi = 0; qi < p.model->dof(); ++qi) names.push_back(p.model->qName(qi));
            return names;
          },
          "The joints of q, in q order (the CLI's order); a floating joint's seven values are NAME/x, NAME/y, "
          "NAME/z, NAME/qw, NAME/qx, NAME/qy, NAME/qz.")
      .def_property_readonly(
          "joint_types",
          [](const PyModel& p) {
            std::vector<std::string> types;
            for (int qi = 0; qi < p.model->dof(); ++qi) types.push_back(robot::jointTypeName(joint(*p.model, qi).type));
            return types;
          },
          "Each q value's joint's URDF type: 'revolute', 'continuous', 'prismatic' or 'floating'.")
      .def_property_readonly(
          "neutral_qpos", [](const PyModel& p) { return Eigen::VectorXd(p.model->neutralConfiguration()); },
          "q with every joint value 0 and every floating joint at its origin, unturned (qw = 1).")
      .def_property_readonly(
          "joint_limits",
          [](const PyModel& p) {
            Eigen::MatrixX2d limits(p.model->dof(), 2);
            for (int qi = 0; qi < p.model->dof(); ++qi) {
              const robot::Joint& j = joint(*p.model, qi);
              limits(qi, 0) = j.limited() ? j.lower : -std::numeric_limits<double>::infinity();
              limits(qi, 1) = j.limited() ? j.upper : std::numeric_limits<double>::infinity();
            }
            return limits;
          },
          "(dof, 2): each q joint's lower and upper limit, rad or m; -inf and inf for continuous joints.")
      .def_property_readonly(
          "mimic_joints",
          [](const PyModel& p) {
            py::list out;
            for (int ji : p.model->mimicJoints()) {
              const robot::Joint& j = p.model->joints()[static_cast<size_t>(ji)];
              py::dict d;
              d["name"] = j.name;
              d["leader"] = p.model->joints()[static_cast<size_t>(j.leader)].name;
              d["multiplier"] = j.q_scale;
              d["offset"] = j.q_offset;
              out.append(d);
            }
            return out;
          },
          "The mimic joints as dicts: name, leader (a joint of q), multiplier and offset (value = multiplier x "
          "leader + offset).")
      .def_property_readonly("total_mass", [](const PyModel& p) { return p.model->totalMass(); },
                             "The sum of the link masses, kg.")
      .def_property_readonly("root_link", [](const PyModel& p) { return p.model->links()[static_cast<size_t>(p.model->rootLink())].name; },
                             "The root link's name.")
      .def_property_readonly("warnings", [](const PyModel& p) { return p.warnings; },
                             "The loader's warnings, 'FILE:LINE: warning: ...' (also issued as RobotFileWarning).")
      .def_property_readonly("source", [](const PyModel& p) { return p.source; },
                             "The file or built-in name the model came from ('' for a built one).")
      .def("to_urdf", [](const PyModel& p) { return robot::writeUrdf(*p.model); },
           "The model's URDF text, as `robosandbox urdf` writes it (reads back to the same model).")
      .def(py::pickle(&modelState, &modelFromState))
      .def("__copy__", [](const std::shared_ptr<PyModel>& p) { return p; }, "The same Model: a Model is immutable.")
      .def(
          "__deepcopy__", [](const std::shared_ptr<PyModel>& p, const py::object&) { return p; }, py::arg("memo"),
          "The same Model: a Model is immutable, so a deep copy shares it.")
      .def(
          "check_qpos",
          [](const PyModel& p, const Eigen::VectorXd& q) {
            checkJointVector(*p.model, q, "q");
            p.model->checkConfiguration(q);
          },
          py::arg("q"), "Raises ValueError unless q has dof finite values within the joint limits.")
      .def("__repr__", [](const PyModel& p) {
        return "<robosandbox.Model '" + p.model->name() + "': " + std::to_string(p.model->links().size()) +
               " links, dof " + std::to_string(p.model->dof()) + ">";
      });

  m.def("load_urdf", &loadUrdf, py::arg("path"), py::arg("package_paths") = std::vector<std::string>{},
        py::arg("strict") = false,
        "Loads a URDF file as the CLI does: package:// names looked up in package_paths first, then "
        "ROS_PACKAGE_PATH, AMENT_PREFIX_PATH and the file's ancestors. Problems the robot can be built despite are "
        "issued as RobotFileWarning (and kept in Model.warnings); strict=True makes them errors. Raises "
        "RobotFileError ('PATH:LINE: what').");
  m.def("builtin", &builtin, py::arg("name"),
        "A built-in robot by name (see builtin_names()), as the CLI's --robot NAME loads it.");
  m.def(
      "builtin_names",
      [] {
        std::vector<std::string> names;
        for (const robot::BuiltinRobot& b : robot::builtinRobots()) names.push_back(b.name);
        return names;
      },
      "The names of the built-in robots.");
  m.def(
      "toy_arm", [] { return builtin("toy_arm"); },
      "The homework's toy arm (Problem 3): q = (q1 rad, q2 rad, q3 m).");
}

}  // namespace pyrobosandbox
