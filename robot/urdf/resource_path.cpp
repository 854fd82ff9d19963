// Resolution of URDF resource names: package folders found by their package.xml as rospack and ament find them,
// crawled once per folder and kept for the process.
#include "robot/urdf/resource_path.h"

#include <tinyxml.h>

#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

namespace robot {
namespace fs = std::filesystem;
namespace {

constexpr int kAncestorDepth = 2;       // folders below each ancestor of the URDF searched for the package
constexpr int kSearchPathDepth = 12;    // folders below a package-path or ROS_PACKAGE_PATH entry
constexpr int kMaxCrawledFolders = 20000;  // per crawl: a search path holding a whole disk ends instead of hanging

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

fs::path normalised(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::absolute(p, ec).lexically_normal() : c;
}

// The <name> of the package.xml in `dir`, if it has a readable one.
std::optional<std::string> packageName(const fs::path& dir) {
  const fs::path xml = dir / "package.xml";
  std::error_code ec;
  if (!fs::is_regular_file(xml, ec) || fs::file_size(xml, ec) > (1u << 20)) return std::nullopt;
  TiXmlDocument doc;
  if (!doc.LoadFile(xml.string().c_str())) return std::nullopt;
  const TiXmlElement* root = doc.RootElement();
  const TiXmlElement* name = root ? root->FirstChildElement("name") : nullptr;
  if (!name || !name->GetText()) return std::nullopt;
  std::string s = name->GetText();
  const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// What a crawl of one folder found: each package name with the nearest folder declaring it (package.xml) and the
// nearest folder merely named like it.
struct Crawl {
  std::map<std::string, fs::path> declared, named;
};

// Breadth first below `root` to `depth` levels, hidden folders skipped; like rospack, a package's own folder is
// not searched further.
Crawl crawl(const fs::path& root, int depth) {
  Crawl c;
  std::deque<std::pair<fs::path, int>> queue{{root, 0}};
  int visited = 0;
  while (!queue.empty() && visited < kMaxCrawledFolders) {
    auto [dir, level] = queue.front();
    queue.pop_front();
    ++visited;
    if (level > 0) c.named.emplace(dir.filename().string(), dir);
    if (auto name = packageName(dir)) {
      c.declared.emplace(*name, dir);
      if (level > 0) continue;
    }
    if (level >= depth) continue;
    std::error_code ec;
    fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      const std::string n = it->path().filename().string();
      if (n.empty() || n[0] == '.') continue;
      std::error_code dec;
      if (it->is_directory(dec)) queue.emplace_back(it->path(), level + 1);
    }
  }
  return c;
}

// Crawls kept for the process, per folder and depth.
const Crawl& crawled(const fs::path& root, int depth) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, int>, Crawl> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(root.string(), depth);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, crawl(root, depth)).first;
  return it->second;
}

