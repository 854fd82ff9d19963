// MuJoCo's step beside ours, on the same URDFs (MuJoCo 2.2 reads URDF itself): the toy arm and the 7-DoF arm held
// at a configuration under gravity by joint torques, the bias forces of the step before plus a PD term (MuJoCo's
// way to hold an arm without actuators), at 1/240 s, with contacts off (our robot collides with nothing either).
// libmujoco is opened at run time (mujoco_api.h); without it the benchmarks skip. "hold_error" is the
// largest |q - target| at the end, rad or m.
#if defined(ROBOSANDBOX_BENCH_MUJOCO)  // tools/bench/CMakeLists.txt: where MuJoCo is installed
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "bench_common.h"
#include "mujoco_api.h"

namespace {


void mujocoHeldStep(benchmark::State& state, const char* urdf, const std::vector<double>& target) {
  const bench::MujocoApi* mj = bench::MujocoApi::get();
  if (!mj) {
    state.SkipWithError("MuJoCo is not installed (Debian: libmujoco-dev)");
    return;
  }
  char message[1000] = "";
  mjModel* m = mj->loadXML((std::string(ROBOSANDBOX_ASSETS_DIR "/") + urdf).c_str(), nullptr, message, sizeof message);
  if (!m || m->nq != static_cast<int>(target.size())) {
    state.SkipWithError(("MuJoCo: " + std::string(message)).c_str());
    return;
  }
  m->opt.timestep = 1.0 / 240.0;
  m->opt.disableflags |= mjDSBL_CONTACT;
  mjData* d = mj->makeData(m);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = target[static_cast<std::size_t>(i)];
  mj->forward(m, d);
  const double w = 40.0;  // rad/s, as the computed-torque drive's default bandwidth
  for (auto _ : state) {
    for (int i = 0; i < m->nv; ++i)
      d->qfrc_applied[i] =
          d->qfrc_bias[i] + w * w * (target[static_cast<std::size_t>(i)] - d->qpos[i]) - 2 * w * d->qvel[i];
    mj->step(m, d);
    benchmark::DoNotOptimize(d->xpos);
    benchmark::ClobberMemory();
  }
  double error = 0;
  for (int i = 0; i < m->nq; ++i) error = std::max(error, std::abs(d->qpos[i] - target[static_cast<std::size_t>(i)]));
  state.counters["hold_error"] = error;
}

void BM_MujocoToyArmHeldStep(benchmark::State& state) { mujocoHeldStep(state, "toy_arm.urdf", {0.7, -0.4, 0.3}); }
BENCHMARK(BM_MujocoToyArmHeldStep);
void BM_MujocoSevenDofHeldStep(benchmark::State& state) {
  mujocoHeldStep(state, "seven_dof_arm.urdf", {0.4, -0.6, 0.3, -1.2, 0.2, 0.8, -0.3});
}
BENCHMARK(BM_MujocoSevenDofHeldStep);

}  // namespace
#endif
