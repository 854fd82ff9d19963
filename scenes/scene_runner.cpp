#include "scenes/scene_runner.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "robot/kinematics/kinematics.h"
#include "robot/builtin/builtin_robots.h"
#include "scenes/scene_loader.h"
#include "scenes/summary_fields.h"
#include "scenes/trajectory.h"
#include "sim/dynamics_check.h"
#include "sim/world.h"

namespace scenes {
namespace {

// the links a scene logs and prints, as model indices
std::vector<int> loggedLinks(const SceneDef& scene, const robot::Model& model) {
  std::vector<int> out;
  if (scene.output.links.empty()) {
    for (int i = 0; i < static_cast<int>(model.links().size()); ++i) out.push_back(i);
  } else {
    for (const std::string& name : scene.output.links) out.push_back(model.findLink(name));
  }
  return out;
}

// the closed-form poses a scene's robot has (a built-in robot that comes with them), and the model index of each
// of their links; no form when the robot has none or its model lacks one of the links
struct ClosedFormCheck {
  const robot::ClosedFormPoses* form = nullptr;
  std::vector<int> links;
};

ClosedFormCheck closedFormCheck(const SceneDef& scene, const robot::Model& model) {
  const robot::BuiltinRobot* builtin = robot::findBuiltinRobot(scene.robot);
  if (!builtin || !builtin->closed_form.poses) return {};
  ClosedFormCheck check;
  for (const std::string& name : builtin->closed_form.links) {
    const int i = model.findLink(name);
    if (i < 0) return {};
    check.links.push_back(i);
  }
  check.form = &builtin->closed_form;
  return check;
}

// the larger of a running maximum and a new value, where a NaN value sticks (std::max would drop it)
double maxOf(double running, double v) { return v <= running ? running : v; }

int qIndexOf(const robot::Model& model, const std::string& joint) {
  return model.joints()[static_cast<std::size_t>(model.findJoint(joint))].q_index;
}

// the joint values the motors are meant to reach, per mode; NaN for the joints of a velocity case that are
// driven at a velocity or left free
Eigen::VectorXd targetOf(const CaseDef& c, const robot::Model& model) {
  const int dof = model.dof();
  switch (c.mode) {
    case CaseMode::Set:
    case CaseMode::Drive: return c.q;
    case CaseMode::Trajectory: return c.waypoints.back().q;
    case CaseMode::Velocity: {
      Eigen::VectorXd q = c.start.size() == dof ? c.start : Eigen::VectorXd::Zero(dof);
      for (const JointCommand& h : c.holds) q[qIndexOf(model, h.joint)] = h.value;
      for (const auto* list : {&c.velocities, &c.free})
        for (const JointCommand& v : *list) q[qIndexOf(model, v.joint)] = std::numeric_limits<double>::quiet_NaN();
      return q;
    }
    case CaseMode::Passive: break;
  }
  return c.q.size() == dof ? c.q : Eigen::VectorXd::Zero(dof);
}

// whether a case takes a snapshot at `step`, besides at its end; snapshotSteps lists the same steps (a test in
// tests/scenes checks that the two agree)
bool snapshotDue(const CaseDef& c, long step, double dt) {
  if (c.snapshot_every > 0 && step % c.snapshot_every == 0) return true;
  for (double t : c.snapshot_times)
    if (std::lround(t / dt) == step) return true;
  return false;
}

// everything one case needs while it steps, sized once so that the step loop allocates nothing
struct CaseState {
  explicit CaseState(const robot::Model& m)
      : fk(m), q(m.dof()), qdot(m.dof()), q_ref(m.dof()), qdot_ref(m.dof()), qddot_ref(m.dof()) {}
  robot::KinematicsData fk;
  Eigen::VectorXd q, qdot, q_ref, qdot_ref, qddot_ref;
};

class CaseRun {
 public:
  CaseRun(const SceneDef& scene, const robot::Model& model, const CaseDef& c, PoseLog& log,
          const RunControl& control, const std::vector<int>& links, const ClosedFormCheck& closed_form)
      : scene_(scene), model_(model), c_(c), log_(log), control_(control), links_(links), closed_form_(closed_form),
        state_(model) {}

