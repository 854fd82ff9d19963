// robosandbox fk [--robot toy_arm|FILE.urdf] --qpos A,B,C [--json]
// robosandbox fk --symbolic [--link NAME] [--latex] [--qpos A,B,C] [--robot ...] [--json]
#include <cmath>
#include <iostream>
#include <memory>

#include "mesh/mesh_file.h"
#include "robot/kinematics/kinematics.h"
#include "robot/kinematics/lowest_point.h"
#include "robot/analysis/symbolic_fk.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/number_text.h"
#include "tools/pose_output.h"

namespace tools {
namespace {

// "q1 = joint1 (revolute, rad)" for each variable of the expression
std::string variablesText(const robot::Model& model, const robot::SymbolicPose& X, bool latex) {
  std::string s;
  for (int ji : X.joints) {
    const robot::Joint& j = model.joints()[ji];
    const std::string q = std::to_string(j.q_index + 1);
    s += (s.empty() ? "" : ", ") + (latex ? "q_{" + q + "}" : "q" + q) + " = " + j.name + " (" +
         robot::jointTypeName(j.type) + ", " + (j.type == robot::JointType::Prismatic ? "m" : "rad") + ")";
  }
  return s.empty() ? "no joint variables: the link is fixed to the root" : "where " + s;
}

int runSymbolic(const robot::Model& model, const std::string& link_name, const std::string& qpos, bool latex,
                bool json) {
  const int link = parseLink(model, link_name, "--link");
  const robot::SymbolicPose X = robot::symbolicForwardKinematics(model, link);
  const std::string& name = model.links()[link].name;
  Eigen::VectorXd q;
  robot::Pose at_q;
  double deviation = 0.0;
  if (!qpos.empty()) {
    q = parseValueList(qpos, "--qpos");
    model.checkConfiguration(q);
    at_q = X.evaluate(q);
    const robot::Pose fk = robot::computeLinkPoses(model, q)[link];
    deviation = std::max((at_q.R - fk.R).cwiseAbs().maxCoeff(), (at_q.p - fk.p).cwiseAbs().maxCoeff());
  }
  if (json) {
    nlohmann::json matrix = nlohmann::json::array(), variables = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 4; ++c) row.push_back(X.entryText(r, c));
      matrix.push_back(row);
    }
    for (int ji : X.joints) {
      const robot::Joint& j = model.joints()[ji];
      variables.push_back(
          {{"name", "q" + std::to_string(j.q_index + 1)}, {"joint", j.name}, {"type", robot::jointTypeName(j.type)}});
    }
    nlohmann::json out = {{"robot", model.name()}, {"link", name},       {"variables", variables},
                          {"matrix", matrix},      {"latex", X.latex()}, {"decimals", X.decimals}};
    if (q.size() > 0) {
      out["qpos"] = jsonVector(q);
      out["value"] = jsonMatrix(at_q.matrix());
      out["deviation_from_fk"] = deviation;
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (latex) {
    std::cout << "% T(q) = X_WL(q), the pose of link " << name << " of " << model.name() << " in the world\n"
              << "% " << variablesText(model, X, true) << "\n"
              << "T(q) = " << X.latex() << "\n";
  } else {
    std::cout << "T(q) = X_WL(q), the pose of link " << name << " of " << model.name() << " in the world:\n"
              << X.text() << variablesText(model, X, false) << "\n";
  }
  if (q.size() > 0) {
    std::cout << (latex ? "% " : "") << "at qpos " << robot::formatQpos(q) << ":\n";
    std::cout << formatMatrix(at_q.matrix(), latex ? "% " : "  ");
    std::cout << (latex ? "% " : "") << "largest difference from forward kinematics: " << robot::formatNumber(deviation)
              << "\n";
  }
  return 0;
}

}  // namespace

CommandAction addFkCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos;
    bool json = false;
    bool symbolic = false;
    std::string link;
    bool latex = false;
    std::string base;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fk", "Analytic forward kinematics: the world pose of every link");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  cmd->add_flag("--json", o->json, "Print JSON");
  auto* symbolic = cmd->add_flag("--symbolic", o->symbolic,
                                 "Print T(q) of one link as a closed-form 4x4 expression in q1, q2, ... "
                                 "(--qpos optional: also its value there)");
  cmd->add_option("--link", o->link, "With --symbolic: the link (default end_effector, else the deepest link)")
      ->needs(symbolic);
  cmd->add_flag("--latex", o->latex, "With --symbolic: print LaTeX")->needs(symbolic);
  cmd->add_option("--base", o->base,
                  "The root link in the world: X,Y,Z[,ROLL,PITCH,YAW] (m, rad; default origin), or auto: lifted so "
                  "that the robot's lowest collision point at q (visual, without collision geometry) touches z = 0");
  return [o] {
    BaseSpec base = parseBase(o->base);
    const robot::Model model = loadRobot(o->robot);
    if (o->symbolic) return runSymbolic(model, o->link, o->qpos, o->latex, o->json);
    const Eigen::VectorXd q = parseQpos(o->qpos, model);
    model.checkConfiguration(q);
    std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
    if (base.automatic) {
      bool found = false;
      base.X_WR = robot::liftOntoGround(model, base.X_WR, q, 0.0, &mesh::readMeshVertices, &found);
      if (!found)
        std::cerr << "warning: --base auto: " << model.name() << " has no geometry to stand on; the root stays at "
                  << "the origin\n";
    }
    placeAtBase(base.X_WR, X_WL);
    if (o->json) {
      std::cout << posesJson(model, q, X_WL).dump(2) << "\n";
    } else {
      std::cout << "Forward kinematics of " << model.name() << " at qpos: " << robot::formatQpos(q) << ".\n"
                << posesText(model, X_WL);
    }
    return 0;
  };
}

}  // namespace tools
