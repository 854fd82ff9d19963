// robosandbox jacobian --link NAME --qpos ... [--frame space|body] [--robot ...] [--json]
// The twist Jacobian of a link: rows [v; w] (robot/kinematics/jacobian.h), one column per joint value.
#include <algorithm>
#include <iostream>
#include <memory>

#include "robot/kinematics/jacobian.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/number_text.h"
#include "tools/pose_output.h"

namespace tools {
namespace {

const char* const kRows[6] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};

// a table with a header of joint names and one labelled row per twist component
std::string jacobianTable(const robot::Matrix6Xd& J, const std::vector<std::string>& joints) {
  std::vector<std::string> cells(static_cast<size_t>(J.size()));
  std::vector<size_t> width(joints.size());
  for (size_t c = 0; c < joints.size(); ++c) {
    width[c] = joints[c].size();
    for (int r = 0; r < 6; ++r) {
      cells[r * joints.size() + c] = robot::formatNumber(J(r, static_cast<Eigen::Index>(c)));
      width[c] = std::max(width[c], cells[r * joints.size() + c].size());
    }
  }
  std::string s = "     ";
  for (size_t c = 0; c < joints.size(); ++c) s += "  " + std::string(width[c] - joints[c].size(), ' ') + joints[c];
  s += "\n";
  for (int r = 0; r < 6; ++r) {
    s += std::string("  ") + kRows[r] + " ";
    for (size_t c = 0; c < joints.size(); ++c) {
      const std::string& cell = cells[r * joints.size() + c];
      s += "  " + std::string(width[c] - cell.size(), ' ') + cell;
    }
    s += "\n";
  }
  return s;
}

}  // namespace

CommandAction addJacobianCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string link;
    std::string qpos;
    std::string frame = "space";
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("jacobian", "The twist Jacobian of a link, rows [v; w], one column per joint");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--link", o->link, "The link")->required();
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  cmd->add_option("--frame", o->frame,
                  "space: twist in the world, v of the body point at the world origin; "
                  "body: twist in the link frame, v of the link origin")
      ->check(CLI::IsMember({"space", "body"}))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] {
    const robot::Model model = loadRobot(o->robot);
    const int link = parseLink(model, o->link, "--link");
    const Eigen::VectorXd q = parseQpos(o->qpos, model);
    const std::vector<std::string> notes = checkJointValues(model, q);
    const bool space = o->frame == "space";
    robot::JacobianData data(model);
    robot::updateKinematics(model, q, data);
    robot::Matrix6Xd J(6, model.nv());
    robot::linkJacobian(model, data, link, space ? robot::TwistFrame::Space : robot::TwistFrame::Body, J);
    const std::vector<std::string> joints = velocityNames(model);  // the columns
    const std::string& name = model.links()[link].name;
    if (o->json) {
      std::cout << nlohmann::json{{"robot", model.name()},     {"link", name},
                                  {"frame", o->frame},         {"joints", joints},
                                  {"qpos", jsonVector(q)},     {"rows", std::vector<std::string>(kRows, kRows + 6)},
                                  {"jacobian", jsonMatrix(J)}, {"outside_limits", notes}}
                       .dump(2)
                << "\n";
      return 0;
    }
    std::cout << (space ? "Space" : "Body") << " Jacobian " << (space ? "J_s" : "J_b") << " of link " << name << " of "
              << model.name() << " at qpos: " << robot::formatQpos(q) << ".\n"
              << (space ? "Twist [v; w] in the world frame W: v is the velocity of the point of the link's body at "
                          "W's origin (m/s), w its angular velocity (rad/s), per unit joint velocity.\n"
                        : "Twist [v; w] in the link frame L: v is the velocity of L's origin (m/s), w the link's "
                          "angular velocity (rad/s), both expressed in L, per unit joint velocity.\n")
              << jacobianTable(J, joints);
    for (const std::string& n : notes) std::cout << "note: " << n << "; evaluated there all the same\n";
    return 0;
  };
}

}  // namespace tools
