// Every example scene in scenes/examples/ runs through the batch runner and passes; the playground's bodies come to rest
// and the toy car drives where its wheel speeds take it.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Geometry>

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

// the cells of the last row of a poses.csv for `case_name` and `link`
std::vector<std::string> lastRow(const std::string& csv_path, const std::string& case_name, const std::string& link) {
  std::ifstream in(csv_path);
  std::vector<std::string> last;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    if (f.size() > 11 && f[1] == case_name && f[4] == link) last = f;
  }
  return last;
}

// position (x, y, z) and orientation (w, x, y, z) of a poses.csv row
Eigen::Vector3d positionOf(const std::vector<std::string>& f) {
  return Eigen::Vector3d(std::stod(f[5]), std::stod(f[6]), std::stod(f[7]));
}
Eigen::Quaterniond orientationOf(const std::vector<std::string>& f) {
  return Eigen::Quaterniond(std::stod(f[8]), std::stod(f[9]), std::stod(f[10]), std::stod(f[11]));
}

}  // namespace

TEST_CASE("every example scene in scenes/examples/ runs and passes its checks", "[scenes][examples]") {
  std::vector<scenes::SceneSource> sources;
  for (const auto& e : fs::directory_iterator(ROBOSANDBOX_SOURCE_DIR "/scenes/examples"))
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

  // the toy car: 3 s straight at 1.5 m/s (less the first few steps of spinning up) along x
  const std::string car = out + "/toy_car_drive/poses.csv";
  const std::vector<std::string> straight = lastRow(car, "straight", "body");
  REQUIRE(straight.size() > 11);
  CHECK(positionOf(straight).x() == Approx(4.5).margin(0.15));
  CHECK(std::abs(positionOf(straight).y()) < 0.01);
  // the left circle: the rear axle's centre keeps its distance R = 1.6 / tan(0.296) = 5.26 m from the centre
  // (-0.8, R) of the turn, and after 6 s at 1.5 m/s (9 m of a 33 m circle) the car has turned by about 9 / R
  const std::vector<std::string> circle = lastRow(car, "circle_left", "body");
  REQUIRE(circle.size() > 11);
  const double R = 1.6 / std::tan(std::atan(std::tan(0.3) * std::cos(10.0 * M_PI / 180.0)));
  const Eigen::Quaterniond q_WB = orientationOf(circle);
  const Eigen::Vector3d rear_axle = positionOf(circle) + q_WB * Eigen::Vector3d(-0.8, 0, -0.25);
  CHECK((rear_axle.head<2>() - Eigen::Vector2d(-0.8, R)).norm() == Approx(R).epsilon(0.02));
  const Eigen::Vector3d heading = q_WB * Eigen::Vector3d::UnitX();
  CHECK(std::atan2(heading.y(), heading.x()) == Approx(9.0 / R).epsilon(0.05));
  fs::remove_all(out);
}
