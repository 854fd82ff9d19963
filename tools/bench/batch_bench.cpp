// The scene runner and the batch: the runner's cost per step against a bare motor-driven Bullet step, and a
// batch of 200 toy-arm cases x 480 steps with one worker and with two.
#include <stdlib.h>
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "alloc_counter.h"
#include "bench_common.h"
#include "scenes/batch_runner.h"
#include "scenes/log_files.h"
#include "scenes/scene_loader.h"
#include "sim/world.h"

namespace {

namespace fs = std::filesystem;

// the cases of one scene of the batch below: 25 (200 cases in 8 files)
constexpr int kSceneCases = 25;

// a toy-arm scene of `cases` drive cases of 480 steps (2 s) each, logged every `log_every` steps (24: 10 Hz), driving to
// bench::toyArmConfigurations() from `offset` on (written exactly)
std::string driveScene(const std::string& name, int cases, int offset, int log_every = 24) {
  std::string s = "name: " + name + "\nrobot:\n  urdf: toy_arm\ncases:\n";
  const auto& qs = bench::toyArmConfigurations();
  for (int c = 0; c < cases; ++c) {
    const Eigen::Vector3d& q = qs[static_cast<size_t>(offset + c) % qs.size()];
    char line[160];
    std::snprintf(line, sizeof line, "  - name: c%d\n    drive: [%.17g, %.17g, %.17g]\n    steps: 480\n    log_every: %d\n",
                  c, q[0], q[1], q[2], log_every);
    s += line;
  }
  return s;
}

// one scene of the batch (25 cases) run by the scene runner, its logs streamed to files as the batch runner
// writes them (temporary files, committed at the end); reported per scene and per simulated step
void runnerSteps(benchmark::State& state, int log_every) {
  const scenes::SceneDef scene =
      scenes::loadSceneString(driveScene("runner", kSceneCases, 0, log_every), "runner.yaml", ".");
  const robot::Model& model = bench::toyArm();
  std::string dir = (fs::temp_directory_path() / "robosandbox_bench_XXXXXX").string();
  if (!mkdtemp(dir.data())) {
    state.SkipWithError("no temporary folder");
    return;
  }
  long steps = 0;
  for (auto _ : state) {
    // each run writes new files, as a batch does into a fresh output folder: the previous run's go untimed
    state.PauseTiming();
    fs::remove_all(dir + "/runner");
    state.ResumeTiming();
    scenes::LogFiles files(dir + "/runner", true);
    scenes::PoseLog log(files);
    const scenes::SceneOutcome o = scenes::runScene(scene, model, log);
    log.flush();
    files.commit();
    steps += o.steps;
  }
  fs::remove_all(dir);
  state.SetItemsProcessed(steps);
  state.counters["ns/step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate |
                                                                                benchmark::Counter::kInvert);
}
void BM_SceneRunnerPerStep(benchmark::State& state) { runnerSteps(state, 24); }
BENCHMARK(BM_SceneRunnerPerStep)->Unit(benchmark::kMillisecond);
// the same without the logs at 10 Hz (only each case's last step is logged): what the runner costs but for them
void BM_SceneRunnerNoLogsPerStep(benchmark::State& state) { runnerSteps(state, 0); }
BENCHMARK(BM_SceneRunnerNoLogsPerStep)->Unit(benchmark::kMillisecond);

// the same drives without the runner: a fresh World per case (built and aimed outside the timing), then 480
// bare World::step calls each (a Bullet step and the motors' speed clamps: see BM_WorldMotorStepAndRead against
// BM_BulletBareStep); reported, like the runner, per scene of 25 cases
void BM_WorldDriveSteps(benchmark::State& state) {
  const robot::Model& model = bench::toyArm();
  const auto& qs = bench::toyArmConfigurations();
  for (auto _ : state) {
    for (int c = 0; c < kSceneCases; ++c) {
      state.PauseTiming();
      {
        sim::World world(model);
        world.setMotorTargets(qs[static_cast<size_t>(c) % qs.size()]);
        state.ResumeTiming();
        for (int i = 0; i < 480; ++i) world.step();
        benchmark::DoNotOptimize(world.readLinkPoses().data());
        state.PauseTiming();
      }
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_WorldDriveSteps)->Unit(benchmark::kMillisecond);

// one link pose row of the logs, CSV and JSON Lines, with the analytic pose and the errors: 16 numbers of full
// precision, formatted into memory (the buffers handed on every 1000 rows, as a sink would take them)
void BM_PoseLogRow(benchmark::State& state) {
  auto log = std::make_unique<scenes::PoseLog>();
  const std::string scene = "runner", case_name = "c12", link = "link2";
  robot::Pose X_sim;
  X_sim.p = Eigen::Vector3d(0.7144523659878934, 0.35994140736278357, 1.7);
  X_sim.R = Eigen::AngleAxisd(0.7345678901234, Eigen::Vector3d(0.3, 0.5, 0.8).normalized()).toRotationMatrix();
  robot::Pose X_fk = X_sim;
  X_fk.p.y() += 1.1102230246251565e-16;
  long step = 0;
  for (auto _ : state) {
    log->addPose({&scene, &case_name, step, static_cast<double>(step) / 240.0, &link, &X_sim, &X_fk,
                  1.1102230246251565e-16, 5.551115123125783e-17});
    if (++step % 1000 == 0) log = std::make_unique<scenes::PoseLog>();
  }
}
BENCHMARK(BM_PoseLogRow);

// 200 cases x 480 steps in 8 scene files, run as a batch with state.range(0) workers, outputs written
void BM_Batch200Cases(benchmark::State& state) {
  std::string dir = (fs::temp_directory_path() / "robosandbox_bench_XXXXXX").string();
  if (!mkdtemp(dir.data())) {
    state.SkipWithError("no temporary folder");
    return;
  }
  std::vector<scenes::SceneSource> sources;
  for (int i = 0; i < 8; ++i)
    sources.push_back({"s" + std::to_string(i) + ".yaml",
                       driveScene("s" + std::to_string(i), kSceneCases, kSceneCases * i)});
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
