// Runs one scene: every case in a fresh Bullet world, logged and checked against the analytic model.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "io/checksum.h"
#include "robot/model/model.h"
#include "scenes/drive_expectation.h"
#include "scenes/pose_log.h"
#include "scenes/scene_def.h"
#include "scenes/snapshots.h"
#include "sim/world.h"

namespace scenes {

/// The outcome of one case.
struct CaseOutcome {
  std::string name;
  CaseMode mode = CaseMode::Drive;
  /// the configuration checked against: set/drive q, a trajectory's last waypoint, a velocity case's held
  /// positions (NaN for its driven and free joints, which are checked at their simulated values)
  Eigen::VectorXd target;
  long steps = 0;                ///< steps simulated
  bool checked = false;          ///< compared with the analytic model at the end
  bool diverged = false;         ///< the simulation produced a non-finite state and stopped
  std::string divergence;        ///< when diverged: what went non-finite first and when (sim::World::divergence)
  double settle_time = -1;       ///< s until every joint was within 1e-9 of target and at rest; -1 if never
  double position_error = 0;     ///< m: largest final distance between a simulated and an analytic link frame
  double rotation_error = 0;     ///< rad: likewise for orientations
  double consistency_error = 0;  ///< m or rad: largest Bullet-vs-FK(simulated q) difference over logged steps
  /// A checked case of a floating base: the largest final distance of a joint from its target, rad or m (its links
  /// are checked at the simulated q); NaN otherwise
  double target_error = std::numeric_limits<double>::quiet_NaN();
  double target_tolerance = 0.01;  ///< the case's target_tolerance (floating bases)
  /// Passive cases: the largest relative mismatch, over the steps compared, between the joint accelerations Bullet
  /// applied ((qd[k+1] - qd[k]) / dt) and the model's forward dynamics at (q[k], qd[k]); -1 when not compared (a
  /// floating base, or no step free of contacts and joint limits)
  double dynamics_error = -1;
  long dynamics_steps = 0;       ///< the steps compared: those without contacts and with every joint inside its limits
  double dynamics_tolerance = 1e-6;  ///< the case's dynamics_tolerance
  /// when the dynamics check fails: the links (with inertials) of the bodies that Bullet holds with other mass
  /// properties than the URDF's inertials combine to
  std::vector<std::string> dynamics_links;
  /// where the dynamics check first disagreed: step, time and joint (sim::DynamicsCheck::firstDisagreement)
  std::string dynamics_first;
  /// the joints that reached Bullet's joint speed cap, and at which step (sim::DynamicsCheck::speedCapped)
  std::vector<std::string> speed_capped;
  std::vector<robot::Pose> final_X_WL;  ///< every link's final pose, Model::links() order
  Eigen::VectorXd final_q;     ///< the final joint positions, rad or m (empty if the case did not end)
  Eigen::VectorXd final_qdot;  ///< the final joint velocities, rad/s or m/s (likewise)
  /// A checked drive case: every joint against its target, within the case's tolerance (a floating base's:
  /// within its target_tolerance), with the likeliest reason for each that did not settle
  std::vector<JointVerdict> joints;
  std::vector<std::string> sim_warnings;  ///< what the simulation could not take as given (sim::World::warnings)
  sim::CollisionShapes collision_shapes;  ///< what the robot's collision geometry became
  /// True if the case ran to the end without diverging and, if checked, within its tolerance.
  bool passed(double tolerance) const {
    return !diverged && (!checked || (position_error <= tolerance && rotation_error <= tolerance)) &&
           dynamics_error <= dynamics_tolerance && !(target_error > target_tolerance);
  }
};

/// The outcome of a whole scene.
struct SceneOutcome {
  std::vector<CaseOutcome> cases;
  long steps = 0;                ///< steps simulated over all cases
  double position_error = 0;     ///< m, largest over checked cases
  double rotation_error = 0;     ///< rad, likewise
  std::vector<std::string> sim_warnings;  ///< the first case's simulation warnings (every case's world is alike)
  sim::CollisionShapes collision_shapes;  ///< the first case's collision geometry, likewise
  bool interrupted = false;      ///< a stop was requested before the scene finished
  bool log_failed = false;       ///< the log's sink failed (a full disk, say), so the run stopped there
  bool passed = false;           ///< every case passed and the scene was not interrupted
};

/// The simulated world of `scene`: its world section with the robot placed at scene.X_WR, collision meshes read
/// through `mesh_vertices` (unset: left out, with a warning), and sim's defaults for the rest (a solver iteration
/// count of 0 is the robot's default, sim::defaultSolverIterations).
sim::WorldConfig worldConfigOf(const SceneDef& scene,
                               const sim::MeshVertexReader& mesh_vertices = &mesh::readMeshVertices);

/// What a scene run is given besides the scene: where to stop and count, and what to do with snapshots.
struct RunControl {
  const std::atomic<bool>* stop = nullptr;  ///< checked every step: when true, the run returns interrupted
  std::atomic<long>* steps_done = nullptr;  ///< if set, increased as steps are taken, in blocks of 64 (for progress)
  std::atomic<long>* frames_done = nullptr;  ///< if set, increased by one for every video frame taken
  /// if set, called every 256 steps of a case with the steps taken in it so far (a terminal's progress line)
  std::function<void(long steps)> progress;
  SnapshotFn snapshot;                      ///< if set, called for every snapshot the cases ask for
  VideoFn video;                            ///< if set, called for every video frame the cases ask for
  /// reads collision mesh vertices, each mesh simulated as its convex hull (sim::WorldConfig); unset: left out
  sim::MeshVertexReader mesh_vertices = &mesh::readMeshVertices;
  /// for testing the dynamics check: one link's inertial handed to Bullet instead of the model's
  sim::WorldConfig::InertialOverride inertial_override;
};

/// Runs every case of `scene` on `model` (both made ready by prepareRun, batch_loading.h), appending the logs the
/// scene's output section asks for to `log`. The toy arm is also checked against its closed-form T(q). A log whose
/// sink fails stops the run at its next logged step (SceneOutcome::log_failed).
/// @throws sim::SimError or robot::ModelError for a world the scene cannot build (bad bodies, bad world values).
SceneOutcome runScene(const SceneDef& scene, const robot::Model& model, PoseLog& log, const RunControl& control = {});

/// The homework's Fig. 2 print of a scene: per case, "Test with qpos: [..]." then one
/// "Link NAME's pose is: Pose(..)." line per logged link (output.links, or every link).
std::string formatFigureBlocks(const SceneDef& scene, const robot::Model& model, const SceneOutcome& outcome);

/// The scene's summary as JSON: scene, robot, a fingerprint of its inputs (`inputs`, for resuming), cases with
/// their mode, target, steps, checks and errors, and the verdict. Holds no timings, so the same scene gives the
/// same bytes on every run.
/// `snapshots`, if given, lists the snapshot files written (key `snapshots`), `videos` the videos (key `videos`),
/// `plots` the plots (key `plots`), which a rerun removes first; `outputs` the size and checksum of every file
/// written before the summary (key `outputs`: name -> {bytes, fnv1a64}), which --resume checks.
std::string summaryJson(const SceneDef& scene, const SceneOutcome& outcome, const std::string& inputs,
                        const std::vector<std::string>* snapshots = nullptr,
                        const std::vector<std::string>* videos = nullptr,
                        const std::vector<std::string>* plots = nullptr,
                        const std::vector<std::pair<std::string, io::FileDigest>>* outputs = nullptr);

}  // namespace scenes
