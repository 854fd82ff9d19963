// A batch of one task's episodes over a range of seeds: the seeds of a shard, run on threads, each episode's
// outcome written to SEED/outcome.json under the task's folder as it ends (with its logs, if asked), and
// report.json over every outcome the folder holds for the range (so the last shard to finish reports them all).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tasks/task_registry.h"
#include "tasks/task_report.h"

namespace tasks {

/// What a batch runs.
struct TaskBatchDef {
  SeedRange seeds;
  int shard = 1, shards = 1;  ///< this batch runs the seeds s with s % shards == shard - 1
  int threads = 1;            ///< >= 1
  /// true: a seed whose outcome.json (and, with `log`, summary.json) is already there is read, not run again
  bool resume = false;
  std::string folder;         ///< the task's folder: OUT/NAME
  /// true: each episode also writes its logs and summary.json into OUT/NAME/SEED (tasks/episode_log.h)
  bool log = false;
  int log_every = 8;          ///< steps between logged states, >= 1 (8 at 240 Hz: 30 a second)
  std::string robot;          ///< the robot as the episodes' summary.json names it (its URDF path)
};

/// The seeds of `def`'s shard, in order.
std::vector<unsigned long> shardSeeds(const TaskBatchDef& def);

/// Runs `def`'s batch of `task` and writes its files; `progress` (if set) is called after each episode with the
/// number done and the number to do. Returns every outcome of the range in the folder, sorted by seed.
/// @throws TaskError for an outcome.json it cannot read; io::OutputError for a file it cannot write.
std::vector<EpisodeOutcome> runTaskBatch(const TaskDef& task, const TaskRobot& robot, const TaskParams& params,
                                         const TaskBatchDef& def,
                                         const std::function<void(long, long)>& progress = {});

}  // namespace tasks
