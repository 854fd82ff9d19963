// robosandbox run [SCENE|DIR...] [--scene-list FILE] [--out DIR] [-j N] [--resume] [--shard K/N] [--tolerance T]
// Without scenes: the built-in default job, the homework's Fig. 2 simulated and checked.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>

#include "scenes/batch_runner.h"
#include "scenes/builtin_scene.h"
#include "scenes/scene_loader.h"
#include "tools/render_module_loader.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/executable_folder.h"
#include "tools/stop_signals.h"

namespace tools {
namespace {

// The drawing module of a scene's output.gl (auto: the one --gl chose), loaded on first use.
const drawing::RenderModule& sceneModule(const scenes::SceneDef& scene) {
  return renderModule(parseGlApi(scene.output.gl, "output.gl"));
}

// A scene's snapshot handler that loads the render module, and has it make the real handler, only when a case
// first asks for a snapshot: a batch that takes none never loads the renderer.
scenes::SnapshotFn lazySnapshotWriter(const scenes::SceneDef& scene, const robot::Model& model,
                                      const std::string& folder) {
  auto made = std::make_shared<std::optional<scenes::SnapshotFn>>();
  return [made, &scene, &model, folder](const scenes::CaseDef& c, long step, const std::vector<robot::Pose>& X_WL,
                                        const std::vector<robot::Pose>& X_WB) {
    if (!*made) *made = sceneModule(scene).snapshot_writer(scene, model, folder);
    if (**made) (**made)(c, step, X_WL, X_WB);
  };
}

// A scene's video writer that loads the render module only when a case's first frame comes.
scenes::VideoFn lazyVideoWriter(const scenes::SceneDef& scene, const robot::Model& model, const std::string& folder) {
  auto made = std::make_shared<std::optional<scenes::VideoFn>>();
  return [made, &scene, &model, folder](const scenes::CaseDef& c, long frame, const std::vector<robot::Pose>& X_WL,
                                        const std::vector<robot::Pose>& X_WB) {
    if (!*made) *made = sceneModule(scene).video_writer(scene, model, folder);
    (**made)(c, frame, X_WL, X_WB);
  };
}


std::string verdict(const scenes::BatchResults& r, double tolerance_override) {
  char line[320];
  if (r.interrupted) return "STOPPED: the run was interrupted; finished scenes are complete, the rest wrote nothing\n";
  if (r.size() == 1) {
    const scenes::SceneReport s = r.at(0);
    if (s.status == scenes::SceneStatus::Error) return "";  // its one-line reason is on stderr
    const bool ok = s.status == scenes::SceneStatus::Passed || s.status == scenes::SceneStatus::Skipped;
    const double t = tolerance_override >= 0 ? tolerance_override : s.tolerance;
    char t_text[32];
    // the shortest text that reads back as t (formatNumber would write 1e-20 as 0)
    *std::to_chars(t_text, t_text + sizeof t_text - 1, t).ptr = '\0';
    const std::string tol = t >= 0 ? std::string(t_text) + " m and rad" : "each case's tolerance";
    const bool dynamics = s.dynamics_error >= 0 || std::isnan(s.dynamics_error);
    char dyn[160] = "";
    if (dynamics)
      std::snprintf(dyn, sizeof dyn, "Bullet's joint accelerations %s the model's dynamics in the passive cases "
                    "(largest relative mismatch %.3g)", ok ? "agree with" : "do NOT agree with", s.dynamics_error);
    if (dynamics && s.links_checked == 0)
      return std::string(ok ? "PASS: " : "FAIL: ") + dyn + "\n" +
             (s.status == scenes::SceneStatus::Skipped ? "(not run again: " + s.note + ")\n" : "");
    if (ok && s.links_checked == 0)
      return std::string("PASS: ") +
             (s.status == scenes::SceneStatus::Skipped ? "(not run again: " + s.note + ") " : "") +
             "nothing to compare: no case of the scene checks link poses against the analytic model\n";
    std::snprintf(line, sizeof line,
                  "%s: %d link poses of %d configurations %s the analytic model within %s (largest deviation "
                  "%.3g m, %.3g rad)\n",
                  ok ? "PASS" : "FAIL", s.links_checked, s.cases, ok ? "agree with" : "do NOT agree with", tol.c_str(),
                  s.position_error, s.rotation_error);
    std::string out = line;
    if (dynamics) out += std::string("  and ") + dyn + "\n";
    if (s.status == scenes::SceneStatus::Skipped) out += "(not run again: " + s.note + ")\n";
    return out;
  }
  int passed = 0, failed = 0, errors = 0, skipped = 0;
  r.forEach([&](const scenes::SceneReport& s) {
    passed += s.status == scenes::SceneStatus::Passed || s.status == scenes::SceneStatus::Skipped;
    failed += s.status == scenes::SceneStatus::Failed || s.status == scenes::SceneStatus::Interrupted;
    errors += s.status == scenes::SceneStatus::Error;
    skipped += s.status == scenes::SceneStatus::Skipped;
  });
  std::snprintf(line, sizeof line, "%s: %d of %zu scenes passed, %d failed, %d could not run, %d already complete\n",
                failed + errors == 0 ? "PASS" : "FAIL", passed, r.size(), failed, errors, skipped);
  return line;
}

// in a build tree with the Python package, the line that says how to start Python with it (build/robosandbox-python
// beside build/tools/robosandbox), else ""
std::string pythonHint() {
  const std::filesystem::path folder = executableFolder();
  if (folder.empty()) return "";
  const std::filesystem::path launcher = folder.parent_path() / "robosandbox-python";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(launcher, ec)) return "";
  std::filesystem::path shown = std::filesystem::proximate(launcher, ec);
  if (ec || shown.empty()) shown = launcher;
  const std::string text = shown.is_absolute() || shown.string().rfind("../", 0) == 0 ? shown.string()
                                                                                      : "./" + shown.string();
  return "Python with this build's robosandbox module: " + text + " (e.g. " + text +
         " -c 'import robosandbox'; examples/ has scripts)\n";
}

}  // namespace

