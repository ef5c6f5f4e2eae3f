// Micro-benchmarks: the local map, the initial population, one GA generation from a
// fresh population, a whole planning cycle along a drive (fresh map and population,
// warm start), at the paper's three densities.

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gaplan/gaplan.hpp"

namespace gaplan {
namespace {

// The problem a robot halfway across a table1 world sees.
struct Fixture {
  Scenario s;
  std::vector<ObservedObstacle> visible;
  PlanningProblem pr;
  explicit Fixture(int n) : s(table1Scenario(n, 1, 0)) {
    const Vec2 robot{50, 50};
    for (const auto& o : s.obstacles) {
      if (distance(o.position, robot) <= s.robot.sensor_range + o.radius)
        visible.push_back({o.id, o.position, o.velocity, o.radius});
    }
    pr.robot = robot;
    pr.bounds = s.world.bounds;
    pr.goal.position = s.robot.goal;
    pr.obstacles = visible;
  }
};

void BM_LocalMap(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  LocalMap map;
  GaParams p;
  for (auto _ : state) {
    map.build(f.pr, p.map);
    benchmark::DoNotOptimize(map.cost(0, map.centre()));
  }
}
BENCHMARK(BM_LocalMap)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

// The initial population alone (step 2), on a freshly built map.
void BM_GaInitialise(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  GaPlanner ga;
  for (auto _ : state) {
    ga.initialise(f.pr);
    benchmark::DoNotOptimize(ga.population().data());
  }
}
BENCHMARK(BM_GaInitialise)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

// One generation from a fresh population (the first generation, where the search has
// the most to do; re-running a converged population measured only its no-ops). The
// initial population is built outside the timing.
void BM_GaGeneration(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  GaPlanner ga;
  for (auto _ : state) {
    state.PauseTiming();
    ga.initialise(f.pr);
    state.ResumeTiming();
    benchmark::DoNotOptimize(ga.generation());
  }
}
BENCHMARK(BM_GaGeneration)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

// A real planning cycle: the robot drives along y = 50 through a table1 world whose
// obstacles move on (constant velocity, no bounces: a benchmark needs no physics), so
// every cycle builds a fresh map and population and warm-starts from the cycle before,
// as in a run. Cycles go round a list of 40 such problems.
struct Drive {
  Scenario s;
  std::vector<std::vector<ObservedObstacle>> visible;
  std::vector<PlanningProblem> problems;
  explicit Drive(int n) : s(table1Scenario(n, 1, 0)) {
    constexpr int kCycles = 40;
    visible.resize(kCycles);
    for (int k = 0; k < kCycles; ++k) {
      const Vec2 robot{30.0 + k, 50.0};
      for (const auto& o : s.obstacles) {
        const Vec2 p = o.position + o.velocity * (k * s.time_step);
        if (distance(p, robot) <= s.robot.sensor_range + o.radius)
          visible[k].push_back({o.id, p, o.velocity, o.radius});
      }
      PlanningProblem pr;
      pr.robot = robot;
      pr.robot_radius = s.robot.radius;
      pr.max_speed = s.robot.max_speed;
      pr.time_step = s.time_step;
      pr.sensor_range = s.robot.sensor_range;
      pr.time = k * s.time_step;
      pr.bounds = s.world.bounds;
      pr.goal.position = s.robot.goal;
      pr.obstacles = visible[k];
      problems.push_back(pr);
    }
  }
};

void runCycles(benchmark::State& state, GaParams params) {
  Drive d(static_cast<int>(state.range(0)));
  GaPlanner ga(params, 1);
  Plan plan;
  std::size_t k = 0;
  long generations = 0, cycles = 0;
  for (auto _ : state) {
    if (k == 0) ga.reset(1);  // each lap starts a run afresh
    ga.plan(d.problems[k], plan);
    benchmark::DoNotOptimize(plan.path.data());
    generations += ga.generationsRun();
    ++cycles;
    k = (k + 1) % d.problems.size();
  }
  state.counters["generations"] = static_cast<double>(generations) / static_cast<double>(cycles);
}

void BM_PlanningCycle(benchmark::State& state) { runCycles(state, GaParams{}); }

// The distribution of one cycle's CPU time over the drive (the thread's CPU clock: on a
// shared machine wall time per cycle also counts the time slices other processes got,
// 12 ms at a time, which made the suite's p99 meaningless there). Counters: median and
// 99th percentile in us, over every cycle of every lap.
void BM_PlanningCycleQuantiles(benchmark::State& state) {
  Drive d(static_cast<int>(state.range(0)));
  GaPlanner ga(GaParams{}, 1);
  Plan plan;
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    for (std::size_t k = 0; k < d.problems.size(); ++k) {
      if (k == 0) ga.reset(1);
      timespec t0{}, t1{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
      ga.plan(d.problems[k], plan);
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
      if (us.size() < us.capacity())
        us.push_back((t1.tv_sec - t0.tv_sec) * 1e6 + (t1.tv_nsec - t0.tv_nsec) * 1e-3);
      benchmark::DoNotOptimize(plan.path.data());
    }
  }
  std::sort(us.begin(), us.end());
  auto at = [&](double q) {
    return us.empty() ? 0.0 : us[static_cast<std::size_t>(q * (us.size() - 1))];
  };
  state.counters["cpu_us_median"] = at(0.5);
  state.counters["cpu_us_p99"] = at(0.99);
}
BENCHMARK(BM_PlanningCycleQuantiles)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanningCycle)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

// The same cycle with evolution off (generations = 0): map, initial population,
// smoothing and the safety filter; the difference to the above is the search.
void BM_PlanningCycleNoEvolution(benchmark::State& state) {
  GaParams p;
  p.generations = 0;
  runCycles(state, p);
}
BENCHMARK(BM_PlanningCycleNoEvolution)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

// A whole 89-step crossing in a world of N obstacles at density 0.04: the cost
// must follow what the robot sees, not N (the spatial index).
void BM_Crossing(benchmark::State& state) {
  const Scenario s = scaleScenario(static_cast<int>(state.range(0)), 1, 0);
  for (auto _ : state) {
    GaPlanner ga;
    const RunResult r = simulate(s, ga);
    benchmark::DoNotOptimize(r.steps);
    state.counters["steps"] = r.steps;
    state.counters["plan_ms_median"] = timingOf(r.plan_ms).median;
  }
}
BENCHMARK(BM_Crossing)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

// The first-step safety filter (shieldFirstStep) on table1's visible obstacles: the
// usual cycle, a planned step that is clear and has a way on (standing at its end).
void BM_SafetyFilterClear(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)));
  const SafetyParams p;
  std::vector<Vec2> path;
  path.reserve(4);
  for (auto _ : state) {
    path.assign({f.pr.robot, f.pr.robot + Vec2{1.0, 0.0}});
    benchmark::DoNotOptimize(shieldFirstStep(f.pr, p, path));
  }
}
BENCHMARK(BM_SafetyFilterClear)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

