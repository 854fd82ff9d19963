// The arms of the benchmarks as both this project and KDL see them, built once per process.
#pragma once

#include <kdl/chain.hpp>
#include <vector>

#include "robot/model/model.h"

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

}  // namespace bench
