// `robosandbox view`: one self-contained HTML file that plays a logged case, with its glTF, its deviation plot
// and three.js embedded; in headless Chromium it loads without a console error, stops at ?t=T at the logged poses
// and draws the robot; bad input refused with nothing written.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "../tools/cli_runner.h"
#include "image/png.h"
#include "scenes/batch_runner.h"
#include "drawing/scene_plots.h"
#include "scenes/pose_log_reader.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kChromium = "/usr/bin/chromium";

const char* kScene =
    "name: viewed\nrobot: {urdf: toy_arm}\nworld: {ground: {height: 0}}\n"
    "bodies:\n  - {name: crate, shape: box, size: [0.5, 0.5, 0.5], mass: 2, position: [2.5, -1.5, 0.25],"
    " color: [0.2, 0.6, 0.3, 1]}\n"
    "cases:\n  - {name: reach, drive: [1.2, 0.5, 0.4], duration: 1.0, log_every: 24}\n"
    "  - {name: hold, set: [0, 0, 0], steps: 24}\n";

// a scene run into `dir`/out, with its plots: its output folder
std::string runScene(const tools_test::TempDir& dir) {
  const std::string scene_path = dir.write("viewed.yaml", kScene);
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  options.plots = drawing::writeScenePlots;
  const scenes::BatchReport r = scenes::runBatch({{scene_path, ""}}, options);
  REQUIRE(r.exitCode() == 0);
  return options.out_dir + "/viewed";
}

std::string base64Decoded(const std::string& text) {
  std::string out;
  std::uint32_t v = 0;
  int bits = 0;
  for (const char c : text) {
    int d = -1;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    else if (c >= '0' && c <= '9') d = c - '0' + 52;
    else if (c == '+') d = 62;
    else if (c == '/') d = 63;
    else if (c == '=') break;
    if (d < 0) throw std::runtime_error(std::string("not base64: '") + c + "'");
    v = (v << 6) | static_cast<std::uint32_t>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((v >> bits) & 0xFF));
    }
  }
  return out;
}

// the text of the element that starts with `open` and ends with the next `close`
std::string element(const std::string& html, const std::string& open, const std::string& close) {
  const std::size_t at = html.find(open);
  REQUIRE(at != std::string::npos);
  const std::size_t end = html.find(close, at + open.size());
  REQUIRE(end != std::string::npos);
  return html.substr(at + open.size(), end - at - open.size());
}

// the lines Chromium logs for the page's console (its messages and uncaught errors), without the browser's own
// notices about its software WebGL ("[.WebGL-0x...]GL Driver Message ...")
std::vector<std::string> consoleLines(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find(":CONSOLE");
    if (at == std::string::npos) continue;
    const std::size_t message = line.find("] \"", at);
    if (message != std::string::npos && line.compare(message + 3, 8, "[.WebGL-") == 0 &&
        line.find("GL Driver Message") != std::string::npos)
      continue;
    lines.push_back(line);
  }
  return lines;
}

// headless Chromium on `page` with `extra` arguments (software WebGL, as no GPU is used)
tools_test::CliResult chromium(const std::string& url, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"--headless=new", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                                   "--enable-logging=stderr", "--v=0", "--virtual-time-budget=5000"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back(url);
  return tools_test::runProgram(kChromium, args);
}

bool haveChromium() {
  if (::access(kChromium, X_OK) == 0) return true;
  WARN("skipped: " << kChromium << " is missing (bash tools/install_deps.sh --tests)");
  return false;
}

}  // namespace

