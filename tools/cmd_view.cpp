// robosandbox view OUT/SCENE [--case C] [-o FILE.html]
// One self-contained HTML file that plays a logged case in a browser: the case's animated binary glTF (as the gltf
// command makes it), its deviation plot and a player on three.js, all embedded, nothing fetched when viewed. The
// player (player.html) and the three.js modules are read at run time from the viewer folder: viewer/ beside the
// executable (the build tree) or ../share/robosandbox/viewer (an installed tree).
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "io/text_format.h"
#include "io/atomic_file.h"
#include "io/bounded_read.h"
#include "tools/case_gltf.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/executable_folder.h"
#include "tools/render_module_loader.h"

namespace tools {
namespace {

namespace fs = std::filesystem;

// the three.js modules the player imports, as paths in the npm package three (all of them, with what they
// import); the import map names each "three/" + path, build/three.module.js also "three"
const std::vector<std::string> kModules = {
    "build/three.module.js",
    "build/three.core.js",
    "examples/jsm/loaders/GLTFLoader.js",
    "examples/jsm/controls/OrbitControls.js",
    "examples/jsm/utils/BufferGeometryUtils.js",
    "examples/jsm/utils/SkeletonUtils.js",
};
constexpr const char* kTemplate = "player.html";
constexpr std::size_t kMaxModuleBytes = 16u << 20, kMaxPlotBytes = 64u << 20;

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

// the viewer folder that holds the player and every module, or "" (none of the two has them all)
std::string viewerFolder() {
  const fs::path exe_dir = executableFolder();
  if (exe_dir.empty()) return "";
  for (const fs::path& dir : {exe_dir / "viewer", exe_dir.parent_path() / "share" / "robosandbox" / "viewer"}) {
    std::error_code ec;
    bool complete = fs::is_regular_file(dir / kTemplate, ec);
    for (const std::string& m : kModules) complete = complete && fs::is_regular_file(dir / "three" / m, ec);
    if (complete) return dir.string();
  }
  return "";
}

// module `path`'s source with its relative imports ('./x.js', '../utils/y.js') turned into the import map's names
std::string withMappedImports(const std::string& path, const std::string& source) {
  static const std::regex kRelative(R"((\b(?:from|import)\s*)(['"])(\.\.?/[^'"]+)\2)");
  std::string out;
  auto last = source.cbegin();
  for (std::sregex_iterator it(source.begin(), source.end(), kRelative), end; it != end; ++it) {
    const std::smatch& m = *it;
    const std::string target = (fs::path(path).parent_path() / m[3].str()).lexically_normal().generic_string();
    if (std::find(kModules.begin(), kModules.end(), target) == kModules.end())
      throw UsageError("the viewer's three.js module " + path + " imports " + target +
                       ", which the viewer does not have (run tools/install_deps.sh and configure again)");
    out.append(last, m[0].first);
    out += m[1].str() + m[2].str() + "three/" + target + m[2].str();
    last = m[0].second;
  }
  out.append(last, source.cend());
  return out;
}

// JSON safe inside a <script> element: every '<' (only ever inside a string) as \u003c, so that nothing in it
// can end the element or open a comment
std::string scriptSafe(const std::string& json_text) {
  std::string out;
  for (const char c : json_text) {
    if (c == '<') out += "\\u003c";
    else out.push_back(c);
  }
  return out;
}

// the file `path` (of at most `max_bytes`), or a UsageError naming it
std::string readInput(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  try {
    return io::readBoundedFile(path, max_bytes, kind);
  } catch (const io::ReadError& e) {
    throw UsageError(path + ": " + e.what());
  }
}

// `text` with its next `field` at or after `from` replaced by `value`; returns the position after the value, so
// that fields are filled in the order they appear and a value is never searched for the fields after it
std::size_t fill(std::string& text, std::size_t from, const std::string& field, const std::string& value) {
  const std::size_t at = text.find(field, from);
  if (at == std::string::npos) throw UsageError(std::string("the viewer's ") + kTemplate + " has no " + field);
  text.replace(at, field.size(), value);
  return at + value.size();
}

}  // namespace

CommandAction addViewCommand(CLI::App& app) {
  struct Options {
    std::string folder, case_name, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write one self-contained HTML file that plays a scene's logged case in a browser (three.js)");
  cmd->add_option("folder", o->folder, "A scene's output folder (OUT/SCENE, with its summary.json and poses.csv)")
      ->required()
      ->check(nonEmpty("a folder"));
  cmd->add_option("--case", o->case_name, "The case (default: the only case the log holds)")->check(nonEmpty("a case"));
  cmd->add_option("-o,--out", o->out, "The HTML file to write (default: OUT/SCENE/CASE.html)")
      ->check(nonEmpty("a file name"));
  return [o] {
    const std::string viewer = viewerFolder();
    if (viewer.empty())
      throw UsageError("the viewer's three.js files are missing: run tools/install_deps.sh, then configure and "
                       "build again");
    const std::unique_ptr<CaseGltf> c = loadCaseGltf(o->folder, o->case_name, RobotSpec{});
    const std::string glb = renderModule().gltf_bytes(c->job);

    nlohmann::json imports = nlohmann::json::object();
    for (const std::string& m : kModules) {
      const std::string source =
          withMappedImports(m, readInput(viewer + "/three/" + m, kMaxModuleBytes, "three.js module"));
      const std::string url = "data:text/javascript;base64," + base64(source);
      imports["three/" + m] = url;
      if (m == "build/three.module.js") imports["three"] = url;
    }
    nlohmann::json data = {{"case", c->case_name}, {"glb", base64(glb)},
                           {"start", c->track.times.front()}, {"end", c->track.times.back()},
                           {"links", nlohmann::json::array()}, {"bodies", nlohmann::json::array()}};
    data["scene"] = c->scene.empty() ? fs::path(o->folder).lexically_normal().filename().string() : c->scene;
    for (const robot::Link& l : c->model.links()) data["links"].push_back(l.name);
    for (const world::BodyDef& b : c->job.bodies) data["bodies"].push_back(b.name);
    const std::string plot = o->folder + "/" + c->case_name + "_deviation.png";
    std::error_code ec;
    data["deviation"] = nullptr;
    if (fs::is_regular_file(plot, ec))
      data["deviation"] = "data:image/png;base64," + base64(readInput(plot, kMaxPlotBytes, "plot"));

    std::string html = readInput(viewer + "/" + kTemplate, kMaxModuleBytes, "viewer template");
    std::size_t at = fill(html, 0, "@TITLE@", io::escapeXml(c->case_name + " - robosandbox view"));
    at = fill(html, at, "@IMPORT_MAP@", scriptSafe(nlohmann::json{{"imports", imports}}.dump()));
    fill(html, at, "@CASE_DATA@", scriptSafe(data.dump()));
    const std::string out = o->out.empty() ? o->folder + "/" + c->case_name + ".html" : o->out;
    // into the scene's folder a planted link is replaced; a file named with --out is written as named
    io::writeFileAtomically(out, html, o->out.empty() ? io::ExistingPath::Replace : io::ExistingPath::FollowLinks);
    std::cout << "wrote " << out << " (" << html.size() << " bytes, case '" << c->case_name << "': "
              << c->model.links().size() << " links and " << c->job.bodies.size()
              << (c->job.bodies.size() == 1 ? " body" : " bodies") << " over " << c->track.times.back() << " s"
              << (data["deviation"].is_null() ? "" : ", with its deviation plot") << ")\n";
    return 0;
  };
}

}  // namespace tools
