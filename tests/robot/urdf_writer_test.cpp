// The generated URDF: committed bytes, and a lossless round trip through the loader.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "io/text_format.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

namespace {

// A one-link robot "r" whose link "a" carries the given visuals.
robot::Model oneLink(std::vector<robot::Shape> visuals) {
  robot::ModelDef def;
  def.name = "r";
  def.links.push_back(robot::LinkDef{"a", std::nullopt, std::move(visuals), {}});
  return robot::Model::create(std::move(def));
}

robot::Shape box(const Eigen::Vector3d& p, std::optional<Eigen::Vector4d> rgba, const std::string& material) {
  return robot::Shape{"", robot::Pose::translation(p), robot::Geometry::box({0.1, 0.2, 0.3}), rgba, material, "", ""};
}

// Every <material> the text defines, by name: what a reader resolving materials by name across the file sees.
// Fails if one name is defined with two different colours.
std::map<std::string, std::string> materialColors(const std::string& urdf) {
  static const std::regex material("<material name=\"([^\"]*)\"><color rgba=\"([^\"]*)\"/></material>");
  std::map<std::string, std::string> colors;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), material); it != std::sregex_iterator(); ++it) {
    const auto [entry, inserted] = colors.emplace((*it)[1], (*it)[2]);
    CAPTURE(entry->first, entry->second, (*it)[2].str());
    REQUIRE((inserted || entry->second == (*it)[2]));
  }
  return colors;
}

}  // namespace

TEST_CASE("committed assets/toy_arm.urdf is byte-identical to a fresh generation", "[robot][urdf_writer]") {
  std::ifstream in(ROBOSANDBOX_ASSETS_DIR "/toy_arm.urdf", std::ios::binary);
  REQUIRE(in.good());
  std::stringstream committed;
  committed << in.rdbuf();
  // regenerate with: robosandbox urdf toy_arm -o assets/toy_arm.urdf
  REQUIRE(committed.str() == robot::writeUrdf(robot::toyArmModel()));
}

TEST_CASE("toy arm read back from its URDF has the same links, joints, masses and poses", "[robot][urdf_writer]") {
  const robot::Model built = robot::toyArmModel();
  const robot::Model loaded = robot::loadUrdfString(robot::writeUrdf(built), "toy_arm.urdf");
  REQUIRE(loaded.links().size() == built.links().size());
  REQUIRE(loaded.joints().size() == built.joints().size());
  REQUIRE(loaded.dof() == 3);
  for (size_t i = 0; i < built.links().size(); ++i) {
    const robot::Link& a = built.links()[i];
    const robot::Link& b = loaded.links()[i];
    REQUIRE(a.name == b.name);
    REQUIRE(a.inertial.has_value() == b.inertial.has_value());
    if (a.inertial) {
      REQUIRE(a.inertial->mass == b.inertial->mass);
      REQUIRE((a.inertial->I_I - b.inertial->I_I).cwiseAbs().maxCoeff() <= 1e-15);
    }
    REQUIRE(a.collisions.size() == b.collisions.size());  // capsules come back as one capsule
    for (size_t k = 0; k < a.collisions.size(); ++k)
      REQUIRE(a.collisions[k].geometry.type == b.collisions[k].geometry.type);
  }
  const Eigen::Vector3d q(1.1, -0.4, 0.3);
  const auto Xa = robot::computeLinkPoses(built, q), Xb = robot::computeLinkPoses(loaded, q);
  for (size_t i = 0; i < Xa.size(); ++i) {
    REQUIRE(robot::translationDistance(Xa[i], Xb[i]) <= 1e-14);
    REQUIRE(robot::rotationDistance(Xa[i], Xb[i]) <= 1e-14);
  }
}

TEST_CASE("numbers are written in their shortest round-trip form", "[robot][urdf_writer]") {
  REQUIRE(io::formatShortest(1.7) == "1.7");
  REQUIRE(io::formatShortest(-0.0) == "0");
  REQUIRE(std::stod(io::formatShortest(M_PI / 2)) == M_PI / 2);
}

