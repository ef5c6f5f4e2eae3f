#pragma once
// The benchmark harness: every planner on the same scenarios of a suite, with
// the paper's statistics (best / worst / avg / sample std) per row.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gaplan/planning/params.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan {

// One run's outcome, kept so that shards merge exactly.
struct RunRecord {
  int run = 0;
  bool reached = false;
  int steps = 0;  // max_steps when not reached
  int collisions = 0;
  int collision_steps = 0;
  double path_length = 0.0;
  double min_clearance = 0.0;   // reportedClearance: infinity when no obstacle came in range
  std::vector<double> plan_ms;  // every planning cycle
  std::vector<GenerationStats> convergence;  // per generation, averaged over the run's cycles
  // Worlds with static geometry: the shortest collision-free path of the robot's disc
  // (suite/shortest_path.hpp), its length in world units and the steps it takes
  // (stepsAlong); -1 when the world has none, or no path.
  double shortest_length = -1.0;
  int shortest_steps = -1;
  // Cycles in which the planner searched, for one that searches once and then replays
  // its plan (the oracle: OraclePlanner::searches); -1: it plans every cycle.
  int searches = -1;
};

// The min_clearance a report gives (run --json, bench per_run): the smallest gap between
// the robot's and any obstacle's disc over the run, or infinity (null in JSON) when no
// obstacle ever came into sensor range. The simulator measures the obstacles near enough
// to be checked for contact, a superset of those in range; once one was in range the
// closest of all is among them, so the number is exact, and without one it is dropped.
double reportedClearance(const RunResult& r);

struct Stat {
  double best = 0, worst = 0, avg = 0, std = 0;  // std: sample (n - 1)
};
Stat statOf(const std::vector<double>& values);

struct RowResult {
  std::string label;  // "20", "80", "200" for table1; a scene name for crowds
  int obstacles = 0;
  double density = 0.0;
  std::vector<RunRecord> runs;  // sorted by run index

  int reached() const;
  Stat steps() const;
  Stat collisions() const;
  Stat pathLength() const;
  // Over the runs that have a shortest path (hasShortest(): any).
  bool hasShortest() const;
  Stat shortestSteps() const;
  Timing planMs() const;
  // True when the row's planner replays a plan between searches (the oracle); then
  // msPerSearch() is its planning time per search it made: every cycle's time summed
  // (the replayed cycles cost next to nothing) over the searches.
  bool replays() const;
  double msPerSearch() const;
  // Per generation: the mean over the row's runs of each run's per-cycle average.
  std::vector<GenerationStats> convergence() const;
};

struct PlannerResult {
  std::string name;
  std::vector<RowResult> rows;
};

struct BenchResult {
  std::string suite;
  int runs = 0;
  std::uint64_t seed = 0;
  // The runs this result holds: shard_index, shard_index + shard_count, ... below runs
  // (0 and 1 for a whole sweep), so that a merge can tell a missing shard.
  int shard_index = 0;
  int shard_count = 1;
  std::string version;  // of the gaplan that ran it: planner defaults depend on it
  // The sensing preset every scenario had (bench --sensing): "exact" or "noisy".
  std::string sensing = "exact";
  RobotModel robot = RobotModel::kHolonomic;  // the robot of every run (bench --robot)
  std::vector<PlannerResult> planners;
};

}  // namespace gaplan
