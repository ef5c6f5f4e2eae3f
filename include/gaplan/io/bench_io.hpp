#pragma once
// Bench results as JSON: the summary a reader wants and every run, so that
// shards of one sweep merge exactly.

#include <string>
#include <string_view>
#include <vector>

#include "gaplan/suite/bench.hpp"

namespace gaplan {

// with_runs: also every run's record (needed by merge; the default).
std::string benchToJson(const BenchResult& b, bool with_runs = true);

struct LoadedBench {
  BenchResult bench;
  std::string error;  // "" on success
};
LoadedBench benchFromJson(std::string_view text, std::string_view name);

// Combines shards of the same sweep (same suite, seed, runs and planners, disjoint
// runs). "" on success, else what does not fit.
std::string mergeBench(const std::vector<BenchResult>& parts, BenchResult& out);

}  // namespace gaplan
