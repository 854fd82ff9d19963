// Batches of scenes: loaded and run by worker threads, one scene at a time each, the reports kept on disk.
#include "scenes/batch_runner.h"

#include <nlohmann/json.hpp>

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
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
#include "scenes/batch_spool.h"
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
  Batch(const SceneList& sources, const BatchOptions& options)
      : sources_(sources), options_(options), count_(sources.size()), names_(sources.size()) {}

  BatchResults run() {
    const Clock::time_point t0 = Clock::now();
    int jobs = options_.jobs > 0 ? options_.jobs : static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::max(1, std::min<int>(jobs, static_cast<int>(count_)));
    std::vector<std::thread> workers;
    for (int w = 0; w < jobs; ++w)
      workers.emplace_back([this] {
        for (size_t i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) runOne(i);
      });
    std::thread reporter;
    if (options_.progress && options_.progress_bar) reporter = std::thread([this, t0] { showProgress(t0); });
    for (std::thread& w : workers) w.join();
    finished_ = true;
    if (reporter.joinable()) reporter.join();
    // a report that could not be kept (the temporary folder full) leaves the batch without its summary
    if (!spool_error_.empty()) throw io::OutputError(spool_error_);
    results_.wall_time = secondsSince(t0);
    results_.interrupted = stopped();
    return std::move(results_);
  }

 private:
  bool stopped() const { return options_.stop && options_.stop->load(); }

  // loads scene `source`, or puts the reason it cannot run into its report
  std::unique_ptr<PreparedScene> prepareOne(const SceneSource& source, SceneReport& r) {
    try {
      LoadOptions load;
      load.tolerance = options_.tolerance;
      load.mesh_vertices = options_.mesh_vertices;
      // a scene that gets as far as its name takes part in the duplicate-name check, loaded or not
      auto p = std::make_unique<PreparedScene>(prepareScene(source, load, &r.name));
      r.warnings = p->scene.robot_warnings;
      return p;
    } catch (const std::exception& e) {
      r.status = SceneStatus::Error;
      r.error = dynamic_cast<const std::bad_alloc*>(&e) ? "out of memory while loading the scene" : oneLine(e.what());
      return nullptr;
    }
  }

  // Scene i, loaded on this worker while the others load or run theirs, takes its name in the order given, after
  // every scene before it: the first with a name keeps it, and the scenes that cannot run are announced in that
  // order, so that neither depends on the timing.
  void claimInOrder(size_t i, std::unique_ptr<PreparedScene>& p, SceneReport& r) {
    std::unique_lock<std::mutex> lock(claim_mutex_);
    claim_turn_changed_.wait(lock, [&] { return claim_turn_ == i; });
    if (!r.name.empty()) {  // the scene got as far as its name
      try {
        const size_t first = names_.claim(r.name, i);
        if (first != i) {  // the name's error comes first, as the name comes before the rest of a scene
          p.reset();
          r.status = SceneStatus::Error;
          r.error = oneLine(r.source + ": scene name '" + r.name + "' is also the name of " + sources_.at(first).path);
        }
      } catch (const std::exception& e) {  // the table on disk could not be written: the scene cannot run
        p.reset();
        r.status = SceneStatus::Error;
        r.error = oneLine(e.what());
      }
    }
    if (p)
      for (const CaseDef& c : p->scene.cases) {
        loaded_steps_ += c.steps;
        // the video frames to take, for the progress line
        const int fps = !options_.videos ? 0 : c.video ? c.video->fps : options_.video_every_case ? 30 : 0;
        if (fps > 0) loaded_frames_ += static_cast<long>(c.steps * p->scene.world.timestep * fps + 1e-9) + 1;
      }
    if (!p && r.status == SceneStatus::Error) announce(r);
    ++claim_turn_;
    lock.unlock();
    claim_turn_changed_.notify_all();
  }

  void runOne(size_t i) {
    SceneReport r;
    std::unique_ptr<PreparedScene> p;
    try {
      const SceneSource source = sources_.at(i);
      r.source = source.path;
      if (stopped())  // a stopped batch loads nothing more: the scenes not reached are listed as stopped
        r.status = SceneStatus::Interrupted;
      else
        p = prepareOne(source, r);
    } catch (const std::exception& e) {  // the list on disk could not be read back
      r.status = SceneStatus::Error;
      r.error = oneLine(e.what());
    }
    claimInOrder(i, p, r);
    if (p) runPrepared(*p, r);
    p.reset();  // the model and logs go now, and the report goes to disk: memory stays flat however many scenes
    try {
      results_.put(i, r);
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(print_mutex_);
      if (spool_error_.empty()) spool_error_ = e.what();
    }
  }

  void runPrepared(PreparedScene& prepared, SceneReport& r) {
    PreparedScene* p = &prepared;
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
      std::snprintf(line, sizeof line, "[%d/%zu] %s: ERROR: %s\n", done, count_, r.source.c_str(),
                    r.error.c_str());
    else if (r.status == SceneStatus::Skipped)
      std::snprintf(line, sizeof line, "[%d/%zu] %s: %s: %s (%d cases, %ld steps)\n", done, count_,
                    r.name.c_str(), sceneStatusName(r.status), r.note.c_str(), r.cases, r.steps);
    else
      std::snprintf(line, sizeof line, "[%d/%zu] %s: %s (%d cases, %ld steps, %.2f s)\n", done, count_,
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
      // until every scene has loaded, the steps of those not loaded yet are guessed from the mean of the others
      const size_t loaded = claim_turn_.load();
      const bool all = loaded >= count_;
      const long total_steps = all || loaded == 0 ? loaded_steps_.load()
                                                  : static_cast<long>(static_cast<double>(loaded_steps_.load()) *
                                                                      static_cast<double>(count_) / loaded);
      const long total_frames = all || loaded == 0 ? loaded_frames_.load()
                                                   : static_cast<long>(static_cast<double>(loaded_frames_.load()) *
                                                                       static_cast<double>(count_) / loaded);
      const double left = static_cast<double>(std::max(0L, total_steps - steps));
      const double eta = mean_rate > 0 ? left / mean_rate : 0;
      char line[240], frames[64] = "";
      if (total_frames > 0)
        std::snprintf(frames, sizeof frames, ", %ld of %s%ld video frames", frames_done_.load(), all ? "" : "about ",
                      total_frames);
      std::snprintf(line, sizeof line, "\r[%d/%zu scenes] %ld of %s%ld steps%s, %.0f steps/s, %.0f s left   ", done,
                    count_, steps, all ? "" : "about ", total_steps, frames, rate, eta);
      std::lock_guard<std::mutex> lock(print_mutex_);
      *options_.progress << line << std::flush;
    }
    *options_.progress << "\n" << std::flush;
  }

  const SceneList& sources_;
  const BatchOptions& options_;
  const size_t count_;
  BatchResults results_;
  NameTable names_;  // the scene names taken so far, on disk
  std::mutex claim_mutex_;
  std::condition_variable claim_turn_changed_;
  std::atomic<size_t> claim_turn_{0};  // the scene whose turn it is to take its name; all before it have loaded
  std::atomic<size_t> next_{0};
  std::atomic<int> done_{0};
  std::atomic<long> steps_done_{0};
  std::atomic<long> loaded_steps_{0};  // every case's steps in the scenes that loaded so far
  std::atomic<long> frames_done_{0};
  std::atomic<long> loaded_frames_{0};  // the video frames those cases take
  std::atomic<bool> finished_{false};
  std::mutex print_mutex_;
  std::string spool_error_;  // the first report that could not be written to disk, under print_mutex_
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

