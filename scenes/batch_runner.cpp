#include "scenes/batch_runner.h"

#include <nlohmann/json.hpp>


#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <set>
#include <ostream>
#include <thread>

#include "io/atomic_file.h"
#include "io/folder_lock.h"
#include "scenes/batch_plan.h"
#include "scenes/log_files.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_loader.h"

namespace scenes {
namespace {

namespace fs = std::filesystem;

// removes an earlier run's output file; anything else of that name (a folder, a FIFO) is the user's: refused
void removeOldOutput(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec || !fs::exists(st)) return;
  if (!fs::is_regular_file(st) && !fs::is_symlink(st))
    throw io::OutputError(path + ": is " + (fs::is_directory(st) ? "a folder" : "not a regular file") +
                          ", where the scene writes a file of that name; move it or choose another --out");
  fs::remove(path, ec);
}

// refuses a folder at `path`, where the scene writes a file of that name
void checkNotAFolder(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(path, ec)))
    throw io::OutputError(path + ": is a folder, where the scene writes a file of that name; move it or choose "
                          "another --out");
}

// a scene's folder is a real folder inside --out (or not there yet): a symbolic link there would take every output
// of the scene somewhere else
void checkSceneFolder(const std::string& folder) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder, ec);
  if (ec || !fs::exists(st) || fs::is_directory(st)) return;
  throw io::OutputError(folder + ": is " + (fs::is_symlink(st) ? "a symbolic link" : "not a folder") +
                        "; a scene's outputs go only into a real folder inside --out: remove it or choose another "
                        "--out");
}

// a fresh folder inside the scene's folder that the run writes into, swapped in once the scene is done
// ("FOLDER/.run.tmp.XXXXXX", the temporaries' pattern: one a killed run left is swept by the next)
std::string makeStage(const std::string& folder) {
  std::string stage = folder + "/.run.tmp.XXXXXX";
  if (!::mkdtemp(stage.data()))
    throw io::OutputError(folder + ": cannot make a folder to write the run in: " + std::strerror(errno));
  return stage;
}

// the finished run's files from `stage` into `folder`, its summary last, and the earlier run's images and logs
// that this run did not write taken away. Until this moment the earlier results are whole: a run that fails or is
// stopped before it leaves them as they were.
void swapIn(const std::string& stage, const std::string& folder) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(stage)) names.push_back(e.path().filename().string());
  // a folder where a file goes is the user's: refused before anything of the earlier run is touched (a link,
  // FIFO or device there is replaced by the rename)
  for (const std::string& name : names) checkNotAFolder(folder + "/" + name);
  const std::vector<std::string> earlier = earlierImageFiles(folder);
  removeOldOutput(folder + "/summary.json");  // the folder is incomplete until the new summary lands
  std::set<std::string> moved;
  std::error_code ec;
  for (const std::string& name : names) {
    if (name == "summary.json") continue;
    fs::rename(stage + "/" + name, folder + "/" + name, ec);
    if (ec) throw io::OutputError(folder + "/" + name + ": cannot move into place: " + ec.message());
    moved.insert(name);
  }
  for (const std::string& name : earlier)
    if (!moved.count(name)) fs::remove(folder + "/" + name, ec);
  for (const char* log : {"joints.csv", "contacts.csv"})
    if (!moved.count(log)) io::removeWrittenFile(folder + "/" + log);  // an earlier run's, not a FIFO or link
  fs::rename(stage + "/summary.json", folder + "/summary.json", ec);
  if (ec) throw io::OutputError(folder + "/summary.json: cannot move into place: " + ec.message());
  fs::remove(stage, ec);
}

