#include "scenes/batch_plan.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "io/bounded_read.h"
#include "io/checksum.h"
#include "scenes/snapshots.h"

namespace scenes {
namespace {

namespace fs = std::filesystem;

// the largest summary.json read back; a real one is a few kB

bool fileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// a summary.json read back: null when it is missing or not a JSON object (a damaged file, or not one of ours)
nlohmann::json readSummary(const std::string& path) {
  try {
    nlohmann::json j = nlohmann::json::parse(io::readBoundedFile(path, kMaxSummaryBytes, "summary"), nullptr, false);
    return j.is_discarded() || !j.is_object() ? nlohmann::json() : j;
  } catch (const io::ReadError&) {
    return nlohmann::json();
  }
}

}  // namespace

bool inShard(const std::string& path, int k, int n) {
  return io::fnv1a64(fs::path(path).filename().string()) % static_cast<std::uint64_t>(n) ==
         static_cast<std::uint64_t>(k - 1);
}

std::vector<SceneSource> selectShard(const std::vector<SceneSource>& scenes, int k, int n) {
  std::vector<SceneSource> out;
  for (const SceneSource& s : scenes)
    if (inShard(s.path, k, n)) out.push_back(s);
  return out;
}

std::string inputsFingerprint(const std::string& scene_text, const std::string& robot_text, double tolerance) {
  char tol[32];
  std::snprintf(tol, sizeof tol, "%.17g", tolerance);
  // a stable fingerprint of the scene's inputs
  return io::hexDigest(io::fnv1a64(tol, io::fnv1a64(robot_text, io::fnv1a64(scene_text))));
}

EarlierRun findEarlierRun(const std::string& folder, const SceneDef& scene, const std::string& inputs, bool images,
                          bool videos) {
  EarlierRun run;
  if (!fileExists(folder + "/summary.json")) return run;
  run.summary = readSummary(folder + "/summary.json");
  const nlohmann::json& j = run.summary;
  if (j.is_null() || j.value("inputs", "") != inputs || j.value("passed", false) != true) return run;
  // every file the scene writes is listed in the summary's outputs with its size and checksum, and is intact:
  // a summary whose outputs were emptied (or one of an older run, which lists none) vouches for nothing
  std::vector<std::string> required = {"poses.csv", "poses.jsonl"};
  if (scene.output.joint_states) required.push_back("joints.csv");
  if (scene.output.contacts) required.push_back("contacts.csv");
  // images only when this run draws them: without a renderer a missing snapshot is no reason to run again
  if (images)
    for (const std::string& file : snapshotFileNames(scene)) required.push_back(file);
  if (videos)
    for (const std::string& file : videoFileNames(scene)) required.push_back(file);
  if (!j.contains("outputs") || !j["outputs"].is_object()) return run;
  const nlohmann::json& outputs = j["outputs"];
  const auto intact = [&folder](const std::string& name, const nlohmann::json& d) {
    if (name.empty() || name.find('/') != std::string::npos || !d.is_object()) return false;
    const std::optional<io::FileDigest> now = io::digestFile(folder + "/" + name);
    return now && d.contains("bytes") && d["bytes"].is_number_unsigned() &&
           d["bytes"].get<std::uint64_t>() == now->bytes && d.value("fnv1a64", "") == io::hexDigest(now->fnv1a);
  };
  for (const std::string& name : required)
    if (!outputs.contains(name) || !intact(name, outputs[name])) return run;
  const auto listed = [&j](const char* key, const std::string& name) {
    return j.contains(key) && j[key].is_array() && std::find(j[key].begin(), j[key].end(), name) != j[key].end();
  };
  for (const auto& [name, d] : outputs.items()) {
    if ((!images && listed("snapshots", name)) || (!videos && listed("videos", name))) continue;
    if (!intact(name, d)) return run;
  }
  if (j.contains("plots") && j["plots"].is_array())  // the plots it drew
    for (const nlohmann::json& file : j["plots"])
      if (!file.is_string() || !fileExists(folder + "/" + file.get<std::string>())) return run;
  run.complete = true;
  return run;
}

double estimateOutputBytes(const SceneDef& scene, std::size_t links, int dof) {
  const double logged_links =
      static_cast<double>(scene.output.links.empty() ? links : scene.output.links.size()) + scene.bodies.size();
  // a pose row in poses.csv and poses.jsonl together, with the analytic pose: about 900 bytes; without, 500
  const double pose_row = scene.output.analytic ? 900.0 : 500.0, joint_row = 150.0;
  double pixels = 0;
  for (const world::CameraDef& c : scene.cameras) pixels += static_cast<double>(c.width) * c.height;
  double bytes = 0;
  for (const CaseDef& c : scene.cases) {
    const double rows = c.log_every > 0 ? static_cast<double>(c.steps) / c.log_every + 2 : 1;
    bytes += rows * (logged_links * pose_row + (scene.output.joint_states ? dof * joint_row : 0.0));
    if (scene.output.images) bytes += static_cast<double>(snapshotSteps(c, scene.world.timestep).size()) * pixels * 1.5;
  }
  return bytes;
}

std::vector<std::string> earlierImageFiles(const std::string& folder) {
  std::vector<std::string> out;
  const std::string path = folder + "/summary.json";
  if (!fileExists(path)) return out;
  const nlohmann::json summary = readSummary(path);
  if (!summary.is_object()) return out;
  for (const auto& [key, extension] :
       {std::pair{"snapshots", ".png"}, std::pair{"videos", ".mp4"}, std::pair{"plots", ".png"}}) {
    if (!summary.contains(key) || !summary[key].is_array()) continue;
    for (const nlohmann::json& name : summary[key]) {
      if (!name.is_string()) continue;
      const std::string file = name.get<std::string>();
      // only a PNG or MP4 in the folder itself: a summary is data, never a licence to delete elsewhere
      if (file.empty() || file.find('/') != std::string::npos || file == "." || file == ".." || file.size() < 5 ||
          file.compare(file.size() - 4, 4, extension) != 0)
        continue;
      out.push_back(file);
    }
  }
  return out;
}

double summaryNumber(const nlohmann::json& summary, const std::string& key) {
  if (!summary.is_object()) return 0.0;
  const auto it = summary.find(key);
  return it != summary.end() && it->is_number() ? it->get<double>() : 0.0;
}

namespace {

// calls f on every case object of a summary
template <typename F>
void forEachCase(const nlohmann::json& summary, F f) {
  if (summary.is_object() && summary.contains("cases") && summary["cases"].is_array())
    for (const nlohmann::json& c : summary["cases"])
      if (c.is_object()) f(c);
}

}  // namespace

int checkedCases(const nlohmann::json& summary) {
  int n = 0;
  forEachCase(summary, [&](const nlohmann::json& c) { n += c.value("checked", false); });
  return n;
}

double largestDynamicsError(const nlohmann::json& summary) {
  double largest = -1;
  forEachCase(summary, [&](const nlohmann::json& c) {
    if (c.contains("dynamics_error") && c["dynamics_error"].is_number())
      largest = std::max(largest, c["dynamics_error"].get<double>());
  });
  return largest;
}

}  // namespace scenes
