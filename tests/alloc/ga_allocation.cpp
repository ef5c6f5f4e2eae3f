// The GA's planning loop allocates nothing once its buffers are sized: a replaced
// global operator new counts every allocation while steady-state cycles run. Its own
// executable, so the counting operator new touches no other test.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/planning/final_approach.hpp"
#include "gaplan/planning/safety.hpp"
#include "gaplan/suite/table1.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/laser_perception.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace gaplan {
namespace {

// A drive along y = 50 through table1 at 200 obstacles, the obstacles moving on:
// each cycle a new map, population and warm start, as in a run.
std::vector<PlanningProblem> drive(const Scenario& s,
                                   std::vector<std::vector<ObservedObstacle>>& seen, int cycles) {
  seen.assign(static_cast<std::size_t>(cycles), {});
  std::vector<PlanningProblem> out;
  for (int k = 0; k < cycles; ++k) {
    PlanningProblem pr;
    pr.robot = {20.0 + k, 50.0};
    pr.time = k;
    pr.bounds = s.world.bounds;
    pr.goal.position = s.robot.goal;
    for (const auto& o : s.obstacles) {
      const Vec2 p = o.position + o.velocity * double(k);
      if (distance(p, pr.robot) <= pr.sensor_range + o.radius)
        seen[k].push_back({o.id, p, o.velocity, o.radius});
    }
    pr.obstacles = seen[k];
    out.push_back(pr);
  }
  return out;
}

long allocationsOver(GaPlanner& ga, const std::vector<PlanningProblem>& problems, int warm) {
  Plan plan;
  // Warm-up: the first cycles size every buffer (map, population, plan, runners-up).
  for (int k = 0; k < warm; ++k) ga.plan(problems[k], plan);
  g_allocations = 0;
  g_counting = true;
  for (std::size_t k = warm; k < problems.size(); ++k) ga.plan(problems[k], plan);
  g_counting = false;
  return g_allocations.load();
}

TEST(GaAllocation, NoneInSteadyStateCycles) {
  const Scenario s = table1Scenario(200, 2026, 3);
  std::vector<std::vector<ObservedObstacle>> seen;
  const auto problems = drive(s, seen, 50);
  GaPlanner ga(GaParams{}, 1);
  EXPECT_EQ(allocationsOver(ga, problems, 10), 0);
  // The counter does count: one vector of a new size is one allocation.
  g_allocations = 0;
  g_counting = true;
  std::vector<int> v(100);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 1);
  (void)v;
}

TEST(GaAllocation, NoneWithThePapersSettings) {
  const Scenario s = table1Scenario(80, 7, 1);
  std::vector<std::vector<ObservedObstacle>> seen;
  const auto problems = drive(s, seen, 40);
  GaPlanner ga(GaParams::paper(), 1);
  EXPECT_EQ(allocationsOver(ga, problems, 10), 0);
}

TEST(GaAllocation, NoneNearTheGoalNorInTheCommandCheckWithUncertainTracks) {
  // The drive on to x = 94, half a step from the goal: its last cycles run the final
  // approach (approach_steps 6). Then the same as a unicycle moving at full speed with
  // uncertain tracks: every cycle runs the velocity command's look-ahead check and
  // the grown gap.
  const Scenario s = table1Scenario(200, 2026, 3);
  std::vector<std::vector<ObservedObstacle>> seen;
  auto problems = drive(s, seen, 75);
  GaPlanner ga(GaParams{}, 1);
  EXPECT_EQ(allocationsOver(ga, problems, 10), 0);
  for (auto& cycle : seen)
    for (auto& o : cycle) o.covariance = {0.01, 0.0, 0.04};
  for (auto& pr : problems) {
    pr.model = RobotModel::kUnicycle;
    pr.limits = {1.0, 0.5, 1.0};
    pr.velocity.v = 1.0;
  }
  GaPlanner uni(GaParams{}, 1);
  EXPECT_EQ(allocationsOver(uni, problems, 10), 0);
}

TEST(GaAllocation, NoneInARestart) {
  // An empty world, goal east: a cycle with the goal 5 away, then three with it 30 away
  // (the first of them restarts after each stall: the best never improves on the chord).
  PlanningProblem near, far;
  near.robot = far.robot = {50, 50};
  near.bounds = far.bounds = {{0, 0}, {100, 100}};
  near.goal.position = {55, 50};
  far.goal.position = {80, 50};
  GaParams p;
  p.restarts = 3;
  GaPlanner ga(p, 7);
  Plan plan;
  ga.plan(far, plan);  // sizes every buffer
  ga.plan(near, plan);
  g_allocations = 0;
  g_counting = true;
  ga.plan(far, plan);
  g_counting = false;
  EXPECT_EQ(ga.restartsRun(), 3);
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(GaAllocation, NoneInTheWaitRepairOrTheTrappedFilter) {
  // The GA's drives seldom plan a wait, so the wait repair (shortenWaits) is called
  // directly, with buffers sized as the GA sizes them; and the first-step filter in a
  // closing ring, where every candidate looks for a way on.
  PlanningProblem pr;
  pr.bounds = {{-50, -50}, {50, 50}};
  pr.goal.position = {40, 0};
  std::vector<ObservedObstacle> ring;
  for (int h = 0; h < 16; ++h) {
    const double a = 2.0 * 3.141592653589793 * h / 16;
    ring.push_back(
        {h + 1, Vec2{std::cos(a), std::sin(a)} * 4.5, Vec2{std::cos(a), std::sin(a)} * -2.0, 1.0});
  }
  std::vector<Vec2> path, scratch, step;
  path.reserve(16);
  scratch.reserve(ApproachParams::kMaxSteps + 1);
  step.reserve(4);
  g_allocations = 0;
  g_counting = true;
  path.assign({{0, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}});
  const bool repaired = shortenWaits(pr, ApproachParams{}, 2, path, scratch);
  pr.obstacles = ring;
  step.assign({{0, 0}, {1, 0}});
  SafetyParams p;
  p.escape_cycles = 1;
  shieldFirstStep(pr, p, step);
  g_counting = false;
  EXPECT_TRUE(repaired);
  EXPECT_EQ(g_allocations.load(), 0);
}

// The laser's scan, extraction and association: nothing after the first cycles (the cost
// matrix grows to the largest track and detection count seen, then stays).
TEST(LaserAllocation, NoneInSteadyStateCycles) {
  LaserSpec spec;
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  noise.reset(1);
  LaserPerceptionParams p;
  p.tracks.filter.measurement_sigma = 0.06;
  p.tracks.min_gate = 0.3;
  LaserPerception per;
  per.reset(720, p);
  StaticMap map;
  map.polygons.push_back({{{4, -1}, {5, -1}, {5, 1}, {4, 1}}});
  LaserScan scan;
  std::vector<ScanDisc> discs(20);
  auto cycle = [&](int k) {
    const double t = 0.1 * k;
    for (std::size_t i = 0; i < discs.size(); ++i) {
      const double a = 0.3 * static_cast<double>(i) + 0.2 * t;
      discs[i] = {Vec2{std::cos(a), std::sin(a)} * (1.5 + 0.2 * static_cast<double>(i)), 0.3};
    }
    scanner.scan({0, 0}, 0.0, discs, &map, noise, scan);
    per.update(scan, t, &map);
  };
  for (int k = 0; k < 20; ++k) cycle(k);
  g_allocations = 0;
  g_counting = true;
  for (int k = 20; k < 120; ++k) cycle(k);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_FALSE(per.obstacles().empty());  // the scene has movers
}

}  // namespace
}  // namespace gaplan