// a scene skipped as complete: the temporaries and staging folders a killed run left are swept, unless another
// run holds the folder (then they may be its own)
void sweepIdleFolder(const std::string& folder) {
  try {
    const io::FolderLock lock(folder);
    io::removeStaleTemporaries(folder);
  } catch (const io::OutputError&) {
  }
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string caseLine(const CaseOutcome& c, double tolerance) {
  char buf[512];
  const std::string what = std::string(caseModeName(c.mode)) + " " + robot::formatQpos(c.target);
  if (c.diverged) {
    std::snprintf(buf, sizeof buf, "  case %s (%s): DIVERGED after %ld steps: %s left the finite numbers",
                  c.name.c_str(), what.c_str(), c.steps, c.divergence.c_str());
  } else if (c.mode == CaseMode::Passive) {
    std::string links;
    for (const std::string& l : c.dynamics_links) links += (links.empty() ? "" : ", ") + ("'" + l + "'");
    if (!links.empty()) links = "; Bullet's mass properties differ from the URDF's at " + links;
    if (c.dynamics_error >= 0 || std::isnan(c.dynamics_error))
      std::snprintf(buf, sizeof buf,
                    "  case %s (%s): %ld steps, Bullet's joint accelerations against the model's dynamics: largest "
                    "relative mismatch %.3g over %ld steps%s%s",
                    c.name.c_str(), what.c_str(), c.steps, c.dynamics_error, c.dynamics_steps,
                    c.passed(tolerance) ? "" : " (over the dynamics tolerance)", links.c_str());
    else
      std::snprintf(buf, sizeof buf, "  case %s (%s): %ld steps, dynamics not compared (%s)", c.name.c_str(),
                    what.c_str(), c.steps,
                    c.dynamics_steps == 0 && c.steps > 0
                        ? "a floating base, mimic joints, or contacts and joint limits in every step"
                        : "no steps");
  } else if (!c.checked) {
    std::snprintf(buf, sizeof buf, "  case %s (%s): %ld steps, not compared", c.name.c_str(), what.c_str(), c.steps);
  } else {
    std::string settle;
    const bool floating = !std::isnan(c.target_error);  // checked at the simulated q, and its distance to the target
    if (floating)
      settle = "joints " + robot::formatShort(c.target_error) + " from the target (tolerance " +
               robot::formatNumber(c.target_tolerance) + "), ";
    else if (c.mode == CaseMode::Drive)
      settle = c.settle_time >= 0 ? "settled in " + robot::formatNumber(c.settle_time) + " s, " : "NOT settled, ";
    const bool far = floating && c.target_error > c.target_tolerance;
    std::snprintf(buf, sizeof buf, "  case %s (%s): %slargest deviation %.3g m, %.3g rad%s", c.name.c_str(),
                  what.c_str(), settle.c_str(), c.position_error, c.rotation_error,
                  c.passed(tolerance) ? "" : far ? " (joints over the target tolerance)" : " (over the tolerance)");
  }
  return buf;
}

class Batch {
 public:
  Batch(const std::vector<SceneSource>& sources, const BatchOptions& options)
      : sources_(sources), options_(options), prepared_(sources.size()) {
    report_.scenes.resize(sources.size());
  }

  BatchReport run() {
    const Clock::time_point t0 = Clock::now();
    int jobs = options_.jobs > 0 ? options_.jobs : static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::max(1, std::min<int>(jobs, static_cast<int>(sources_.size())));
    prepareAll(jobs);
    for (const auto& p : prepared_)
      if (p)
        for (const CaseDef& c : p->scene.cases) {
          total_steps_ += c.steps;
          // the video frames to take, for the progress line
          const int fps = !options_.videos ? 0 : c.video ? c.video->fps : options_.video_every_case ? 30 : 0;
          if (fps > 0) total_frames_ += static_cast<long>(c.steps * p->scene.world.timestep * fps + 1e-9) + 1;
        }
    std::vector<std::thread> workers;
    for (int w = 0; w < jobs; ++w)
      workers.emplace_back([this] {
        for (size_t i = next_.fetch_add(1); i < sources_.size(); i = next_.fetch_add(1)) runOne(i);
      });
    std::thread reporter;
    if (options_.progress && options_.progress_bar) reporter = std::thread([this, t0] { showProgress(t0); });
    for (std::thread& w : workers) w.join();
    finished_ = true;
    if (reporter.joinable()) reporter.join();
    report_.wall_time = secondsSince(t0);
    report_.interrupted = stopped();
    return std::move(report_);
  }

 private:
  bool stopped() const { return options_.stop && options_.stop->load(); }

  // Loads every scene, `jobs` at a time (a few ms each: its YAML, its robot, the checks), then finds duplicate
  // names in the order given and reports the scenes that cannot run, in that order, so that the output does not
  // depend on the timing.
  void prepareAll(int jobs) {
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t i = next.fetch_add(1); i < sources_.size(); i = next.fetch_add(1)) prepareOne(i);
    };
    std::vector<std::thread> loaders;
    for (int w = 1; w < jobs; ++w) loaders.emplace_back(work);
    work();
    for (std::thread& t : loaders) t.join();
    std::map<std::string, std::string> names;  // scene name -> the file that has it
    for (size_t i = 0; i < sources_.size(); ++i) {
      SceneReport& r = report_.scenes[i];
      if (!r.name.empty()) {  // the scene got as far as its name
        const auto [it, fresh] = names.emplace(r.name, sources_[i].path);
        if (!fresh) {  // the name's error comes first, as the name comes before the rest of a scene
          prepared_[i].reset();
          r.status = SceneStatus::Error;
          r.error = oneLine(sources_[i].path + ": scene name '" + r.name + "' is also the name of " + it->second);
        }
      }
      if (!prepared_[i]) announce(r);
    }
  }

  // loads scene i into prepared_[i], or puts the reason it cannot run into its report
  void prepareOne(size_t i) {
    SceneReport& r = report_.scenes[i];
    r.source = sources_[i].path;
    try {
      LoadOptions load;
      load.tolerance = options_.tolerance;
      load.mesh_vertices = options_.mesh_vertices;
      // a scene that gets as far as its name takes part in the duplicate-name check, loaded or not
      auto p = std::make_unique<PreparedScene>(prepareScene(sources_[i], load, &r.name));
      r.warnings = p->scene.robot_warnings;
      prepared_[i] = std::move(p);
    } catch (const std::exception& e) {
      r.status = SceneStatus::Error;
      r.error = dynamic_cast<const std::bad_alloc*>(&e) ? "out of memory while loading the scene" : oneLine(e.what());
    }
  }

  void runOne(size_t i) {
    SceneReport& r = report_.scenes[i];
    PreparedScene* p = prepared_[i].get();
    if (!p) return;  // it did not load; the report says why
    if (stopped()) {
      r.status = SceneStatus::Interrupted;
      return;
    }
    const Clock::time_point t0 = Clock::now();
    const std::string folder = options_.out_dir + "/" + p->scene.name;
    std::optional<io::FolderLock> lock;
    std::optional<LogFiles> files;
    std::string stage;  // where this run writes, inside the folder, until it is swapped in
    // an unfinished scene leaves the folder as it found it: the staging folder goes, and the scene's folder if
    // this run made it and it is left empty
    const bool images = options_.snapshots && p->scene.output.images;
    const std::vector<std::string> snapshots = images ? snapshotFileNames(p->scene) : std::vector<std::string>{};
    std::vector<std::string> videos, plots;
    const auto discard = [&] {
      files.reset();
      if (!lock) return;  // the folder is another run's: nothing in it is this run's to remove
      std::error_code ec;
      if (!stage.empty()) fs::remove_all(stage, ec);
      fs::remove(folder, ec);  // removes an empty folder only
    };
    try {
      r.cases = static_cast<int>(p->scene.cases.size());
      checkSceneFolder(folder);
      if (options_.videos) {
        checkVideos(p->scene, options_.video_every_case);
        videos = videoFileNames(p->scene);
      }
      // a scene that passed before is not run again; one that failed, or lost a file, is
      if (options_.resume) {
        const EarlierRun earlier =
            findEarlierRun(folder, p->scene, p->inputs, images, !videos.empty());
        if (earlier.complete) {
          sweepIdleFolder(folder);
          summariseSkipped(*p, earlier.summary, r);
          steps_done_ += r.steps;  // done already: the time left counts only what is still to run
          prepared_[i].reset();
          announce(r);
          return;
        }
      }
      // the logs stream into temporary files as the scene runs; they are renamed into place once it is done
      const double estimate = estimateOutputBytes(p->scene, p->model->links().size(), p->model->dof());
      if (!options_.allow_large && estimate > kMaxSceneOutputBytes) {
        char why[200];
        std::snprintf(why, sizeof why,
                      "would write about %.3g GB of logs and snapshots (more than %.0f GB); log less often "
                      "(log_every), take fewer snapshots, or pass --allow-large",
                      estimate / 1e9, kMaxSceneOutputBytes / 1e9);
        throw io::OutputError(p->scene.name + ": " + why);
      }
      // the folder is this run's alone while it writes: a second run (a requeued task overlapping its
      // predecessor) is refused at once, so the sweep of stale temporaries below never meets a live writer's
      lock.emplace(folder);
      io::removeStaleTemporaries(folder);
      // a folder where a log or the summary goes fails the scene now, not after its simulation
      for (const char* name : {"poses.csv", "poses.jsonl", "joints.csv", "contacts.csv", "summary.json"})
        checkNotAFolder(folder + "/" + name);
      // everything is written into a staging folder and swapped in at the end (swapIn), so that an earlier
      // run's results stay whole however this one ends
      stage = makeStage(folder);
      files.emplace(stage, p->scene.output.joint_states, p->scene.output.contacts);
      PoseLog log(*files);
      RunControl control;
      control.mesh_vertices = options_.mesh_vertices;
      control.stop = options_.stop;
      control.steps_done = &steps_done_;
      control.frames_done = &frames_done_;
      if (options_.snapshots) control.snapshot = options_.snapshots(p->scene, *p->model, stage);
      if (!videos.empty()) control.video = options_.videos(p->scene, *p->model, stage);
      const SceneOutcome o = runScene(p->scene, *p->model, log, control);
      r.steps = o.steps;
      files->checkWrites();  // a failed write ends the scene as an error, the moment it happened
      if (o.interrupted) {
        r.status = SceneStatus::Interrupted;
        control = RunControl{};  // an unfinished video's temporary file goes with its writer
        discard();
        return;
      }
      summarise(*p, o, r);
      // the summary goes last: a folder with a summary is complete
      log.flush();
      for (const std::string& path : files->commit())
        r.files.push_back(folder + "/" + fs::path(path).filename().string());
      for (const std::string& name : videos) r.files.push_back(folder + "/" + name);
      // the plots are drawn from the logs as written; a plot that cannot be drawn fails the scene like a log
      if (options_.plots && p->scene.output.plots) {
        plots = options_.plots(p->scene, stage);
        for (const std::string& name : plots) r.files.push_back(folder + "/" + name);
      }
      control = RunControl{};  // the video writer finishes its files before the summary declares them
      // the size and checksum of every file the summary vouches for: the logs as streamed, the images read back
      std::vector<std::pair<std::string, io::FileDigest>> outputs = files->digests();
      using Names = const std::vector<std::string>*;
      for (Names names : {Names{&snapshots}, Names{&videos}, Names{&plots}})
        for (const std::string& name : *names)
          if (const auto d = io::digestFile(stage + "/" + name)) outputs.emplace_back(name, *d);
      io::writeFileAtomically(stage + "/summary.json",
                              summaryJson(p->scene, o, p->inputs, images ? &snapshots : nullptr,
                                          videos.empty() ? nullptr : &videos, plots.empty() ? nullptr : &plots,
                                          &outputs),
                              io::ExistingPath::Replace);
      files.reset();
      swapIn(stage, folder);
      r.files.push_back(folder + "/summary.json");
      r.status = o.passed ? SceneStatus::Passed : SceneStatus::Failed;
    } catch (const std::exception& e) {
      r.status = SceneStatus::Error;
      // the file as the user knows it: OUT/SCENE/poses.csv, not the staging folder's copy
      std::string what = dynamic_cast<const std::bad_alloc*>(&e)
                             ? "out of memory while simulating the scene and writing its outputs"
                             : std::string(e.what());
      if (!stage.empty())
        for (std::size_t at = what.find(stage); at != std::string::npos; at = what.find(stage, at + folder.size()))
          what.replace(at, stage.size(), folder);
      r.error = oneLine(what);
      r.files.clear();  // nothing of this run is in place
      discard();
    }
    r.wall_time = secondsSince(t0);
    prepared_[i].reset();  // the model and logs go now, so memory stays flat however many scenes there are
    announce(r);
  }

  // the links each checked case compares
  static int loggedLinkCount(const PreparedScene& p) {
    return p.scene.output.links.empty() ? static_cast<int>(p.model->links().size())
                                        : static_cast<int>(p.scene.output.links.size());
  }
  // the cases' tolerance if they share one, else -1
  static double sharedTolerance(const SceneDef& scene) {
    double tolerance = scene.cases.empty() ? -1 : scene.cases.front().tolerance;
    for (const CaseDef& c : scene.cases)
      if (c.tolerance != tolerance) tolerance = -1;
    return tolerance;
  }

  void summarise(const PreparedScene& p, const SceneOutcome& o, SceneReport& r) {
    r.position_error = o.position_error;
    r.rotation_error = o.rotation_error;
    const int links = loggedLinkCount(p);
    r.tolerance = sharedTolerance(p.scene);
    for (size_t k = 0; k < o.cases.size(); ++k) {
      if (o.cases[k].checked) r.links_checked += links;
      const double d = o.cases[k].dynamics_error;
      if (std::isnan(d) || d > r.dynamics_error) r.dynamics_error = d;
      r.case_lines.push_back(caseLine(o.cases[k], p.scene.cases[k].tolerance));
    }
    if (p.scene.output.print_poses) r.figure = formatFigureBlocks(p.scene, *p.model, o);
    for (const std::string& w : o.sim_warnings) r.warnings.push_back(p.scene.name + ": warning: " + w);
  }

  // a scene skipped because it passed before: its steps, checks and deviations as that run's summary has them
  void summariseSkipped(const PreparedScene& p, const nlohmann::json& summary, SceneReport& r) {
    r.status = SceneStatus::Skipped;
    r.note = "passed before with the same inputs, and its outputs are all there";
    r.steps = static_cast<long>(summaryNumber(summary, "steps"));
    r.position_error = summaryNumber(summary, "position_error_m");
    r.rotation_error = summaryNumber(summary, "rotation_error_rad");
    r.tolerance = sharedTolerance(p.scene);
    r.links_checked = checkedCases(summary) * loggedLinkCount(p);
    r.dynamics_error = largestDynamicsError(summary);
  }

  void announce(const SceneReport& r) {
    const int done = ++done_;
    if (!options_.progress || options_.progress_bar) return;
    std::lock_guard<std::mutex> lock(print_mutex_);
    char line[512];
    if (r.status == SceneStatus::Error)
      std::snprintf(line, sizeof line, "[%d/%zu] %s: ERROR: %s\n", done, sources_.size(), r.source.c_str(),
                    r.error.c_str());
    else if (r.status == SceneStatus::Skipped)
      std::snprintf(line, sizeof line, "[%d/%zu] %s: %s: %s (%d cases, %ld steps)\n", done, sources_.size(),
                    r.name.c_str(), sceneStatusName(r.status), r.note.c_str(), r.cases, r.steps);
    else
      std::snprintf(line, sizeof line, "[%d/%zu] %s: %s (%d cases, %ld steps, %.2f s)\n", done, sources_.size(),
                    r.name.c_str(), sceneStatusName(r.status), r.cases, r.steps, r.wall_time);
    *options_.progress << line << std::flush;
  }

  void showProgress(Clock::time_point t0) {
    long last_steps = 0;
    Clock::time_point last = t0;
    while (!finished_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      const long steps = steps_done_.load();
      const double dt = secondsSince(last), elapsed = secondsSince(t0);
      const double rate = dt > 0 ? (steps - last_steps) / dt : 0;
      last_steps = steps;
      last = Clock::now();
      const int done = done_.load();
      // the time left from the steps still to take at the mean rate so far (skipped scenes count as done)
      const double mean_rate = elapsed > 0 ? steps / elapsed : 0;
      const double left = static_cast<double>(std::max(0L, total_steps_ - steps));
      const double eta = mean_rate > 0 ? left / mean_rate : 0;
      char line[240], frames[64] = "";
      if (total_frames_ > 0)
        std::snprintf(frames, sizeof frames, ", %ld of %ld video frames", frames_done_.load(), total_frames_);
      std::snprintf(line, sizeof line, "\r[%d/%zu scenes] %ld of %ld steps%s, %.0f steps/s, %.0f s left   ", done,
                    sources_.size(), steps, total_steps_, frames, rate, eta);
      std::lock_guard<std::mutex> lock(print_mutex_);
      *options_.progress << line << std::flush;
    }
    *options_.progress << "\n" << std::flush;
  }

  const std::vector<SceneSource>& sources_;
  const BatchOptions& options_;
  std::vector<std::unique_ptr<PreparedScene>> prepared_;
  BatchReport report_;
  std::atomic<size_t> next_{0};
  std::atomic<int> done_{0};
  std::atomic<long> steps_done_{0};
  long total_steps_ = 0;  // every case's steps in the scenes that loaded
  std::atomic<long> frames_done_{0};
  long total_frames_ = 0;  // the video frames those cases take
  std::atomic<bool> finished_{false};
  std::mutex print_mutex_;
};

}  // namespace

