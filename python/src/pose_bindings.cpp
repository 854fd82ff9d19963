// Poses and rotations: robot::Pose as robosandbox.Pose (p in metres, q as w, x, y, z), printed as the CLI prints,
// and the so3 toolkit of robot/math/rotation.h (quaternions, matrices, axis-angle, exponential coordinates).
#include <cmath>

#include "python/src/bindings.h"
#include "robot/math/pose.h"
#include "robot/math/rotation.h"

namespace pyrobosandbox {
namespace {

using Vec4 = Eigen::Vector4d;

Eigen::Quaterniond quaternion(const Vec4& wxyz, const char* what) {
  if (!wxyz.allFinite()) throw py::value_error(std::string(what) + ": expected 4 finite values (w, x, y, z)");
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

Vec4 wxyz(const Eigen::Quaterniond& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }

Eigen::Matrix3d rotationMatrix(const Eigen::Matrix3d& R, const char* what) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
    throw py::value_error(std::string(what) + ": expected a rotation matrix (orthonormal, determinant +1)");
  return R;
}

Vec4 vec4(const py::object& v, const char* what) {
  const auto a = castArg<std::vector<double>>(v, what, "4 numbers (w, x, y, z)");
  if (a.size() != 4)
    throw py::value_error(std::string(what) + ": expected 4 values (w, x, y, z), got " + std::to_string(a.size()));
  return Vec4(a[0], a[1], a[2], a[3]);
}

}  // namespace

Eigen::Vector3d vector3(const py::object& v, const char* what) {
  std::vector<double> a;
  if (v.is_none()) throw py::type_error(std::string(what) + ": expected 3 numbers, got None");
  try {
    a = py::cast<std::vector<double>>(v);
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(what) + ": expected 3 numbers, got " + typeName(v));
  }
  if (a.size() != 3) throw py::value_error(std::string(what) + ": expected 3 values, got " + std::to_string(a.size()));
  const Eigen::Vector3d out(a[0], a[1], a[2]);
  if (!out.allFinite()) throw py::value_error(std::string(what) + ": expected finite values");
  return out;
}

std::string typeName(const py::handle& obj) {
  if (obj.is_none()) return "None";
  const py::handle type = py::type::handle_of(obj);
  const std::string module = py::str(type.attr("__module__"));
  const std::string name = py::str(type.attr("__qualname__"));
  if (module == "builtins") return name;
  return (module == "robosandbox._robosandbox" ? std::string("robosandbox") : module) + "." + name;
}

robot::Pose poseArg(const py::handle& obj, const char* what) {
  if (obj.is_none()) return robot::Pose::identity();
  return castArg<robot::Pose>(obj, what, "a robosandbox.Pose or None");
}

const std::shared_ptr<PyModel>& modelArg(const std::shared_ptr<PyModel>& model, const char* what) {
  if (!model) throw py::type_error(std::string(what) + ": expected a robosandbox.Model, got None");
  return model;
}

