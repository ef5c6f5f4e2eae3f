// The resource budget's estimates (planning/budget.hpp), each against a count worked
// by hand in the comment beside it.
#include <gtest/gtest.h>

#include "gaplan/baselines/dwa.hpp"
#include "gaplan/baselines/oracle.hpp"
#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/registry/registry.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan {
namespace {

ProblemShape table1Like() {
  ProblemShape s;  // 100 x 100 world, step 1, sensor 15
  s.obstacles = 200;
  s.max_obstacle_radius = 1.0;
  s.max_obstacle_speed = 0.5;
  s.max_steps = 400;
  return s;
}

TEST(Budget, OracleCountsLayersGridAndSearch) {
  const Need n = oracleNeed(OracleParams{}, table1Like());
  // 401 cycles. Grid pitch 1 + 0 + 1 + 1e-6 + 0.5 = 2.500001: ceil(100 / 2.500001) + 1 = 41
  // cells a side, 1681 a cycle (below the cap of 16384).
  // Layers: 401 x 200 x (16 + 1 + 4) = 1,684,200; grid 401 x 1681 x 8 = 5,392,648; tracked
  // list 200 x 4 = 800: 7,077,648.
  // Search: 4,000,000 x (32 + 24) = 224,000,000; table slots bit_ceil(8,000,002) = 8,388,608,
  // 1.5 x 8,388,608 x 12 = 150,994,944: 374,994,944.
  EXPECT_DOUBLE_EQ(n.bytes, 7077648.0 + 374994944.0);
  EXPECT_DOUBLE_EQ(n.path_points, 401.0);
  EXPECT_EQ(n.what, "max_nodes 4000000 (375.0 MB)");
}

TEST(Budget, OracleGridIsCappedInAnEmptyHugeWorld) {
  ProblemShape s;
  s.bounds = {{0, 0}, {5000, 5000}};
  s.max_steps = 100;
  OracleParams p;
  p.max_nodes = 1000;
  const Need n = oracleNeed(p, s);
  // No obstacles: only the grid, at most 16384 cells a cycle: 101 x 16384 x 8 = 13,238,272
  // (before the cap, 4096 x 4096 cells a cycle: 13.6 GB). Search: 1000 x 56 + 1.5 x 65536 x 12.
  EXPECT_LE(n.bytes, 13238272.0 + 56000.0 + 1179648.0);
  EXPECT_GT(n.bytes, 56000.0 + 1179648.0);
}

TEST(Budget, OracleHorizonBoundsItsLayers) {
  OracleParams p;
  p.horizon = 49;  // 50 cycles instead of 401
  ProblemShape s = table1Like();
  const double all = oracleNeed(OracleParams{}, s).bytes, fewer = oracleNeed(p, s).bytes;
  // Per cycle 200 x 21 + 1681 x 8 = 17,648 bytes; 351 cycles fewer.
  EXPECT_DOUBLE_EQ(all - fewer, 351.0 * 17648.0);
}

TEST(Budget, GaCountsItsMapLayers) {
  ProblemShape s = table1Like();
  const Need n = gaNeed(GaParams{}, s);
  // S = 2 x 15 + 1 = 31, 961 cells, 10 layers: 961 x 4 x 12 + 961 x 17 = 62,465.
  // Paths of 6 x 31 + 8 = 194 cells: 194 x 8 x (20 + 8 + 2) + 194 x 16 = 49,664.
  // Plan: 3 + 194 sqrt 2 + 2 = 279.357 points, x 16 x (2 + 2).
  const double points = 3 + 194 * 1.4142135623730951 + 2;
  EXPECT_DOUBLE_EQ(n.path_points, points);
  EXPECT_DOUBLE_EQ(n.bytes, 62465.0 + 49664.0 + points * 64);

  GaParams all_layers;
  all_layers.map.layers = 0;
  s.sensor_range = 500;
  const Need big = gaNeed(all_layers, s);
  // S = 1001 and 1001 / 2 + 2 = 502 layers: 1,002,001 x 4 x 504 + 1,002,001 x 8 = 2,028,050,024.
  EXPECT_GT(big.bytes, 2028050024.0);
  EXPECT_EQ(big.what, "a map of 1001 x 1001 cells x 502 layers (2.0 GB)");
}

TEST(Budget, GaPlanPointsAreCapped) {
  ProblemShape s;
  s.max_speed = 1e-9;  // one cell of 1 world unit is 10^9 steps
  s.sensor_range = 1e-7;
  GaParams p;
  p.map.resolution = 1;
  EXPECT_DOUBLE_EQ(gaNeed(p, s).path_points, double(kMaxGaPlanPoints));
}

TEST(Budget, DwaRolloutIsCapped) {
  ProblemShape s;
  s.time_step = 1e-5;  // horizon 2 s: 200,000 cycles, cut at 1000
  EXPECT_DOUBLE_EQ(dwaNeed(DwaParams{}, s).path_points, 1001.0);
  s.time_step = 1.0;  // 2 cycles and the robot
  EXPECT_DOUBLE_EQ(dwaNeed(DwaParams{}, s).path_points, 3.0);
}

TEST(Budget, EveryPlannerHasAnEstimate) {
  for (const auto& e : plannerEntries()) {
    SCOPED_TRACE(std::string(e.name));
    ASSERT_NE(e.estimate, nullptr);
    const Need n = plannerNeed(e.name, {}, table1Like());
    EXPECT_GT(n.bytes, 0.0);
    EXPECT_GE(n.path_points, 1.0);
    EXPECT_EQ(n.what.rfind("planner " + std::string(e.name) + ": ", 0), 0u) << n.what;
  }
  EXPECT_DOUBLE_EQ(plannerNeed("nosuch", {}, table1Like()).bytes, 0.0);
}

// A robot inside a disc of radius 1e9 cannot follow any plan: before, every cycle searched
// max_nodes again (over 300 s at the default); max_nodes now bounds the whole run.
TEST(Budget, OracleNodesBoundTheWholeRun) {
  Scenario s;
  s.max_steps = 50;
  Obstacle o;
  o.id = 1;
  o.position = {50, 50};
  o.radius = 1e9;
  s.obstacles.push_back(o);
  s.planner.name = "oracle";
  s.planner.params = {{"max_nodes", 1000.0}};
  MadePlanner m = makePlanner(s);
  ASSERT_TRUE(m.planner) << m.error;
  const RunResult r = simulate(s, *m.planner);
  const auto& oracle = dynamic_cast<const OraclePlanner&>(*m.planner);
  EXPECT_EQ(r.steps, 50);
  EXPECT_LE(oracle.runNodes(), 1000u);
  EXPECT_EQ(oracle.searches(), 1u);  // 1000 - the first search's nodes < 16 directions + 3
}

Scenario emptyStraight() {
  Scenario s;  // 100 x 100, step 1, sensor 15, no obstacles
  s.max_steps = 400;
  s.planner.name = "straight";
  return s;
}

TEST(Budget, RunCountsSimulatorIndexAndOutputs) {
  const Scenario s = emptyStraight();
  // straight: ceil(15 / 1) + 2 = 17 points, 272 bytes. Simulator: 400 plan times x 8 = 3200.
  // Index: pitch max(15, 2) = 15, (ceil(100 / 15) + 1)^2 = 64 cells x 8 = 512.
  EXPECT_DOUBLE_EQ(runNeed(s).memory, 272.0 + 3200.0 + 512.0);
  RunRecording rec;
  rec.trace = true;
  // 400 x (320 + 52 x 17) = 481,600.
  EXPECT_DOUBLE_EQ(runNeed(s, rec).trace_bytes, 481600.0);
  rec.plans = true;
  // + 400 x (512 + 112 x 17) = 966,400.
  EXPECT_DOUBLE_EQ(runNeed(s, rec).memory, 3984.0 + 966400.0);
}

TEST(Budget, CheckNamesTheLimitAndTheValue) {
  Scenario s = emptyStraight();
  ResourceBudget b;
  EXPECT_EQ(checkRunBudget(s, b), "");
  s.max_steps = 20001;
  EXPECT_EQ(checkRunBudget(s, b), "/max_steps: 20001 steps, more than the step budget of 20000");
  b.steps = 20001;
  EXPECT_EQ(checkRunBudget(s, b), "");
  b.bytes = 100000;  // 272 + 20001 x 8 + 512 = 160,792 bytes
  EXPECT_EQ(checkRunBudget(s, b),
            "the run would need up to 160792 bytes (160.8 kB; the scenario and the simulator: 0 "
            "obstacles "
            "(160.5 kB)), more than the memory budget of 100000 bytes");
  s.max_steps = 100;
  RunRecording rec;
  rec.trace = true;  // 100 x (320 + 17 x 52) = 120,400 bytes
  EXPECT_EQ(checkRunBudget(s, b, rec),
            "the trace would take up to 120400 bytes (100 steps of 17 plan points), more than the "
            "output limit of "
            "100000 bytes");
}

}  // namespace
}  // namespace gaplan
