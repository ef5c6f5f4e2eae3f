#include "gaplan/suite/bench.hpp"

#include <cctype>
#include <charconv>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <thread>

#include "gaplan/baselines/oracle.hpp"
#include "gaplan/geometry/random.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/shortest_path.hpp"
#include "gaplan/suite/table1.hpp"
#include "gaplan/version.hpp"

namespace gaplan {

Stat statOf(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  s.best = *std::min_element(v.begin(), v.end());
  s.worst = *std::max_element(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.avg = sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.avg) * (x - s.avg);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

namespace {
template <class F>
Stat statBy(const std::vector<RunRecord>& runs, F f) {
  std::vector<double> v;
  v.reserve(runs.size());
  for (const auto& r : runs) v.push_back(f(r));
  return statOf(v);
}
}  // namespace

int RowResult::reached() const {
  int n = 0;
  for (const auto& r : runs) n += r.reached ? 1 : 0;
  return n;
}
Stat RowResult::steps() const {
  return statBy(runs, [](const RunRecord& r) { return double(r.steps); });
}
Stat RowResult::collisions() const {
  return statBy(runs, [](const RunRecord& r) { return double(r.collisions); });
}
Stat RowResult::pathLength() const {
  return statBy(runs, [](const RunRecord& r) { return r.path_length; });
}
bool RowResult::hasShortest() const {
  for (const auto& r : runs)
    if (r.shortest_steps >= 0) return true;
  return false;
}
Stat RowResult::shortestSteps() const {
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.shortest_steps >= 0) v.push_back(r.shortest_steps);
  return statOf(v);
}

double reportedClearance(const RunResult& r) {
  return r.any_obstacle_seen ? r.min_clearance : std::numeric_limits<double>::infinity();
}

Timing RowResult::planMs() const {
  std::vector<double> all;
  for (const auto& r : runs) all.insert(all.end(), r.plan_ms.begin(), r.plan_ms.end());
  return timingOf(std::move(all));
}
bool RowResult::replays() const {
  return std::any_of(runs.begin(), runs.end(), [](const RunRecord& r) { return r.searches >= 0; });
}

double RowResult::msPerSearch() const {
  double ms = 0;
  long long searches = 0;
  for (const auto& r : runs) {
    for (const double t : r.plan_ms) ms += t;
    searches += r.searches >= 0 ? r.searches : static_cast<long long>(r.plan_ms.size());
  }
  return searches > 0 ? ms / static_cast<double>(searches) : 0.0;
}

std::vector<GenerationStats> RowResult::convergence() const {
  std::vector<GenerationStats> out;
  int n = 0;
  for (const auto& r : runs) {
    if (r.convergence.empty()) continue;
    if (out.size() < r.convergence.size()) out.resize(r.convergence.size());
    for (std::size_t g = 0; g < r.convergence.size(); ++g) {
      out[g].min += r.convergence[g].min;
      out[g].mean += r.convergence[g].mean;
    }
    ++n;
  }
  for (auto& g : out) {
    g.min /= n;
    g.mean /= n;
  }
  return out;
}

std::string parsePlannerVariant(const std::string& text, PlannerVariant& out) {
  out = {};
  out.label = text;
  std::size_t pos = text.find(':');
  out.name = text.substr(0, pos);
  if (out.name.empty()) return fmt::format("planner \"{}\": empty name", text);
  while (pos != std::string::npos) {
    const std::size_t next = text.find(':', pos + 1);
    const std::string kv =
        text.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    Param p;
    if (!parseParamAssignment(kv, "", p).empty())
      return fmt::format("planner \"{}\": expected key=value after ':'", text);
    p.origin = fmt::format("--planner {}: {}", text, p.key);
    out.params.push_back(p);
    pos = next;
  }
  return {};
}

std::string parsePlannerList(const std::string& list, std::vector<PlannerVariant>& out) {
  out.clear();
  std::size_t a = 0;
  while (a <= list.size()) {
    const std::size_t b = std::min(list.find(',', a), list.size());
    if (b > a || b < list.size()) {  // an empty item is an error unless it is the trailing one
      PlannerVariant v;
      if (auto e = parsePlannerVariant(list.substr(a, b - a), v); !e.empty())
        return "--planner: " + e;
      for (const auto& w : out)
        if (w.label == v.label) return fmt::format("--planner: \"{}\" is given twice", v.label);
      out.push_back(std::move(v));
    }
    a = b + 1;
  }
  if (out.empty()) return "--planner: no planner given";
  return {};
}

std::string parseShard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  int k = -1, m = -1;
  auto whole = [](const std::string& s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), k) ||
      !whole(text.substr(slash + 1), m) || m < 1 || k < 0 || k >= m)
    return fmt::format("--shard {}: expected K/M with 0 <= K < M", text);
  index = k;
  count = m;
  return {};
}

