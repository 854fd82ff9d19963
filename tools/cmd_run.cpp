// robosandbox run: the built-in default job, the homework's Fig. 2 simulated in Bullet and checked.
#include <cstdio>
#include <iostream>
#include <memory>

#include "scenes/atomic_file.h"
#include "scenes/toy_arm_job.h"
#include "tools/cli_values.h"
#include "tools/commands.h"

namespace tools {

CommandAction addRunCommand(CLI::App& app) {
  struct Options {
    std::string out = "out";
    double tolerance = 1e-6;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run the built-in job: the toy arm's test configurations simulated and checked (Fig. 2)");
  cmd->add_option("--out", o->out, "Folder for the pose logs")->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance, "Largest deviation that passes, m and rad")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [o] {
    // the toy arm as its generated URDF, read back through the loader
    const robot::Model model = loadRobot("toy_arm");
    const scenes::JobResult r = scenes::runToyArmJob(model, scenes::toyArmJobCases(), o->tolerance);
    for (const scenes::CaseResult& c : r.cases) std::cout << scenes::formatFigureBlock(c);

    std::cout << "\nChecked against the analytic model (generic FK and closed-form T(q)):\n";
    size_t links = 0;
    for (const scenes::CaseResult& c : r.cases) {
      double dp = 0, dr = 0;
      for (const scenes::LinkCheck& l : c.links) {
        dp = std::max(dp, l.position_error);
        dr = std::max(dr, l.rotation_error);
      }
      links += c.links.size();
      char line[200];
      std::snprintf(line, sizeof line, "  qpos %s: %s in %.4g s, largest deviation %.3g m, %.3g rad\n",
                    scenes::formatQpos(c.q).c_str(), c.drive.settled ? "settled" : "NOT settled",
                    c.drive.settle_time, dp, dr);
      std::cout << line;
    }
    const std::string csv = o->out + "/fig2_poses.csv", jsonl = o->out + "/fig2_poses.jsonl";
    scenes::writeFileAtomically(csv, scenes::poseLogCsv(r));
    scenes::writeFileAtomically(jsonl, scenes::poseLogJsonl(r));
    std::cout << "wrote " << csv << ", " << jsonl << "\n";

    char verdict[240];
    std::snprintf(verdict, sizeof verdict,
                  "%s: %zu link poses of %zu configurations %s the analytic model within %g m and rad "
                  "(largest deviation %.3g m, %.3g rad)\n",
                  r.passed() ? "PASS" : "FAIL", links, r.cases.size(), r.passed() ? "agree with" : "do NOT agree with",
                  r.tolerance, r.max_position_error, r.max_rotation_error);
    std::cout << verdict;
    return r.passed() ? 0 : 1;
  };
}

}  // namespace tools
