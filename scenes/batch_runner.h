// Batches of scenes: run in parallel worker threads, each scene's outputs in its own folder, complete or absent.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "scenes/batch_plan.h"
#include "scenes/batch_sources.h"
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

/// A batch's exit code: 130 if it was stopped, else 2 if a scene could not be run, 1 if one failed, 0 otherwise.
int batchExitCode(bool interrupted, long errors, long failures);

/// A whole batch's report, scenes in the order given.
struct BatchReport {
  std::vector<SceneReport> scenes;
  bool interrupted = false;
  double wall_time = 0;  ///< s
  /// batchExitCode of its scenes: an interrupted scene counts as failed, a skipped one (passed before) as passed.
  int exitCode() const;
};

/// A whole batch's reports, scenes in the order given, kept on disk (a RecordSpool) rather than in memory.
class BatchResults {
 public:
  /// No results yet; the store on disk is made at once. @throws io::OutputError.
  BatchResults();
  BatchResults(BatchResults&&) noexcept;
  BatchResults& operator=(BatchResults&&) noexcept;
  ~BatchResults();
  /// Records scene i's report (each scene once, from any thread).
  void put(std::size_t i, const SceneReport& report);
  /// One more than the highest scene recorded: the batch's number of scenes once it has run.
  std::size_t size() const;
  /// Scene i's report, read back.
  SceneReport at(std::size_t i) const;
  /// Calls `f` with every scene's report in order, one at a time.
  void forEach(const std::function<void(const SceneReport&)>& f) const;
  /// As BatchReport::exitCode.
  int exitCode() const;

  bool interrupted = false;
  double wall_time = 0;  ///< s

 private:
  struct Store;  // the reports on disk and the counts of errors and failures
  std::unique_ptr<Store> store_;
};

/// Runs the scenes. Bad or failing scenes fail alone; the others complete. Outputs per scene: poses.csv,
/// poses.jsonl, joints.csv (if asked for) and summary.json, written last, each to a temporary name and renamed.
/// Each worker loads a scene just before it runs it, and its report goes to disk once it is done, so that memory
/// does not grow with the number of scenes. Scenes take their names in the order given (the first keeps a name
/// used twice), and the ones that cannot run are announced in that order.
BatchResults runBatch(const SceneList& scenes, const BatchOptions& options);

/// runBatch for scenes given in memory, the reports gathered into one BatchReport.
BatchReport runBatch(const std::vector<SceneSource>& scenes, const BatchOptions& options);

/// The summary table: scene, cases, steps, largest sim-vs-analytic deviation, wall time, status.
std::string formatSummaryTable(const BatchReport& report);
/// The same table of a batch's results, written to `out` a line at a time.
void writeSummaryTable(const BatchResults& results, std::ostream& out);

}  // namespace scenes