int runsInShard(int runs, int index, int count) {
  int n = 0;
  for (int r = index; r < runs; r += count) ++n;
  return n;
}

std::string checkTable1Rows(const std::vector<int>& rows) {
  for (int n : rows)
    if (n < 0 || n > 1000000) return fmt::format("--rows: {} is out of range", n);
  return {};
}

ConvergencePick pickConvergence(const BenchResult& result, const std::string& row) {
  for (const auto& p : result.planners) {
    for (const auto& r : p.rows) {
      if (r.convergence().empty()) break;  // a planner without generations
      if (row.empty() || r.label == row) return {&p, &r};
    }
  }
  return {};
}

std::string convergencePictureName(const std::string& suite, const std::string& planner,
                                   const std::string& row) {
  std::string safe = planner;  // variants hold ':' and '='
  for (char& ch : safe)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  return fmt::format("{}-convergence-{}-{}.svg", suite, safe, row);
}

Scenario benchScenario(const SuiteDef& suite, const BenchOptions& opt, std::size_t row, int run) {
  Scenario s = suite.make(row, run);
  if (opt.robot == RobotModel::kUnicycle) {
    s.robot.model = RobotModel::kUnicycle;
    s.robot.limits = suite.unicycle;
  }
  if (opt.sensing == SensingPreset::kNoisy)
    s.sensing = noisySensing(s, suite.noisy_position_noise, suite.seed);
  if (opt.sensing == SensingPreset::kLaser) s.sensing = laserSensing(s, suite.seed);
  return s;
}

SuiteDef table1Suite(std::uint64_t seed, const std::vector<int>& rows) {
  SuiteDef s;
  s.name = "table1";
  s.seed = seed;
  // A TurtleBot in table1's units (a step is 1 s): 1 rad a step, 0.5 a step^2; the turn
  // rate reaches its limit within one step.
  s.unicycle = {1.0, 0.5, 1.0};
  for (int n : rows) s.rows.push_back({std::to_string(n), n, table1Density(n)});
  s.make = [seed, rows](std::size_t row, int run) { return table1Scenario(rows[row], seed, run); };
  return s;
}

const char* sensingPresetName(SensingPreset p) {
  switch (p) {
    case SensingPreset::kNoisy:
      return "noisy";
    case SensingPreset::kLaser:
      return "laser";
    default:
      return "exact";
  }
}

SensingSpec noisySensing(const Scenario& s, double noise, std::uint64_t suite_seed) {
  SensingSpec sp;
  sp.position_noise = noise >= 0 ? noise : 0.05 * s.step();
  sp.dropout = 0.1;
  sp.latency = 1;
  sp.velocity = VelocitySource::kEstimated;
  // Within a file's seed range (int64), like the suites' planner seeds.
  sp.seed = Rng::mix(suite_seed, s.planner.seed, 0x5e45196) >> 16;
  return sp;
}

SensingPreset sensingPresetOf(std::string_view name) {
  if (name == "noisy") return SensingPreset::kNoisy;
  if (name == "laser") return SensingPreset::kLaser;
  return SensingPreset::kExact;
}

SensingSpec laserSensing(const Scenario& s, std::uint64_t suite_seed) {
  SensingSpec sp;
  sp.model = SensingModel::kLaser;
  sp.laser.beams = 720;
  sp.laser.fov = 2.0 * std::numbers::pi;
  sp.laser.range_noise = 0.01;
  sp.laser.max_range = s.robot.sensor_range;
  sp.seed = Rng::mix(suite_seed, s.planner.seed, 0x1a5e4) >> 16;
  return sp;
}

