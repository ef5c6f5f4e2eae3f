#pragma once
// Runs every planner on the same scenarios of a suite, in parallel if asked;
// the result does not depend on the number of jobs.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/params.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/bench.hpp"

namespace gaplan {

struct SuiteRow {
  std::string label;
  int obstacles = 0;
  double density = 0.0;
};

struct SuiteDef {
  std::string name;
  std::uint64_t seed = 1;
  std::vector<SuiteRow> rows;
  // Scenario of run `run` in row `row`; must be safe to call from several threads.
  std::function<Scenario(std::size_t row, int run)> make;
  // The noisy sensing preset's position noise in this suite, world units; < 0: 0.05
  // of the robot's step (table1's abstract units).
  double noisy_position_noise = -1.0;
  // The limits `--robot unicycle` gives the suite's robot (a TurtleBot's in table1's
  // units and in the crowds; a Jackal's in the static suites; BENCHMARKS.md).
  RobotLimits unicycle;
};

// bench --sensing: the sensor every scenario of a sweep gets.
enum class SensingPreset {
  kExact,  // as each scenario says (the suites' scenarios: exact)
  kNoisy,  // noisySensing
  kLaser,  // laserSensing
};
// "exact", "noisy" or "laser" (the bench JSON's "sensing").
const char* sensingPresetName(SensingPreset p);
// The preset of a name sensingPresetName gives (anything else: kExact).
SensingPreset sensingPresetOf(std::string_view name);
// The noisy preset for a scenario of a suite: Gaussian position noise of `noise` world
// units a axis (< 0: 0.05 of a step), dropout 0.1, latency 1 cycle, estimated
// velocities, and a sensing seed from the suite's seed and the run's planner seed.
SensingSpec noisySensing(const Scenario& s, double noise, std::uint64_t suite_seed);
// The laser preset, a 2D lidar's: 720 beams over 360 degrees, range noise 0.01 world
// units, max_range the robot's sensor range, and a sensing seed as noisySensing's.
SensingSpec laserSensing(const Scenario& s, std::uint64_t suite_seed);

// A planner as the bench names it: "ga", or a variant "ga:warm_start=false:population=20".
struct PlannerVariant {
  std::string label;  // as given
  std::string name;   // the planner
  ParamSet params;
};

// Parses "name[:key=value]..."; "" on success, else an error.
std::string parsePlannerVariant(const std::string& text, PlannerVariant& out);
// A comma-separated list of variants (--planner): "" or "--planner: what is wrong"
// (an empty list, a bad variant, a label given twice).
std::string parsePlannerList(const std::string& list, std::vector<PlannerVariant>& out);

// "K/M" (--shard): "" or "--shard TEXT: expected K/M with 0 <= K < M".
std::string parseShard(const std::string& text, int& index, int& count);
// How many of runs 0 .. runs - 1 shard index/count holds.
int runsInShard(int runs, int index, int count);

struct BenchOptions {
  int runs = 30;
  int shard_index = 0;  // runs shard_index, shard_index + shard_count, ...
  int shard_count = 1;
  int jobs = 1;
  std::function<void()> on_run_done;  // called once per finished run, from any thread
  // What each run may take (planning/budget.hpp); checked on run 0 of every row for
  // every planner before anything runs.
  ResourceBudget budget;
  // The sensor every scenario gets (applied after the suite makes it).
  SensingPreset sensing = SensingPreset::kExact;
  // The robot of every scenario (benchScenario).
  RobotModel robot = RobotModel::kHolonomic;
};

// The scenario the bench runs: the suite's, with the sweep's robot model (unicycle:
// the suite's unicycle limits, starting towards the goal) and sensor.
Scenario benchScenario(const SuiteDef& suite, const BenchOptions& opt, std::size_t row, int run);

// The most obstacles a bench row may have: on table1's 100 x 100 world one GA run
// takes 1.4 s at 10^4 obstacles and 51 s at 10^5 (and a bench has 30 runs a row).
inline constexpr int kMaxBenchRowObstacles = 10000;

// The table1 suite: rows of 20, 80 and 200 obstacles.
SuiteDef table1Suite(std::uint64_t seed, const std::vector<int>& rows = {20, 80, 200});
// "" when every row is an obstacle count in [0, 1000000], else "--rows: ...".
std::string checkTable1Rows(const std::vector<int>& rows);

// The row of the first planner with generations (a GA) to draw as the paper's Figure 2:
// the row labelled `row`, or its first row when `row` is empty. Both nullptr when none.
struct ConvergencePick {
  const PlannerResult* planner = nullptr;
  const RowResult* row = nullptr;
};
ConvergencePick pickConvergence(const BenchResult& result, const std::string& row);
// The file name of a row's convergence picture in bench --svg DIR:
// "<suite>-convergence-<planner>-<row>.svg", the planner label made file-safe.
std::string convergencePictureName(const std::string& suite, const std::string& planner,
                                   const std::string& row);

// Runs the suite. Planner construction errors, rows over kMaxBenchRowObstacles and
// runs over the budget are reported before anything runs: the returned string is ""
// or the error.
std::string runBench(const SuiteDef& suite, const std::vector<PlannerVariant>& planners,
                     const BenchOptions& options, BenchResult& out);

}  // namespace gaplan
