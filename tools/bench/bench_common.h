// Shared inputs of the benchmarks: the toy arm read back from its generated URDF, and random configurations.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <ctime>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace bench {

/// The generated toy-arm URDF text.
const std::string& toyArmUrdf();
/// The toy arm as the loader reads it from its generated URDF.
const robot::Model& toyArm();
/// 1024 configurations of the toy arm drawn uniformly within its joint limits (fixed seed).
const std::vector<Eigen::Vector3d>& toyArmConfigurations();
/// CPU time of the whole process (every thread), milliseconds.
inline double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
/// Records heap allocations per iteration as the counter "allocs/iter"; pass the count from before the loop.
void reportAllocations(benchmark::State& state, std::uint64_t allocations_before);

}  // namespace bench
