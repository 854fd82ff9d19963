// rs.plan: a collision-free, timed joint-space path for a Model (plan::planMotion, plan::planToPose), among a
// CollisionChecker's bodies, with the GIL released while it plans.
#include "plan/motion_planner.h"
#include "robot/kinematics/kinematic_chain.h"
#include "python/src/bindings.h"

namespace pyrobosandbox {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMatrix stack(const std::vector<Eigen::VectorXd>& qs, Eigen::Index dof) {
  RowMatrix m(static_cast<Eigen::Index>(qs.size()), dof);
  for (std::size_t k = 0; k < qs.size(); ++k) m.row(static_cast<Eigen::Index>(k)) = qs[k].transpose();
  return m;
}

}  // namespace

void bindPlanning(py::module_& m) {
  m.def(
      "plan",
      [](const std::shared_ptr<PyModel>& model, const Eigen::VectorXd& start, const py::object& goal,
         const py::object& goal_pose, const py::object& link, PyCollisionChecker* checker, const std::string& planner,
         double time_limit, unsigned seed, double resolution, double velocity_scale, const py::object& bodies,
         const py::object& scene, const py::object& base) {
        const robot::Model& mdl = *modelArg(model, "model")->model;
        checkJointVector(mdl, start, "start");
        if (goal.is_none() == goal_pose.is_none()) throw py::value_error("give goal (joint values) or goal_pose, one");
        if (checker && checker->model->model.get() != &mdl)
          throw py::value_error("checker: a CollisionChecker of another model");
        if (checker && !(bodies.is_none() && scene.is_none() && base.is_none()))
          throw py::value_error("give a checker, or bodies, scene and base, not both");
        // without a checker, one of the robot with `bodies` (dicts, as CollisionChecker takes them) and `scene`
        std::unique_ptr<PyCollisionChecker> own;
        if (!checker) own = makeCollisionChecker(model, bodies, scene, base, true, 0.0, py::none(), 10000, 0);
        sim::CollisionChecker& c = checker ? *checker->checker : *own->checker;
        plan::PlanDef def;
        def.planner = planner;
        def.time_limit = time_limit;
        def.seed = seed;
        def.resolution = resolution;
        def.velocity_scale = velocity_scale;
        plan::PlanResult r;
        try {
          if (!goal.is_none()) {
            const Eigen::VectorXd q_goal = castArg<Eigen::VectorXd>(goal, "goal", "a sequence of joint values");
            checkJointVector(mdl, q_goal, "goal");
            py::gil_scoped_release release;
            std::unique_lock<std::mutex> lock;
            if (checker) lock = std::unique_lock<std::mutex>(checker->busy);
            r = plan::planMotion(mdl, c, start, q_goal, def);
          } else {
            const robot::Pose X = poseArg(goal_pose, "goal_pose");
            const int li = link.is_none() ? robot::defaultTipLink(mdl) : linkIndex(mdl, link);
            py::gil_scoped_release release;
            std::unique_lock<std::mutex> lock;
            if (checker) lock = std::unique_lock<std::mutex>(checker->busy);
            r = plan::planToPose(mdl, c, start, li, X, def);
          }
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        } catch (const robot::ModelError& e) {
          throw py::value_error(e.what());
        }
        py::dict out;
        out["solved"] = r.solved;
        out["message"] = r.message;
        out["goal"] = r.goal;
        out["waypoints"] = stack(r.path, mdl.dof());
        out["times"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.timed.times.data(),
                                                                          static_cast<Eigen::Index>(r.timed.times.size())));
        out["trajectory"] = stack(r.timed.q, mdl.dof());
        out["duration"] = r.timed.duration;
        out["path_length"] = r.path_length;
        out["planning_time"] = r.planning_time;
        out["checked_states"] = r.checked_states;
        out["smooth"] = r.smooth;
        return out;
      },
      py::arg("model"), py::arg("start"), py::arg("goal") = py::none(), py::arg("goal_pose") = py::none(),
      py::arg("link") = py::none(), py::arg("checker") = nullptr, py::arg("planner") = "RRTConnect",
      py::arg("time_limit") = 1.0, py::arg("seed") = 0u, py::arg("resolution") = 0.01, py::arg("velocity_scale") = 1.0,
      py::arg("bodies") = py::none(), py::arg("scene") = py::none(), py::arg("base") = py::none(),
      "A collision-free joint-space path from start to goal (joint values) or to goal_pose (a Pose of `link` in "
      "the root frame, through the IK), among `checker`'s bodies, or `bodies` (dicts as CollisionChecker takes "
      "them) and a `scene` file's, placed at `base` (default: the robot alone), planned with OMPL "
      "(`planner`), shortened, smoothed and timed within the joint limits. Returns a dict: solved, message, goal, "
      "waypoints (N, dof), times (M,), trajectory (M, dof), duration, path_length, planning_time, "
      "checked_states, smooth. With RRTConnect the same seed gives the same path. Releases the GIL while planning "
      "(the checker is locked meanwhile).");
}

}  // namespace pyrobosandbox