  CaseOutcome run() {
    CaseOutcome out = runSteps();
    if (control_.steps_done) control_.steps_done->fetch_add(out.steps % kStepsPerCount, std::memory_order_relaxed);
    return out;
  }

 private:
  static constexpr long kStepsPerCount = 64;

  CaseOutcome runSteps() {
    CaseOutcome out;
    out.name = c_.name;
    out.mode = c_.mode;
    out.target = targetOf(c_, model_);
    out.checked = c_.check && c_.mode != CaseMode::Passive;

    sim::WorldConfig config = worldConfigOf(scene_, control_.mesh_vertices);
    config.inertial_override = control_.inertial_override;
    if (c_.mode == CaseMode::Passive) config.joint_motors = false;
    sim::World world(model_, config);
    out.sim_warnings = world.warnings();
    out.collision_shapes = world.collisionShapes();
    for (const world::BodyDef& b : scene_.bodies) world.addRigidBody(b);
    if (c_.mode != CaseMode::Passive)  // checked against the model by prepareRun
      for (const SceneDrive& d : scene_.drives) world.setDriveProperty(driveIndex(model_, d.joint), d.drive);
    state_.fk.X_WR = scene_.X_WR;
    start(world, out.target);
    out.dynamics_tolerance = c_.dynamics_tolerance;
    out.target_tolerance = c_.target_tolerance;
    // passive cases: Bullet's joint accelerations against the model's dynamics at every step
    std::optional<sim::DynamicsCheck> dynamics;
    if (c_.mode == CaseMode::Passive) {
      dynamics.emplace(model_, config);
      dynamics->setTolerance(c_.dynamics_tolerance);
    }

    const double dt = config.timestep;
    // the video's frames, frame k at frame_steps[k] (made once, before the step loop)
    const bool video = control_.video && c_.video;
    const std::vector<long> frame_steps = video ? videoFrameSteps(c_, dt) : std::vector<long>{};
    std::size_t frame = 0;
    for (long step = 0;; ++step) {
      if (c_.mode == CaseMode::Trajectory) {
        Eigen::Ref<Eigen::VectorXd> qddot(state_.qddot_ref);
        sampleTrajectory(c_.waypoints, c_.interpolation, step * dt, state_.q_ref, state_.qdot_ref, &qddot);
        world.trackMotorTargets(state_.q_ref, state_.qdot_ref, &state_.qddot_ref);
      }
      const bool last = step == c_.steps;
      if (last || (c_.log_every > 0 && step % c_.log_every == 0)) {
        logState(world, step, step * dt, out);
        if (log_.failed()) return out;
      }
      if (control_.snapshot && (snapshotDue(c_, step, dt) || (last && c_.snapshot_at_end)))
        control_.snapshot(c_, step, world.readLinkPoses(), world.readBodyPoses());
      for (; frame < frame_steps.size() && frame_steps[frame] == step; ++frame) {
        control_.video(c_, static_cast<long>(frame), world.readLinkPoses(), world.readBodyPoses());
        if (control_.frames_done) control_.frames_done->fetch_add(1, std::memory_order_relaxed);
      }
      if (c_.mode == CaseMode::Drive && out.settle_time < 0 && settled(world, out.target))
        out.settle_time = step * dt;
      if (last) break;
      if (control_.stop && control_.stop->load(std::memory_order_relaxed)) return out;
      if (dynamics) dynamics->before(world);
      if (world.step() != sim::StepStatus::Ok) {
        out.diverged = true;
        out.divergence = world.divergence();
        out.steps = step + 1;
        if (video) control_.video(c_, -1, world.readLinkPoses(), world.readBodyPoses());  // up to the divergence
        return out;
      }
      if (dynamics) dynamics->after(world);
      out.steps = step + 1;
      // counted in blocks: workers adding to one counter every step would pass its cache line back and forth
      if (control_.steps_done && out.steps % kStepsPerCount == 0)
        control_.steps_done->fetch_add(kStepsPerCount, std::memory_order_relaxed);
      if (control_.progress && (out.steps & 255) == 0) control_.progress(out.steps);
    }
    out.final_X_WL = world.readLinkPoses();
    world.readJointState(state_.q, state_.qdot);
    out.final_q = state_.q;
    out.final_qdot = state_.qdot;
    if (video) control_.video(c_, -1, out.final_X_WL, world.readBodyPoses());
    if (out.checked) checkFinal(world, out);
    if (dynamics) {
      out.dynamics_error = dynamics->error();
      out.dynamics_steps = dynamics->steps();
      out.dynamics_first = dynamics->firstDisagreement();
      out.speed_capped = dynamics->speedCapped();
      if (!(out.dynamics_error <= out.dynamics_tolerance)) out.dynamics_links = dynamics->suspects(world);
    }
    return out;
  }