TEST_CASE("view writes one HTML file that embeds the case's glTF and deviation plot and loads nothing from the web",
          "[render][view]") {
  tools_test::TempDir dir;
  const std::string folder = runScene(dir);
  const tools_test::CliResult r = tools_test::runCli({"view", folder, "--case", "reach"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const std::string page = folder + "/reach.html";  // the default: OUT/SCENE/CASE.html
  CHECK(r.out.find("wrote " + page) != std::string::npos);
  const std::string html = tools_test::readFile(page);
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  // three.js through an import map of data: URLs only
  const json imports = json::parse(element(html, "<script type=\"importmap\">", "</script>"))["imports"];
  for (const char* name : {"three", "three/examples/jsm/loaders/GLTFLoader.js",
                           "three/examples/jsm/controls/OrbitControls.js"}) {
    INFO(name);
    REQUIRE(imports.contains(name));
  }
  for (const auto& [name, url] : imports.items()) {
    INFO(name);
    CHECK(url.get<std::string>().rfind("data:text/javascript;base64,", 0) == 0);
  }
  // the glb byte for byte as `gltf` writes it, and the deviation plot as a data: URL
  const json data = json::parse(element(html, "<script type=\"application/json\" id=\"case-data\">", "</script>"));
  CHECK(data["case"] == "reach");
  CHECK(data["scene"] == "viewed");
  const std::string glb = dir.path() + "/reach.glb";
  REQUIRE(tools_test::runCli({"gltf", folder, "--case", "reach", "-o", glb}).exit_code == 0);
  CHECK(base64Decoded(data["glb"].get<std::string>()) == tools_test::readFile(glb));
  const std::string deviation = data["deviation"].get<std::string>();
  REQUIRE(deviation.rfind("data:image/png;base64,", 0) == 0);
  CHECK(base64Decoded(deviation.substr(22)) == tools_test::readFile(folder + "/reach_deviation.png"));
  CHECK(data["links"].size() == 9);
  CHECK(data["bodies"] == json::array({"crate"}));

  // -o names the file; without the plot in the folder the page has none
  fs::remove(folder + "/hold_deviation.png");
  const std::string other = dir.path() + "/hold_page.html";
  REQUIRE(tools_test::runCli({"view", folder, "--case", "hold", "-o", other}).exit_code == 0);
  CHECK_FALSE(fs::exists(folder + "/hold.html"));
  const json hold = json::parse(
      element(tools_test::readFile(other), "<script type=\"application/json\" id=\"case-data\">", "</script>"));
  CHECK(hold["case"] == "hold");
  CHECK(hold["deviation"].is_null());
}

TEST_CASE("in headless Chromium the page loads without a console error and stops at ?t=T at the logged poses",
          "[render][view]") {
  if (!haveChromium()) return;
  tools_test::TempDir dir;
  const std::string folder = runScene(dir);
  REQUIRE(tools_test::runCli({"view", folder, "--case", "reach"}).exit_code == 0);
  const scenes::CaseTrack track = scenes::readCaseTrack(folder + "/poses.csv", "reach");
  for (const double t : {0.5, 0.37}) {
    INFO("t = " << t);
    std::ostringstream url;
    url << "file://" << folder << "/reach.html?t=" << t;
    const tools_test::CliResult r = chromium(url.str(), {"--dump-dom"});
    REQUIRE(r.exit_code == 0);
    const std::vector<std::string> console = consoleLines(r.err);
    std::string lines;
    for (const std::string& line : console) lines += line + "\n";
    INFO(lines);
    CHECK(console.empty());
    const json poses = json::parse(element(r.out, "<pre id=\"poses\">", "</pre>"));
    CHECK(poses["case"] == "reach");
    CHECK(poses["t"].get<double>() == t);
    std::vector<robot::Pose> logged;
    track.posesAt(t, logged);
    std::size_t links = 0;
    for (std::size_t i = 0; i < track.names.size(); ++i) {
      const std::string& name = track.names[i];
      if (name.rfind("body/", 0) == 0) continue;
      INFO(name);
      ++links;
      REQUIRE(poses["links"].contains(name));
      const json& p = poses["links"][name]["p"];
      const json& q = poses["links"][name]["q"];  // w, x, y, z
      CHECK((Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()) - logged[i].p).norm() <
            1e-6);
      const Eigen::Quaterniond shown(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
      const Eigen::Quaterniond expected = logged[i].quaternion();
      const double sign = shown.dot(expected) < 0.0 ? -1.0 : 1.0;
      CHECK((shown.coeffs() - sign * expected.coeffs()).norm() < 1e-6);
    }
    CHECK(links == 9);
    CHECK(poses["links"].size() == links);
  }
}

TEST_CASE("a screenshot of the page in headless Chromium shows the robot drawn, not a blank view", "[render][view]") {
  if (!haveChromium()) return;
  tools_test::TempDir dir;
  const std::string folder = runScene(dir);
  REQUIRE(tools_test::runCli({"view", folder, "--case", "reach"}).exit_code == 0);
  const std::string shot = dir.path() + "/shot.png";
  const tools_test::CliResult r =
      chromium("file://" + folder + "/reach.html?t=0.5", {"--screenshot=" + shot, "--window-size=800,600"});
  REQUIRE(r.exit_code == 0);
  const image::DecodedPng png = image::decodePng(tools_test::readFile(shot));
  REQUIRE(png.width == 800);
  REQUIRE(png.height == 600);
  REQUIRE(png.channels >= 3);
  // the 3D view (the left half, below the header and above the controls): the robot and the ground grid on the
  // background, not one colour
  const double full = (1 << png.bit_depth) - 1;  // the largest sample
  double sum = 0.0, sum2 = 0.0;
  long n = 0;
  for (int y = 60; y < 520; ++y)
    for (int x = 10; x < 400; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = png.at(x, y, c) / full;
        sum += v;
        sum2 += v * v;
        ++n;
      }
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  INFO("mean " << mean << ", variance " << variance);
  CHECK(variance > 1e-3);
}

TEST_CASE("view refuses a folder without summary.json and an unknown case with 2, one line and no file",
          "[render][view]") {
  tools_test::TempDir dir;
  const auto refused = [&](const std::vector<std::string>& args, const std::string& says) {
    INFO(says);
    const tools_test::CliResult r = tools_test::runCli(args);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(says) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());
  };
  fs::create_directories(dir.path() + "/empty");
  refused({"view", dir.path() + "/empty"}, "no summary.json");
  refused({"view", dir.path() + "/empty", "-o", dir.path() + "/a.html"}, "no summary.json");
  CHECK(fs::is_empty(dir.path() + "/empty"));
  CHECK_FALSE(fs::exists(dir.path() + "/a.html"));
  const std::string folder = runScene(dir);
  refused({"view", folder, "--case", "nope"}, "nope");
  refused({"view", folder, "--case", "nope", "-o", dir.path() + "/a.html"}, "nope");
  refused({"view", folder}, "--case is required");
  CHECK_FALSE(fs::exists(folder + "/nope.html"));
  CHECK_FALSE(fs::exists(dir.path() + "/a.html"));
  for (const auto& entry : fs::directory_iterator(folder)) CHECK(entry.path().extension() != ".html");
  refused({"view"}, "folder");
}

TEST_CASE("view without the three.js files beside the executable exits 2 saying to run install_deps.sh",
          "[render][view]") {
  // a copy of the executable alone in a folder: no viewer/ beside it, no ../share/robosandbox/viewer
  tools_test::TempDir dir;
  const std::string folder = runScene(dir), exe = dir.path() + "/bin/robosandbox";
  fs::create_directories(dir.path() + "/bin");
  fs::copy_file(ROBOSANDBOX_CLI, exe);
  const tools_test::CliResult r = tools_test::runProgram(exe, {"view", folder, "--case", "reach"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("run tools/install_deps.sh") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(folder + "/reach.html"));
}
