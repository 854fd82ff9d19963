// Fig. 1: the toy arm at several configurations from one camera, each image and a captioned contact sheet.
#include <catch2/catch.hpp>
#include <filesystem>

#include "../tools/cli_runner.h"
#include "ray_cast.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "render/figures/caption_text.h"
#include "render/figures/contact_sheet.h"
#include "render/figures/figure.h"
#include "render/render_error.h"
#include "drawing/fig1.h"


TEST_CASE("a figure renders every configuration from one camera that keeps the whole arm in view", "[render]") {
  const robot::Model model = robot::toyArmModel();
  const std::vector<Eigen::VectorXd> qs = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(M_PI, M_PI / 2, -1),
                                           Eigen::Vector3d(4.5, -1.2, 1)};
  figures::FigureDef def;
  def.tile_width = 240;
  def.tile_height = 200;
  def.workspace_samples = 64;
  const figures::FigureImages fig = figures::renderFigure(model, qs, {"a", "b", "c"}, def);
  REQUIRE(fig.configuration_pngs.size() == 3);
  std::vector<image::DecodedPng> tiles;
  for (const std::string& png : fig.configuration_pngs) {
    tiles.push_back(image::decodePng(png));
    CHECK((tiles.back().width == 240 && tiles.back().height == 200));
  }
  CHECK(tiles[0].samples != tiles[1].samples);
  // every point inside every link of every configuration projects inside the image
  const render_test::JsonCamera cam = render_test::JsonCamera::parse(fig.camera_json);
  for (const Eigen::VectorXd& q : qs) {
    const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
    for (size_t l = 0; l < X_WL.size(); ++l)
      for (const robot::Shape& s : model.links()[l].visuals) {
        const Eigen::Vector3d uvz = cam.project(X_WL[l] * s.X_LG.p);
        if (uvz.z() > 0 && (X_WL[l] * s.X_LG.p).z() < 0) continue;  // under the ground
        CHECK((uvz.x() > 0 && uvz.x() < 239 && uvz.y() > 0 && uvz.y() < 199));
      }
  }
  const image::DecodedPng sheet = image::decodePng(fig.sheet_png);
  CHECK(sheet.width == def.sheet.padding + 3 * (240 + def.sheet.padding));
  CHECK(sheet.height > 200 + figures::measureText("a", def.sheet.caption_px).height);
}

TEST_CASE("a contact sheet puts the images side by side with their captions under them", "[render]") {
  std::vector<render::RgbImage> tiles(2);
  for (size_t i = 0; i < 2; ++i) {
    tiles[i].resize(30, 20);
    std::fill(tiles[i].pixels.begin(), tiles[i].pixels.end(), static_cast<std::uint8_t>(i == 0 ? 10 : 200));
  }
  figures::ContactSheetDef def;
  def.padding = 4;
  def.caption_gap = 2;
  def.caption_px = 10;
  const int line = figures::measureText("q1", 10).height;
  CHECK(line >= 10);
  const render::RgbImage sheet = figures::composeContactSheet(tiles, {"q1", "-"}, def);
  CHECK(sheet.width == 4 + 2 * (30 + 4));
  CHECK(sheet.height == 4 + 20 + 2 + line + 4);
  CHECK(sheet.at(4, 4)[0] == 10);
  CHECK(sheet.at(4 + 34, 4)[0] == 200);
  CHECK(sheet.at(0, 0)[0] == 255);
  // some caption ink under the first tile, none beside the captions
  int ink = 0;
  for (int y = 26; y < 26 + line; ++y)
    for (int x = 4; x < 34; ++x) ink += sheet.at(x, y)[0] < 128;
  CHECK(ink > 5);
  CHECK_THROWS_AS(figures::composeContactSheet(tiles, {"only one"}, def), render::RenderError);
}

TEST_CASE("Fig. 1 writes one PNG per configuration, the contact sheet fig1.png and its camera", "[render]") {
  tools_test::TempDir dir;
  const robot::Model model = robot::toyArmModel();
  const std::vector<Eigen::VectorXd> qs = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(M_PI / 4, -M_PI / 6, 0.5)};
  const std::string out = dir.path() + "/out";
  const std::vector<std::string> written = drawing::writeFig1(model, qs, out);
  CHECK(written == std::vector<std::string>{out + "/fig1_1.png", out + "/fig1_2.png", out + "/fig1.png",
                                            out + "/fig1.json"});
  const image::DecodedPng sheet = image::decodePng(tools_test::readFile(out + "/fig1.png"));
  const image::DecodedPng one = image::decodePng(tools_test::readFile(out + "/fig1_1.png"));
  CHECK((one.width == 480 && one.height == 400));
  CHECK(sheet.width > 2 * one.width);
  CHECK(sheet.height > one.height);
  CHECK_THROWS_AS(drawing::writeFig1(model, {Eigen::Vector3d(0, 0, 5)}, out), robot::ModelError);
}
