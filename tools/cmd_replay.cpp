// robosandbox replay OUT/SCENE [--case C] [--camera NAME] --video FILE.mp4 [--fps N] [--no-shadows]
// A logged case drawn again from its pose log, without simulating: what the scene's summary.json says it drew (the
// robot, its cameras, free bodies and ground) at the poses of poses.csv, one frame per 1/fps s.
#include <iostream>
#include <memory>

#include "tools/case_replay.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/render_module_loader.h"
#include "tools/stop_signals.h"

namespace tools {

CommandAction addReplayCommand(CLI::App& app) {
  struct Options {
    std::string folder, case_name, camera, video;
    int fps = 30;
    bool no_shadows = false;
    RobotSpec robot;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Draw a logged case again from its pose log (no simulation): a video of OUT/SCENE's case");
  cmd->add_option("folder", o->folder, "A scene's output folder (OUT/SCENE, with its summary.json and poses.csv)")
      ->required()
      ->check(nonEmpty("a folder"));
  cmd->add_option("--case", o->case_name, "The case (default: the only case the log holds)")->check(nonEmpty("a case"));
  cmd->add_option("--camera", o->camera, "A camera of the scene (default: its first)")->check(nonEmpty("a camera"));
  cmd->add_option("--video", o->video, "The MP4 file to write (H.264)")->required()->check(nonEmpty("a file name"));
  cmd->add_option("--fps", o->fps, "Frames per second of simulated time")->capture_default_str()->transform(wholeNumber(1, 240));
  cmd->add_flag("--no-shadows", o->no_shadows, "Draw without the shadow map");
  addGlOption(cmd);
  addLoadOptions(cmd, o->robot);
  return [o] {
    ReplayRequest r;
    r.folder = o->folder, r.case_name = o->case_name, r.camera = o->camera, r.video = o->video;
    r.fps = o->fps, r.shadows = !o->no_shadows, r.robot = o->robot;
    const ReplayResult done = replayCase(r);
    if (done.frames < 0) return StopSignals::exitCode();
    std::cout << "wrote " << o->video << " (" << done.frames << " frames at " << o->fps << " fps, case '"
              << done.case_name << "' from camera '" << done.camera << "')\n";
    return 0;
  };
}

}  // namespace tools
