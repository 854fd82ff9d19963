// A batch's scenes gathered from files, folders and scene lists into a list on disk.
#include "scenes/batch_sources.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <queue>
#include <vector>

namespace scenes {
namespace {

namespace fs = std::filesystem;

// the names sorted in memory at once; more are sorted in runs of this many, written to disk and merged
constexpr std::size_t kRunNames = 16384;

// one sorted run of names on disk, '\0' after each, read back in small pieces
class NameRun {
 public:
  explicit NameRun(const std::vector<std::string>& sorted) {
    std::string bytes;
    for (const std::string& name : sorted) bytes.append(name).push_back('\0');
    file_.writeAt(0, bytes.data(), bytes.size());
    end_ = bytes.size();
  }
  // the next name, false at the end
  bool next(std::string& name) {
    name.clear();
    for (;;) {
      if (at_ == buffer_.size()) {
        if (offset_ >= end_) return false;
        buffer_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(4096, end_ - offset_)));
        file_.readAt(offset_, buffer_.data(), buffer_.size());
        offset_ += buffer_.size();
        at_ = 0;
      }
      const char* start = buffer_.data() + at_;
      const void* zero = std::memchr(start, '\0', buffer_.size() - at_);
      const std::size_t n = zero ? static_cast<std::size_t>(static_cast<const char*>(zero) - start)
                                 : buffer_.size() - at_;
      name.append(start, n);
      at_ += n;
      if (zero) {
        ++at_;
        return true;
      }
    }
  }

 private:
  SpoolFile file_;
  std::uint64_t end_ = 0, offset_ = 0;
  std::string buffer_;
  std::size_t at_ = 0;
};

// the entry names of one folder in byte order, with at most kRunNames of them in memory
class SortedNames {
 public:
  explicit SortedNames(const fs::path& folder) {
    std::error_code ec;
    fs::directory_iterator it(folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      names_.push_back(it->path().filename().string());
      if (names_.size() == kRunNames) spill();
    }
    if (ec) throw SceneListError(folder.string() + ": cannot read the folder: " + ec.message());
    std::sort(names_.begin(), names_.end());
    if (runs_.empty()) return;
    if (!names_.empty()) spill();
    for (std::size_t r = 0; r < runs_.size(); ++r) pull(r);
  }

  // the next name in order, false after the last
  bool next(std::string& name) {
    if (runs_.empty()) {
      if (at_ == names_.size()) return false;
      name = std::move(names_[at_++]);
      return true;
    }
    if (heads_.empty()) return false;
    Head head = heads_.top();
    heads_.pop();
    name = std::move(head.name);
    pull(head.run);
    return true;
  }

 private:
  struct Head {
    std::string name;
    std::size_t run;
    bool operator<(const Head& o) const { return o.name < name; }  // the smallest name on top
  };

  void spill() {
    std::sort(names_.begin(), names_.end());
    runs_.push_back(std::make_unique<NameRun>(names_));
    names_.clear();
  }
  void pull(std::size_t r) {
    Head head{std::string(), r};
    if (runs_[r]->next(head.name)) heads_.push(std::move(head));
  }

  std::vector<std::string> names_;  // all of them when they fit in one run, else the run being filled
  std::size_t at_ = 0;
  std::vector<std::unique_ptr<NameRun>> runs_;
  std::priority_queue<Head> heads_;  // the next name of each run
};

// calls f with the scene files under `folder` in path order; returns how many
std::size_t walk(const fs::path& folder, const std::function<void(const std::string&)>& f) {
  std::size_t found = 0;
  SortedNames names(folder);
  for (std::string name; names.next(name);) {
    if (name.empty() || name[0] == '.') continue;
    const fs::path path = folder / name;
    std::error_code ec;
    const fs::file_status own = fs::symlink_status(path, ec);
    if (fs::is_directory(own)) {
      found += walk(path, f);
      continue;
    }
    if (!isSceneFileName(name)) continue;
    // a link to a folder is not followed; a link to a file, or a broken one, is the scene's to load or refuse
    if (fs::is_symlink(own) && fs::is_directory(fs::status(path, ec))) continue;
    f(path.string());
    ++found;
  }
  return found;
}

