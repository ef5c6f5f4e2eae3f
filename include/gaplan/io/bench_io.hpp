#pragma once
// Bench results as JSON: the summary a reader wants and every run, so that
// shards of one sweep merge exactly. Reading is strict: a file is checked against
// the sweep it claims, and every bad input becomes one message
// "FILE: /json/pointer: what is wrong".

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/suite/bench.hpp"

namespace gaplan {

// Limits enforced before memory is taken (documented in docs/bad-inputs.md).
struct BenchLimits {
  static constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;  // 256 MiB per file
  // JSON values (numbers, strings, arrays, ...) over all the files of one merge: about
  // 16 bytes each in memory, so the whole merge stays well under 2 GB.
  static constexpr std::size_t kMaxValues = 16'000'000;
  static constexpr int kMaxRuns = 1'000'000;       // as `gaplan bench --runs`
  static constexpr int kMaxObstacles = 1'000'000;  // a row's obstacles, as `--rows`
  static constexpr int kMaxDepth = 16;             // JSON nesting (a bench file has 7 levels)
};

// with_runs: also every run's record (needed by merge; the default).
std::string benchToJson(const BenchResult& b, bool with_runs = true);

struct LoadedBench {
  BenchResult bench;
  std::string error;  // "" on success, else "NAME: /pointer: what is wrong"
};
// Parses one bench file and checks it alone: types and ranges, no duplicate keys,
// every row of every planner the same, per_run holding exactly the runs of the shard
// it claims (in order), and the summaries equal to what per_run gives.
LoadedBench benchFromJson(std::string_view text, std::string_view name);
// Reads a regular file of at most kMaxFileBytes and parses it as above.
LoadedBench loadBench(const std::string& path);

// Combines the shards of one sweep: all of the same suite, seed, runs, version,
// planners (labels with their parameters) and rows, shard count M, and every shard
// 0..M-1 exactly once. names[i] names parts[i] in messages. "" on success.
std::string mergeBench(const std::vector<BenchResult>& parts, const std::vector<std::string>& names,
                       BenchResult& out);
// loadBench for every file (kMaxValues over all of them), then mergeBench.
LoadedBench mergeBenchFiles(const std::vector<std::string>& paths);

}  // namespace gaplan