TEST_CASE("two unnamed coloured visuals keep their own colours through write and load", "[robot][urdf_writer]") {
  const Eigen::Vector4d red(1, 0, 0, 1), blue(0, 0.25, 1, 0.5);
  const robot::Model built = oneLink({box({0, 0, 0}, red, ""), box({0, 0, 1}, blue, "")});
  const std::string text = robot::writeUrdf(built);
  const auto colors = materialColors(text);
  REQUIRE(colors == std::map<std::string, std::string>{{"a_visual0", "1 0 0 1"}, {"a_visual1", "0 0.25 1 0.5"}});
  const robot::Model loaded = robot::loadUrdfString(text, "r.urdf");
  const auto& visuals = loaded.links().at(0).visuals;
  REQUIRE(visuals.size() == 2);
  REQUIRE(visuals[0].rgba == red);
  REQUIRE(visuals[1].rgba == blue);
  REQUIRE(visuals[0].material == "a_visual0");
  REQUIRE(visuals[1].material == "a_visual1");
  REQUIRE(robot::writeUrdf(loaded) == text);  // the names are stable: writing the loaded model changes nothing
}

TEST_CASE("an unnamed coloured visual's material name avoids names the model already uses", "[robot][urdf_writer]") {
  const Eigen::Vector4d red(1, 0, 0, 1), green(0, 1, 0, 1);
  const robot::Model built = oneLink({box({0, 0, 0}, red, ""), box({0, 0, 1}, green, "a_visual0")});
  const std::string text = robot::writeUrdf(built);
  REQUIRE(materialColors(text) ==
          std::map<std::string, std::string>{{"a_visual0", "0 1 0 1"}, {"a_visual0_2", "1 0 0 1"}});
  const robot::Model loaded = robot::loadUrdfString(text, "r.urdf");
  REQUIRE(loaded.links()[0].visuals[0].rgba == red);
  REQUIRE(loaded.links()[0].visuals[1].rgba == green);
  REQUIRE(loaded.links()[0].visuals[1].material == "a_visual0");
}

TEST_CASE("an unnamed coloured capsule is written under one material name and loads back as one capsule",
          "[robot][urdf_writer]") {
  const Eigen::Vector4d red(1, 0, 0, 1);
  robot::Shape capsule{"", robot::Pose::translation({0, 0, 0.5}), robot::Geometry::capsule(0.1, 0.4), red, "", "", ""};
  const robot::Model built = oneLink({box({0, 0, 0}, Eigen::Vector4d(0, 0, 1, 1), ""), capsule});
  const std::string text = robot::writeUrdf(built);
  REQUIRE(materialColors(text).at("a_visual1") == "1 0 0 1");
  const robot::Model loaded = robot::loadUrdfString(text, "r.urdf");
  const auto& visuals = loaded.links().at(0).visuals;
  REQUIRE(visuals.size() == 2);
  REQUIRE(visuals[1].geometry.type == robot::GeometryType::Capsule);
  REQUIRE(visuals[1].rgba == red);
}

TEST_CASE("a visual with a material name but no colour is written without a material and loads back uncoloured",
          "[robot][urdf_writer]") {
  const robot::Model built = oneLink({box({0, 0, 0}, std::nullopt, "paint"), box({0, 0, 1}, std::nullopt, "")});
  const std::string text = robot::writeUrdf(built);
  REQUIRE(text.find("<material") == std::string::npos);
  const robot::Model loaded = robot::loadUrdfString(text, "r.urdf");
  const auto& visuals = loaded.links().at(0).visuals;
  REQUIRE(visuals.size() == 2);
  for (const robot::Shape& v : visuals) {
    REQUIRE_FALSE(v.rgba.has_value());
    REQUIRE(v.material.empty());  // URDF has no material without a colour or texture to keep the name in
  }
}

TEST_CASE("collisions are written without a material", "[robot][urdf_writer]") {
  robot::ModelDef def;
  def.name = "r";
  def.links.push_back(robot::LinkDef{"a", std::nullopt, {}, {box({0, 0, 0}, Eigen::Vector4d(1, 0, 0, 1), "m")}});
  const std::string text = robot::writeUrdf(robot::Model::create(std::move(def)));
  REQUIRE(text.find("<material") == std::string::npos);
  REQUIRE(robot::loadUrdfString(text, "r.urdf").links().at(0).collisions.size() == 1);
}
