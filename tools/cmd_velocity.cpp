// robosandbox velocity --link NAME [--point X,Y,Z] --qpos ... --qvel ... [--robot ...] [--json]
// The velocity of a point fixed on a link, as the homework defines it: v_s = d(p_W)/dt in the spatial (world)
// frame, and v_e = R_WL^T v_s expressed in the link's frame.
#include <iostream>
#include <memory>

#include "robot/kinematics/jacobian.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/number_text.h"
#include "tools/pose_output.h"

namespace tools {

CommandAction addVelocityCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string link;
    std::string point = "0,0,0";
    std::string qpos, qvel;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("velocity", "The velocity of a point fixed on a link, in the world and link frames");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--link", o->link, "The link the point is fixed on")->required();
  cmd->add_option("--point", o->point, "The point's coordinates in the link frame, metres")->capture_default_str();
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  cmd->add_option("--qvel", o->qvel, "Joint velocities, same order (rad/s or m/s; a floating joint's 6: VX,VY,VZ,WX,WY,WZ in its child frame)")->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] {
    const robot::Model model = loadRobot(o->robot);
    const int link = parseLink(model, o->link, "--link");
    const Eigen::Vector3d p_L = parseVector3(o->point, "--point");
    const Eigen::VectorXd q = parseQpos(o->qpos, model);
    const std::vector<std::string> notes = checkJointValues(model, q);
    const Eigen::VectorXd qdot = parseValueList(o->qvel, "--qvel");
    if (qdot.size() != model.nv())
      throw UsageError("--qvel: expected " + std::to_string(model.nv()) + " joint velocities, got " +
                       std::to_string(qdot.size()));
    robot::JacobianData data(model);
    robot::updateKinematics(model, q, data);
    const robot::Pose& X_WL = data.kinematics.X_WL[link];
    const Eigen::Vector3d p_W = X_WL * p_L;
    const Eigen::Vector3d v_s = robot::pointVelocity(model, data, link, p_L, qdot);
    const Eigen::Vector3d v_e = X_WL.R.transpose() * v_s;
    if (!(p_W.allFinite() && v_s.allFinite() && v_e.allFinite()))
      throw UsageError("velocity: the result overflows for these --point, --qpos and --qvel (it is not finite)");
    const std::string& name = model.links()[link].name;
    if (o->json) {
      std::cout << nlohmann::json{{"robot", model.name()},
                                  {"link", name},
                                  {"joints", movableJointNames(model)},
                                  {"velocities", velocityNames(model)},
                                  {"qpos", jsonVector(q)},
                                  {"qvel", jsonVector(qdot)},
                                  {"point_link", jsonVector(p_L)},
                                  {"point_world", jsonVector(p_W)},
                                  {"v_s", jsonVector(v_s)},
                                  {"v_e", jsonVector(v_e)},
                                  {"outside_limits", notes}}
                       .dump(2)
                << "\n";
      return 0;
    }
    std::cout << "Velocity of the point " << formatVector(p_L) << " of link " << name << " of " << model.name()
              << " at qpos: " << robot::formatQpos(q) << ", qvel: " << robot::formatQpos(qdot) << ".\n"
              << "  point in the link frame        p_L = " << formatVector(p_L) << " m\n"
              << "  point in the spatial frame     p_W = X_WL p_L = " << formatVector(p_W) << " m\n"
              << "  velocity in the spatial frame  v_s = d(p_W)/dt = " << formatVector(v_s) << " m/s\n"
              << "  velocity in the link frame     v_e = R_WL^-1 v_s = " << formatVector(v_e) << " m/s\n";
    for (const std::string& n : notes) std::cout << "note: " << n << "; evaluated there all the same\n";
    return 0;
  };
}

}  // namespace tools
