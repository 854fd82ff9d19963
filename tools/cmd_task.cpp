// robosandbox task --list | NAME --help | NAME --seeds A:B [--param KEY=VALUE]... [--out DIR] [-j N] [--shard K/N]
// [--resume] [--log] [--video] [--robot URDF] [--tool-link L] [--finger-joint J]
// Runs a manipulation task's scripted solution over a range of seeds and writes its report (tasks/).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

#include "io/text_format.h"
#include "tasks/task_batch.h"
#include "tools/cli_checks.h"
#include "tools/case_replay.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/render_module_loader.h"
#include "tools/stop_signals.h"

namespace tools {
namespace {

// the panda of example-robot-data: $ROBOSANDBOX_ROBOTS, else the robots folder beside the source tree
std::string defaultPanda(std::string& robots) {
  const char* env = std::getenv("ROBOSANDBOX_ROBOTS");
  robots = env ? env : ROBOSANDBOX_DEFAULT_ROBOTS;
  return robots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
}

std::string paramsHelp(const tasks::TaskDef& task) {
  std::string s = task.name + ": " + task.summary + "\nparameters (--param KEY=VALUE):\n";
  const tasks::TaskParams defaults = task.defaults();
  for (const tasks::TaskParam& p : defaults.all())
    s += "  " + p.name + " = " + io::formatShortest(p.value) + (p.unit.empty() ? "" : " " + p.unit) + "  " +
         p.help + " (" + io::formatShortest(p.min) + " to " + io::formatShortest(p.max) + ")\n";
  return s;
}

}  // namespace

CommandAction addTaskCommand(CLI::App& app) {
  struct Options {
    bool list = false;
    std::string name, seeds = "0:100", out = "out", shard = "1/1", tool_link = "panda_hand_tcp",
                      finger_joint = "panda_finger_joint1";
    std::vector<std::string> params;
    int threads = 1, fps = 30;
    bool resume = false, help = false, log = false, video = false;
    RobotSpec robot;
  };
  auto o = std::make_shared<Options>();
  o->robot.robot.clear();
  CLI::App* cmd = app.add_subcommand("task", "Run a manipulation task's scripted solution over many seeds and report "
                                             "its success rate");
  cmd->add_flag("--list", o->list, "List the tasks, one name a line");
  cmd->add_option("name", o->name, "The task (robosandbox task --list)");
  cmd->add_option("--seeds", o->seeds, "Seeds A:B, B excluded")->capture_default_str();
  cmd->add_option("--param", o->params, "A task parameter KEY=VALUE (robosandbox task NAME --help lists them)");
  cmd->add_option("--out", o->out, "Output folder: OUT/NAME/report.json and OUT/NAME/SEED/outcome.json")
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o->threads, "Episodes run at once")->capture_default_str()->transform(wholeNumber(1, 1024));
  cmd->add_option("--shard", o->shard, "Run only the seeds s with s % N == K - 1 (K/N)")->capture_default_str();
  cmd->add_flag("--resume", o->resume, "Read the outcomes already written instead of running their seeds again");
  cmd->add_flag("--log", o->log,
                "Also write each episode's logs into OUT/NAME/SEED (poses.csv, joints.csv, contacts.csv, "
                "summary.json), which replay and view read");
  cmd->add_flag("--video", o->video, "Also draw each episode run into OUT/NAME/SEED/episode.mp4 (implies --log)");
  cmd->add_option("--fps", o->fps, "Frames per second of simulated time, of the logs and the videos")
      ->capture_default_str()
      ->transform(wholeNumber(1, 240));
  addGlOption(cmd);
  addRobotOptions(cmd, o->robot, "the arm with a two-finger gripper (default: example-robot-data's panda)");
  cmd->add_option("--tool-link", o->tool_link, "The link between the fingertips, z along the fingers")
      ->capture_default_str();
  cmd->add_option("--finger-joint", o->finger_joint, "The finger joint (its mimic joint follows)")
      ->capture_default_str();
  cmd->set_help_flag("");  // NAME --help lists the task's parameters
  cmd->add_flag("-h,--help", o->help, "Print this help, or with NAME the task's parameters");
  return [o, cmd] {
    if (o->list) {
      for (const tasks::TaskDef& t : tasks::taskList()) std::cout << t.name << "\n";
      return 0;
    }
    const tasks::TaskDef* task = o->name.empty() ? nullptr : tasks::findTask(o->name);
    if (o->help) {
      std::cout << (task ? paramsHelp(*task) : cmd->help());
      return 0;
    }
    if (o->name.empty()) throw UsageError("task: give a task NAME or --list");
    if (!task) throw UsageError("task: no task '" + o->name + "' (robosandbox task --list)");
    try {
      tasks::TaskParams params = task->defaults();
      for (const std::string& p : o->params) params.set(p);
      tasks::TaskBatchDef def;
      def.seeds = tasks::parseSeedRange(o->seeds);
      std::tie(def.shard, def.shards) = parseShard(o->shard);
      def.threads = o->threads;
      def.resume = o->resume;
      def.folder = o->out + "/" + task->name;
      RobotSpec spec = o->robot;
      if (spec.robot.empty()) {
        std::string robots;
        spec.robot = defaultPanda(robots);
        if (!std::ifstream(spec.robot))
          throw UsageError("task " + task->name + ": no panda at " + spec.robot +
                           " (set ROBOSANDBOX_ROBOTS to the folder holding example-robot-data, or give --robot)");
        spec.package_paths.push_back(robots);
      }
      const robot::Model model = loadRobot(spec);
      const tasks::TaskRobot arm = tasks::gripperArm(model, o->tool_link, o->finger_joint);
      def.log = o->log || o->video;
      def.log_every = std::max(1, static_cast<int>(std::lround(1.0 / (o->fps * params["timestep"]))));
      def.robot = std::filesystem::absolute(spec.robot).lexically_normal().string();
      if (o->video) renderModule();  // a machine that cannot draw is told so before the episodes run
      const bool tty = isatty(STDERR_FILENO) != 0;
      const std::vector<tasks::EpisodeOutcome> all = tasks::runTaskBatch(
          *task, arm, params, def, [tty](long done, long total) {
            if (tty) std::cerr << "\repisode " << done << " of " << total << (done == total ? "\n" : "") << std::flush;
          });
      long successes = 0;
      for (const tasks::EpisodeOutcome& e : all) successes += e.success ? 1 : 0;
      std::cout << task->name << ": " << successes << " of " << all.size() << " episodes succeeded; "
                << def.folder << "/report.json\n";
      if (o->video) {
        // the episodes of this run's seeds, drawn from their logs
        for (const unsigned long s : tasks::shardSeeds(def)) {
          ReplayRequest r;
          r.folder = def.folder + "/" + std::to_string(s);
          r.video = r.folder + "/episode.mp4";
          r.fps = o->fps;
          r.robot = spec;
          // drawn by the run resumed, from the logs there now (a seed run again has newer logs)
          namespace fs = std::filesystem;
          std::error_code ec;
          if (o->resume && fs::exists(r.video) &&
              fs::last_write_time(r.video, ec) >= fs::last_write_time(r.folder + "/summary.json", ec))
            continue;
          if (replayCase(r).frames < 0) return StopSignals::exitCode();
        }
        std::cout << "videos: " << def.folder << "/SEED/episode.mp4\n";
      }
      return 0;
    } catch (const tasks::TaskError& e) {
      throw UsageError(e.what());
    }
  };
}

}  // namespace tools
