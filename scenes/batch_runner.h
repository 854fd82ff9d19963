// Batches of scenes: run in parallel worker threads, each scene's outputs in its own folder, complete or absent.
#pragma once

#include <atomic>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "scenes/batch_plan.h"
#include "scenes/scene_runner.h"

namespace scenes {

/// How a batch runs.
struct BatchOptions {
  std::string out_dir = "out";  ///< each scene writes to out_dir/<scene name>/
  int jobs = 0;                 ///< worker threads; 0: one per core
  /// skip scenes that passed before: their summary says they passed and names the same inputs, and every file
  /// this run would write (logs, summary, snapshots) is there. A skipped scene counts as passed.
  bool resume = false;
  double tolerance = -1;        ///< if >= 0, replaces every case's tolerance (m and rad)
  const std::atomic<bool>* stop = nullptr;  ///< when set to true, workers stop within a step and write nothing more
  std::ostream* progress = nullptr;         ///< progress reports (stderr), or none
  bool progress_bar = false;                ///< a live progress line (a terminal) instead of a line per scene
  /// If set, makes the snapshot handler of a scene, given the scene, its model and its output folder.
  std::function<SnapshotFn(const SceneDef&, const robot::Model&, const std::string&)> snapshots;
  /// If set, makes the video writer of a scene (given the scene, its model and its output folder) for the cases
  /// that ask for a video (`video:`)
  std::function<VideoFn(const SceneDef&, const robot::Model&, const std::string&)> videos;
  /// If set, draws the plots of a finished scene (given the scene and its output folder) from its logs and returns
  /// the file names written (drawing::writeScenePlots), for scenes whose output.plots is on
  std::function<std::vector<std::string>(const SceneDef&, const std::string&)> plots;
  /// true: every case without a video of its own gets one with the defaults (`run --video`)
  bool video_every_case = false;
  /// Reads collision mesh vertices for every scene's world (see sim::WorldConfig::mesh_vertices); unset: mesh
  /// colliders left out.
  sim::MeshVertexReader mesh_vertices = &mesh::readMeshVertices;
  /// run scenes whose estimated output passes kMaxSceneOutputBytes (batch_plan.h) instead of refusing them
  bool allow_large = false;
};

/// How one scene of a batch ended.
enum class SceneStatus { Passed, Failed, Error, Skipped, Interrupted };

/// The spelling of a status in the summary ("PASS", "FAIL", "ERROR", "SKIPPED", "STOPPED").
const char* sceneStatusName(SceneStatus status);

/// One scene's report.
struct SceneReport {
  std::string source;            ///< the scene file (or "<built-in>")
  std::string name;              ///< the scene's name (its folder under out_dir); empty if it did not load
  SceneStatus status = SceneStatus::Error;
  std::string error;             ///< for Error: the one-line reason, naming file, line and column
  std::string note;              ///< for Skipped: why it was not run again (it passed before, outputs all there)
  int cases = 0;
  long steps = 0;
  int links_checked = 0;         ///< link poses compared with the analytic model
  double position_error = 0;     ///< m
  double rotation_error = 0;     ///< rad
  /// the largest relative mismatch of the passive cases' dynamics check (Bullet against the model), -1 if none
  double dynamics_error = -1;
  double wall_time = 0;          ///< s
  double tolerance = -1;         ///< m and rad, the cases' tolerance if they share one, else -1
  std::string figure;            ///< the Fig. 2 print, for scenes whose output asks for it
  std::vector<std::string> files;  ///< the files written
  std::vector<std::string> case_lines;  ///< one line per case: target, settling, deviation
  std::vector<std::string> warnings;    ///< the robot loader's warnings, "FILE:LINE: warning: ..."
};

/// A whole batch's report, scenes in the order given.
struct BatchReport {
  std::vector<SceneReport> scenes;
  bool interrupted = false;
  double wall_time = 0;  ///< s
  /// 0 if every scene passed (or was skipped, having passed before), 2 if a scene could not be run, 1 if one failed,
  /// 130 if the batch was stopped.
  int exitCode() const;
};

/// Runs the scenes. Bad or failing scenes fail alone; the others complete. Outputs per scene: poses.csv,
/// poses.jsonl, joints.csv (if asked for) and summary.json, written last, each to a temporary name and renamed.
BatchReport runBatch(const std::vector<SceneSource>& scenes, const BatchOptions& options);

/// The summary table: scene, cases, steps, largest sim-vs-analytic deviation, wall time, status.
std::string formatSummaryTable(const BatchReport& report);

}  // namespace scenes
