// robosandbox plan [--robot R] [--scene S.yaml] (--goal-qpos Q | --goal-pose P [--link L]) [--start-qpos Q]
// [--planner NAME] [--time-limit S] [--seed N] [--resolution R] [-o PLAN.yaml] [--json]
// A collision-free, timed joint-space path among a scene's bodies (plan::planMotion), written as a scene whose
// trajectory case `robosandbox run` executes.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "plan/motion_planner.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/urdf/srdf_reader.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_writer.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/scene_robot.h"

namespace tools {
namespace {

nlohmann::json rows(const std::vector<Eigen::VectorXd>& qs) {
  nlohmann::json a = nlohmann::json::array();
  for (const Eigen::VectorXd& q : qs) a.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  return a;
}

}  // namespace

CommandAction addPlanCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string scene, start, goal_qpos, goal_pose, link, out, srdf;
    plan::PlanDef def;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan a collision-free, timed joint-space path among a scene's bodies (OMPL), written as a scene");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file (default: the scene's robot)");
  cmd->add_option("--scene", o->scene, "A scene file: its bodies are the obstacles, its base places the robot");
  auto* goal_q = cmd->add_option("--goal-qpos", o->goal_qpos, "The goal configuration (rad or m; pi expressions)");
  auto* goal_p = cmd->add_option("--goal-pose", o->goal_pose,
                                 "The goal pose X,Y,Z,QW,QX,QY,QZ of --link in the robot's root frame, reached "
                                 "through the inverse kinematics");
  goal_q->excludes(goal_p);
  cmd->add_option("--link", o->link, "With --goal-pose: the link (default end_effector, else the deepest link)")
      ->needs(goal_p);
  cmd->add_option("--start-qpos", o->start, "The start configuration (default 0)");
  cmd->add_option("--planner", o->def.planner, "OMPL's planner: RRTConnect, RRT, RRTstar, PRM, LazyPRM, EST, "
                                               "KPIECE1, BKPIECE1 or SBL")
      ->capture_default_str();
  cmd->add_option("--time-limit", o->def.time_limit, "Seconds of planning before giving up")->capture_default_str();
  cmd->add_option("--seed", o->def.seed, "Of the sampling: the same inputs give the same path")->capture_default_str();
  cmd->add_option("--resolution", o->def.resolution,
                  "rad or m: states along each segment are checked at most this far apart")
      ->capture_default_str();
  cmd->add_option("--velocity-scale", o->def.velocity_scale, "Of the URDF velocity limits, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--srdf", o->srdf, "A MoveIt SRDF whose collision pairs are left out (default: beside the URDF)");
  cmd->add_option("-o,--out", o->out, "Write the plan as a scene file with one trajectory case");
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o, cmd] {
    if (o->goal_qpos.empty() && o->goal_pose.empty()) throw UsageError("plan: give --goal-qpos Q or --goal-pose P");
    SceneRobot loaded = loadSceneRobot(o->scene, o->robot, cmd->get_option("--robot")->count() > 0);
    const scenes::SceneDef& scene = loaded.scene;
    const std::unique_ptr<robot::Model>& model = loaded.model;
    for (const std::string& w : scene.robot_warnings) std::cerr << "warning: " << w << "\n";
    const Eigen::VectorXd start =
        o->start.empty() ? Eigen::VectorXd::Zero(model->dof()) : parseQpos(o->start, *model);
    sim::CollisionCheckDef check;
    check.X_WR = scene.X_WR;
    check.bodies = scene.bodies;
    check.sample_pairs = 10000;
    check.disabled = srdfPairs(o->srdf, scene, *model, nullptr);
    sim::CollisionChecker checker(*model, check);
    for (const std::string& w : checker.warnings()) std::cerr << "warning: " << w << "\n";
    plan::PlanResult r;
    try {
      if (!o->goal_qpos.empty()) {
        const Eigen::VectorXd goal = parseQpos(o->goal_qpos, *model);
        r = plan::planMotion(*model, checker, start, goal, o->def);
      } else {
        const Eigen::VectorXd v = parseValueList(o->goal_pose, "--goal-pose");
        if (v.size() != 7 || !v.allFinite()) throw UsageError("--goal-pose: expected 7 finite values X,Y,Z,QW,QX,QY,QZ");
        const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
        if (!(quat.norm() > 1e-12)) throw UsageError("--goal-pose: the quaternion is zero");
        robot::Pose X;
        X.p = v.head<3>();
        X.R = quat.normalized().toRotationMatrix();
        r = plan::planToPose(*model, checker, start, parseLink(*model, o->link, "--link"), X, o->def);
      }
    } catch (const std::invalid_argument& e) {  // "field: ..." of PlanDef, named as its option
      std::string what = e.what();
      const std::size_t colon = what.find(':');
      std::replace(what.begin(), what.begin() + static_cast<std::ptrdiff_t>(colon == std::string::npos ? 0 : colon), '_', '-');
      throw UsageError("--" + what);
    }
    if (r.solved && !o->out.empty()) {
      scenes::SceneDef written = scene;
      written.name = "plan";
      written.cases.clear();
      written.output.contacts = true;  // a run of the plan shows that it touches nothing
      written.output.joint_states = true;
      scenes::CaseDef c;
      c.name = "plan";
      c.mode = scenes::CaseMode::Trajectory;
      c.interpolation = scenes::Interpolation::Linear;
      for (std::size_t k = 0; k < r.timed.q.size(); ++k) {
        scenes::Waypoint wp;
        wp.time = r.timed.times[k];
        wp.q = r.timed.q[k];
        c.waypoints.push_back(wp);
      }
      // the motion and half a second to settle, logged at 20 Hz
      const double steps = std::ceil((r.timed.duration + 0.5) / scene.world.timestep);
      if (!(steps <= 1e9)) throw UsageError("-o: the plan's " + robot::formatShort(r.timed.duration) + " s are more "
                                            "than a scene case's 10^9 steps");
      c.steps = static_cast<int>(steps);
      c.log_every = std::max(1, static_cast<int>(std::lround(0.05 / scene.world.timestep)));
      c.length_given = true;
      written.cases.push_back(c);
      io::writeFileAtomically(o->out, scenes::sceneYaml(written));
    }
    if (o->json) {
      nlohmann::json j = {{"solved", r.solved}, {"message", r.message}, {"planner", o->def.planner},
                          {"robot", model->name()}, {"seed", o->def.seed}, {"resolution", o->def.resolution},
                          {"planning_time_s", r.planning_time}, {"checked_states", r.checked_states},
                          {"planner_states", r.planner_states}};
      if (r.solved) {
        j["goal"] = std::vector<double>(r.goal.data(), r.goal.data() + r.goal.size());
        j["waypoints"] = rows(r.path);
        j["path_length"] = r.path_length;
        j["duration_s"] = r.timed.duration;
        j["smooth"] = r.smooth;
        j["times"] = r.timed.times;
        j["trajectory"] = rows(r.timed.q);
        j["peak_velocity_ratio"] = r.timed.peak_velocity_ratio;
        j["peak_acceleration_ratio"] = r.timed.peak_acceleration_ratio;
      }
      if (r.solved && !o->out.empty()) j["written"] = o->out;
      std::cout << j.dump(2) << "\n";
    } else if (r.solved) {
      std::cout << "Planned " << model->name() << " from " << robot::formatQpos(start) << " to "
                << robot::formatQpos(r.goal) << " with " << o->def.planner << " in "
                << robot::formatShort(r.planning_time) << " s: " << r.planner_states << " states shortened to "
                << r.path.size() << ", path length " << robot::formatShort(r.path_length) << ", timed over "
                << robot::formatShort(r.timed.duration) << " s (" << (r.smooth ? "cubic" : "straight segments")
                << "); " << r.checked_states << " states checked, at most " << robot::formatShort(o->def.resolution)
                << " apart\n";
      if (!o->out.empty())
        std::cout << "wrote " << o->out << " (trajectory case 'plan', " << r.timed.q.size() << " waypoints)\n";
    } else {
      std::cout << "No plan for " << model->name() << ": " << r.message << "\n";
    }
    return r.solved ? 0 : 1;
  };
}

}  // namespace tools
