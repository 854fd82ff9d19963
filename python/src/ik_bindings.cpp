// Inverse kinematics of a Model: Model.ik for one target (a Pose or x, y, z, qw, qx, qy, qz) and Model.ik_batch
// over (N, 7) targets on threads with the GIL released, both through robot::InverseKinematics.
#include <pybind11/numpy.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "python/src/bindings.h"
#include "robot/kinematics/inverse_kinematics.h"

namespace pyrobosandbox {
namespace {

using Vec = Eigen::VectorXd;

// what one solve found, as Python sees it
struct PyIkResult {
  Vec q;
  bool converged = false;
  double position_error = 0, rotation_error = 0;
  int iterations = 0, attempts = 0;
};

// the results of a batch, one row or entry per target
struct PyIkBatch {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> converged;
  Vec position_error, rotation_error;
  Eigen::VectorXi iterations;
};

robot::IkOptions optionsOf(bool position_only, double tolerance, int restarts, int max_iterations, unsigned seed) {
  if (!(tolerance > 0)) throw py::value_error("tolerance: expected a number > 0");
  if (restarts < 0) throw py::value_error("restarts: expected a whole number >= 0");
  if (max_iterations < 1) throw py::value_error("max_iterations: expected a whole number >= 1");
  robot::IkOptions o;
  o.position_only = position_only;
  o.position_tolerance = o.rotation_tolerance = tolerance;
  o.restarts = restarts;
  o.max_iterations = max_iterations;
  o.random_seed = seed;
  return o;
}

// a target from 7 values x, y, z, qw, qx, qy, qz (or 3 when only the position counts)
robot::Pose targetOf(const double* v, Eigen::Index n, const char* what) {
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) throw py::value_error(std::string(what) + ": every value must be finite");
  robot::Pose X;
  X.p = Eigen::Vector3d(v[0], v[1], v[2]);
  if (n == 7) {
    const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
    if (!(quat.norm() > 1e-12)) throw py::value_error(std::string(what) + ": the quaternion is zero");
    X.R = quat.normalized().toRotationMatrix();
  }
  return X;
}

robot::Pose poseTarget(const py::object& pose, bool position_only) {
  if (py::isinstance<robot::Pose>(pose)) return pose.cast<robot::Pose>();
  const Vec v = castArg<Vec>(pose, "pose", "a robosandbox.Pose or 7 numbers x, y, z, qw, qx, qy, qz");
  if (!(v.size() == 7 || (position_only && v.size() == 3)))
    throw py::value_error(std::string("pose: expected 7 values x, y, z, qw, qx, qy, qz") +
                          (position_only ? " or 3 values x, y, z" : "") + ", got " + std::to_string(v.size()));
  return targetOf(v.data(), v.size(), "pose");
}

std::unique_ptr<robot::InverseKinematics> solverOf(const PyModel& p, int link, const robot::IkOptions& o) {
  try {
    return std::make_unique<robot::InverseKinematics>(*p.model, link, o);
  } catch (const robot::ModelError& e) {
    throw py::value_error(e.what());
  }
}

Vec seedOf(const PyModel& p, const py::object& q0) {
  if (q0.is_none()) return Vec::Zero(p.model->dof());
  const Vec q = castArg<Vec>(q0, "q0", "a sequence of joint values or None");
  checkJointVector(*p.model, q, "q0");
  return q;
}

}  // namespace

