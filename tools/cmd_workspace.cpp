// robosandbox workspace [--robot R] [--link NAME] [--point X,Y,Z] [--limits LO:HI,...] [--samples N]
//                       [--probes N] [--seed S] [--out DIR] [--json]
// The reachable workspace of a point on a link: sampled, measured, its volume estimated, the closed form printed
// beside it where the chain has one, and plotted as PNG files.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "robot/analysis/workspace.h"
#include "robot/analysis/workspace_closed_form.h"
#include "io/atomic_file.h"
#include "render/render_error.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/number_text.h"
#include "plot/chart.h"
#include "tools/render_module_loader.h"

namespace tools {
namespace {

using robot::formatNumber;

robot::JointRanges parseRanges(const robot::Model& model, const std::string& text) {
  std::vector<std::string> items;
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(items.size()) != model.dof())
    throw UsageError("--limits: expected " + std::to_string(model.dof()) + " ranges LO:HI, got " +
                     std::to_string(items.size()));
  robot::JointRanges r{Eigen::VectorXd(model.dof()), Eigen::VectorXd(model.dof())};
  for (int i = 0; i < model.dof(); ++i) {
    const std::string what = "--limits range " + std::to_string(i + 1);
    const size_t colon = items[i].find(':');
    if (colon == std::string::npos) throw UsageError(what + ": expected LO:HI, got '" + items[i] + "'");
    r.lower[i] = parseValue(items[i].substr(0, colon), what);
    r.upper[i] = parseValue(items[i].substr(colon + 1), what);
    if (r.lower[i] > r.upper[i]) throw UsageError(what + ": '" + items[i] + "' has LO above HI");
  }
  return r;
}

std::string rangesText(const robot::Model& model, const robot::JointRanges& r) {
  std::string s;
  for (int i = 0; i < model.dof(); ++i)
    s += (i ? " x " : "") + std::string("[") + formatNumber(r.lower[i]) + ", " + formatNumber(r.upper[i]) + "]";
  return s;
}

// "sqrt(l1^2 + l2^2 + 2 l1 l2 cos(phase - q2))" with the numbers filled in, q the second joint's variable
std::string radiusFormula(const robot::Model& model, const robot::AnnularWorkspace& w) {
  const std::string q = "q" + std::to_string(model.joints()[w.joints[1]].q_index + 1);
  // cos is even: with no phase the sign of q does not matter
  const std::string angle = std::abs(w.phase) < 1e-12 ? q : formatNumber(w.phase) + (w.s2 > 0 ? " + " : " - ") + q;
  return "r = sqrt(" + formatNumber(w.l1 * w.l1 + w.l2 * w.l2) + " + " + formatNumber(2 * w.l1 * w.l2) + " cos(" +
         angle + "))  (l1 = " + formatNumber(w.l1) + " m between the revolute axes, l2 = " + formatNumber(w.l2) +
         " m from the second axis to the point)";
}

std::string heightFormula(const robot::Model& model, const robot::AnnularWorkspace& w) {
  const std::string q = "q" + std::to_string(model.joints()[w.joints[2]].q_index + 1);
  return "h = " + formatNumber(w.h0) + (w.s3 > 0 ? " + " : " - ") + q;
}

nlohmann::json closedFormJson(const robot::AnnularWorkspace& w) {
  return {{"kind", "annular cylinder"},
          {"radius_min", w.radius_min},
          {"radius_max", w.radius_max},
          {"height_min", w.height_min},
          {"height_max", w.height_max},
          {"l1", w.l1},
          {"l2", w.l2},
          {"phase", w.phase},
          {"volume", w.volume()}};
}

// the robot's configuration in the 3-D view: q = 0 if the ranges allow it, else their middle
Eigen::VectorXd viewConfiguration(const robot::JointRanges& r) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(r.lower.size());
  if (((q.array() >= r.lower.array()) && (q.array() <= r.upper.array())).all()) return q;
  return (r.lower + r.upper) / 2;
}

}  // namespace

