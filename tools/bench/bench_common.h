// Shared inputs of the benchmarks: the toy arm read back from its generated URDF, and random configurations.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model.h"

namespace bench {

/// The generated toy-arm URDF text.
const std::string& toyArmUrdf();
/// The toy arm as the loader reads it from its generated URDF.
const robot::Model& toyArm();
/// 1024 configurations of the toy arm drawn uniformly within its joint limits (fixed seed).
const std::vector<Eigen::Vector3d>& toyArmConfigurations();
/// Records heap allocations per iteration as the counter "allocs/iter"; pass the count from before the loop.
void reportAllocations(benchmark::State& state, std::uint64_t allocations_before);

}  // namespace bench
