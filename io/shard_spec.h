// The K/N of a --shard option (shard K of N, 1 <= K <= N), read once for the command line and Python alike; what
// a shard holds is the caller's rule (scenes by a hash of the file name, task seeds by s mod N).
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace io {

/// Shard `k` of `n`.
struct ShardSpec {
  int k = 1, n = 1;
};

/// Reads "K/N" with 1 <= K <= N; nothing for any other text (the caller names the argument in its error).
inline std::optional<ShardSpec> parseShardSpec(const std::string& text) {
  ShardSpec s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.k, &s.n, &tail) != 2 || s.n < 1 || s.k < 1 || s.k > s.n)
    return std::nullopt;
  return s;
}

}  // namespace io
