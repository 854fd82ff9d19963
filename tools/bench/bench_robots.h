// The arms of the benchmarks as both this project and KDL see them, built once per process.
#pragma once

#include <kdl/chain.hpp>
#include <vector>

#include "robot/model/model.h"
#include "robot/urdf/srdf_reader.h"
#include "world/body_def.h"

namespace bench {

/// One robot as both libraries see it: the model, the KDL chain from the root to the tip, and 1024 random
/// configurations within the limits (fixed seed).
struct BenchRobot {
  robot::Model model;
  int tip;          ///< the chain's last link in the model
  KDL::Chain chain;
  std::vector<Eigen::VectorXd> qs;
};

/// The toy arm, its chain from the base to the right pad.
const BenchRobot& toyArmRobot();
/// The 7-DoF arm (assets/seven_dof_arm.urdf), its chain from the base to the end effector.
const BenchRobot& sevenDof();

/// The panda of example-robot-data (ROBOSANDBOX_PANDA_URDF, else ../shared/robots beside the project), its chain
/// from panda_link0 to panda_hand; null where the file is not there.
const BenchRobot* panda();

/// The panda read from its file with its meshes (../shared/robots beside the project) and its SRDF's disabled
/// collision pairs, for the collision and planning benchmarks; null where the file is not there.
struct PandaWithMeshes {
  robot::Model model;
  std::vector<robot::DisabledCollision> disabled;
};
const PandaWithMeshes* pandaWithMeshes();

/// A static box of full edge lengths `size` centred at `at`, m.
world::BodyDef staticBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& at);

}  // namespace bench