  void start(sim::World& world, const Eigen::VectorXd& target) {
    const int n = model_.dof();
    switch (c_.mode) {
      case CaseMode::Set: world.setConfiguration(c_.q); break;
      case CaseMode::Drive:
        // without a start the world's own q = 0, also where that is outside a joint's limits (as a robot's zero
        // pose may be: the motors then drive it in)
        if (c_.start.size() == n) world.setConfiguration(c_.start);
        world.setMotorTargets(c_.q);
        break;
      case CaseMode::Trajectory:
        world.setConfiguration(c_.start.size() == n ? c_.start : c_.waypoints.front().q);
        world.setMotorTargets(c_.waypoints.back().q);  // plans the motors' braking for the whole move
        break;
      case CaseMode::Passive:
        world.setConfiguration(c_.q);
        if (c_.qvel.size() == n) world.setJointVelocities(c_.qvel);
        break;
      case CaseMode::Velocity: {
        const Eigen::VectorXd q0 = c_.start.size() == n ? c_.start : Eigen::VectorXd::Zero(n);
        world.setConfiguration(q0);
        // held joints go to their positions (the driven and free ones stay at the start), then the driven and
        // free joints leave position mode
        world.setMotorTargets(target.binaryExpr(q0, [](double t, double s) { return std::isnan(t) ? s : t; }));
        for (const JointCommand& v : c_.velocities) world.setMotorVelocity(qIndexOf(model_, v.joint), v.value);
        for (const JointCommand& f : c_.free) world.releaseMotor(qIndexOf(model_, f.joint));
        break;
      }
    }
  }

  bool settled(const sim::World& world, const Eigen::VectorXd& target) {
    world.readJointState(state_.q, state_.qdot);
    // the infinity norm is 0 for a robot with no joints, where maxCoeff is undefined
    return (state_.q - target).lpNorm<Eigen::Infinity>() <= 1e-9 && state_.qdot.lpNorm<Eigen::Infinity>() <= 1e-9;
  }