std::vector<std::string> splitPathList(const char* value) {
  std::vector<std::string> out;
  if (!value) return out;
  const std::string s = value;
  for (size_t b = 0; b <= s.size();) {
    const size_t e = std::min(s.find(':', b), s.size());
    if (e > b) out.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

// The folder of package `pkg`, or nothing; every place looked in is added to `looked`.
std::optional<fs::path> findPackage(const std::string& pkg, const fs::path& urdf_folder, const PackageSearch& search,
                                    std::vector<std::string>& looked) {
  for (const std::string& dir : search.package_paths) {
    const fs::path d = normalised(dir);
    looked.push_back("package path " + d.string());
    if (!isDirectory(d)) continue;
    if (d.filename() == pkg || packageName(d) == pkg) return d;
    const Crawl& c = crawled(d, kSearchPathDepth);
    if (auto it = c.declared.find(pkg); it != c.declared.end()) return it->second;
    if (auto it = c.named.find(pkg); it != c.named.end()) return it->second;
  }
  if (search.use_environment) {
    for (const std::string& dir : splitPathList(std::getenv("ROS_PACKAGE_PATH"))) {
      const fs::path d = normalised(dir);
      looked.push_back("ROS_PACKAGE_PATH " + d.string());
      if (!isDirectory(d)) continue;
      const Crawl& c = crawled(d, kSearchPathDepth);
      if (auto it = c.declared.find(pkg); it != c.declared.end()) return it->second;
    }
    for (const std::string& prefix : splitPathList(std::getenv("AMENT_PREFIX_PATH"))) {
      const fs::path d = normalised(fs::path(prefix) / "share" / pkg);
      looked.push_back("AMENT_PREFIX_PATH " + d.string());
      if (isDirectory(d)) return d;
    }
  }
  if (urdf_folder.empty()) return std::nullopt;
  looked.push_back(urdf_folder.string() + " and its ancestors, with " + std::to_string(kAncestorDepth) +
                   " levels of folders below each");
  for (fs::path a = urdf_folder;; a = a.parent_path()) {
    if (a.filename() == pkg || packageName(a) == pkg) return a;
    const Crawl& c = crawled(a, kAncestorDepth);
    if (auto it = c.declared.find(pkg); it != c.declared.end()) return it->second;
    if (auto it = c.named.find(pkg); it != c.named.end()) return it->second;
    if (a == a.parent_path() || a.empty()) break;
  }
  return std::nullopt;
}

}  // namespace

ResolvedResource resolveResource(const std::string& name, const std::string& urdf_folder,
                                 const PackageSearch& search) {
  ResolvedResource r;
  const fs::path folder = urdf_folder.empty() ? fs::path() : normalised(urdf_folder);
  std::string not_a_file;  // the first place looked in that holds something other than a file, and what
  const auto tryFile = [&r, &not_a_file](const fs::path& p) {
    const fs::path n = normalised(p);
    r.looked.push_back(n.string());
    if (!isFile(n)) {
      std::error_code ec;
      const fs::file_status st = fs::status(n, ec);
      if (not_a_file.empty() && !ec && fs::exists(st))
        not_a_file = n.string() + (fs::is_directory(st) ? " is a folder, not a file"
                                                        : " is not a regular file (a FIFO, socket or device)");
      return false;
    }
    r.path = n.string();
    return true;
  };
  // a name that found something other than a file says so instead of "no such file"
  const auto finish = [&r, &not_a_file]() -> ResolvedResource& {
    if (r.path.empty() && !not_a_file.empty()) r.problem = not_a_file;
    return r;
  };
  // a path relative to the URDF's folder, then (for package names) to its parent, as PyBullet reads them
  const auto tryRelative = [&](const std::string& rel, bool also_parent) {
    if (folder.empty()) return false;
    if (tryFile(folder / rel)) return true;
    return also_parent && folder.has_parent_path() && tryFile(folder.parent_path() / rel);
  };

  // a name inside a package stays inside it: package://pkg/../../etc/passwd names no file of the package
  const auto climbs = [](const std::string& inner) {
    const fs::path normal = fs::path(inner).lexically_normal();
    return normal.is_absolute() || (!normal.empty() && *normal.begin() == "..");
  };
  if (startsWith(name, "package://")) {
    std::string rest = name.substr(10);
    if (!rest.empty() && rest[0] == '/') {  // package:///PKG/PATH: read as package://PKG/PATH, else as PATH
      rest = rest.substr(rest.find_first_not_of('/') == std::string::npos ? rest.size() : rest.find_first_not_of('/'));
      if (rest.empty()) {
        r.problem = "expected package://PACKAGE/PATH";
        return r;
      }
      if (climbs(rest)) {
        r.problem = "the path climbs out of its package ('..'); a package's files are inside it";
        return r;
      }
      const size_t cut = rest.find('/');
      if (cut != std::string::npos && cut + 1 < rest.size()) {
        const std::string pkg = rest.substr(0, cut);
        if (pkg != "." && pkg != "..") {
          const auto dir = findPackage(pkg, folder, search, r.looked);
          if (dir && tryFile(*dir / rest.substr(cut + 1))) return finish();
        }
      }
      if (!tryRelative(rest, true)) r.problem = "no such file";
      return finish();
    }
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) {
      r.problem = "expected package://PACKAGE/PATH";
      return r;
    }
    const std::string pkg = rest.substr(0, slash), inner = rest.substr(slash + 1);
    if (pkg == "." || pkg == "..") {
      r.problem = "'" + pkg + "' is no package name";
      return r;
    }
    if (climbs(inner)) {
      r.problem = "the path climbs out of package '" + pkg + "' ('..'); a package's files are inside it";
      return r;
    }
    const auto dir = findPackage(pkg, folder, search, r.looked);
    if (dir && tryFile(*dir / inner)) return finish();
    if (!tryRelative(inner, true))
      r.problem = dir ? "no such file in package '" + pkg + "' at " + dir->string()
                      : "package '" + pkg + "' found nowhere, nor the file beside the URDF";
    return finish();
  }
  const std::string path = startsWith(name, "file://") ? name.substr(7) : name;
  if (path.empty()) {
    r.problem = "expected a file name";
    return r;
  }
  if (fs::path(path).is_absolute()) {
    if (!tryFile(path)) r.problem = "no such file";
  } else if (folder.empty()) {
    r.problem = "a relative file name, and no folder to resolve it against";
  } else if (!tryRelative(path, false)) {
    r.problem = "no such file";
  }
  return finish();
}

std::string describeMissing(const ResolvedResource& r) {
  std::string s = r.problem.empty() ? "not found" : r.problem;
  if (r.looked.empty()) return s;
  s += " (looked in ";
  for (size_t i = 0; i < r.looked.size(); ++i) s += (i ? ", " : "") + r.looked[i];
  return s + ")";
}

}  // namespace robot
