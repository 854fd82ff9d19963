// What a batch of task episodes writes: each episode's outcome (outcome.json in its seed's folder, read back by
// --resume and by the other shards' reports) and the task's report.json with the success rate and its 95%
// Wilson interval.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tasks/task_params.h"
#include "tasks/task_registry.h"

namespace tasks {

/// Seeds [begin, end).
struct SeedRange {
  unsigned long begin = 0, end = 1;  ///< 0 <= begin < end <= 2^32
};

/// Parses "A:B" (0 <= A < B < 2^32, at most 10,000,000 seeds). @throws TaskError "--seeds: ..." naming the problem.
SeedRange parseSeedRange(const std::string& text);

/// The 95% Wilson score interval of k successes in n trials (n > 0), within [0, 1].
std::pair<double, double> wilsonInterval(long k, long n);

/// One episode's outcome as JSON: seed, success, time_to_success (null when never), failure (null on success),
/// duration, object_start, goal, object_end.
std::string outcomeJson(const EpisodeOutcome& outcome);
/// Reads what outcomeJson wrote. @throws TaskError naming `where` for text that is not an outcome.
EpisodeOutcome readOutcomeJson(const std::string& text, const std::string& where);

/// The task's report over `outcomes` (sorted by seed): {"task", "seeds": [A, B], "episodes", "successes",
/// "success_rate", "ci95": [lo, hi], "params": {...}, "outcomes": [...], "failures": [{"seed", "failure"}]}.
std::string reportJson(const std::string& task, const SeedRange& seeds, const TaskParams& params,
                       const std::vector<EpisodeOutcome>& outcomes);

}  // namespace tasks
