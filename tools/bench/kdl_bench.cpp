// The reference: KDL's recursive chain solver over the same URDF, every segment's frame of the chain from the
// base to a pad (KDL is a benchmark-only dependency).
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <stdexcept>

#include "alloc_counter.h"
#include "bench_common.h"

namespace {

void BM_KdlChainAllSegments(benchmark::State& state) {
  KDL::Tree tree;
  KDL::Chain chain;
  if (!kdl_parser::treeFromString(bench::toyArmUrdf(), tree) || !tree.getChain("base", "right_pad", chain)) {
    state.SkipWithError("KDL could not read the toy arm");
    return;
  }
  KDL::ChainFkSolverPos_recursive solver(chain);
  std::vector<KDL::Frame> frames(chain.getNrOfSegments());
  KDL::JntArray q(chain.getNrOfJoints());
  const auto& qs = bench::toyArmConfigurations();
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    const Eigen::Vector3d& qi = qs[i++ & 1023];
    for (unsigned j = 0; j < q.rows(); ++j) q(j) = qi[j];
    solver.JntToCart(q, frames, -1);
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
  state.counters["frames"] = static_cast<double>(frames.size());
}
BENCHMARK(BM_KdlChainAllSegments);

}  // namespace
