#include "scenes/log_files.h"

namespace scenes {

LogFiles::LogFiles(const std::string& folder, bool joint_states, bool contacts) {
  files_[static_cast<int>(LogStream::PosesCsv)] = std::make_unique<io::AtomicFileWriter>(folder + "/poses.csv");
  files_[static_cast<int>(LogStream::PosesJsonl)] = std::make_unique<io::AtomicFileWriter>(folder + "/poses.jsonl");
  if (joint_states)
    files_[static_cast<int>(LogStream::JointsCsv)] = std::make_unique<io::AtomicFileWriter>(folder + "/joints.csv");
  if (contacts)
    files_[static_cast<int>(LogStream::ContactsCsv)] =
        std::make_unique<io::AtomicFileWriter>(folder + "/contacts.csv");
}

void LogFiles::write(LogStream stream, std::string_view text) noexcept {
  io::AtomicFileWriter* f = files_[static_cast<int>(stream)].get();
  if (!f || !error_.empty() || text.empty()) return;
  try {
    f->append(text);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void LogFiles::checkWrites() const {
  if (!error_.empty()) throw io::OutputError(error_);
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