// Its worst case: a closed ring of discs closing in at twice the robot's speed, so
// that no step has a way on and every one of the 49 candidates tries all 26 ways for
// 3 cycles; N more discs within sight but far enough not to matter.
void BM_SafetyFilterTrapped(benchmark::State& state) {
  PlanningProblem pr;
  pr.robot = {0.0, 0.0};
  pr.bounds = {{-100, -100}, {100, 100}};
  std::vector<ObservedObstacle> seen;
  for (int h = 0; h < 16; ++h) {
    const double a = 2.0 * 3.141592653589793 * h / 16;
    seen.push_back(
        {h + 1, Vec2{std::cos(a), std::sin(a)} * 4.5, Vec2{std::cos(a), std::sin(a)} * -2.0, 1.0});
  }
  const int extra = static_cast<int>(state.range(0));
  for (int k = 0; k < extra; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / std::max(1, extra);
    seen.push_back({100 + k, Vec2{std::cos(a), std::sin(a)} * 14.0, Vec2{}, 0.2});
  }
  pr.obstacles = seen;
  const SafetyParams p;
  std::vector<Vec2> path;
  path.reserve(4);
  for (auto _ : state) {
    path.assign({pr.robot, pr.robot + Vec2{1.0, 0.0}});
    benchmark::DoNotOptimize(shieldFirstStep(pr, p, path));
  }
}
BENCHMARK(BM_SafetyFilterTrapped)->Arg(0)->Arg(200)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gaplan

BENCHMARK_MAIN();
