// robosandbox dynamics [--robot ...] --qpos ... [--qvel ...] [--qacc ... | --torque ...] [--floating-base
// [--base-twist V] [--base-acc A]] [--json]
// The rigid-body dynamics of the model at a fixed base: inverse dynamics (the torques for given accelerations) or
// forward dynamics (the accelerations under given torques), with the mass matrix, the gravity and Coriolis
// torques, the energies, the mass and the centre of mass. With --floating-base the root is free: inverse dynamics
// also gives the wrench on the root, forward dynamics the root's acceleration, with the (6 + dof) mass matrix.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "robot/dynamics/dynamics.h"
#include "robot/dynamics/floating_dynamics.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/number_text.h"
#include "tools/pose_output.h"

namespace tools {
namespace {

// a vector option with one value per value of q, zero when not given
Eigen::VectorXd perJoint(const robot::Model& model, const std::string& text, const char* what, const char* unit) {
  if (text.empty()) return Eigen::VectorXd::Zero(model.dof());
  const Eigen::VectorXd v = parseValueList(text, what);
  if (v.size() != model.dof())
    throw UsageError(std::string(what) + ": expected " + std::to_string(model.dof()) + " " + unit + ", got " +
                     std::to_string(v.size()));
  return v;
}

std::vector<double> values(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::vector<std::vector<double>> rows(const Eigen::MatrixXd& M) {
  std::vector<std::vector<double>> out;
  for (Eigen::Index r = 0; r < M.rows(); ++r) out.push_back(values(M.row(r).transpose()));
  return out;
}

// six values [v; w] of a root twist or acceleration, zero when not given
robot::Vector6d sixValues(const std::string& text, const char* what) {
  if (text.empty()) return robot::Vector6d::Zero();
  const Eigen::VectorXd v = parseValueList(text, what);
  if (v.size() != 6) throw UsageError(std::string(what) + ": expected 6 values [v; w], got " + std::to_string(v.size()));
  return robot::Vector6d(v);
}

}  // namespace

CommandAction addDynamicsCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos, qvel, qacc, torque, base_twist, base_acc;
    bool json = false, floating = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "dynamics", "Inverse or forward dynamics at a fixed base: torques or accelerations, mass matrix, energies");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  cmd->add_option("--qvel", o->qvel, "Joint velocities, same order (rad/s or m/s; default 0)");
  CLI::Option* qacc = cmd->add_option("--qacc", o->qacc, "Joint accelerations (rad/s^2 or m/s^2): gives the torques");
  CLI::Option* torque =
      cmd->add_option("--torque", o->torque, "Joint torques or forces (N m or N): gives the accelerations");
  qacc->excludes(torque);
  cmd->add_flag("--floating-base", o->floating,
                "A free-floating root: the wrench on it (inverse) or its acceleration (forward) besides the joints'");
  cmd->add_option("--base-twist", o->base_twist,
                  "With --floating-base: the root's twist VX,VY,VZ,WX,WY,WZ in its frame (m/s, "
                  "rad/s; default 0)");
  CLI::Option* base_acc = cmd->add_option(
      "--base-acc", o->base_acc,
      "With --floating-base and --qacc: the root's spatial acceleration in its frame (m/s^2, rad/s^2; default 0)");
  base_acc->excludes(torque);
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] {
    const robot::Model model = loadRobot(o->robot);
    model.requireOneValuePerJoint("dynamics");
    const Eigen::VectorXd q = parseQpos(o->qpos, model);
    const std::vector<std::string> notes = checkJointValues(model, q);
    const Eigen::VectorXd qd = perJoint(model, o->qvel, "--qvel", "joint velocities");
    if (!o->floating && (!o->base_twist.empty() || !o->base_acc.empty()))
      throw UsageError(std::string(o->base_twist.empty() ? "--base-acc" : "--base-twist") +
                       ": only with --floating-base");
    const robot::Vector6d V_R = sixValues(o->base_twist, "--base-twist");
    robot::Vector6d A_R = sixValues(o->base_acc, "--base-acc"), wrench = robot::Vector6d::Zero();
    robot::DynamicsData data(model);
    const Eigen::MatrixXd M = robot::massMatrix(model, data, q);
    const Eigen::VectorXd g = robot::gravityTorques(model, data, q);
    const Eigen::VectorXd c = robot::coriolisTorques(model, data, q, qd);
    const bool forward = !o->torque.empty();
    Eigen::VectorXd qdd, tau;
    Eigen::MatrixXd M_free;  // the free robot's, with --floating-base
    if (forward) {
      tau = perJoint(model, o->torque, "--torque", "joint torques");
      if (model.dof() > 0 && Eigen::LLT<Eigen::MatrixXd>(M).info() != Eigen::Success)
        throw UsageError("dynamics: the mass matrix of " + model.name() +
                         " is singular (a joint moves no mass): --torque has no unique answer");
    } else {
      qdd = perJoint(model, o->qacc, "--qacc", "joint accelerations");
    }
    if (o->floating) {
      M_free = robot::floatingMassMatrix(model, data, q);
      if (forward) {
        const Eigen::VectorXd nu_dot = robot::floatingForwardDynamics(model, data, q, V_R, qd, tau);
        A_R = nu_dot.head<6>();
        qdd = nu_dot.tail(model.dof());
      } else {
        const Eigen::VectorXd tau_free = robot::floatingInverseDynamics(model, data, q, V_R, qd, A_R, qdd);
        wrench = tau_free.head<6>();
        tau = tau_free.tail(model.dof());
      }
    } else if (forward) {
      qdd = robot::forwardDynamics(model, data, q, qd, tau);
    } else {
      tau = robot::inverseDynamics(model, data, q, qd, qdd);
    }
    const double kinetic = o->floating ? robot::floatingKineticEnergy(model, data, q, V_R, qd)
                                       : robot::kineticEnergy(model, data, q, qd);
    const double potential = robot::potentialEnergy(model, data, q);
    const Eigen::Vector3d com = robot::centreOfMass(model, data, q);
    if (!(qdd.allFinite() && tau.allFinite() && M.allFinite() && A_R.allFinite() && wrench.allFinite() &&
          std::isfinite(kinetic) && std::isfinite(potential)))
      throw UsageError("dynamics: the result overflows for these values (it is not finite)");
    if (o->json) {
      nlohmann::ordered_json j;
      j["robot"] = model.name();
      j["joints"] = movableJointNames(model);
      j["qpos"] = values(q);
      j["qvel"] = values(qd);
      j["qacc"] = values(qdd);
      j["tau"] = values(tau);
      if (o->floating) {
        j["floating_base"] = true;
        j["base_twist"] = values(V_R);
        j["base_acc"] = values(A_R);
        j["base_wrench"] = values(wrench);
      }
      j["mass_matrix"] = rows(M);
      if (o->floating) j["floating_mass_matrix"] = rows(M_free);
      j["gravity"] = values(g);
      j["coriolis"] = values(c);
      j["kinetic_energy"] = kinetic;
      j["potential_energy"] = potential;
      j["mass"] = model.totalMass();
      j["com"] = values(com);
      j["outside_limits"] = notes;
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << (forward ? "Forward" : "Inverse") << " dynamics of " << model.name()
              << (o->floating ? " with a free-floating root at the origin" : " at a fixed base") << ", qpos "
              << robot::formatQpos(q) << ", qvel " << robot::formatQpos(qd);
    if (o->floating) std::cout << ", root twist [v; w] " << formatVector(V_R) << " (root frame)";
    std::cout << ", gravity (0, 0, -9.81) m/s^2.\n";
    const std::string root_acc = "  root acceleration       A_R = " + formatVector(A_R) + " (m/s^2, rad/s^2, root frame)\n";
    if (forward)
      std::cout << "  torques                 tau = " << formatVector(tau) << " (N m or N)\n"
                << (o->floating ? root_acc : "") << "  accelerations           qacc = "
                << (o->floating ? "" : "M^-1 (tau - C qvel - g) = ") << formatVector(qdd) << " (rad/s^2 or m/s^2)\n";
    else
      std::cout << (o->floating ? root_acc : "") << "  accelerations           qacc = " << formatVector(qdd)
                << " (rad/s^2 or m/s^2)\n"
                << (o->floating ? "  wrench on the root      [f; n] = " + formatVector(wrench) +
                                      " (N, N m, root frame: 0 for a motion the free robot makes by itself)\n"
                                : std::string())
                << "  torques                 tau = " << (o->floating ? "" : "M qacc + C qvel + g = ")
                << formatVector(tau) << " (N m or N)\n";
    if (o->floating)
      std::cout << "  mass matrix of the free robot (root twist first, then q):\n" << formatMatrix(M_free, "    ");
    else
      std::cout << "  gravity torques         g = " << formatVector(g) << " (what holds qpos still)\n"
                << "  Coriolis, centrifugal   C qvel = " << formatVector(c) << "\n"
                << "  mass matrix M:\n"
                << formatMatrix(M, "    ");
    std::cout << "  kinetic energy " << robot::formatNumber(kinetic) << " J, potential energy "
              << robot::formatNumber(potential) << " J\n"
              << "  mass " << robot::formatNumber(model.totalMass()) << " kg, centre of mass " << formatVector(com)
              << " m in the world frame\n";
    for (const std::string& n : notes) std::cout << "note: " << n << "; evaluated there all the same\n";
    return 0;
  };
}

}  // namespace tools
