// SIGINT and SIGTERM as a request to stop: long commands (run, replay) poll a flag between steps or frames, leave
// nothing half-written and exit 128 + the signal's number, as a shell reports a process the signal ended.
#pragma once

#include <atomic>

namespace tools {

/// While it lives, SIGINT and SIGTERM set stopRequested() instead of ending the process; the default actions come
/// back when it is destroyed.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The flag the signals set, for the loops to poll.
  static const std::atomic<bool>& stopRequested();
  /// 128 + the number of the signal that asked to stop (130 for SIGINT, 143 for SIGTERM); 0 if none did.
  static int exitCode();
};

}  // namespace tools
