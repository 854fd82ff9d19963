// Plots of a scene's cases: CASE_deviation.png and CASE_joints.png beside the logs, their points the logged ones,
// listed in the summary, off with output.plots: false.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../tools/cli_runner.h"
#include "image/png.h"
#include "scenes/batch_runner.h"
#include "drawing/scene_plots.h"
#include "tests/io/io_test_util.h"

namespace fs = std::filesystem;

namespace {

const char* kScene =
    "name: plotted\nrobot: {urdf: toy_arm}\n"
    "cases:\n  - {name: reach, drive: [1.0, 0.5, 0.3], duration: 1.0, log_every: 12}\n"
    "  - {name: hold, set: [0.2, 0, 0], steps: 48, log_every: 24}\n";

// the rows of a CSV log, split at commas (the test's logs hold no quoted fields)
std::vector<std::vector<std::string>> csvRows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}

}  // namespace

TEST_CASE("a scene's plots are drawn beside its logs, from the logged points", "[render][scenes][plots]") {
  tools_test::TempDir dir;
  const std::string scene = dir.write("plotted.yaml", kScene);
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  options.plots = drawing::writeScenePlots;
  REQUIRE(scenes::runBatch({{scene, ""}}, options).exitCode() == 0);
  const std::string folder = options.out_dir + "/plotted";
  for (const char* name : {"reach_deviation.png", "reach_joints.png", "hold_deviation.png", "hold_joints.png"}) {
    INFO(name);
    REQUIRE(fs::exists(folder + "/" + name));
    const image::DecodedPng png = image::decodePng(io_test::readText(folder + "/" + name));
    CHECK(png.width == 900);
    CHECK(png.height == (std::string(name).find("deviation") != std::string::npos ? 520 : 3 * 420));
  }
  const nlohmann::json summary = nlohmann::json::parse(io_test::readText(folder + "/summary.json"));
  CHECK(summary["plots"] == nlohmann::json::array({"reach_deviation.png", "reach_joints.png", "hold_deviation.png",
                                                   "hold_joints.png"}));

  // the joint plot's points are joints.csv's rows of the case: time and position of each joint
  const std::vector<drawing::PlotSeries> q =
      drawing::jointSeries(scenes::readJointTrack(folder + "/joints.csv", "reach"), 0);
  std::map<std::string, std::vector<Eigen::Vector2d>> logged;
  for (const auto& f : csvRows(folder + "/joints.csv"))
    if (f[1] == "reach") logged[f[4]].emplace_back(std::stod(f[3]), std::stod(f[5]));
  int joints = 0;
  for (const drawing::PlotSeries& s : q) {
    if (s.dashed) continue;
    ++joints;
    REQUIRE(logged.count(s.label));
    CHECK(s.points == logged[s.label]);
  }
  CHECK(joints == 3);
  CHECK(std::count_if(q.begin(), q.end(), [](const drawing::PlotSeries& s) { return s.dashed; }) == 3);  // targets
  // the deviation plot's points: per logged step, the largest position error over the logged links
  const std::vector<drawing::PlotSeries> dev =
      drawing::deviationSeries(scenes::readCaseTrack(folder + "/poses.csv", "reach"));
  std::map<double, double> worst;
  for (const auto& f : csvRows(folder + "/poses.csv"))
    if (f[1] == "reach") worst[std::stod(f[3])] = std::max(worst[std::stod(f[3])], std::stod(f[19]));
  REQUIRE(dev[0].points.size() == worst.size());
  std::size_t i = 0;
  for (const auto& [t, e] : worst) {
    CHECK(dev[0].points[i].x() == t);
    CHECK(dev[0].points[i].y() == e);
    ++i;
  }
}

TEST_CASE("output.plots: false draws no plots, and run draws them by default", "[render][scenes][plots][cli]") {
  tools_test::TempDir dir;
  std::string quiet = std::string(kScene) + "output: {plots: false}\n";
  quiet.replace(quiet.find("plotted"), 7, "quiet");
  const std::string off = dir.write("off.yaml", quiet), on = dir.write("on.yaml", kScene);
  REQUIRE(tools_test::runCli({"run", off, on, "--out", dir.path() + "/out"}).exit_code == 0);
  CHECK(fs::exists(dir.path() + "/out/quiet/poses.csv"));
  CHECK_FALSE(fs::exists(dir.path() + "/out/quiet/reach_deviation.png"));
  CHECK(fs::exists(dir.path() + "/out/plotted/reach_deviation.png"));
  CHECK(fs::exists(dir.path() + "/out/plotted/hold_joints.png"));
}
