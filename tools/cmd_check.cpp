// robosandbox check [--strict] [--package-path DIR]... [--json] PATH...: one URDF in detail, or folders of them
// (walked for *.urdf) one line each with a summary.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "robot/model/assumed_inertials.h"
#include "robot/urdf/urdf_loader.h"
#include "mesh/mesh_file.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/mesh_check.h"

namespace tools {
namespace fs = std::filesystem;
namespace {

// What checking one file found.
struct FileCheck {
  std::string path;
  std::optional<robot::Model> model;
  std::vector<robot::UrdfWarning> warnings;
  std::string error;      // empty: the robot loaded and its meshes read
  int meshes = 0;         // mesh shapes (visual and collision)
  int missing = 0;        // of those, the ones whose file was found nowhere (each a warning)
  const char* status() const { return !error.empty() ? "error" : warnings.empty() ? "ok" : "warnings"; }
};

// the mesh shapes (visual and collision), or those of them whose file was found nowhere
int countMeshes(const robot::Model& m, bool missing_only = false) {
  int meshes = 0;
  for (const robot::Link& l : m.links())
    for (const auto* shapes : {&l.visuals, &l.collisions})
      for (const robot::Shape& s : *shapes)
        meshes += s.geometry.type == robot::GeometryType::Mesh && (!missing_only || !s.geometry.mesh_missing.empty());
  return meshes;
}

// Loads the file and reads its meshes as the renderer would (through the drawing module, only when there are any).
FileCheck checkFile(const std::string& path, const RobotSpec& spec) {
  FileCheck c;
  c.path = path;
  RobotSpec s = spec;
  s.robot = path;
  try {
    c.model = loadRobot(s, &c.warnings);
    c.meshes = countMeshes(*c.model);
    c.missing = countMeshes(*c.model, true);
    if (c.meshes > 0) checkMeshFiles(*c.model, fs::absolute(path).parent_path().string());
  } catch (const robot::ModelError& e) {
    c.error = e.what();
  } catch (const mesh::MeshError& e) {
    c.error = path + ": " + e.what();
  }
  return c;
}

// The URDF files a path names: the file itself, or every *.urdf below a folder, sorted.
std::vector<std::string> urdfFiles(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<std::string> files;
  fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw UsageError("check: cannot read the folder " + path + ": " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw UsageError("check: cannot read the folder " + path + ": " + ec.message());
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
    std::error_code fec;
    if (ext == ".urdf" && it->is_regular_file(fec)) files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UsageError("check: no .urdf file in the folder " + path);
  return files;
}

void printDetails(const FileCheck& c) {
  const robot::Model& m = *c.model;
  std::cout << c.path << ": valid" << (c.warnings.empty() ? "" : " with warnings") << "\n"
            << "robot: " << m.name() << "\n"
            << "links: " << m.links().size() << " (root " << m.links()[m.rootLink()].name << ")\n"
            << "joints: " << m.joints().size() << " (" << m.movableJoints().size() << " movable"
            << (m.mimicJoints().empty() ? "" : ", " + std::to_string(m.mimicJoints().size()) + " mimic") << ")\n"
            << "degrees of freedom: " << m.nv()
            << (m.hasFloatingJoints() ? " (" + std::to_string(m.nq()) + " values of q)" : "") << "\n";
  for (int ji : m.movableJoints()) {
    const robot::Joint& j = m.joints()[static_cast<std::size_t>(ji)];
    std::cout << "  q" << j.q_index + 1;
    if (j.nq() > 1) std::cout << "-q" << j.q_index + j.nq();
    std::cout << ": " << j.name << " (" << robot::jointTypeName(j.type);
    if (j.limited()) std::cout << ", [" << robot::formatNumber(j.lower) << ", " << robot::formatNumber(j.upper) << "]";
    if (j.type == robot::JointType::Floating) std::cout << ": x, y, z, qw, qx, qy, qz";
    std::cout << ")\n";
  }
  for (int ji : m.mimicJoints()) {
    const robot::Joint& j = m.joints()[ji];
    std::cout << "  mimic: " << j.name << " (" << robot::jointTypeName(j.type) << ") = "
              << robot::formatNumber(j.mimic->multiplier) << " * " << j.mimic->joint << " + "
              << robot::formatNumber(j.mimic->offset) << "\n";
  }
  std::cout << "total mass: " << robot::formatNumber(m.totalMass()) << " kg\n";
  const std::vector<int> assumed = robot::linksNeedingInertials(m);
  if (!assumed.empty()) {
    std::cout << "assumed inertials: " << assumed.size() << " moving links have no <inertial>; the simulation gives "
              << "them a solid of their geometry at " << robot::formatNumber(robot::kAssumedDensity) << " kg/m^3:";
    for (int li : assumed) std::cout << " " << m.links()[static_cast<std::size_t>(li)].name;
    std::cout << "\n";
  }
  if (c.meshes > 0 && c.missing == 0)
    std::cout << "mesh files: " << c.meshes << ", all found and readable\n";
  else if (c.meshes > 0)
    std::cout << "mesh files: " << c.meshes << ", " << c.meshes - c.missing << " found and readable, " << c.missing
              << " found nowhere (drawn and simulated without them)\n";
  if (!c.warnings.empty()) {
    std::cout << "warnings: " << c.warnings.size() << "\n";
    for (const robot::UrdfWarning& w : c.warnings) std::cout << "  " << robot::formatWarning(c.path, w) << "\n";
  }
}

nlohmann::json toJson(const FileCheck& c) {
  nlohmann::json j = {{"path", c.path}, {"status", c.status()}};
  if (c.model) {
    j["robot"] = c.model->name();
    j["links"] = c.model->links().size();
    j["joints"] = c.model->joints().size();
    j["dof"] = c.model->nv();
    j["nq"] = c.model->nq();
    j["mimic_joints"] = nlohmann::json::array();
    for (int ji : c.model->mimicJoints()) {
      const robot::Joint& mj = c.model->joints()[ji];
      j["mimic_joints"].push_back({{"joint", mj.name},
                                   {"leader", mj.mimic->joint},
                                   {"multiplier", mj.mimic->multiplier},
                                   {"offset", mj.mimic->offset}});
    }
    j["assumed_inertials"] = nlohmann::json::array();
    for (int li : robot::linksNeedingInertials(*c.model))
      j["assumed_inertials"].push_back(c.model->links()[static_cast<std::size_t>(li)].name);
    j["mesh_files"] = c.meshes;
    j["meshes_checked"] = true;  // every mesh file found is read (mesh/), with or without the drawing module
    j["mesh_files_missing"] = c.missing;
  }
  j["warnings"] = nlohmann::json::array();
  for (const robot::UrdfWarning& w : c.warnings)
    j["warnings"].push_back({{"line", w.line}, {"message", w.message}, {"changes_physics", w.changes_physics}});
  if (!c.error.empty()) j["error"] = c.error;
  return j;
}

}  // namespace

CommandAction addCheckCommand(CLI::App& app) {
  struct Options {
    RobotSpec spec;
    std::vector<std::string> paths;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Load URDFs with every check: one file in detail, or files and folders (walked for *.urdf) one line "
               "each with a summary (exit 2 if any is invalid)");
  cmd->add_option("file", o->paths, "URDF files or folders")->required();
  addLoadOptions(cmd, o->spec);
  cmd->add_flag("--json", o->json, "Print JSON: one object per file and the counts");
  return [o] {
    std::vector<std::string> files;
    for (const std::string& p : o->paths) {
      if (p.empty()) throw UsageError("check: expected a file or folder, got an empty path");
      for (std::string& f : urdfFiles(p)) files.push_back(std::move(f));
    }
    const bool corpus = files.size() > 1 || (o->paths.size() == 1 && fs::is_directory(o->paths[0]));
    std::vector<FileCheck> checks;
    int ok = 0, warned = 0, failed = 0;
    for (const std::string& f : files) {
      checks.push_back(checkFile(f, o->spec));
      const FileCheck& c = checks.back();
      (c.error.empty() ? (c.warnings.empty() ? ok : warned) : failed) += 1;
      if (o->json) continue;
      if (!corpus) {
        if (!c.error.empty()) throw robot::ModelError(c.error);
        printDetails(c);
        continue;
      }
      if (!c.error.empty()) {
        std::cout << "error     " << c.error << "\n";
      } else {
        std::cout << (c.warnings.empty() ? "ok        " : "warnings  ") << c.path << " (" << c.model->name() << ", "
                  << c.model->links().size() << " links, " << c.model->nv() << " dof"
                  << (c.warnings.empty() ? "" : ", " + std::to_string(c.warnings.size()) + " warnings") << ")\n";
        for (const robot::UrdfWarning& w : c.warnings) std::cout << "          " << robot::formatWarning(c.path, w) << "\n";
      }
    }
    if (o->json) {
      nlohmann::json out = {{"files", nlohmann::json::array()}, {"ok", ok}, {"warnings", warned}, {"errors", failed}};
      for (const FileCheck& c : checks) out["files"].push_back(toJson(c));
      std::cout << out.dump(2) << "\n";
    } else if (corpus) {
      std::cout << "\n"
                << "files  ok  warnings  errors\n"
                << std::setw(5) << checks.size() << std::setw(4) << ok << std::setw(10) << warned << std::setw(8)
                << failed << "\n";
    }
    return failed > 0 ? 2 : 0;
  };
}

}  // namespace tools
