// Every example scene in scenes/ runs through the batch runner and passes; the playground's bodies come to rest.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scenes/batch_runner.h"

namespace fs = std::filesystem;

namespace {

// the last logged z of every free body in a poses.csv
std::map<std::string, double> finalBodyHeights(const std::string& csv_path) {
  std::ifstream in(csv_path);
  std::map<std::string, double> z;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    if (f.size() > 7 && f[4].rfind("body/", 0) == 0) z[f[4].substr(5)] = std::stod(f[7]);
  }
  return z;
}

}  // namespace

TEST_CASE("every example scene in scenes/ runs and passes its checks", "[scenes][examples]") {
  std::vector<scenes::SceneSource> sources;
  for (const auto& e : fs::directory_iterator(ROBOSANDBOX_SOURCE_DIR "/scenes"))
    if (e.path().extension() == ".yaml") sources.push_back({e.path().string(), ""});
  std::sort(sources.begin(), sources.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  REQUIRE(sources.size() >= 4);
  const std::string out = (fs::temp_directory_path() / "robosandbox_examples").string();
  fs::remove_all(out);
  scenes::BatchOptions options;
  options.out_dir = out;
  const scenes::BatchReport r = scenes::runBatch(sources, options);
  for (const scenes::SceneReport& s : r.scenes) {
    INFO(s.source << ": " << scenes::sceneStatusName(s.status) << " " << s.error);
    CHECK(s.status == scenes::SceneStatus::Passed);
    CHECK(fs::exists(out + "/" + s.name + "/summary.json"));
  }
  CHECK(r.exitCode() == 0);

  // the playground's three crates end stacked on the ground, 0.4 m each
  const auto z = finalBodyHeights(out + "/playground/poses.csv");
  REQUIRE(z.count("crate1"));
  CHECK(z.at("crate1") == Approx(0.2).margin(0.01));
  CHECK(z.at("crate2") == Approx(0.6).margin(0.01));
  CHECK(z.at("crate3") == Approx(1.0).margin(0.01));
  fs::remove_all(out);
}