int batchExitCode(bool interrupted, long errors, long failures) {
  if (interrupted) return 130;
  if (errors > 0) return 2;
  return failures > 0 ? 1 : 0;
}

int BatchReport::exitCode() const {
  long errors = 0, failures = 0;
  for (const SceneReport& s : scenes) {
    errors += s.status == SceneStatus::Error ? 1 : 0;
    failures += s.status == SceneStatus::Failed || s.status == SceneStatus::Interrupted ? 1 : 0;
  }
  return batchExitCode(interrupted, errors, failures);
}

namespace {

// a report as bytes, for the batch's results on disk: numbers as their bytes, texts and lists with their lengths
class Writer {
 public:
  template <typename T>
  void raw(const T& v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& t) {
    raw(static_cast<std::uint64_t>(t.size()));
    bytes += t;
  }
  void texts(const std::vector<std::string>& ts) {
    raw(static_cast<std::uint64_t>(ts.size()));
    for (const std::string& t : ts) text(t);
  }
  std::string bytes;
};

class Reader {
 public:
  explicit Reader(const std::string& b) : bytes_(b) {}
  template <typename T>
  void raw(T& v) {
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
  }
  void text(std::string& t) {
    std::uint64_t n = 0;
    raw(n);
    need(n);
    t.assign(bytes_, at_, n);
    at_ += n;
  }
  void texts(std::vector<std::string>& ts) {
    std::uint64_t n = 0;
    raw(n);
    ts.resize(n);
    for (std::string& t : ts) text(t);
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw io::OutputError("the batch's temporary file (in $TMPDIR) holds a cut report");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

std::string encodeReport(const SceneReport& r) {
  Writer w;
  w.text(r.source);
  w.text(r.name);
  w.raw(r.status);
  w.text(r.error);
  w.text(r.note);
  w.raw(r.cases);
  w.raw(r.steps);
  w.raw(r.links_checked);
  w.raw(r.position_error);
  w.raw(r.rotation_error);
  w.raw(r.dynamics_error);
  w.raw(r.wall_time);
  w.raw(r.tolerance);
  w.text(r.figure);
  w.texts(r.files);
  w.texts(r.case_lines);
  w.texts(r.warnings);
  return std::move(w.bytes);
}

SceneReport decodeReport(const std::string& bytes) {
  SceneReport r;
  Reader in(bytes);
  in.text(r.source);
  in.text(r.name);
  in.raw(r.status);
  in.text(r.error);
  in.text(r.note);
  in.raw(r.cases);
  in.raw(r.steps);
  in.raw(r.links_checked);
  in.raw(r.position_error);
  in.raw(r.rotation_error);
  in.raw(r.dynamics_error);
  in.raw(r.wall_time);
  in.raw(r.tolerance);
  in.text(r.figure);
  in.texts(r.files);
  in.texts(r.case_lines);
  in.texts(r.warnings);
  return r;
}

// the summary table's first line and a scene's line (and its error's), `width` the widest scene name
std::string tableHeader(std::size_t width) {
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %6s %9s %12s %12s %12s %8s  %s\n", static_cast<int>(width), "scene",
                "cases", "steps", "dev (m)", "dev (rad)", "dynamics", "wall (s)", "status");
  return line;
}
std::string tableRow(const SceneReport& s, std::size_t width) {
  char line[512];
  char dynamics[32] = "-";  // the largest relative mismatch of the passive cases' dynamics check
  if (s.dynamics_error >= 0 || std::isnan(s.dynamics_error))
    std::snprintf(dynamics, sizeof dynamics, "%.3g", s.dynamics_error);
  std::snprintf(line, sizeof line, "%-*s %6d %9ld %12.3g %12.3g %12s %8.2f  %s\n", static_cast<int>(width),
                (s.name.empty() ? s.source : s.name).c_str(), s.cases, s.steps, s.position_error, s.rotation_error,
                dynamics, s.wall_time, sceneStatusName(s.status));
  std::string t = line;
  if (s.status == SceneStatus::Error) t += "  " + s.error + "\n";
  return t;
}
std::size_t tableWidth(std::size_t width, const SceneReport& s) {
  return std::max(width, (s.name.empty() ? s.source : s.name).size());
}

}  // namespace

struct BatchResults::Store {
  RecordSpool reports;
  std::atomic<int> errors{0}, failures{0};
};

BatchResults::BatchResults() : store_(std::make_unique<Store>()) {}
BatchResults::BatchResults(BatchResults&&) noexcept = default;
BatchResults& BatchResults::operator=(BatchResults&&) noexcept = default;
BatchResults::~BatchResults() = default;

void BatchResults::put(std::size_t i, const SceneReport& report) {
  store_->reports.put(i, encodeReport(report));
  if (report.status == SceneStatus::Error) store_->errors.fetch_add(1);
  if (report.status == SceneStatus::Failed || report.status == SceneStatus::Interrupted) store_->failures.fetch_add(1);
}

std::size_t BatchResults::size() const { return store_->reports.size(); }

SceneReport BatchResults::at(std::size_t i) const { return decodeReport(store_->reports.get(i)); }

void BatchResults::forEach(const std::function<void(const SceneReport&)>& f) const {
  for (std::size_t i = 0, n = size(); i < n; ++i) f(at(i));
}

int BatchResults::exitCode() const {
  return batchExitCode(interrupted, store_->errors.load(), store_->failures.load());
}

BatchResults runBatch(const SceneList& scenes, const BatchOptions& options) { return Batch(scenes, options).run(); }

BatchReport runBatch(const std::vector<SceneSource>& scenes, const BatchOptions& options) {
  SceneList list;
  for (const SceneSource& s : scenes) list.add(s);
  const BatchResults results = runBatch(list, options);
  BatchReport report;
  report.scenes.reserve(results.size());
  results.forEach([&report](const SceneReport& s) { report.scenes.push_back(s); });
  report.interrupted = results.interrupted;
  report.wall_time = results.wall_time;
  return report;
}

std::string formatSummaryTable(const BatchReport& report) {
  std::size_t width = 5;
  for (const SceneReport& s : report.scenes) width = tableWidth(width, s);
  std::string t = tableHeader(width);
  for (const SceneReport& s : report.scenes) t += tableRow(s, width);
  return t;
}

void writeSummaryTable(const BatchResults& results, std::ostream& out) {
  std::size_t width = 5;
  results.forEach([&width](const SceneReport& s) { width = tableWidth(width, s); });
  out << tableHeader(width);
  results.forEach([&out, width](const SceneReport& s) { out << tableRow(s, width); });
}

}  // namespace scenes
