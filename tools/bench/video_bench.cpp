// Videos: a 10 s toy-arm case filmed at 30 fps, 640x480, against the same 301 frames taken as PNG snapshots (the
// same scene run, simulation included, on the real batch path); and a replay of a logged case at 320x240 without
// shadows, frames per second.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/renderer.h"
#include "robot/builtin/builtin_robots.h"
#include "scenes/batch_runner.h"
#include "drawing/scene_snapshots.h"
#include "drawing/scene_video.h"
#include "scenes/pose_log_reader.h"
#include "drawing/replay_video.h"

namespace {

namespace fs = std::filesystem;

const std::string kFolder = (fs::temp_directory_path() / "robosandbox_video_bench").string();

// a 10 s drive of the toy arm (2400 steps) filmed from one 640x480 camera: as a video at 30 fps, or as a snapshot
// every 8 steps (the same 301 frames)
std::string filmScene(bool video) {
  return std::string("name: film\nrobot: {urdf: toy_arm}\n"
                     "cameras:\n  - {name: cam, position: [8, -7, 5], look_at: [0, 0, 1.2], width: 640, height: 480}\n"
                     "cases:\n  - {name: reach, drive: [3.0, 1.0, 0.6], duration: 10.0, ") +
         (video ? "video: {camera: cam, fps: 30}" : "snapshots: {every: 8}") + "}\n";
}

void runFilm(benchmark::State& state, bool video) {
  fs::create_directories(kFolder);
  const std::string path = kFolder + (video ? "/video.yaml" : "/png.yaml");
  std::ofstream(path) << filmScene(video);
  scenes::BatchOptions options;
  options.out_dir = kFolder + (video ? "/out_video" : "/out_png");
  options.jobs = 1;
  if (video)
    options.videos = drawing::makeVideoWriter;
  else
    options.snapshots = drawing::makeSnapshotWriter;
  for (auto _ : state) {
    const scenes::BatchReport r = scenes::runBatch({{path, ""}}, options);
    if (r.exitCode() != 0) state.SkipWithError("the film scene failed");
  }
  state.counters["frames"] = 301;
}

void BM_FilmCaseVideo640x480(benchmark::State& state) { runFilm(state, true); }
BENCHMARK(BM_FilmCaseVideo640x480)->UseRealTime()->Iterations(1);

void BM_FilmCasePngSnapshots640x480(benchmark::State& state) { runFilm(state, false); }
BENCHMARK(BM_FilmCasePngSnapshots640x480)->UseRealTime()->Iterations(1);

// replay of a logged 10 s case (logged every 8 steps) at 30 fps, 320x240, no shadows: per frame
void BM_ReplayFrame320x240(benchmark::State& state) {
  fs::create_directories(kFolder);
  const std::string scene = kFolder + "/log.yaml";
  std::ofstream(scene) << "name: log\nrobot: {urdf: toy_arm}\n"
                          "cases:\n  - {name: reach, drive: [3.0, 1.0, 0.6], duration: 10.0, log_every: 8}\n";
  scenes::BatchOptions options;
  options.out_dir = kFolder + "/out_log";
  if (scenes::runBatch({{scene, ""}}, options).exitCode() != 0) state.SkipWithError("the logged scene failed");
  const scenes::CaseTrack track = scenes::readCaseTrack(options.out_dir + "/log/poses.csv", "reach");
  const robot::Model& model = robot::builtinRobotModel(*robot::findBuiltinRobot("toy_arm"));
  drawing::ReplayJob job;
  job.model = &model;
  job.camera.width = 320, job.camera.height = 240;
  job.track = &track;
  for (const robot::Link& l : model.links()) job.link_names.push_back(track.find(l.name));
  job.shadows = false;
  job.out = kFolder + "/replay.mp4";
  long frames = 0;
  for (auto _ : state) frames += drawing::replayVideo(job);
  state.SetItemsProcessed(frames);
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReplayFrame320x240)->UseRealTime()->Iterations(1);

}  // namespace
