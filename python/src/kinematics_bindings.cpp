// Kinematics and dynamics of a Model: FK of every link (as Poses, as (n, 4, 4) arrays, batched over
// configurations), space and body Jacobians, point Jacobians and velocities, the symbolic T(q), the workspace, and
// the rigid-body dynamics (fixed and floating base). Every call checks its vectors first (ValueError "expected N
// values, got M").
#include "python/src/bindings.h"
#include "robot/dynamics/floating_dynamics.h"
#include "robot/kinematics/kinematics.h"
#include "robot/analysis/symbolic_fk.h"
#include "robot/analysis/workspace.h"
#include "robot/analysis/workspace_closed_form.h"

namespace pyrobosandbox {
namespace {

using Vec = Eigen::VectorXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

robot::Pose basePose(const py::object& base) { return poseArg(base, "base"); }

// FK at q into the model's own workspace
const std::vector<robot::Pose>& linkPoses(PyModel& p, const Vec& q, const py::object& base) {
  checkJointVector(*p.model, q, "q");
  robot::JacobianData& d = p.jacobianData();
  d.kinematics.X_WR = basePose(base);
  robot::updateKinematics(*p.model, q, d);
  return d.kinematics.X_WL;
}

// writes each pose's 4x4 matrix, row-major, at out
void matrices(const std::vector<robot::Pose>& X, double* out) {
  for (std::size_t i = 0; i < X.size(); ++i) {
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> T(out + 16 * i);
    T = X[i].matrix();
  }
}

// a symbolic pose with the size of q it takes
struct PySymbolic {
  robot::SymbolicPose pose;
  int dof = 0;
};

robot::DynamicsData& dynamics(PyModel& p, const py::object& base, const py::object& gravity) {
  robot::DynamicsData& d = p.dynamicsData();
  d.X_WR = basePose(base);
  d.gravity_W = gravity.is_none() ? Eigen::Vector3d(0, 0, -9.81) : vector3(gravity, "gravity");
  d.use_external = false;
  return d;
}

robot::Vector6d twist(const Vec& v, const char* what) {
  if (v.size() != 6 || !v.allFinite())
    throw py::value_error(std::string(what) + ": expected 6 finite values [v; w], got " + std::to_string(v.size()));
  return robot::Vector6d(v);
}

}  // namespace

void bindKinematics(py::module_& m) {
  auto model = py::reinterpret_borrow<py::class_<PyModel, std::shared_ptr<PyModel>>>(m.attr("Model"));
  const auto base_arg = py::arg("base") = py::none();
  model
      .def(
          "fk",
          [](PyModel& p, const Vec& q, const py::object& base) {
            const std::vector<robot::Pose>& X = linkPoses(p, q, base);
            py::dict out;
            for (std::size_t i = 0; i < X.size(); ++i) out[py::str(p.model->links()[i].name)] = X[i];
            return out;
          },
          py::arg("q"), base_arg,
          "Every link's pose in the world at q, X_WL, as a dict name -> Pose; the root at `base` (a Pose; the "
          "origin by default). Limits are not checked (see check_qpos).")
      .def(
          "fk_matrices",
          [](PyModel& p, const Vec& q, const py::object& base) {
            const std::vector<robot::Pose>& X = linkPoses(p, q, base);
            py::array_t<double> out({static_cast<py::ssize_t>(X.size()), py::ssize_t{4}, py::ssize_t{4}});
            matrices(X, out.mutable_data());
            return out;
          },
          py::arg("q"), base_arg, "Every link's X_WL at q as an (n_links, 4, 4) array, in link_names order.")
      .def(
          "fk_batch",
          [](PyModel& p, const RowMatrix& Q, const py::object& base) {
            const robot::Model& model = *p.model;
            if (Q.cols() != model.dof())
              throw py::value_error("q batch: expected (N, " + std::to_string(model.dof()) + ") values, got (" +
                                    std::to_string(Q.rows()) + ", " + std::to_string(Q.cols()) + ")");
            if (!Q.allFinite()) throw py::value_error("q batch: expected finite values");
            for (Eigen::Index k = 0; k < Q.rows() && model.hasFloatingJoints(); ++k) {
              try {
                model.checkQuaternions(Q.row(k).transpose());
              } catch (const robot::ModelError& e) {
                throw py::value_error("q batch row " + std::to_string(k) + ": " + e.what());
              }
            }
            const py::ssize_t n = static_cast<py::ssize_t>(model.links().size());
            py::array_t<double> out({static_cast<py::ssize_t>(Q.rows()), n, py::ssize_t{4}, py::ssize_t{4}});
            double* data = out.mutable_data();
            const robot::Pose X_WR = basePose(base);
            {
              py::gil_scoped_release release;
              robot::KinematicsData d(model);  // its own workspace: other threads may use the model's meanwhile
              d.X_WR = X_WR;
              Vec q(model.dof());
              for (Eigen::Index k = 0; k < Q.rows(); ++k) {
                q = Q.row(k).transpose();
                robot::forwardKinematics(model, q, d);
                matrices(d.X_WL, data + k * n * 16);
              }
            }
            return out;
          },
          py::arg("Q"), base_arg,
          "FK over a batch of configurations: Q is (N, dof); returns (N, n_links, 4, 4). Releases the GIL.")
      .def(
          "jacobian",
          [](PyModel& p, const py::object& link, const Vec& q, const std::string& frame) {
            const int li = linkIndex(*p.model, link);
            if (frame != "space" && frame != "body")
              throw py::value_error("frame: expected 'space' or 'body', got '" + frame + "'");
            linkPoses(p, q, py::none());
            robot::Matrix6Xd J(6, p.model->nv());
            robot::linkJacobian(*p.model, p.jacobianData(), li, frame == "space" ? robot::TwistFrame::Space : robot::TwistFrame::Body, J);
            return Eigen::MatrixXd(J);
          },
          py::arg("link"), py::arg("q"), py::arg("frame") = "space",
          "The (6, nv) twist Jacobian of a link, rows [v; w]: 'space' (J_s, twist in the world about its "
          "origin) or 'body' (J_b, in the link frame about the link's origin). A mimic joint adds to its leader's "
          "column.")
      .def(
          "point_jacobian",
          [](PyModel& p, const py::object& link, const py::object& point, const Vec& q) {
            const int li = linkIndex(*p.model, link);
            const Eigen::Vector3d p_LP = vector3(point, "point");
            linkPoses(p, q, py::none());
            robot::Matrix3Xd J(3, p.model->nv());
            robot::pointJacobian(*p.model, p.jacobianData(), li, p_LP, J);
            return Eigen::MatrixXd(J);
          },
          py::arg("link"), py::arg("point"), py::arg("q"),
          "The (3, nv) linear Jacobian, in the world, of the point fixed on `link` at `point` (metres, link frame).")
      .def(
          "point_velocity",
          [](PyModel& p, const py::object& link, const py::object& point, const Vec& q, const Vec& qdot) {
            const int li = linkIndex(*p.model, link);
            const Eigen::Vector3d p_LP = vector3(point, "point");
            checkVelocityVector(*p.model, qdot, "qdot");
            linkPoses(p, q, py::none());
            return Eigen::Vector3d(robot::pointVelocity(*p.model, p.jacobianData(), li, p_LP, qdot));
          },
          py::arg("link"), py::arg("point"), py::arg("q"), py::arg("qdot"),
          "The world velocity (m/s) of the point fixed on `link` at `point` (metres, link frame) at q moving with "
          "qdot (rad/s or m/s).")
      .def(
          "symbolic_fk",
          [](PyModel& p, const py::object& link) {
            return PySymbolic{robot::symbolicForwardKinematics(*p.model, linkIndex(*p.model, link)), p.model->dof()};
          },
          py::arg("link"), "T(q) of a link as expressions: .text(), .latex(), .evaluate(q).")
      .def(
          "workspace",
          [](PyModel& p, const py::object& link, const py::object& point, int samples, int volume_probes,
             unsigned seed) {
            robot::WorkspaceDef def;
            def.link = linkIndex(*p.model, link);
            def.p_LP = vector3(point, "point");
            def.samples = samples;
            def.volume_probes = volume_probes;
            def.seed = seed;
            robot::WorkspaceSamples s;
            std::optional<robot::AnnularWorkspace> closed;
            {
              py::gil_scoped_release release;
              s = robot::sampleWorkspace(*p.model, def);
              closed = robot::annularWorkspace(*p.model, def);
            }
            py::dict out;
            Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> points(s.points.size(), 3);
            for (std::size_t i = 0; i < s.points.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = s.points[i];
            out["points"] = points;
            out["box_min"] = s.box_min;
            out["box_max"] = s.box_max;
            out["axis_point"] = s.axis.point;
            out["axis_direction"] = s.axis.direction;
            out["radius_min"] = s.radius_min;
            out["radius_max"] = s.radius_max;
            out["height_min"] = s.height_min;
            out["height_max"] = s.height_max;
            out["volume"] = s.volume;
            out["volume_std"] = s.volume_std;
            out["probes"] = s.probes;
            out["hits"] = s.hits;
            if (closed) {
              py::dict c;
              c["radius_min"] = closed->radius_min;
              c["radius_max"] = closed->radius_max;
              c["height_min"] = closed->height_min;
              c["height_max"] = closed->height_max;
              c["volume"] = closed->volume();
              out["closed_form"] = c;
            } else {
              out["closed_form"] = py::none();
            }
            return out;
          },
          py::arg("link"), py::arg("point") = std::vector<double>{0, 0, 0}, py::arg("samples") = 100000,
          py::arg("volume_probes") = 20000, py::arg("seed") = 1,
          "The reachable workspace of a point on a link over the joint limits, as the CLI's workspace command "
          "measures it: points (samples, 3), box_min/box_max, radius and height ranges about the first joint's "
          "axis (m), the Monte Carlo volume and its standard deviation (m^3), and closed_form (the annulus of a "
          "SCARA-type chain, or None). Deterministic for a seed; releases the GIL.");

  // dynamics
  const auto gravity_arg = py::arg("gravity") = py::none();
  model
      .def(
          "inverse_dynamics",
          [](PyModel& p, const Vec& q, const Vec& qd, const Vec& qdd, const py::object& base,
             const py::object& gravity) {
            checkJointVector(*p.model, q, "q"), checkVelocityVector(*p.model, qd, "qd"), checkVelocityVector(*p.model, qdd, "qdd");
            return Vec(robot::inverseDynamics(*p.model, dynamics(p, base, gravity), q, qd, qdd));
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), base_arg, gravity_arg,
          "tau = M(q) qdd + C(q, qd) qd + g(q), N m or N per value of q (recursive Newton-Euler), for the base "
          "fixed at `base`; gravity in m/s^2, world frame (default (0, 0, -9.81)).")
      .def(
          "mass_matrix",
          [](PyModel& p, const Vec& q) {
            checkJointVector(*p.model, q, "q");
            return Eigen::MatrixXd(robot::massMatrix(*p.model, dynamics(p, py::none(), py::none()), q));
          },
          py::arg("q"), "The joint-space mass matrix M(q), (dof, dof), symmetric positive definite.")
      .def(
          "gravity_torques",
          [](PyModel& p, const Vec& q, const py::object& base, const py::object& gravity) {
            checkJointVector(*p.model, q, "q");
            return Vec(robot::gravityTorques(*p.model, dynamics(p, base, gravity), q));
          },
          py::arg("q"), base_arg, gravity_arg, "g(q): the joint torques that hold q still against gravity.")
      .def(
          "coriolis_torques",
          [](PyModel& p, const Vec& q, const Vec& qd) {
            checkJointVector(*p.model, q, "q"), checkVelocityVector(*p.model, qd, "qd");
            return Vec(robot::coriolisTorques(*p.model, dynamics(p, py::none(), py::none()), q, qd));
          },
          py::arg("q"), py::arg("qd"), "C(q, qd) qd: the Coriolis and centrifugal torques.")
      .def(
          "forward_dynamics",
          [](PyModel& p, const Vec& q, const Vec& qd, const Vec& tau, const py::object& base,
             const py::object& gravity) {
            checkJointVector(*p.model, q, "q"), checkVelocityVector(*p.model, qd, "qd"), checkVelocityVector(*p.model, tau, "tau");
            return Vec(robot::forwardDynamics(*p.model, dynamics(p, base, gravity), q, qd, tau));
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), base_arg, gravity_arg,
          "qdd from q, qd and the joint torques tau (articulated-body algorithm), rad/s^2 or m/s^2.")
      .def(
          "kinetic_energy",
          [](PyModel& p, const Vec& q, const Vec& qd) {
            checkJointVector(*p.model, q, "q"), checkVelocityVector(*p.model, qd, "qd");
            return robot::kineticEnergy(*p.model, dynamics(p, py::none(), py::none()), q, qd);
          },
          py::arg("q"), py::arg("qd"), "The kinetic energy at (q, qd), J.")
      .def(
          "potential_energy",
          [](PyModel& p, const Vec& q, const py::object& base, const py::object& gravity) {
            checkJointVector(*p.model, q, "q");
            return robot::potentialEnergy(*p.model, dynamics(p, base, gravity), q);
          },
          py::arg("q"), base_arg, gravity_arg, "The potential energy of gravity at q, J (0 with every mass at the origin).")
      .def(
          "center_of_mass",
          [](PyModel& p, const Vec& q, const py::object& base) {
            checkJointVector(*p.model, q, "q");
            return Eigen::Vector3d(robot::centreOfMass(*p.model, dynamics(p, base, py::none()), q));
          },
          py::arg("q"), base_arg, "The robot's centre of mass at q in the world, m.")
      .def(
          "floating_mass_matrix",
          [](PyModel& p, const Vec& q) {
            checkJointVector(*p.model, q, "q");
            return Eigen::MatrixXd(robot::floatingMassMatrix(*p.model, dynamics(p, py::none(), py::none()), q));
          },
          py::arg("q"),
          "The (6 + dof) mass matrix of the robot with a free-floating root: the root's twist [v; w] (root frame) "
          "first, then q.")
      .def(
          "floating_forward_dynamics",
          [](PyModel& p, const Vec& q, const Vec& V_R, const Vec& qd, const Vec& tau, const py::object& base,
             const py::object& gravity) {
            checkJointVector(*p.model, q, "q"), checkVelocityVector(*p.model, qd, "qd"), checkVelocityVector(*p.model, tau, "tau");
            return Vec(robot::floatingForwardDynamics(*p.model, dynamics(p, base, gravity), q, twist(V_R, "V_R"), qd, tau));
          },
          py::arg("q"), py::arg("V_R"), py::arg("qd"), py::arg("tau"), base_arg, gravity_arg,
          "The accelerations [A_R; qdd] of the free-floating robot with its root at `base` moving with twist V_R = "
          "[v; w] (root frame, m/s and rad/s): A_R the root's spatial acceleration in its frame.")
      .def(
          "floating_inverse_dynamics",
          [](PyModel& p, const Vec& q, const Vec& V_R, const Vec& qd, const Vec& A_R, const Vec& qdd,
             const py::object& base, const py::object& gravity) {
            checkJointVector(*p.model, q, "q"), checkVelocityVector(*p.model, qd, "qd"), checkVelocityVector(*p.model, qdd, "qdd");
            return Vec(robot::floatingInverseDynamics(*p.model, dynamics(p, base, gravity), q, twist(V_R, "V_R"), qd,
                                                      twist(A_R, "A_R"), qdd));
          },
          py::arg("q"), py::arg("V_R"), py::arg("qd"), py::arg("A_R"), py::arg("qdd"), base_arg, gravity_arg,
          "The wrench [f; n] on the root (root frame, N and N m) and the joint torques that give the free-floating "
          "robot the accelerations (A_R, qdd).");

  py::class_<PySymbolic>(m, "SymbolicPose", "X_WL(q) of a link as expressions of q1, q2, ... (q order).")
      .def("text", [](const PySymbolic& s) { return s.pose.text(); },
           "Four bracketed rows of plain text, as `robosandbox fk --symbolic` prints them.")
      .def("latex", [](const PySymbolic& s) { return s.pose.latex(); }, "A LaTeX bmatrix.")
      .def("entry", [](const PySymbolic& s, int r, int c) {
             if (r < 0 || r > 3 || c < 0 || c > 3) throw py::value_error("entry: expected row and col in 0..3");
             return s.pose.entryText(r, c);
           }, py::arg("row"), py::arg("col"), "Entry (row, col) of the 4x4 matrix as text.")
      .def(
          "evaluate",
          [](const PySymbolic& s, const Vec& q) {
            if (q.size() != s.dof || !q.allFinite())
              throw py::value_error("q: expected " + std::to_string(s.dof) + " finite values, got " + std::to_string(q.size()));
            return s.pose.evaluate(q);
          },
          py::arg("q"), "The pose the expressions give at q.")
      .def("__str__", [](const PySymbolic& s) { return s.pose.text(); })
      .def("__repr__", [](const PySymbolic& s) { return s.pose.text(); })
      .def("_repr_latex_", [](const PySymbolic& s) { return "$" + s.pose.latex() + "$"; });
}

}  // namespace pyrobosandbox