std::string trimmed(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

void SceneList::keepShard(int k, int n) {
  shard_k_ = k;
  shard_n_ = n;
}

void SceneList::add(const SceneSource& source) {
  if (shard_n_ > 1 && !inShard(source.path, shard_k_, shard_n_)) return;
  const std::uint64_t length = source.path.size();
  std::string record(sizeof length, '\0');
  std::memcpy(record.data(), &length, sizeof length);
  records_.put(size_++, record + source.path + source.text);
}

SceneSource SceneList::at(std::size_t i) const {
  const std::string record = records_.get(i);
  std::uint64_t length = 0;
  if (record.size() >= sizeof length) std::memcpy(&length, record.data(), sizeof length);
  if (record.size() < sizeof length || length > record.size() - sizeof length) return {};
  return {record.substr(sizeof length, length), record.substr(sizeof length + length)};
}

bool isSceneFileName(const std::string& name) {
  const auto endsWith = [&name](const char* tail) {
    const std::size_t n = std::strlen(tail);
    return name.size() > n && name.compare(name.size() - n, n, tail) == 0;
  };
  return endsWith(".yaml") || endsWith(".yml");
}

void forEachSceneFile(const std::string& folder, const std::function<void(const std::string&)>& f) {
  if (walk(fs::path(folder), f) == 0)
    throw SceneListError(folder + ": no scene file (*.yaml, *.yml) in the folder or its subfolders");
}

void addSceneArgument(SceneList& list, const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    forEachSceneFile(path, [&list](const std::string& file) { list.add({file, ""}); });
  else
    list.add({path, ""});
}

void addSceneListFile(SceneList& list, const std::string& list_file) {
  std::error_code ec;
  if (fs::is_directory(list_file, ec))
    throw SceneListError(list_file + ": is a folder, not a scene list (give a folder of scenes without "
                         "--scene-list)");
  std::ifstream in(list_file, std::ios::binary);
  if (!in) throw SceneListError(list_file + ": cannot read the scene list: " + std::strerror(errno));
  const fs::path base = fs::path(list_file).parent_path();
  std::streambuf* buf = in.rdbuf();
  std::size_t named = 0;
  std::string line;
  for (long number = 1;; ++number) {
    line.clear();
    int c;
    while ((c = buf->sbumpc()) != std::char_traits<char>::eof() && c != '\n') {
      if (line.size() == kMaxSceneListLine)
        throw SceneListError(list_file + ":" + std::to_string(number) + ": the line is longer than " +
                             std::to_string(kMaxSceneListLine) + " bytes");
      line.push_back(static_cast<char>(c));
    }
    const bool last = c == std::char_traits<char>::eof();
    const std::string entry = trimmed(line);
    const std::string where = list_file + ":" + std::to_string(number) + ": ";
    if (!entry.empty() && entry[0] != '#') {
      if (entry.find('\0') != std::string::npos) throw SceneListError(where + "the path holds a NUL byte");
      const fs::path path = fs::path(entry).is_absolute() || base.empty() ? fs::path(entry) : base / entry;
      const fs::file_status st = fs::status(path, ec);
      if (!fs::exists(st))
        throw SceneListError(where + "no scene file '" + entry + "'" +
                             (path.string() != entry ? " (looked for " + path.string() + ")" : ""));
      if (fs::is_directory(st)) {
        try {
          forEachSceneFile(path.string(), [&list](const std::string& file) { list.add({file, ""}); });
        } catch (const SceneListError& e) {
          throw SceneListError(where + e.what());
        }
      } else {
        list.add({path.string(), ""});
      }
      ++named;
    }
    if (last) break;
  }
  if (in.bad()) throw SceneListError(list_file + ": cannot read the scene list");
  if (named == 0) throw SceneListError(list_file + ": the scene list names no scene file");
}

}  // namespace scenes