CommandAction addWorkspaceCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string link, point = "0,0,0", limits, out;
    int samples = 100000, probes = 20000;
    unsigned seed = 1;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("workspace",
                                     "The reachable workspace of a point on a link: sampled, measured, "
                                     "its volume estimated and plotted");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--link", o->link, "The link (default end_effector, else the deepest link)");
  cmd->add_option("--point", o->point, "The point in the link frame, metres")->capture_default_str();
  cmd->add_option("--limits", o->limits,
                  "The configuration box Q, one LO:HI per joint value (default the joint limits; continuous "
                  "joints [-pi, pi]), e.g. 0:2pi,-pi/2:pi/2,-1:1");
  cmd->add_option("--samples", o->samples, "Configurations sampled uniformly in Q")
      ->transform(wholeNumber(1, 50000000))
      ->capture_default_str();
  cmd->add_option("--probes", o->probes, "Points tested for reachability in the volume estimate")
      ->transform(wholeNumber(0, 10000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  cmd->add_option("--out", o->out, "Write workspace_top.png, workspace_side.png and workspace_3d.png here")
      ->check(nonEmpty("a folder name"));
  cmd->add_flag("--json", o->json, "Print JSON");
  addGlOption(cmd);
  return [o] {
    const robot::Model model = loadRobot(o->robot);
    model.requireOneValuePerJoint("workspace");
    robot::WorkspaceDef def;
    def.link = parseLink(model, o->link, "--link");
    def.p_LP = parseVector3(o->point, "--point");
    def.ranges = o->limits.empty() ? robot::jointLimitRanges(model) : parseRanges(model, o->limits);
    def.samples = o->samples;
    def.volume_probes = o->probes;
    def.seed = o->seed;
    const robot::WorkspaceSamples s = robot::sampleWorkspace(model, def);
    const std::optional<robot::AnnularWorkspace> closed = robot::annularWorkspace(model, def);
    const std::string& name = model.links()[def.link].name;
    // the line radius and height are measured about: the first joint's axis, or W's z axis without joints
    const std::string first = s.axis.joint >= 0 ? model.joints()[s.axis.joint].name : "";
    const std::string about = first.empty() ? "the world's z axis" : first + "'s axis";

    std::vector<std::string> plots, notes;
    if (!o->out.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o->out, ec);
      if (ec) throw UsageError("--out: cannot create '" + o->out + "': " + ec.message());
      const std::string title = model.name() + " " + name;
      // each plot is written atomically; one that fails takes back those before it
      auto takeBack = [&plots] {
        for (const std::string& p : plots) io::removeWrittenFile(p);
      };
      try {
        plots.push_back(renderModule().top_view(o->out, title, s, closed));
        plots.push_back(renderModule().side_view(o->out, title, s, closed));
      } catch (const plot::PlotError& e) {
        takeBack();
        throw UsageError(std::string("--out: ") + e.what());
      }
      try {
        const Eigen::VectorXd q_view = viewConfiguration(def.ranges);
        plots.push_back(renderModule().perspective_view(o->out, title, model, q_view, s));
      } catch (const render::RenderError& e) {
        notes.push_back(std::string("no 3-D view: ") + e.what());
      } catch (const plot::PlotError& e) {
        takeBack();
        throw UsageError(std::string("--out: ") + e.what());
      }
    }

    if (o->json) {
      nlohmann::json ranges = nlohmann::json::array();
      for (int i = 0; i < model.dof(); ++i)
        ranges.push_back({{"joint", model.joints()[model.movableJoints()[i]].name},
                          {"lower", def.ranges.lower[i]},
                          {"upper", def.ranges.upper[i]}});
      nlohmann::json j = {{"robot", model.name()},
                          {"link", name},
                          {"point", jsonVector(def.p_LP)},
                          {"samples", def.samples},
                          {"seed", def.seed},
                          {"ranges", ranges},
                          {"bounding_box", {{"min", jsonVector(s.box_min)}, {"max", jsonVector(s.box_max)}}},
                          {"axis",
                           {{"joint", first.empty() ? nlohmann::json(nullptr) : nlohmann::json(first)},
                            {"point", jsonVector(s.axis.point)},
                            {"direction", jsonVector(s.axis.direction)}}},
                          {"radius", {{"min", s.radius_min}, {"max", s.radius_max}}},
                          {"height", {{"min", s.height_min}, {"max", s.height_max}}},
                          {"volume",
                           {{"estimate", s.volume},
                            {"std", s.volume_std},
                            {"probes", s.probes},
                            {"hits", s.hits},
                            {"probe_box_volume", s.probe_box_volume}}},
                          {"closed_form", closed ? closedFormJson(*closed) : nlohmann::json(nullptr)},
                          {"plots", plots},
                          {"notes", notes}};
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "Reachable workspace of the point " << formatVector(def.p_LP) << " of link " << name << " of "
              << model.name() << ", " << def.samples
              << " configurations sampled uniformly in\n  Q = " << rangesText(model, def.ranges) << "\n"
              << "  bounding box: x [" << formatNumber(s.box_min.x()) << ", " << formatNumber(s.box_max.x()) << "], y ["
              << formatNumber(s.box_min.y()) << ", " << formatNumber(s.box_max.y()) << "], z ["
              << formatNumber(s.box_min.z()) << ", " << formatNumber(s.box_max.z()) << "] m\n"
              << "  radius r about " << about << " (through " << formatVector(s.axis.point) << " along "
              << formatVector(s.axis.direction) << "): [" << formatNumber(s.radius_min) << ", "
              << formatNumber(s.radius_max) << "] m\n"
              << "  height h along that axis: [" << formatNumber(s.height_min) << ", " << formatNumber(s.height_max)
              << "] m\n"
              << "  volume: " << formatNumber(s.volume) << " +- " << formatNumber(s.volume_std) << " m^3 (" << s.hits
              << " of " << s.probes << " random points of a " << formatNumber(s.probe_box_volume)
              << " m^3 box reachable; +- one standard deviation)\n";
    if (closed) {
      const robot::AnnularWorkspace& w = *closed;
      const double sigmas = s.volume_std > 0 ? (s.volume - w.volume()) / s.volume_std : 0.0;
      std::cout << "Closed form (" << first << " turns a full circle; the two revolute axes and the prismatic one "
                << "are parallel):\n"
                << "  W = { p : " << formatNumber(w.radius_min) << " <= r(p) <= " << formatNumber(w.radius_max) << ", "
                << formatNumber(w.height_min) << " <= h(p) <= " << formatNumber(w.height_max) << " } (m)\n"
                << "  with " << radiusFormula(model, w) << "\n"
                << "  and " << heightFormula(model, w) << ": a thick-walled tube about the axis, an annulus "
                << "swept along it\n"
                << "  exact volume pi (r_max^2 - r_min^2) (h_max - h_min) = " << formatNumber(w.volume())
                << " m^3; sampled " << formatNumber(s.volume) << " +- " << formatNumber(s.volume_std) << " ("
                << (sigmas >= 0 ? "+" : "") << formatNumber(std::round(sigmas * 10) / 10) << " sigma)\n";
    }
    for (const std::string& p : plots) std::cout << "wrote " << p << "\n";
    for (const std::string& n : notes) std::cout << "note: " << n << "\n";
    return 0;
  };
}

}  // namespace tools
