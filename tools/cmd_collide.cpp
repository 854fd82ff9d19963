// robosandbox collide [--robot R] --qpos Q [--scene S.yaml] [--srdf FILE|none] [--samples N] [--margin M] [--json]
// [--write-srdf OUT.srdf]
// Whether a configuration collides, with itself or a scene's bodies, without simulating (sim::CollisionChecker).
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/kinematics/lowest_point.h"
#include "robot/urdf/srdf_reader.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_loader.h"
#include "sim/collision_checker.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/scene_robot.h"

namespace tools {
namespace {

nlohmann::json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

CommandAction addCollideCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos, scene, srdf, write_srdf;
    int samples = 10000;
    double margin = 0.0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "collide", "Check a configuration for collisions of the robot with itself and a scene's bodies, without simulating");
  addRobotOptions(cmd, o->robot);
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)")
      ->required();
  cmd->add_option("--scene", o->scene,
                  "A scene file whose bodies (and base) the robot is checked against; its robot unless --robot");
  cmd->add_option("--srdf", o->srdf,
                  "A MoveIt SRDF whose <disable_collisions> pairs are left out (default: STEM.srdf beside the URDF "
                  "or in ../srdf/), or none");
  cmd->add_option("--samples", o->samples,
                  "Random configurations sampled to leave out the link pairs that never or always collide (0: none)")
      ->capture_default_str()
      ->transform(wholeNumber(0, 10000000));
  cmd->add_option("--margin", o->margin, "Distance under which a pair counts as colliding, m (0 to 0.01)")
      ->capture_default_str();
  cmd->add_option("--write-srdf", o->write_srdf, "Write every pair left out as an SRDF file");
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o, cmd] {
    if (!(o->margin >= 0 && o->margin <= 0.01)) throw UsageError("--margin: expected 0 to 0.01 m");
    // the scene's robot unless --robot names one
    const SceneRobot loaded = loadSceneRobot(o->scene, o->robot, cmd->get_option("--robot")->count() > 0);
    const scenes::SceneDef& scene = loaded.scene;
    const robot::Model& model = *loaded.model;
    const Eigen::VectorXd q = parseQpos(o->qpos, model);
    model.checkConfiguration(q);
    sim::CollisionCheckDef def;
    def.margin = o->margin;
    def.sample_pairs = o->samples;
    def.bodies = scene.bodies;
    def.X_WR = scene.X_WR;
    const std::string scene_name = o->scene.empty() ? "" : scene.name.empty() ? o->scene : scene.name;
    std::vector<std::string> warnings;
    std::string srdf;
    def.disabled = srdfPairs(o->srdf, scene, model, &warnings, &srdf);
    sim::CollisionChecker checker(model, def);
    warnings.insert(warnings.end(), checker.warnings().begin(), checker.warnings().end());
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    const std::vector<sim::CollisionPair> pairs = checker.check(q);
    const auto nameOf = [&](const sim::CollisionSide& s) {
      return s.kind == sim::CollisionSide::Kind::Link ? model.links()[static_cast<std::size_t>(s.index)].name
                                                      : "body/" + def.bodies[static_cast<std::size_t>(s.index)].name;
    };
    if (!o->write_srdf.empty()) io::writeFileAtomically(o->write_srdf, robot::writeSrdf(model.name(), checker.disabledPairs()));
    std::map<std::string, int> reasons;
    for (const robot::DisabledCollision& d : checker.disabledPairs()) ++reasons[d.reason];
    if (o->json) {
      nlohmann::json j = {{"robot", model.name()}, {"qpos", std::vector<double>(q.data(), q.data() + q.size())},
                          {"collides", !pairs.empty()}, {"margin_m", o->margin}};
      j["pairs"] = nlohmann::json::array();
      for (const sim::CollisionPair& p : pairs)
        j["pairs"].push_back({{"a", nameOf(p.a)}, {"b", nameOf(p.b)}, {"distance", p.distance},
                              {"point", vec3(p.p_W)}, {"normal", vec3(p.n_W)}});
      j["disabled_pairs"] = nlohmann::json::array();
      for (const robot::DisabledCollision& d : checker.disabledPairs())
        j["disabled_pairs"].push_back({{"link1", d.link1}, {"link2", d.link2}, {"reason", d.reason}});
      j["bodies"] = def.bodies.size();
      j["warnings"] = warnings;
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "Collision check of " << model.name() << " at qpos " << robot::formatQpos(q)
                << (scene_name.empty() ? "" : " in scene " + scene_name + " (" + std::to_string(def.bodies.size()) + " bodies)")
                << ": " << (pairs.empty() ? "no collision" : std::to_string(pairs.size()) + " colliding pairs") << "\n";
      for (const sim::CollisionPair& p : pairs)
        std::cout << "  " << nameOf(p.a) << " - " << nameOf(p.b) << ": "
                  << (p.distance < 0 ? "depth " + robot::formatShort(-p.distance) + " m"
                                     : "distance " + robot::formatShort(p.distance) + " m")
                  << " at " << robot::formatQpos(p.p_W) << "\n";
      std::string off;
      for (const auto& [reason, count] : reasons) off += (off.empty() ? "" : ", ") + std::to_string(count) + " " + reason;
      std::cout << checker.disabledPairs().size() << " link pairs left out" << (off.empty() ? "" : " (" + off + ")")
                << (srdf.empty() ? "" : "; SRDF " + srdf) << "\n";
    }
    return pairs.empty() ? 0 : 1;
  };
}

}  // namespace tools