namespace {

// Every row within the obstacle limit, every planner made once and every row's first run
// within the budget, before anything runs: the error, or empty.
std::string checkBench(const SuiteDef& suite, const std::vector<PlannerVariant>& planners,
                       const BenchOptions& opt) {
  for (const auto& row : suite.rows)
    if (row.obstacles > kMaxBenchRowObstacles)
      return fmt::format("row {}: {} obstacles, more than the limit of {} a bench row may have",
                         row.label, row.obstacles, kMaxBenchRowObstacles);
  if (!suite.rows.empty()) {
    const Scenario probe = benchScenario(suite, opt, 0, 0);
    for (const auto& p : planners) {
      MadePlanner m = makePlanner(p.name, p.params, probe);
      if (!m.planner)
        return m.error.rfind("--planner ", 0) == 0
                   ? m.error
                   : fmt::format("--planner {}: {}", p.label, m.error);
    }
  }
  for (std::size_t r = 0; r < suite.rows.size() && opt.runs > 0; ++r) {
    Scenario probe = benchScenario(suite, opt, r, 0);
    for (const auto& p : planners) {
      probe.planner.name = p.name;
      probe.planner.params = p.params;
      if (auto e = checkRunBudget(probe, opt.budget); !e.empty())
        return fmt::format("--planner {}: row {}: {}", p.label, suite.rows[r].label, e);
    }
  }
  return {};
}

// The result's header: what ran, before any run.
BenchResult resultHeader(const SuiteDef& suite, const BenchOptions& opt) {
  BenchResult out;
  out.suite = suite.name;
  out.runs = opt.runs;
  out.seed = suite.seed;
  out.shard_index = opt.shard_index;
  out.shard_count = opt.shard_count;
  out.version = std::string(version());
  out.sensing = sensingPresetName(opt.sensing);
  out.robot = opt.robot;
  return out;
}

// Per planner, the suite's rows without runs.
void addEmptyRows(const SuiteDef& suite, const std::vector<PlannerVariant>& planners,
                  BenchResult& out) {
  out.planners.resize(planners.size());
  for (std::size_t p = 0; p < planners.size(); ++p) {
    out.planners[p].name = planners[p].label;
    for (const auto& row : suite.rows) {
      RowResult rr;
      rr.label = row.label;
      rr.obstacles = row.obstacles;
      rr.density = row.density;
      out.planners[p].rows.push_back(rr);
    }
  }
}

struct BenchTask {
  std::size_t planner, row;
  int run;
};

// Scenario-major order: with several jobs the slow planners spread out.
std::vector<BenchTask> benchTasks(const SuiteDef& suite, std::size_t planners,
                                  const BenchOptions& opt) {
  std::vector<BenchTask> tasks;
  for (std::size_t r = 0; r < suite.rows.size(); ++r)
    for (int run = opt.shard_index; run < opt.runs; run += opt.shard_count)
      for (std::size_t p = 0; p < planners; ++p) tasks.push_back({p, r, run});
  return tasks;
}

// One run's record from its result; the static suites' shortest path beside it.
RunRecord recordOf(const Scenario& s, const RunResult& res, const Planner& planner, int run) {
  RunRecord rec;
  rec.run = run;
  rec.reached = res.reached;
  rec.steps = res.steps;
  rec.collisions = res.collisions;
  rec.collision_steps = res.collision_steps;
  rec.path_length = res.path_length;
  rec.min_clearance = reportedClearance(res);
  rec.plan_ms = res.plan_ms;
  rec.convergence = res.convergence;
  if (s.world.hasStatics()) {
    // The reference the static suites are measured by; the same for every planner.
    const ShortestPath sp = shortestPath(s.world, s.robot.start, s.robot.goal, s.robot.radius);
    if (sp.found) {
      rec.shortest_length = sp.length;
      rec.shortest_steps = stepsAlong(sp.length, s.step(), s.goalTolerance());
    }
  }
  if (const auto* o = dynamic_cast<const OraclePlanner*>(&planner))
    rec.searches = static_cast<int>(o->searches());
  return rec;
}

}  // namespace

std::string runBench(const SuiteDef& suite, const std::vector<PlannerVariant>& planners,
                     const BenchOptions& opt, BenchResult& out) {
  out = resultHeader(suite, opt);
  if (std::string e = checkBench(suite, planners, opt); !e.empty()) return e;
  const std::vector<BenchTask> tasks = benchTasks(suite, planners.size(), opt);
  addEmptyRows(suite, planners, out);
  std::vector<RunRecord> records(tasks.size());
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::string error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size()) return;
      const BenchTask& t = tasks[i];
      try {
        const Scenario s = benchScenario(suite, opt, t.row, t.run);
        MadePlanner m = makePlanner(planners[t.planner].name, planners[t.planner].params, s);
        if (!m.planner) {
          std::lock_guard<std::mutex> lock(error_mutex);
          error = m.error;
          continue;
        }
        records[i] = recordOf(s, simulate(s, *m.planner), *m.planner, t.run);
        if (opt.on_run_done) opt.on_run_done();
      } catch (const std::exception& e) {
        // An exception must not escape a thread (that terminates the process).
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty())
          error = fmt::format("run {} of row {}: {}", t.run, suite.rows[t.row].label, e.what());
      }
    }
  };
  const int jobs = std::max(1, opt.jobs);
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();
  if (!error.empty()) return error;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    out.planners[tasks[i].planner].rows[tasks[i].row].runs.push_back(std::move(records[i]));
  return {};
}

}  // namespace gaplan