  void logState(sim::World& world, long step, double time, CaseOutcome& out) {
    const std::vector<robot::Pose>& X_sim = world.readLinkPoses();
    world.readJointState(state_.q, state_.qdot);
    if (!scene_.world.fixed_base) state_.fk.X_WR = world.basePose();
    // the analytic model at the joint values the simulation has: how consistent Bullet's frames are with FK
    robot::forwardKinematics(model_, state_.q, state_.fk);
    for (int li : links_) {
      const robot::Pose& X_fk = state_.fk.X_WL[li];
      const double dp = robot::translationDistance(X_sim[li], X_fk), dr = robot::rotationDistance(X_sim[li], X_fk);
      out.consistency_error = maxOf(maxOf(out.consistency_error, dp), dr);
      log_.addPose({&scene_.name, &c_.name, step, time, &model_.links()[li].name, &X_sim[li],
                    scene_.output.analytic ? &X_fk : nullptr, dp, dr});
    }
    const std::vector<robot::Pose>& X_WB = world.readBodyPoses();
    for (size_t bi = 0; bi < X_WB.size(); ++bi) {
      body_names_.resize(X_WB.size());
      if (body_names_[bi].empty()) body_names_[bi] = "body/" + world.rigidBodies()[bi].name;
      log_.addPose({&scene_.name, &c_.name, step, time, &body_names_[bi], &X_WB[bi], nullptr, 0, 0});
    }
    if (scene_.output.contacts) logContacts(world, step, time);
    if (!scene_.output.joint_states) return;
    for (int qi = 0; qi < model_.dof(); ++qi) {
      const double target = c_.mode == CaseMode::Passive ? std::numeric_limits<double>::quiet_NaN()
                            : c_.mode == CaseMode::Trajectory ? state_.q_ref[qi]
                                                              : out.target[qi];
      // the effort of the step that led here (none at step 0)
      const double effort = step > 0 ? world.jointEffort(qi) : std::numeric_limits<double>::quiet_NaN();
      log_.addJoint(scene_.name, c_.name, step, time, model_.joints()[model_.movableJoints()[qi]].name,
                    state_.q[qi], state_.qdot[qi], target, effort);
    }
  }

  // every contact point of the last step, its sides named as in poses.csv
  void logContacts(const sim::World& world, long step, double time) {
    static const std::string kGround = "ground";
    world.readContacts(contacts_);
    const auto name = [&](const sim::ContactSide& s) -> const std::string& {
      switch (s.kind) {
        case sim::ContactSide::Kind::Link: return model_.links()[s.index].name;
        case sim::ContactSide::Kind::Body: return body_names_[s.index];
        case sim::ContactSide::Kind::Ground: break;
      }
      return kGround;
    };
    for (const sim::ContactPoint& k : contacts_)
      log_.addContact(scene_.name, c_.name, step, time, name(k.a), name(k.b), k.p_W, k.n_W, k.normal_force,
                      k.friction_force);
  }

  // the final poses against the analytic model at the target (a velocity case: at the simulated values of the
  // driven and free joints; a floating base: from its simulated pose), and for the toy arm its closed form too
  void checkFinal(const sim::World& world, CaseOutcome& out) {
    world.readJointState(state_.q, state_.qdot);
    Eigen::VectorXd& q_check = state_.q_ref;
    const bool floating = !scene_.world.fixed_base;
    if (floating) out.target_error = 0;
    for (Eigen::Index qi = 0; qi < out.target.size(); ++qi) {
      q_check[qi] = std::isnan(out.target[qi]) ? state_.q[qi] : out.target[qi];
      // a floating base stands on its joints, which carry its weight off their targets: its links are checked at
      // the simulated q, and the distance to the target has its own tolerance
      if (floating && !std::isnan(out.target[qi])) {
        out.target_error = std::max(out.target_error, std::abs(state_.q[qi] - out.target[qi]));
        q_check[qi] = state_.q[qi];
      }
    }
    if (c_.mode == CaseMode::Drive) {
      const double tolerance = floating ? c_.target_tolerance : c_.tolerance;
      for (int qi = 0; qi < model_.dof(); ++qi)
        out.joints.push_back(judgeJoint(model_, world, qi, c_.start.size() == model_.dof() ? c_.start[qi] : 0.0,
                                        out.target[qi], state_.q[qi], std::abs(state_.qdot[qi]),
                                        tolerance, static_cast<double>(out.steps) * world.config().timestep,
                                        c_.drive_time));
    }
    state_.fk.X_WR = scene_.world.fixed_base ? scene_.X_WR : world.basePose();
    robot::forwardKinematics(model_, q_check, state_.fk);
    for (int li : links_) {
      out.position_error = maxOf(out.position_error, robot::translationDistance(out.final_X_WL[li], state_.fk.X_WL[li]));
      out.rotation_error = maxOf(out.rotation_error, robot::rotationDistance(out.final_X_WL[li], state_.fk.X_WL[li]));
    }
    if (!closed_form_.form || !scene_.world.fixed_base || !scene_.X_WR.R.isIdentity(0.0) ||
        !scene_.X_WR.p.isZero(0.0))
      return;
    std::vector<robot::Pose> X_cf;
    closed_form_.form->poses(q_check, X_cf);
    for (size_t k = 0; k < closed_form_.links.size(); ++k) {
      const robot::Pose& X = out.final_X_WL[closed_form_.links[k]];
      out.position_error = maxOf(out.position_error, robot::translationDistance(X, X_cf[k]));
      out.rotation_error = maxOf(out.rotation_error, robot::rotationDistance(X, X_cf[k]));
    }
  }

