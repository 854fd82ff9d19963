#include "render/worker_pool.h"

#include <algorithm>

namespace render {

WorkerPool::WorkerPool(int threads) {
  threads_.reserve(static_cast<std::size_t>(std::max(threads, 0)));
  for (int t = 0; t < threads; ++t) threads_.emplace_back([this] { serve(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : threads_) t.join();
}

WorkerPool& WorkerPool::shared(int max_helpers) {
  // never destroyed: encoders may still run on other threads while static destructors do
  static WorkerPool* pool = new WorkerPool(
      std::clamp(static_cast<int>(std::thread::hardware_concurrency()) - 1, 0, std::max(max_helpers, 0)));
  return *pool;
}

bool WorkerPool::claim(int& i) {
  if (next_ >= count_) return false;
  i = next_++;
  return true;
}

void WorkerPool::run(int n, Task task, void* context) {
  std::unique_lock<std::mutex> one_job(run_mutex_, std::defer_lock);
  if (threads_.empty() || n <= 1 || !one_job.try_lock()) {
    for (int i = 0; i < n; ++i) task(context, i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    context_ = context;
    next_ = 0;
    count_ = n;
    unfinished_ = n;
    ++generation_;
  }
  work_ready_.notify_all();
  std::unique_lock<std::mutex> lock(mutex_);
  int i = 0;
  while (claim(i)) {
    lock.unlock();
    task(context, i);
    lock.lock();
    --unfinished_;
  }
  work_done_.wait(lock, [this] { return unfinished_ == 0; });
  task_ = nullptr;
  context_ = nullptr;
}

void WorkerPool::serve() {
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    int i = 0;
    bool finished_last = false;
    while (claim(i)) {
      const Task task = task_;
      void* context = context_;
      lock.unlock();
      task(context, i);
      lock.lock();
      finished_last = --unfinished_ == 0;
    }
    if (finished_last) work_done_.notify_one();
  }
}

}  // namespace render
