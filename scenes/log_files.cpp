#include "scenes/log_files.h"

#include <filesystem>

namespace scenes {
namespace {
// the logs are inside the scene's folder: a link or FIFO planted there is replaced, never written through
constexpr io::ExistingPath kInside = io::ExistingPath::Replace;
}  // namespace

LogFiles::LogFiles(const std::string& folder, bool joint_states, bool contacts) {
  files_[static_cast<int>(LogStream::PosesCsv)] = std::make_unique<io::AtomicFileWriter>(folder + "/poses.csv", kInside);
  files_[static_cast<int>(LogStream::PosesJsonl)] = std::make_unique<io::AtomicFileWriter>(folder + "/poses.jsonl", kInside);
  if (joint_states)
    files_[static_cast<int>(LogStream::JointsCsv)] = std::make_unique<io::AtomicFileWriter>(folder + "/joints.csv", kInside);
  if (contacts)
    files_[static_cast<int>(LogStream::ContactsCsv)] =
        std::make_unique<io::AtomicFileWriter>(folder + "/contacts.csv", kInside);
}

void LogFiles::write(LogStream stream, std::string_view text) noexcept {
  io::AtomicFileWriter* f = files_[static_cast<int>(stream)].get();
  if (!f || !error_.empty() || text.empty()) return;
  try {
    f->append(text);
    digests_[static_cast<int>(stream)].add(text);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void LogFiles::checkWrites() const {
  if (!error_.empty()) throw io::OutputError(error_);
}

std::vector<std::pair<std::string, io::FileDigest>> LogFiles::digests() const {
  std::vector<std::pair<std::string, io::FileDigest>> out;
  for (int i = 0; i < kLogStreams; ++i)
    if (files_[i]) out.emplace_back(std::filesystem::path(files_[i]->path()).filename().string(), digests_[i]);
  return out;
}

std::vector<std::string> LogFiles::commit() {
  checkWrites();
  std::vector<std::string> paths;
  for (auto& f : files_) {
    if (!f) continue;
    f->commit();
    paths.push_back(f->path());
  }
  return paths;
}

}  // namespace scenes