void bindPose(py::module_& m) {
  py::class_<robot::Pose>(m, "Pose",
                          "A rigid transform X_AB: the pose of frame B in frame A. p is B's origin in A (metres); q "
                          "the rotation as a unit quaternion (w, x, y, z). Compose with `*`: X_AC = X_AB * X_BC; "
                          "X * point maps a point from B to A.")
      .def(py::init([](const py::object& p, const py::object& q) {
             const Eigen::Vector3d t = vector3(p, "Pose p");
             const Eigen::Quaterniond r = quaternion(vec4(q, "Pose q"), "Pose q");
             if (!(r.norm() > 1e-12)) throw py::value_error("Pose q: expected a non-zero quaternion");
             return robot::Pose::fromQuaternion(r, t);
           }),
           py::arg("p") = std::vector<double>{0, 0, 0}, py::arg("q") = std::vector<double>{1, 0, 0, 0},
           "A pose from a position p (metres) and a quaternion q = (w, x, y, z), normalised.")
      .def_static(
          "from_matrix",
          [](const Eigen::Matrix4d& T) {
            if (!T.allFinite() || (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12)
              throw py::value_error("Pose.from_matrix: expected a 4x4 homogeneous matrix with last row 0 0 0 1");
            return robot::Pose{rotationMatrix(T.topLeftCorner<3, 3>(), "Pose.from_matrix"), T.topRightCorner<3, 1>()};
          },
          py::arg("T"), "The pose of a 4x4 homogeneous matrix [R p; 0 1].")
      .def_static(
          "from_rpy",
          [](const py::object& rpy, const py::object& p) {
            return robot::Pose::fromRpy(vector3(rpy, "rpy"), vector3(p, "p"));
          },
          py::arg("rpy"), py::arg("p") = std::vector<double>{0, 0, 0},
          "A pose from URDF roll-pitch-yaw angles (radians, R = Rz(yaw) Ry(pitch) Rx(roll)) and a position.")
      .def_property_readonly("p", [](const robot::Pose& X) { return Eigen::Vector3d(X.p); },
                             "The position, metres (a copy).")
      .def_property_readonly("q", [](const robot::Pose& X) { return wxyz(X.quaternion()); },
                             "The rotation as a unit quaternion (w, x, y, z), w >= 0.")
      .def_property_readonly("R", [](const robot::Pose& X) { return Eigen::Matrix3d(X.R); },
                             "The rotation matrix (3, 3).")
      .def("to_matrix", &robot::Pose::matrix, "The homogeneous 4x4 matrix [R p; 0 1].")
      .def("inv", &robot::Pose::inverse, "The inverse transform X_BA.")
      .def("inverse", &robot::Pose::inverse, "The inverse transform X_BA (the same as inv).")
      .def(
          "__mul__", [](const robot::Pose& a, const robot::Pose& b) { return a * b; }, py::is_operator())
      .def(
          "__mul__", [](const robot::Pose& a, const Eigen::Vector3d& p) { return Eigen::Vector3d(a * p); },
          py::is_operator())
      .def("to_transformation_matrix", &robot::Pose::matrix, "The homogeneous 4x4 matrix [R p; 0 1] (SAPIEN's name).")
      .def(
          "__eq__",
          [](const robot::Pose& a, const py::object& b) -> py::object {
            if (!py::isinstance<robot::Pose>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
            const robot::Pose& o = b.cast<const robot::Pose&>();
            return py::bool_(a.p == o.p && a.R == o.R);
          },
          py::arg("other"), "Exact equality of position and rotation; is_close compares within a tolerance.")
      .def("__hash__",
           [](const robot::Pose& X) {
             py::tuple t(12);
             for (int i = 0; i < 3; ++i) t[static_cast<std::size_t>(i)] = X.p[i] + 0.0;  // -0.0 == 0.0 hashes alike
             for (int i = 0; i < 9; ++i) t[static_cast<std::size_t>(3 + i)] = X.R(i / 3, i % 3) + 0.0;
             return py::hash(t);
           })
      .def(
          "is_close",
          [](const robot::Pose& a, const robot::Pose& b, double tol) {
            if (!(tol >= 0)) throw py::value_error("tol: expected a number >= 0 (m and rad)");
            return robot::translationDistance(a, b) <= tol && robot::rotationDistance(a, b) <= tol;
          },
          py::arg("other"), py::arg("tol") = 1e-9,
          "True when the positions are within `tol` metres and the rotations within `tol` radians of each other.")
      .def("__repr__", &robot::formatPose)
      .def(py::pickle([](const robot::Pose& X) { return py::make_tuple(Eigen::Vector3d(X.p), wxyz(X.quaternion())); },
                      [](const py::tuple& t) {
                        const Vec4 q = t[1].cast<Vec4>();
                        return robot::Pose::fromQuaternion(quaternion(q, "Pose q"), t[0].cast<Eigen::Vector3d>());
                      }));

  py::module_ so3 = m.def_submodule(
      "so3", "Rotations as quaternions (w, x, y, z), matrices, axis-angle and exponential coordinates (radians).");
  so3.def(
      "quat_to_matrix", [](const py::object& q) { return robot::matrixOf(robot::normalizedQuaternion(quaternion(vec4(q, "q"), "q"))); },
      py::arg("q"), "The rotation matrix of a quaternion (w, x, y, z), normalised first.");
  so3.def(
      "matrix_to_quat", [](const Eigen::Matrix3d& R) { return wxyz(robot::quaternionOf(rotationMatrix(R, "R"))); },
      py::arg("R"), "The unit quaternion (w, x, y, z) of a rotation matrix, w >= 0.");
  so3.def(
      "exp", [](const py::object& w) { return robot::expSO3(vector3(w, "w")); }, py::arg("w"),
      "exp([w]): the rotation matrix of exponential coordinates w (radians about w/|w|).");
  so3.def(
      "log", [](const Eigen::Matrix3d& R) { return Eigen::Vector3d(robot::logSO3(rotationMatrix(R, "R"))); },
      py::arg("R"), "log(R): the exponential coordinates of a rotation matrix, |w| in [0, pi].");
  so3.def(
      "skew", [](const py::object& w) { return robot::skew(vector3(w, "w")); }, py::arg("w"),
      "The skew-symmetric matrix [w], so that [w] v = w x v.");
  so3.def(
      "quat_from_exp", [](const py::object& w) { return wxyz(robot::quaternionFromExpCoords(vector3(w, "w"))); },
      py::arg("w"), "The unit quaternion (w, x, y, z) of exponential coordinates.");
  so3.def(
      "exp_from_quat",
      [](const py::object& q) {
        return Eigen::Vector3d(robot::expCoordsOf(robot::normalizedQuaternion(quaternion(vec4(q, "q"), "q"))));
      },
      py::arg("q"), "The exponential coordinates t n of a quaternion (cos(t/2), sin(t/2) n), t in [0, 2 pi].");
  so3.def(
      "axis_angle",
      [](const py::object& q) {
        const robot::AxisAngle a = robot::axisAngleOf(robot::normalizedQuaternion(quaternion(vec4(q, "q"), "q")));
        return py::make_tuple(Eigen::Vector3d(a.axis), a.angle);
      },
      py::arg("q"), "The (unit axis, angle in radians) of a quaternion (w, x, y, z), angle in [0, 2 pi].");
  so3.def(
      "from_axis_angle",
      [](const py::object& axis, double angle) {
        const Eigen::Vector3d a = vector3(axis, "axis");
        if (!(a.norm() > 0) || !std::isfinite(angle))
          throw py::value_error("from_axis_angle: expected a non-zero axis and a finite angle");
        return robot::rotationAboutAxis(a.normalized(), angle);
      },
      py::arg("axis"), py::arg("angle"), "The rotation matrix of `angle` radians about `axis` (normalised).");
  so3.def(
      "compose",
      [](const py::object& a, const py::object& b) {
        return wxyz(robot::composeQuaternions(robot::normalizedQuaternion(quaternion(vec4(a, "a"), "a")),
                                              robot::normalizedQuaternion(quaternion(vec4(b, "b"), "b"))));
      },
      py::arg("a"), py::arg("b"), "The Hamilton product a b: rotation b, then a in the fixed frame.");
  so3.def(
      "inverse", [](const py::object& q) { return wxyz(robot::inverseQuaternion(robot::normalizedQuaternion(quaternion(vec4(q, "q"), "q")))); },
      py::arg("q"), "The inverse rotation of a quaternion: its conjugate.");
  so3.def(
      "slerp",
      [](const py::object& a, const py::object& b, double t) {
        return wxyz(robot::slerp(robot::normalizedQuaternion(quaternion(vec4(a, "a"), "a")),
                                 robot::normalizedQuaternion(quaternion(vec4(b, "b"), "b")), t));
      },
      py::arg("a"), py::arg("b"), py::arg("t"), "Spherical linear interpolation from a (t = 0) to b (t = 1).");
  so3.def(
      "midpoint",
      [](const py::object& a, const py::object& b) {
        return wxyz(robot::slerp(robot::normalizedQuaternion(quaternion(vec4(a, "a"), "a")),
                                 robot::normalizedQuaternion(quaternion(vec4(b, "b"), "b")), 0.5));
      },
      py::arg("a"), py::arg("b"), "The midpoint of the great arc from a to b as given: the normalised (a + b) / 2.");
  so3.def(
      "geodesic_angle",
      [](const py::object& a, const py::object& b) {
        return robot::geodesicAngle(robot::normalizedQuaternion(quaternion(vec4(a, "a"), "a")),
                                    robot::normalizedQuaternion(quaternion(vec4(b, "b"), "b")));
      },
      py::arg("a"), py::arg("b"), "The angle between two rotations, radians in [0, pi].");
  so3.def(
      "rpy_to_matrix", [](const py::object& rpy) { return robot::rotationFromRpy(vector3(rpy, "rpy")); },
      py::arg("rpy"), "URDF roll-pitch-yaw (radians) to a matrix: R = Rz(yaw) Ry(pitch) Rx(roll).");
  so3.def(
      "matrix_to_rpy", [](const Eigen::Matrix3d& R) { return Eigen::Vector3d(robot::rpyFromRotation(rotationMatrix(R, "R"))); },
      py::arg("R"), "The roll-pitch-yaw angles of a rotation matrix, pitch in [-pi/2, pi/2].");
}

}  // namespace pyrobosandbox
