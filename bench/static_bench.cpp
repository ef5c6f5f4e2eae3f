// The static field's costs on a clutter world (issue 15): building it, setting a goal
// (the navigation function) and a reroute around the discs in sight (follow() after a
// stall: one more Dijkstra over the whole field), which is what a rerouting cycle adds.
#include <benchmark/benchmark.h>

#include <vector>

#include "gaplan/costmap/static_field.hpp"
#include "gaplan/suite/clutter.hpp"

namespace gaplan {
namespace {

// The GA's field on fill30 run 8 of seed 31337 (a corridor a disc keeps shut): half a
// local cell, the clearance limit it asks for.
struct World {
  Scenario s = clutterScenario(3, 31337, 8, 6);
  double res = 0.05, limit = 0.2 + 3.1 * 0.1;
  void build(StaticField& f) const {
    f.build(*s.world.statics, s.world.bounds, s.robot.radius, res, limit);
  }
};

void BM_StaticFieldBuild(benchmark::State& state) {
  World w;
  StaticField f;
  for (auto _ : state) {
    w.build(f);
    benchmark::DoNotOptimize(f.clearance(w.s.robot.start));
  }
}
BENCHMARK(BM_StaticFieldBuild)->Unit(benchmark::kMillisecond);

void BM_StaticFieldGoal(benchmark::State& state) {
  World w;
  StaticField f;
  w.build(f);
  int k = 0;
  for (auto _ : state) {
    // A goal that differs each time, so the navigation function runs.
    f.setGoal(w.s.robot.goal - Vec2{0.001 * (k++ % 2), 0.0});
    benchmark::DoNotOptimize(f.toGoal(w.s.robot.start));
  }
}
BENCHMARK(BM_StaticFieldGoal)->Unit(benchmark::kMillisecond);

void BM_StaticFieldReroute(benchmark::State& state) {
  World w;
  StaticField f;
  w.build(f);
  f.setGoal(w.s.robot.goal);
  // Where the GA waited in that world, and the disc in the corridor ahead of it.
  const Vec2 robot{3.59, 4.85};
  const std::vector<ObservedObstacle> seen{{4, {4.07, 5.97}, {0.0, -0.3}, 0.2}};
  std::int64_t reroutes = 0;
  f.follow(robot, seen, 1, 0.1);  // starts the watch
  for (auto _ : state) {
    // patience 1: every call after the first is a stall, and reroutes from scratch.
    f.follow(robot, seen, 1, 0.1);
    reroutes += f.rerouted() ? 1 : 0;
  }
  state.counters["rerouted"] =
      benchmark::Counter(static_cast<double>(reroutes) / state.iterations());
}
BENCHMARK(BM_StaticFieldReroute)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gaplan
