// Planning a batch: which scenes a machine runs (shards), the fingerprint of a scene's inputs, and which scenes a
// resumed batch may skip because an earlier run of the same inputs passed and left every output.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenes/scene_def.h"

namespace scenes {

/// The largest summary.json read back, bytes: far above any scene's (a few kB per case).
constexpr std::size_t kMaxSummaryBytes = 16u << 20;

/// One scene to run: a file, or scene text given in memory (the built-in scene).
struct SceneSource {
  std::string path;  ///< the scene file; for text, the name errors use ("<built-in>")
  std::string text;  ///< if not empty, the scene itself (then `path` only names it)
};

/// The scenes of shard k of n (1 <= k <= n): a stable choice by a hash of each file's name, so that n machines
/// given the same list share it without overlap, whatever the list's order.
std::vector<SceneSource> selectShard(const std::vector<SceneSource>& scenes, int k, int n);
/// Whether the scene file `path` is in shard k of n (1 <= k <= n): the choice selectShard makes, by a hash of
/// the file's name alone (not its folder).
bool inShard(const std::string& path, int k, int n);

/// A stable fingerprint (16 hex digits) of what a scene's results depend on: its text, its robot's URDF text
/// and the batch's tolerance override (m and rad, < 0 for none).
std::string inputsFingerprint(const std::string& scene_text, const std::string& robot_text, double tolerance);

/// What an earlier run left in a scene's folder and says of itself.
struct EarlierRun {
  bool complete = false;  ///< it passed with the same inputs, and every output this run would write is there
  nlohmann::json summary;  ///< its summary.json, parsed (null when missing or not JSON)
};

/// Looks at `folder` for an earlier run of `scene` with fingerprint `inputs`: complete when its summary names
/// the same inputs and says it passed, and the logs (joints.csv only if the scene writes it) and, when `images`,
/// every snapshot of every camera are there, and when `videos` every video, each file with the size and checksum
/// the summary gives (`outputs`).
EarlierRun findEarlierRun(const std::string& folder, const SceneDef& scene, const std::string& inputs, bool images,
                          bool videos = false);

/// A rough upper estimate of the bytes a run of `scene` with a model of `links` links and `dof` joints writes: its
/// pose and joint log rows and its snapshots (about 1.5 bytes a pixel), to refuse a runaway scene before it starts.
double estimateOutputBytes(const SceneDef& scene, std::size_t links, int dof);
/// The most bytes estimateOutputBytes may give for a scene that runs without BatchOptions::allow_large (20 GB).
inline constexpr double kMaxSceneOutputBytes = 20e9;

/// The snapshots, videos and plots an earlier run's summary.json in `folder` lists (its `snapshots`, `videos` and
/// `plots`: plain file names of a PNG or MP4 in the folder itself only), for a rerun to take away.
std::vector<std::string> earlierImageFiles(const std::string& folder);

/// A number at the top level of a summary, 0 when it holds none.
double summaryNumber(const nlohmann::json& summary, const std::string& key);

/// The cases a summary says were compared with the analytic model.
int checkedCases(const nlohmann::json& summary);

/// The largest dynamics_error of a summary's passive cases, -1 when it holds none.
double largestDynamicsError(const nlohmann::json& summary);

}  // namespace scenes
