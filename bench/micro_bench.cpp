// Micro-benchmarks: the local map, one GA generation, one whole planning cycle,
// at the paper's three densities.

#include <benchmark/benchmark.h>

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

void BM_GaGeneration(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  GaPlanner ga;
  ga.initialise(f.pr);
  for (auto _ : state) benchmark::DoNotOptimize(ga.generation());
}
BENCHMARK(BM_GaGeneration)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_PlanningCycle(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  GaPlanner ga;
  Plan plan;
  for (auto _ : state) {
    ga.plan(f.pr, plan);
    benchmark::DoNotOptimize(plan.path.data());
  }
}
BENCHMARK(BM_PlanningCycle)->Arg(20)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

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

}  // namespace
}  // namespace gaplan

BENCHMARK_MAIN();