CommandAction addRunCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> scenes;
    std::vector<std::string> lists;
    std::string out = "out";
    int jobs = 0;
    bool resume = false;
    std::string shard;
    double tolerance = -1;
    bool allow_large = false;
    bool video = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run scene files (without any: the built-in job, the toy arm's Fig. 2 simulated and checked)");
  cmd->add_option("scenes", o->scenes,
                  "Scene files (YAML, see scenes/README.md) and folders of them: a folder runs every *.yaml and "
                  "*.yml in it and its subfolders, sorted by path");
  cmd->add_option("--scene-list", o->lists,
                  "A file naming scenes, one path a line (relative to the file's folder; empty lines and lines "
                  "starting with # skipped); may be given more than once, after the scenes given directly")
      ->allow_extra_args(false)  // one file a --scene-list: the scenes after it stay scenes
      ->check(nonEmpty("a file name"));
  addGlOption(cmd);
  cmd->add_option("--out", o->out, "Folder for the outputs, one subfolder per scene")
      ->capture_default_str()
      ->check(nonEmpty("a folder name"));
  cmd->add_option("-j,--jobs", o->jobs, "Scenes run at once (default: one per core)")
      ->transform(wholeNumber(1, 1024));
  cmd->add_flag("--resume", o->resume,
                "Skip scenes that passed before with the same inputs and whose outputs are all there");
  cmd->add_option("--shard", o->shard, "Run only shard K of N (K/N) of the scenes, a stable split")
      ->check(nonEmpty("K/N"));
  cmd->add_option("--tolerance", o->tolerance, "Largest deviation that passes, m and rad (default: each case's)")
      ->check(positiveNumber());
  cmd->add_flag("--video", o->video,
                "A video of every case (CASE_CAMERA.mp4, H.264): the scene's first camera at 30 fps unless the case "
                "gives its own `video:`");
  cmd->add_flag("--allow-large", o->allow_large,
                "Run scenes whose logs and snapshots are estimated above 20 GB instead of refusing them");
  return [o] {
    // the scenes, listed on disk: a million files take no memory (and no shell glob past ARG_MAX)
    const bool builtin = o->scenes.empty() && o->lists.empty();
    scenes::SceneList sources;
    if (!o->shard.empty()) {
      const auto [k, n] = parseShard(o->shard);
      sources.keepShard(k, n);
    }
    try {
      if (builtin) sources.add({"<built-in>", scenes::builtinFig2Scene()});
      for (const std::string& path : o->scenes) scenes::addSceneArgument(sources, path);
      for (const std::string& list : o->lists) scenes::addSceneListFile(sources, list);
    } catch (const scenes::SceneListError& e) {  // before anything is written
      throw UsageError(e.what());
    }

    std::optional<StopSignals> signals(std::in_place);  // until the batch ends
    scenes::BatchOptions options;
    options.out_dir = o->out;
    options.jobs = o->jobs;
    options.resume = o->resume;
    options.tolerance = o->tolerance;
    options.allow_large = o->allow_large;
    options.stop = &StopSignals::stopRequested();
    options.snapshots = lazySnapshotWriter;
    options.videos = lazyVideoWriter;
    options.plots = [](const scenes::SceneDef& scene, const std::string& folder) {
      return sceneModule(scene).scene_plots(scene, folder);
    };
    options.video_every_case = o->video;
    // a line per scene for batches; on a terminal, a live line with steps/s and the time left, also for one scene
    options.progress_bar = isatty(STDERR_FILENO) == 1;
    options.progress = sources.size() > 1 || options.progress_bar ? &std::cerr : nullptr;
    const scenes::BatchResults r = scenes::runBatch(sources, options);
    signals.reset();

    // the reports are read back from disk one scene at a time, in the order given, once per part of the output
    // the robot loader's warnings, once per robot file (memory grows only with the different warnings)
    std::set<std::string> warned;
    r.forEach([&warned](const scenes::SceneReport& s) {
      for (const std::string& w : s.warnings)
        if (warned.insert(w).second) std::cerr << w << "\n";
    });
    bool any_files = false;
    r.forEach([&any_files](const scenes::SceneReport& s) {
      std::cout << s.figure;
      any_files = any_files || !s.files.empty();
    });
    const bool one = r.size() == 1;
    const scenes::SceneReport first = one ? r.at(0) : scenes::SceneReport{};
    if (one && !first.case_lines.empty()) {
      std::cout << "\nChecked against the analytic model:\n";
      for (const std::string& line : first.case_lines) std::cout << line << "\n";
    }
    std::vector<std::string> files = first.files;  // one scene's: a batch of many says only where they are
    // the built-in job also draws the homework's Fig. 1: the arm at each configuration, from one camera
    if (builtin && one && !r.interrupted && first.status != scenes::SceneStatus::Error) {
      const scenes::SceneDef fig2 = scenes::loadSceneString(scenes::builtinFig2Scene(), "<built-in>", ".");
      std::vector<Eigen::VectorXd> qs;
      for (const scenes::CaseDef& c : fig2.cases) qs.push_back(c.q);
      const std::vector<std::string> images = renderModule().write_fig1(loadRobot(fig2.robot), qs, o->out);
      files.insert(files.end(), images.begin(), images.end());
    }
    if (r.size() > 1) {
      if (any_files) std::cout << "outputs in " << o->out << "/<scene>/\n";
    } else if (!files.empty()) {
      std::cout << "wrote";
      for (size_t i = 0; i < files.size(); ++i) std::cout << (i ? ", " : " ") << files[i];
      std::cout << "\n";
    }
    if (r.size() > 1) {
      std::cout << "\n";
      scenes::writeSummaryTable(r, std::cout);
    }
    // a scene that could not run is bad input: its reason goes to stderr as one line
    r.forEach([](const scenes::SceneReport& s) {
      if (s.status == scenes::SceneStatus::Error) std::cerr << "robosandbox: error: " << s.error << "\n";
    });
    std::cout << verdict(r, o->tolerance);
    // the built-in job is a new user's first command: its last line says how to go on in Python
    if (builtin && !r.interrupted) std::cout << pythonHint();
    if (r.interrupted) return StopSignals::exitCode();
    return r.exitCode();
  };
}

}  // namespace tools