void bindInverseKinematics(py::module_& m) {
  py::class_<PyIkResult>(m, "IkResult", "What Model.ik found: q, whether it converged, its errors and effort.")
      .def_readonly("qpos", &PyIkResult::q, "The joint values found (the closest attempt's when not converged).")
      .def_readonly("q", &PyIkResult::q, "The same as qpos.")
      .def_readonly("converged", &PyIkResult::converged, "Within the tolerance of the target.")
      .def_readonly("position_error", &PyIkResult::position_error, "m, of q's link origin from the target.")
      .def_readonly("rotation_error", &PyIkResult::rotation_error, "rad, of q's link frame from the target.")
      .def_readonly("iterations", &PyIkResult::iterations, "Forward-kinematics passes over all attempts.")
      .def_readonly("attempts", &PyIkResult::attempts, "1 for the seed, plus the random restarts used.")
      .def("__bool__", [](const PyIkResult& r) { return r.converged; }, "converged")
      .def("__repr__", [](const PyIkResult& r) {
        return std::string("IkResult(converged=") + (r.converged ? "True" : "False") +
               ", position_error=" + std::to_string(r.position_error) +
               ", rotation_error=" + std::to_string(r.rotation_error) + ")";
      });
  py::class_<PyIkBatch>(m, "IkBatchResult", "What Model.ik_batch found, one entry per target.")
      .def_readonly("q", &PyIkBatch::q, "(N, dof) joint values.")
      .def_readonly("converged", &PyIkBatch::converged, "(N,) bool.")
      .def_readonly("position_error", &PyIkBatch::position_error, "(N,) m.")
      .def_readonly("rotation_error", &PyIkBatch::rotation_error, "(N,) rad.")
      .def_readonly("iterations", &PyIkBatch::iterations, "(N,) forward-kinematics passes.");

  auto model = py::reinterpret_borrow<py::class_<PyModel, std::shared_ptr<PyModel>>>(m.attr("Model"));
  model
      .def(
          "ik",
          [](const PyModel& p, const py::object& link, const py::object& pose, const py::object& q0,
             bool position_only, double tolerance, int restarts, int max_iterations, unsigned seed) {
            const int li = linkIndex(*p.model, link);
            const robot::Pose X = poseTarget(pose, position_only);
            PyIkResult out;
            out.q = seedOf(p, q0);
            const auto ik = solverOf(p, li, optionsOf(position_only, tolerance, restarts, max_iterations, seed));
            const robot::IkResult r = ik->solve(X, out.q);
            out.converged = r.converged;
            out.position_error = r.position_error;
            out.rotation_error = r.rotation_error;
            out.iterations = r.iterations;
            out.attempts = r.attempts;
            return out;
          },
          py::arg("link"), py::arg("pose"), py::arg("q0") = py::none(), py::arg("position_only") = false,
          py::arg("tolerance") = 1e-6, py::arg("restarts") = robot::IkOptions{}.restarts,
          py::arg("max_iterations") = robot::IkOptions{}.max_iterations, py::arg("seed") = 0u,
          "Joint values that put `link` at `pose` (a Pose or x, y, z, qw, qx, qy, qz in the robot's root frame; x, "
          "y, z with position_only), within the joint limits, starting from q0 (default zeros): the seed's own "
          "solution if it converges, else the first of `restarts` random in-limit starts that does (seeded by "
          "`seed`). tolerance: m and rad.")
      .def(
          "ik_batch",
          [](const PyModel& p, const py::object& link,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& poses, const py::object& q0,
             bool position_only, double tolerance, int restarts, int max_iterations, unsigned seed, int threads) {
            const int li = linkIndex(*p.model, link);
            if (poses.ndim() != 2 || !(poses.shape(1) == 7 || (position_only && poses.shape(1) == 3)))
              throw py::value_error(std::string("poses: expected an (N, 7) array") + (position_only ? " or (N, 3)" : "") +
                                    " of x, y, z, qw, qx, qy, qz");
            const Eigen::Index n = poses.shape(0), cols = poses.shape(1);
            std::vector<robot::Pose> targets;
            targets.reserve(static_cast<std::size_t>(n));
            for (Eigen::Index k = 0; k < n; ++k) targets.push_back(targetOf(poses.data(k, 0), cols, "poses"));
            const Vec seed_q = seedOf(p, q0);
            const robot::IkOptions options = optionsOf(position_only, tolerance, restarts, max_iterations, seed);
            solverOf(p, li, options);  // refuses a model the solver cannot take before any thread starts
            PyIkBatch out;
            out.q.resize(n, p.model->dof());
            out.converged.resize(n);
            out.position_error.resize(n);
            out.rotation_error.resize(n);
            out.iterations.resize(n);
            // at most one thread per core and per target
            const Eigen::Index cores = std::max(1u, std::thread::hardware_concurrency());
            const int workers = static_cast<int>(
                std::clamp<Eigen::Index>(threads > 0 ? std::min<Eigen::Index>(threads, cores) : cores, 1,
                                         std::max<Eigen::Index>(n, 1)));
            {
              py::gil_scoped_release release;
              std::exception_ptr failed;
              std::mutex failed_mutex;
              const auto work = [&](int w) noexcept {
                try {
                robot::InverseKinematics ik(*p.model, li, options);
                Vec q(p.model->dof());
                for (Eigen::Index k = w; k < n; k += workers) {  // each target alone: any split gives the same
                  q = seed_q;
                  const robot::IkResult r = ik.solve(targets[static_cast<std::size_t>(k)], q);
                  out.q.row(k) = q.transpose();
                  out.converged[k] = r.converged;
                  out.position_error[k] = r.position_error;
                  out.rotation_error[k] = r.rotation_error;
                  out.iterations[k] = r.iterations;
                }
                } catch (...) {  // kept for the caller: an exception must not leave a thread
                  std::lock_guard<std::mutex> lock(failed_mutex);
                  if (!failed) failed = std::current_exception();
                }
              };
              std::vector<std::thread> pool;
              try {
                for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
              } catch (const std::system_error&) {  // fewer threads than asked: the started ones share the rest
              }
              const int started = static_cast<int>(pool.size()) + 1;
              if (started < workers)
                for (int w = started; w < workers; ++w) work(w);
              work(0);
              for (std::thread& t : pool) t.join();
              if (failed) std::rethrow_exception(failed);
            }
            return out;
          },
          py::arg("link"), py::arg("poses"), py::arg("q0") = py::none(), py::arg("position_only") = false,
          py::arg("tolerance") = 1e-6, py::arg("restarts") = robot::IkOptions{}.restarts,
          py::arg("max_iterations") = robot::IkOptions{}.max_iterations, py::arg("seed") = 0u,
          py::arg("threads") = 0,
          "Model.ik over (N, 7) targets x, y, z, qw, qx, qy, qz ((N, 3) with position_only), each from q0, on "
          "`threads` threads (0: one per core) with the GIL released; the same answers for any thread count.");
}

}  // namespace pyrobosandbox
