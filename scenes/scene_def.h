// A scene as plain data: the robot, the world, free bodies, cases, cameras and what to write. Read from YAML by
// the scene loader (scenes/README.md documents the schema), checked once against the robot, then run.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/math/pose.h"
#include "world/body_def.h"
#include "world/camera_def.h"
#include "world/drive_property.h"
#include "world/world_settings.h"

namespace scenes {

/// Where a value came from in its scene file, for error messages; line and column are 1-based, 0 if unknown.
struct SourceMark {
  int line = 0;
  int column = 0;
};

/// How a case moves the robot.
enum class CaseMode {
  Set,         ///< the configuration set kinematically (SAPIEN's set_qpos), then stepped with the motors holding
  Drive,       ///< the motors drive the joints from the start configuration to `q` under gravity
  Trajectory,  ///< the motors track timed waypoints, interpolated linearly or by cubic Hermite splines
  Passive,     ///< no motors: the robot moves under gravity from `q` with velocity `qvel`
  Velocity,    ///< named joints driven at velocities (wheels), others held at positions or left free
};

/// The spelling of a case mode in scene files ("set", "drive", "trajectory", "passive", "velocity").
const char* caseModeName(CaseMode mode);

/// How trajectory waypoints are joined.
enum class Interpolation { Linear, Cubic };

/// The spelling of an interpolation in scene files ("linear", "cubic").
const char* interpolationName(Interpolation interpolation);

/// One waypoint of a trajectory: joint values q (rad or m, the model's q order) at time `time` (s).
struct Waypoint {
  double time = 0.0;
  Eigen::VectorXd q;
  SourceMark mark;
  SourceMark time_mark;                   ///< where its time was written
  std::vector<SourceMark> q_value_marks;  ///< where each value of q was written (empty if unknown)
};

/// A joint named in a velocity case, with its value and where it was written.
struct JointCommand {
  std::string joint;  ///< a movable joint of the robot
  double value = 0;   ///< rad or m (held joints), rad/s or m/s (driven ones); unused for free joints
  SourceMark mark;    ///< where the joint's name was written
  SourceMark value_mark;  ///< where its value was written
};

/// One experiment of a scene, run in a fresh world.
/// A case's video: one frame per 1/fps s of simulated time, from one camera of the scene.
struct VideoRequest {
  std::string camera;  ///< the scene camera's name; empty: the scene's first camera (or the default one)
  int fps = 30;        ///< frames per second of simulated time, 1 to 240 and at most one per step
  SourceMark mark;     ///< where `video` was written (none for `run --video`)
};

struct CaseDef {
  std::string name;
  CaseMode mode = CaseMode::Drive;
  Eigen::VectorXd q;                  ///< Set and Drive: the target; Passive: the initial configuration
  Eigen::VectorXd qvel;               ///< Passive: initial joint velocities (empty: zero)
  Eigen::VectorXd start;              ///< Drive, Trajectory, Velocity: where the robot starts (empty: q = 0)
  std::vector<Waypoint> waypoints;    ///< Trajectory, times strictly increasing
  std::vector<JointCommand> velocities;  ///< Velocity: joints whose motors drive these velocities
  std::vector<JointCommand> holds;       ///< Velocity: joints held at these positions (the unnamed hold `start`)
  std::vector<JointCommand> free;        ///< Velocity: joints whose motors are released
  Interpolation interpolation = Interpolation::Cubic;
  int steps = 480;                    ///< steps simulated (duration / timestep if the file gives a duration)
  /// whether the file gave `steps` or `duration`; a drive case that gives neither lasts as long as its joints
  /// need (scenes::defaultDriveSteps, filled in by scenes::prepareRun), at least 2 s
  bool length_given = false;
  /// The length of a case that gives none, s (a trajectory's: until its last waypoint; a drive's: at least this)
  static constexpr double kDefaultDuration = 2.0;
  /// Drive: how long the joints need to reach q and settle, s (scenes::driveTime, filled in by prepareRun)
  double drive_time = 0;
  int log_every = 0;                  ///< log every N steps (0: only the final state)
  double tolerance = 1e-6;            ///< m and rad: the largest sim-vs-analytic deviation that passes
  /// A floating base's case (checked at the simulated q, as its joints carry the load of standing): the largest
  /// distance of a joint from its target that passes, rad or m (`target_tolerance`)
  double target_tolerance = kFloatingTargetTolerance;
  /// The default target_tolerance: a standing quadruped's joints settle within 1e-4 rad of their targets
  static constexpr double kFloatingTargetTolerance = 0.01;
  /// Passive: the largest relative mismatch between Bullet's joint accelerations and the model's forward
  /// dynamics that passes (`dynamics_tolerance`)
  double dynamics_tolerance = 1e-6;
  bool check = true;                  ///< compare the final state with the analytic model (Passive: off)
  std::vector<double> snapshot_times; ///< s, images taken at these times
  int snapshot_every = 0;             ///< images every N steps (0: none)
  bool snapshot_at_end = false;       ///< an image of the final state
  std::optional<VideoRequest> video;  ///< a video of the case (`video:`), CASE_CAMERA.mp4
  SourceMark mark;                    ///< the case's entry in the file
  SourceMark q_mark;                  ///< where q (or the waypoints) was written
  std::vector<SourceMark> q_value_marks;      ///< Set, Drive, Passive: where each value of q was written
  SourceMark start_mark;                      ///< where `start` was written
  std::vector<SourceMark> start_value_marks;  ///< where each value of `start` was written
  SourceMark qvel_mark;                       ///< where `qvel` was written
  std::vector<SourceMark> qvel_value_marks;   ///< where each value of `qvel` was written
};

/// The most cameras a scene may have: every snapshot step renders each of them.
inline constexpr int kMaxSceneCameras = 32;
/// The most pixels one snapshot step may render over all cameras (16.8 M, a 4096 x 4096 image), so that a step
/// stays well under a second and a few hundred MB.
inline constexpr long kMaxSnapshotPixels = 4096L * 4096L;

/// What a scene writes.
struct OutputDef {
  std::vector<std::string> links;  ///< links logged (empty: every link of the model)
  bool joint_states = true;        ///< joint positions and velocities in their own file
  bool contacts = false;           ///< every contact point of every logged step in contacts.csv
  bool analytic = true;            ///< the analytic pose and the deviation beside each simulated one
  bool images = true;              ///< snapshots, when a renderer is available and the cases ask for them
  bool print_poses = false;        ///< print each case's final poses as Fig. 2 does
  bool plots = true;               ///< CASE_deviation.png and CASE_joints.png per case, when a plotter is available
  /// the GL snapshots and videos are drawn through: "auto" (the command's --gl), "osmesa" or "egl"
  std::string gl = "auto";
  std::vector<SourceMark> link_marks;  ///< where each name of `links` was written
};

/// A joint's drive property given in the scene (`robot.drives`), applied to every case's world.
struct SceneDrive {
  std::string joint;           ///< a joint of q
  world::DriveProperty drive;
  SourceMark mark;             ///< where the joint's name was written
};

/// A whole scene.
struct SceneDef {
  std::string name;                 ///< defaults to the file's stem
  std::string source;               ///< the file it came from (or "<built-in>")
  std::string robot = "toy_arm";    ///< a built-in robot name or a URDF path, resolved against the scene's folder
  /// `robot.package_path`: folders where the robot's package:// names are looked up first (absolute)
  std::vector<std::string> package_paths;
  bool strict = false;              ///< `robot.strict`: every warning of the URDF loader is an error
  /// the URDF loader's warnings, "FILE:LINE: warning: ...", filled when the robot is loaded
  std::vector<std::string> robot_warnings;
  robot::Pose X_WR;                 ///< the root link in the world (a floating base's initial pose)
  /// `base: auto`: runBatch lifts X_WR so that the robot's lowest collision point at q = 0 touches the ground
  bool base_auto = false;
  /// `world:` and the robot's `fixed_base` and `friction`: gravity, timestep, solver iterations (0 until
  /// scenes::prepareRun fills in the robot's default), ground plane, drive; fixed or floating base
  world::WorldSettings world;
  std::vector<world::BodyDef> bodies;      ///< free rigid bodies
  std::vector<SceneDrive> drives;          ///< `robot.drives`: joints with a spring-damper drive
  std::vector<CaseDef> cases;
  std::vector<world::CameraDef> cameras;
  OutputDef output;
  SourceMark robot_mark;
  SourceMark fixed_base_mark;       ///< where `fixed_base` was written
};

}  // namespace scenes