  const SceneDef& scene_;
  const robot::Model& model_;
  const CaseDef& c_;
  PoseLog& log_;
  const RunControl& control_;
  const std::vector<int>& links_;
  const ClosedFormCheck& closed_form_;
  CaseState state_;
  std::vector<std::string> body_names_;
  std::vector<sim::ContactPoint> contacts_;  // the contacts of a logged step
};

}  // namespace

SceneOutcome runScene(const SceneDef& scene, const robot::Model& model, PoseLog& log, const RunControl& control) {
  SceneOutcome outcome;
  const std::vector<int> links = loggedLinks(scene, model);
  const ClosedFormCheck closed_form = closedFormCheck(scene, model);
  bool all_passed = true;
  for (const CaseDef& c : scene.cases) {
    CaseOutcome co = CaseRun(scene, model, c, log, control, links, closed_form).run();
    outcome.steps += co.steps;
    if (co.checked) {
      outcome.position_error = maxOf(outcome.position_error, co.position_error);
      outcome.rotation_error = maxOf(outcome.rotation_error, co.rotation_error);
    }
    all_passed = all_passed && co.passed(c.tolerance);
    if (outcome.cases.empty()) {
      outcome.sim_warnings = co.sim_warnings;
      outcome.collision_shapes = co.collision_shapes;
    }
    const bool stopped = co.final_X_WL.empty() && !co.diverged;
    outcome.cases.push_back(std::move(co));
    if (log.failed()) {
      outcome.log_failed = true;
      break;
    }
    if (stopped) {
      outcome.interrupted = true;
      break;
    }
  }
  outcome.passed = all_passed && !outcome.interrupted && !outcome.log_failed;
  return outcome;
}

sim::WorldConfig worldConfigOf(const SceneDef& scene, const sim::MeshVertexReader& mesh_vertices) {
  sim::WorldConfig config;
  static_cast<world::WorldSettings&>(config) = scene.world;
  config.X_WR = scene.X_WR;
  config.mesh_vertices = mesh_vertices;
  return config;
}

std::string formatFigureBlocks(const SceneDef& scene, const robot::Model& model, const SceneOutcome& outcome) {
  const std::vector<int> links = loggedLinks(scene, model);
  std::string s;
  for (const CaseOutcome& c : outcome.cases) {
    if (c.final_X_WL.empty()) continue;
    s += "Test with qpos: " + robot::formatQpos(c.target) + ".\n";
    for (int li : links)
      s += "Link " + model.links()[li].name + "'s pose is: " + robot::formatPose(c.final_X_WL[li]) + ".\n";
  }
  return s;
}

namespace {

// a number of the summary: null where it is not finite (JSON has no NaN or infinity)
nlohmann::ordered_json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

}  // namespace

std::string summaryJson(const SceneDef& scene, const SceneOutcome& outcome, const std::string& inputs,
                        const std::vector<std::string>* snapshots, const std::vector<std::string>* videos,
                        const std::vector<std::string>* plots,
                        const std::vector<std::pair<std::string, io::FileDigest>>* outputs) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["scene"] = scene.name;
  j["robot"] = scene.robot;
  j["inputs"] = inputs;
  j["robot_warnings"] = scene.robot_warnings;
  j["sim_warnings"] = outcome.sim_warnings;
  const sim::CollisionShapes& cs = outcome.collision_shapes;
  // what the motors apply besides their constraints: the model's inverse-dynamics torques, or nothing
  j["feed_forward"] = scene.world.feed_forward && scene.world.fixed_base && !(scene.world.drive == world::Drive::ComputedTorque);
  j["drive"] = (scene.world.drive == world::Drive::ComputedTorque) ? "computed_torque" : "motors";
  j["collision_shapes"] = {{"primitives", cs.primitives}, {"mesh_hulls", cs.mesh_hulls},
                           {"hull_points", cs.hull_points}, {"left_out", cs.left_out}};
  Json cases = Json::array();
  for (size_t i = 0; i < outcome.cases.size(); ++i) {
    const CaseOutcome& c = outcome.cases[i];
    const double tol = scene.cases[i].tolerance;
    Json target = Json::array();  // null for a joint driven at a velocity or left free
    for (Eigen::Index k = 0; k < c.target.size(); ++k) target.push_back(jsonNumber(c.target[k]));
    Json one;
    one["name"] = c.name;
    one["mode"] = caseModeName(c.mode);
    one["target"] = target;
    one["steps"] = c.steps;
    one["checked"] = c.checked;
    one["settle_time_s"] = c.settle_time >= 0 ? jsonNumber(c.settle_time) : Json(nullptr);
    one["position_error_m"] = jsonNumber(c.position_error);
    one["rotation_error_rad"] = jsonNumber(c.rotation_error);
    one["consistency_error"] = jsonNumber(c.consistency_error);
    if (c.mode == CaseMode::Passive) {
      one["dynamics_error"] = c.dynamics_error >= 0 ? jsonNumber(c.dynamics_error) : Json(nullptr);
      one["dynamics_steps"] = c.dynamics_steps;
      one["dynamics_tolerance"] = c.dynamics_tolerance;
      one["dynamics_links"] = c.dynamics_links;
      one["dynamics_first_disagreement"] = c.dynamics_first;
      one["speed_capped"] = c.speed_capped;
    }
    one["tolerance"] = tol;
    if (!std::isnan(c.target_error)) {
      one["target_error"] = jsonNumber(c.target_error);
      one["target_tolerance"] = c.target_tolerance;
    }
    one["diverged"] = c.diverged;
    one["divergence"] = c.diverged ? Json(c.divergence) : Json(nullptr);
    one["passed"] = c.passed(tol);
    cases.push_back(std::move(one));
  }
  j["cases"] = std::move(cases);
  j["steps"] = outcome.steps;
  j["position_error_m"] = jsonNumber(outcome.position_error);
  j["rotation_error_rad"] = jsonNumber(outcome.rotation_error);
  j["passed"] = outcome.passed;
  if (snapshots) j["snapshots"] = *snapshots;
  if (videos) j["videos"] = *videos;
  if (plots) j["plots"] = *plots;
  if (outputs) {
    Json files = Json::object();
    for (const auto& [name, d] : *outputs) files[name] = {{"bytes", d.bytes}, {"fnv1a64", io::hexDigest(d.fnv1a)}};
    j["outputs"] = std::move(files);
  }
  // what a replay of the logs draws besides the robot: the cameras, the free bodies and the ground
  putDrawnWorld(j, scene.cameras, scene.bodies, scene.world.ground);
  // names and warnings come from user files: bytes that are not UTF-8 are replaced, not refused
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace scenes
