// The PNG encoder's kept threads: every task of a job runs exactly once, the job returns after its last task,
// and jobs handed in from several threads at once take turns.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "render/worker_pool.h"


namespace {

struct Counts {
  std::vector<std::atomic<int>> runs;
  explicit Counts(int n) : runs(static_cast<std::size_t>(n)) {}
};

void count(void* context, int i) noexcept {
  auto& c = *static_cast<Counts*>(context);
  // some work, so that helpers take part
  volatile double x = 0;
  for (int k = 0; k < 20000; ++k) x = x + k;
  c.runs[static_cast<std::size_t>(i)].fetch_add(1);
}

}  // namespace

TEST_CASE("a worker pool runs every task of a job once and returns after the last", "[render][pool]") {
  for (int helpers : {0, 1, 3}) {
    INFO("helpers " << helpers);
    render::WorkerPool pool(helpers);
    CHECK(pool.helpers() == helpers);
    for (int n : {0, 1, 2, 4, 17}) {
      for (int job = 0; job < 20; ++job) {
        Counts c(n);
        pool.run(n, count, &c);
        for (int i = 0; i < n; ++i) REQUIRE(c.runs[static_cast<std::size_t>(i)].load() == 1);
      }
    }
  }
}

TEST_CASE("jobs handed to one worker pool from several threads each run whole", "[render][pool]") {
  render::WorkerPool pool(2);
  std::vector<std::thread> callers;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 4; ++t)
    callers.emplace_back([&] {
      for (int job = 0; job < 50; ++job) {
        Counts c(5);
        pool.run(5, count, &c);
        for (auto& r : c.runs)
          if (r.load() != 1) wrong.fetch_add(1);
      }
    });
  for (std::thread& t : callers) t.join();
  CHECK(wrong.load() == 0);
}
