// A few threads kept for the whole process, each asleep until handed a share of a job. Starting a thread for
// every image costs more than its wake-up, and on two cores the scheduler tends to put a thread started just
// after a frame's rasterizer threads on the caller's own core, where the two take turns rather than run at once.
// Internal to the PNG encoder.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace render {

/// Runs jobs of n independent tasks on the calling thread and the pool's threads together.
class WorkerPool {
 public:
  /// A pool of `threads` helpers (0: the caller does everything).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// The process's pool for image encoding: one helper per further core, at most `max_helpers` (as given by the
  /// first call, which creates it). Not to be used in a child forked while a job runs (fork then exec is fine).
  static WorkerPool& shared(int max_helpers);

  /// A task: the i-th of a job, which must not throw (std::terminate if it does).
  using Task = void (*)(void* context, int i) noexcept;

  /// Calls task(context, i) for every i in [0, n), on the caller and the helpers, and returns when all have
  /// returned. One job at a time: while another thread's job holds the helpers, or for a single task, the
  /// caller runs them all itself.
  void run(int n, Task task, void* context);

  /// The number of helper threads.
  int helpers() const { return static_cast<int>(threads_.size()); }

 private:
  void serve();
  bool claim(int& i);  // the next task of the current job, under mutex_

  std::mutex run_mutex_;  // held by the job the helpers work on
  std::mutex mutex_;
  std::condition_variable work_ready_, work_done_;
  std::vector<std::thread> threads_;
  std::uint64_t generation_ = 0;  // bumped by each job
  Task task_ = nullptr;
  void* context_ = nullptr;
  int next_ = 0, count_ = 0, unfinished_ = 0;
  bool stop_ = false;
};

}  // namespace render
