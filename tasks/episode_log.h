// The logs of a task episode, written like a scene case's: poses.csv and poses.jsonl (every link and body),
// joints.csv and contacts.csv, then summary.json with the outcome and what a replay draws, so that
// `robosandbox replay` and `robosandbox view` show the episode.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "sim/world.h"
#include "world/camera_def.h"
#include "tasks/task_registry.h"

namespace scenes {
class LogFiles;
class PoseLog;
}  // namespace scenes

namespace tasks {

/// The case name an episode's logs give their rows.
inline constexpr const char* kEpisodeCase = "episode";

/// The camera an episode's summary names for replay: in front of the robot and to its right, looking at the
/// workspace in front of it (640 x 480, 45 degrees).
world::CameraDef episodeCamera();

/// Writes one episode's logs into `folder` (created if missing). The files are temporary until finish(); an
/// episode that throws or is dropped before then leaves none.
class EpisodeLog {
 public:
  /// `robot` is the robot as summary.json names it (its URDF path), `every` the steps between logged states
  /// (>= 1). @throws io::OutputError naming a file that cannot be opened.
  EpisodeLog(const std::string& folder, const std::string& task, unsigned seed, const std::string& robot,
             int every);
  /// Drops the files of a log not finished.
  ~EpisodeLog();
  EpisodeLog(const EpisodeLog&) = delete;
  EpisodeLog& operator=(const EpisodeLog&) = delete;

  /// Logs the world's state after `step` steps when `step` is a multiple of `every` (0: the start); `targets`
  /// are the joints' motor targets (dof values).
  void record(sim::World& world, long step, const Eigen::VectorXd& targets);
  /// Logs the world's last state, after `steps` steps, if it was not, and keeps what summary.json lists of the
  /// world (its bodies and ground). Called once, before the world goes.
  void end(sim::World& world, long steps, const Eigen::VectorXd& targets);
  /// Puts the files in place and writes summary.json with `outcome`.
  /// @throws io::OutputError for a file that could not be written.
  void finish(const EpisodeOutcome& outcome);

 private:
  void log(sim::World& world, long step, const Eigen::VectorXd& targets);
  std::string folder_, task_, robot_;
  unsigned seed_;
  int every_;
  long last_ = -1, steps_ = 0;  // the last step logged; the steps of the episode
  std::vector<world::BodyDef> bodies_;
  world::GroundDef ground_;
  std::unique_ptr<scenes::LogFiles> files_;
  std::unique_ptr<scenes::PoseLog> log_;
  std::vector<std::string> body_names_;  // "body/NAME", as poses.csv names free bodies
  std::vector<sim::ContactPoint> contacts_;
};

}  // namespace tasks