const char* sceneStatusName(SceneStatus status) {
  switch (status) {
    case SceneStatus::Passed: return "PASS";
    case SceneStatus::Failed: return "FAIL";
    case SceneStatus::Error: return "ERROR";
    case SceneStatus::Skipped: return "SKIPPED";
    case SceneStatus::Interrupted: return "STOPPED";
  }
  return "?";
}

int BatchReport::exitCode() const {
  if (interrupted) return 130;
  int code = 0;
  for (const SceneReport& s : scenes) {
    if (s.status == SceneStatus::Error) return 2;
    if (s.status == SceneStatus::Failed || s.status == SceneStatus::Interrupted) code = 1;
  }
  return code;
}

BatchReport runBatch(const std::vector<SceneSource>& scenes, const BatchOptions& options) {
  return Batch(scenes, options).run();
}

std::string formatSummaryTable(const BatchReport& report) {
  std::size_t width = 5;
  for (const SceneReport& s : report.scenes) width = std::max(width, (s.name.empty() ? s.source : s.name).size());
  std::string t;
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %6s %9s %12s %12s %12s %8s  %s\n", static_cast<int>(width), "scene",
                "cases", "steps", "dev (m)", "dev (rad)", "dynamics", "wall (s)", "status");
  t += line;
  for (const SceneReport& s : report.scenes) {
    char dynamics[32] = "-";  // the largest relative mismatch of the passive cases' dynamics check
    if (s.dynamics_error >= 0 || std::isnan(s.dynamics_error))
      std::snprintf(dynamics, sizeof dynamics, "%.3g", s.dynamics_error);
    std::snprintf(line, sizeof line, "%-*s %6d %9ld %12.3g %12.3g %12s %8.2f  %s\n", static_cast<int>(width),
                  (s.name.empty() ? s.source : s.name).c_str(), s.cases, s.steps, s.position_error,
                  s.rotation_error, dynamics, s.wall_time, sceneStatusName(s.status));
    t += line;
    if (s.status == SceneStatus::Error) t += "  " + s.error + "\n";
  }
  return t;
}

}  // namespace scenes
