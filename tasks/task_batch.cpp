#include "tasks/task_batch.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "io/atomic_file.h"
#include "tasks/episode_log.h"

namespace tasks {
namespace {

std::string outcomePath(const std::string& folder, unsigned long seed) {
  return folder + "/" + std::to_string(seed) + "/outcome.json";
}

bool readOutcome(const std::string& path, EpisodeOutcome& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  out = readOutcomeJson(text.str(), path);
  return true;
}

}  // namespace

std::vector<unsigned long> shardSeeds(const TaskBatchDef& def) {
  std::vector<unsigned long> seeds;
  for (unsigned long s = def.seeds.begin; s < def.seeds.end; ++s)
    if (static_cast<int>(s % static_cast<unsigned long>(def.shards)) == def.shard - 1) seeds.push_back(s);
  return seeds;
}

std::vector<EpisodeOutcome> runTaskBatch(const TaskDef& task, const TaskRobot& robot, const TaskParams& params,
                                         const TaskBatchDef& def, const std::function<void(long, long)>& progress) {
  std::vector<unsigned long> todo;
  for (const unsigned long s : shardSeeds(def)) {
    EpisodeOutcome done;
    // resumed: an episode counts as done with its outcome, and with its logs when they are asked for
    const bool logged = !def.log || std::filesystem::exists(def.folder + "/" + std::to_string(s) + "/summary.json");
    if (def.resume && logged && readOutcome(outcomePath(def.folder, s), done)) continue;
    todo.push_back(s);
  }
  std::atomic<std::size_t> next{0};
  std::atomic<long> finished{0};
  std::mutex lock;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      try {
        const auto seed = static_cast<unsigned>(todo[i]);
        std::unique_ptr<EpisodeLog> log;
        if (def.log)
          log = std::make_unique<EpisodeLog>(def.folder + "/" + std::to_string(seed), task.name, seed, def.robot,
                                             def.log_every);
        const EpisodeOutcome o = task.run(robot, params, seed, log.get());
        if (log) log->finish(o);
        io::writeFileAtomically(outcomePath(def.folder, todo[i]), outcomeJson(o));
      } catch (...) {
        std::lock_guard<std::mutex> g(lock);
        if (!error) error = std::current_exception();
        next = todo.size();
        return;
      }
      const long n = ++finished;
      if (progress) {
        std::lock_guard<std::mutex> g(lock);
        progress(n, static_cast<long>(todo.size()));
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, def.threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  // the report covers every outcome of the range in the folder, whichever shard ran it
  std::vector<EpisodeOutcome> all;
  for (unsigned long s = def.seeds.begin; s < def.seeds.end; ++s) {
    EpisodeOutcome o;
    if (readOutcome(outcomePath(def.folder, s), o)) all.push_back(o);
  }
  io::writeFileAtomically(def.folder + "/report.json", reportJson(task.name, def.seeds, params, all));
  return all;
}

}  // namespace tasks
