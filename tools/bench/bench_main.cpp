// Runs every benchmark, then prints the medians' ratios against the project's performance targets.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "alloc_counter.h"
#include "bench_common.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

namespace bench {

const std::string& toyArmUrdf() {
  static const std::string text = robot::writeUrdf(robot::toyArmModel());
  return text;
}

const robot::Model& toyArm() {
  static const robot::Model model = robot::loadUrdfString(toyArmUrdf(), "toy_arm.urdf");
  return model;
}

const std::vector<Eigen::Vector3d>& toyArmConfigurations() {
  static const std::vector<Eigen::Vector3d> qs = [] {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> q1(0, 2 * M_PI), q2(-M_PI / 2, M_PI / 2), q3(-1, 1);
    std::vector<Eigen::Vector3d> out(1024);
    for (auto& q : out) q = Eigen::Vector3d(q1(rng), q2(rng), q3(rng));
    return out;
  }();
  return qs;
}

void reportAllocations(benchmark::State& state, std::uint64_t allocations_before) {
  const double per_iter =
      static_cast<double>(allocationCount() - allocations_before) / static_cast<double>(state.iterations());
  state.counters["allocs/iter"] = per_iter;
}

}  // namespace bench

namespace {

// Keeps the median of every benchmark's repetitions, by benchmark name.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_ns;
  /// the medians of the benchmarks' own counters, by benchmark name and counter
  std::map<std::string, std::map<std::string, double>> median_counters;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        for (const auto& [name, counter] : r.counters) median_counters[r.run_name.str()][name] = counter.value;
        // CPU time for the single-threaded benchmarks, what another process on a shared machine disturbs
        // least; real time for those that ask for it (the multi-threaded batch). Each in its benchmark's unit.
        median_ns[r.run_name.str()] =
            r.run_name.time_type.empty() ? r.GetAdjustedCPUTime() : r.GetAdjustedRealTime();
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

// One target line: `what` measured `value`, against a limit; returns whether it is met.
bool target(const char* what, double value, double limit, const char* unit) {
  const bool ok = value <= limit;
  std::printf("  %-64s %8.3f%s (target <= %g%s) %s\n", what, value, unit, limit, unit, ok ? "met" : "MISSED");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  // medians of repeated runs unless the caller asks otherwise
  std::vector<char*> args(argv, argv + argc);
  // and interleaved in random order, so that a disturbance hits a benchmark and its baseline alike
  std::string reps = "--benchmark_repetitions=9", agg = "--benchmark_report_aggregates_only=true",
              mix = "--benchmark_enable_random_interleaving=true";
  bool has_reps = false;
  for (int i = 1; i < argc; ++i) has_reps |= std::string(argv[i]).rfind("--benchmark_repetitions", 0) == 0;
  if (!has_reps) {
    args.push_back(reps.data());
    args.push_back(agg.data());
    args.push_back(mix.data());
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const auto& m = reporter.median_ns;
  auto has = [&](const char* a) { return m.count(a) > 0; };
  std::printf("\nTargets (medians of CPU time in this run):\n");
  bool all = true;
  if (has("BM_ClosedFormEndEffector"))
    all &= target("closed-form T(q) of the end effector", m.at("BM_ClosedFormEndEffector"), 25, " ns");
  if (has("BM_GenericForwardKinematics") && has("BM_KdlChainAllSegments"))
    all &= target("generic FK of every link / KDL JntToCart of all segments",
                  m.at("BM_GenericForwardKinematics") / m.at("BM_KdlChainAllSegments"), 0.3, "x");
  if (has("BM_SevenDofForwardKinematics") && has("BM_KdlSevenDofAllSegments"))
    all &= target("7-DoF arm: generic FK of every link / KDL JntToCart of all segments",
                  m.at("BM_SevenDofForwardKinematics") / m.at("BM_KdlSevenDofAllSegments"), 0.3, "x");
  for (const char* robot : {"ToyArm", "SevenDof"}) {
    const std::string kdl = std::string("BM_Kdl") + robot + "Jacobian";
    for (const char* frame : {"Space", "Body"}) {
      const std::string ours = std::string("BM_") + robot + frame + "Jacobian";
      const std::string what = std::string(robot) + " tip " + frame + " Jacobian with its FK / KDL JntToJac";
      if (has(ours.c_str()) && has(kdl.c_str())) all &= target(what.c_str(), m.at(ours) / m.at(kdl), 0.2, "x");
    }
  }
  // dynamics against KDL's chain solvers: inverse dynamics and the mass matrix <= 0.5x, forward dynamics <= 0.3x
  for (const char* robot : {"ToyArm", "SevenDof"})
    for (auto [what, limit] : {std::pair{"InverseDynamics", 0.5}, std::pair{"MassMatrix", 0.5},
                               std::pair{"ForwardDynamics", 0.3}}) {
      const std::string ours = std::string("BM_") + robot + what, kdl = std::string("BM_Kdl") + robot + what;
      const std::string line = std::string(robot) + " " + what + " / KDL";
      if (has(ours.c_str()) && has(kdl.c_str())) all &= target(line.c_str(), m.at(ours) / m.at(kdl), limit, "x");
    }
  // inverse kinematics: the median time of one solve / KDL's LMA on the same targets, and the success rate
  const auto counter = [&](const std::string& name, const char* c) {
    const auto it = reporter.median_counters.find(name);
    return it == reporter.median_counters.end() || !it->second.count(c) ? -1.0 : it->second.at(c);
  };
  for (const char* robot : {"SevenDof", "Panda"}) {
    const std::string ours = std::string("BM_Ik") + robot + "FullPose/iterations:1",
                      kdl = std::string("BM_KdlLma") + robot + "FullPose/iterations:1";
    const double t_ours = counter(ours, "median_us"), t_kdl = counter(kdl, "median_us");
    if (t_ours > 0 && t_kdl > 0)
      all &= target((std::string(robot) + " IK full pose from zero: median solve / KDL LMA").c_str(), t_ours / t_kdl,
                    0.3, "x");
    const double success = counter(ours, "success");
    if (success >= 0)
      all &= target((std::string(robot) + " IK full pose from zero: failures within 1e-6 m and rad").c_str(),
                    1.0 - success, 0.001, "");
    if (counter(kdl, "success") >= 0)
      std::printf("  %-64s %8.4f (reference)\n", (std::string(robot) + " KDL LMA success rate").c_str(),
                  counter(kdl, "success"));
  }
  {
    const std::string plan = "BM_PlanPandaTableShelf/iterations:1";
    if (counter(plan, "success") >= 0) {
      all &= target("planning the panda around a table and shelf: failed queries", 1.0 - counter(plan, "success"), 0,
                    "");
      all &= target("planning the panda around a table and shelf: median plan", counter(plan, "median_ms"), 50, " ms");
      all &= target("planning the panda around a table and shelf: slowest plan", counter(plan, "max_ms"), 1000, " ms");
    }
  }
  if (has("BM_CollisionCheckPandaTableFiveBoxes"))
    all &= target("collision check: panda against a table and five boxes", m.at("BM_CollisionCheckPandaTableFiveBoxes"),
                  20, " us");
  if (has("BM_WorldSetConfigurationAndRead") && has("BM_BulletSetJointPosAndForwardKinematics"))
    all &= target("World kinematic set + readback / Bullet setJointPos + forwardKinematics",
                  m.at("BM_WorldSetConfigurationAndRead") / m.at("BM_BulletSetJointPosAndForwardKinematics"), 1.1,
                  "x");
  if (has("BM_WorldMotorStepNoFeedForward") && has("BM_BulletBareStep"))
    all &= target("World motor step + readback, no feed-forward / bare Bullet step",
                  m.at("BM_WorldMotorStepNoFeedForward") / m.at("BM_BulletBareStep"), 1.05, "x");
  if (has("BM_WorldMotorStepAndRead") && has("BM_WorldMotorStepNoFeedForward"))
    all &= target("World motor step with feed-forward torques / without",
                  m.at("BM_WorldMotorStepAndRead") / m.at("BM_WorldMotorStepNoFeedForward"), 1.1, "x");
  for (auto [ct, motors, what] :
       {std::tuple{"BM_WorldComputedTorqueStep", "BM_WorldMotorStepAndRead", "toy arm"},
        std::tuple{"BM_SevenDofComputedTorqueStep", "BM_SevenDofMotorStep", "7-DoF arm"}})
    if (has(ct) && has(motors))
      all &= target((std::string("computed-torque step / motor step with feed-forward, ") + what).c_str(),
                    m.at(ct) / m.at(motors), 0.6, "x");
  // the drives a 7-DoF arm can hold a target with, against MuJoCo's held step of the same URDF
  for (auto [ours, what] : {std::pair{"BM_SevenDofMotorStep", "Bullet's motors with feed-forward"},
                            std::pair{"BM_SevenDofComputedTorqueStep", "the computed-torque drive"},
                            std::pair{"BM_SevenDofPdDriveStep", "spring-damper drives, gravity compensated"}})
    if (has(ours) && has("BM_MujocoSevenDofHeldStep"))
      std::printf("  %-64s %8.3fx (target <= 3x for the default drive)\n",
                  (std::string("7-DoF held step, ") + what + " / MuJoCo").c_str(),
                  m.at(ours) / m.at("BM_MujocoSevenDofHeldStep"));
  // what Bullet's own step costs without motors: the least a computed-torque step can cost
  if (has("BM_WorldPassiveStep") && has("BM_WorldMotorStepAndRead"))
    std::printf("  %-64s %8.3fx (the floor of the line above)\n", "toy arm: Bullet step without motors / motor step",
                m.at("BM_WorldPassiveStep") / m.at("BM_WorldMotorStepAndRead"));
  // rendering runs on llvmpipe's threads: real time, in milliseconds
  for (auto [name, what, limit] : {std::tuple{"BM_RenderShadowsMsaa640x480Png/real_time",
                                              "render 640x480 with shadows and 4x MSAA, PNG encoded", 12.0},
                                   std::tuple{"BM_RenderPlain640x480Png/real_time",
                                              "render 640x480 without shadows or MSAA, PNG encoded", 4.0},
                                   std::tuple{"BM_RenderCommandProcess/real_time",
                                              "robosandbox render as a process, start to PNG on disk", 250.0}})
    if (has(name)) all &= target(what, m.at(name) / 1e6, limit, " ms");
  // the PNG image data compressed by libdeflate in a chunk framed by hand, kept while at least 1.5x faster than
  // zlib through libpng (image/png.cpp); one thread each, so real time is CPU time
  if (has("BM_PngEncodeRgb640x480Zlib/real_time") && has("BM_PngEncodeRgb640x480/real_time")) {
    const double speedup = m.at("BM_PngEncodeRgb640x480Zlib/real_time") / m.at("BM_PngEncodeRgb640x480/real_time");
    const bool ok = speedup >= 1.5;
    std::printf("  %-64s %8.3fx (target >= 1.5x) %s\n", "PNG of a 640x480 frame: zlib through libpng / libdeflate",
                speedup, ok ? "met" : "MISSED");
    all &= ok;
  }
  if (has("BM_FilmCaseVideo640x480/iterations:1/real_time") && has("BM_FilmCasePngSnapshots640x480/iterations:1/real_time"))
    all &= target("10 s case filmed at 30 fps, 640x480: video / the same frames as PNG snapshots",
                  m.at("BM_FilmCaseVideo640x480/iterations:1/real_time") /
                      m.at("BM_FilmCasePngSnapshots640x480/iterations:1/real_time"),
                  1.5, "x");
  // 301 frames per replay; the target is a rate, so its inverse is checked: seconds per 1000 frames
  if (has("BM_ReplayFrame320x240/iterations:1/real_time")) {
    const double fps = 301.0 / (m.at("BM_ReplayFrame320x240/iterations:1/real_time") / 1e9);
    const bool ok = fps >= 150.0;
    std::printf("  %-64s %8.1f frames/s (target >= 150 frames/s) %s\n",
                "replay of a logged case, 320x240, no shadows, H.264", fps, ok ? "met" : "MISSED");
    all &= ok;
  }
  if (has("BM_LoadRobot50Meshes") && has("BM_Urdfdom50MeshesAssimp"))
    all &= target("robot with 50 mesh files: load + read meshes / urdfdom + assimp alone",
                  m.at("BM_LoadRobot50Meshes") / m.at("BM_Urdfdom50MeshesAssimp"), 1.5, "x");
  if (has("BM_LoadChain/10000") && has("BM_UrdfdomChain/10000"))
    std::printf("  %-64s %8.3fx (for comparison: urdfdom is the floor)\n",
                "10000-link chain: load / urdfdom alone", m.at("BM_LoadChain/10000") / m.at("BM_UrdfdomChain/10000"));
  if (has("BM_LoadChain/10000") && has("BM_LoadChain/1000"))
    all &= target("load of a chain, cost per link: 10000 links / 1000 links",
                  m.at("BM_LoadChain/10000") / (10 * m.at("BM_LoadChain/1000")), 1.2, "x");
  if (has("BM_SceneRunnerPerStep") && has("BM_WorldDriveSteps"))
    all &= target("scene runner per step (logs at 10 Hz) / bare World steps of the same drives",
                  m.at("BM_SceneRunnerPerStep") / m.at("BM_WorldDriveSteps"), 1.1, "x");
  if (has("BM_SceneRunnerPerStep") && has("BM_BulletBareStep"))
    std::printf("  %-64s %8.3fx (for comparison: a held arm solves fewer active rows than a moving one)\n",
                "scene runner per step / bare Bullet step holding still",
                m.at("BM_SceneRunnerPerStep") / (25 * 480) * 1e6 / m.at("BM_BulletBareStep"));
  if (has("BM_Batch200Cases/1/iterations:3/real_time") && has("BM_Batch200Cases/2/iterations:3/real_time")) {
    const double speedup =
        m.at("BM_Batch200Cases/1/iterations:3/real_time") / m.at("BM_Batch200Cases/2/iterations:3/real_time");
    const bool ok = speedup >= 1.8;
    std::printf("  %-64s %8.3fx (target >= 1.8x on an idle 2-core machine) %s\n", "batch of 200 cases: -j 1 time / -j 2 time",
                speedup, ok ? "met" : "MISSED");
    all &= ok;
  }
  return all ? 0 : 1;
}
