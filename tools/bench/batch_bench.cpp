// The scene runner and the batch: the runner's cost per step against a bare motor-driven Bullet step, and a
// batch of 200 toy-arm cases x 480 steps with one worker and with two.
#include <stdlib.h>
#include <sys/resource.h>

#include <filesystem>
#include <string>

#include "alloc_counter.h"
#include "bench_common.h"
#include "scenes/batch_runner.h"
#include "scenes/scene_loader.h"

namespace {

namespace fs = std::filesystem;

// a toy-arm scene of `cases` drive cases of 480 steps (2 s) each, logged every 24 steps (10 Hz)
std::string driveScene(const std::string& name, int cases, int offset) {
  std::string s = "name: " + name + "\nrobot:\n  urdf: toy_arm\ncases:\n";
  const auto& qs = bench::toyArmConfigurations();
  for (int c = 0; c < cases; ++c) {
    const Eigen::Vector3d& q = qs[static_cast<size_t>(offset + c) % qs.size()];
    s += "  - name: c" + std::to_string(c) + "\n    drive: [" + std::to_string(q[0]) + ", " + std::to_string(q[1]) +
         ", " + std::to_string(q[2]) + "]\n    steps: 480\n    log_every: 24\n";
  }
  return s;
}

// one scene of 8 cases run by the scene runner, logs included; reported per simulated step
void BM_SceneRunnerPerStep(benchmark::State& state) {
  const scenes::SceneDef scene = scenes::loadSceneString(driveScene("runner", 8, 0), "runner.yaml", ".");
  const robot::Model& model = bench::toyArm();
  long steps = 0;
  for (auto _ : state) {
    scenes::PoseLog log;
    const scenes::SceneOutcome o = scenes::runScene(scene, model, log);
    steps += o.steps;
    benchmark::DoNotOptimize(log.posesCsv().data());
  }
  state.SetItemsProcessed(steps);
  state.counters["ns/step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate |
                                                                                benchmark::Counter::kInvert);
}
BENCHMARK(BM_SceneRunnerPerStep)->Unit(benchmark::kMillisecond);

// 200 cases x 480 steps in 8 scene files, run as a batch with state.range(0) workers, outputs written
void BM_Batch200Cases(benchmark::State& state) {
  std::string dir = (fs::temp_directory_path() / "robosandbox_bench_XXXXXX").string();
  if (!mkdtemp(dir.data())) {
    state.SkipWithError("no temporary folder");
    return;
  }
  std::vector<scenes::SceneSource> sources;
  for (int i = 0; i < 8; ++i)
    sources.push_back({"s" + std::to_string(i) + ".yaml", driveScene("s" + std::to_string(i), 25, 25 * i)});
  scenes::BatchOptions options;
  options.out_dir = dir + "/out";
  options.jobs = static_cast<int>(state.range(0));
  long steps = 0;
  for (auto _ : state) {
    const scenes::BatchReport r = scenes::runBatch(sources, options);
    for (const auto& s : r.scenes) steps += s.steps;
    if (r.exitCode() != 0) state.SkipWithError("the batch failed");
  }
  state.SetItemsProcessed(steps);  // steps per second
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  fs::remove_all(dir);
}
BENCHMARK(BM_Batch200Cases)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
