// The GA's steps one at a time, each against an answer worked out by hand or by brute
// force: cut points (shared cells and diagonal crossings, never the shared prefix or
// suffix), children, duplicates, taboo, keep 3 of 4, the worst path replaced, mutation,
// the anytime stops, restarts, the safety filter, and the map's obstacle discs.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "gaplan/geometry/bezier.hpp"
#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/planning/safety.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

// An empty 100 x 100 world, robot at (50, 50): S = 31, centre cell (15, 15), goal east.
PlanningProblem open(Vec2 goal = {80, 50}) {
  PlanningProblem pr;
  pr.robot = {50, 50};
  pr.bounds = {{0, 0}, {100, 100}};
  pr.goal.position = goal;
  return pr;
}

// table1 at 200 obstacles, seen from the middle of the world.
struct Busy {
  Scenario s = table1Scenario(200, 5, 1);
  std::vector<ObservedObstacle> visible;
  PlanningProblem pr;
  Busy() {
    pr.robot = {50, 50};
    pr.bounds = s.world.bounds;
    pr.goal.position = s.robot.goal;
    for (const auto& o : s.obstacles)
      if (distance(o.position, pr.robot) < 16)
        visible.push_back({o.id, o.position, o.velocity, o.radius});
    pr.obstacles = visible;
  }
};

std::vector<Cell> cells(std::initializer_list<Cell> l) { return std::vector<Cell>(l); }

bool noRepeatedCell(const std::vector<Cell>& p) {
  std::set<std::pair<int, int>> seen;
  for (const Cell c : p)
    if (!seen.insert({c.x, c.y}).second) return false;
  return true;
}

TEST(GaCut, TheSharedPrefixAndSuffixAreNoCutPoints) {
  GaPlanner ga;
  ga.initialise(open());
  // a runs east along y = 15; b leaves it after (16,15), bows up to y = 16 and comes
  // back at (20,15), then both run on to (25,15): the two meet again only inside
  // their shared suffix, so every cut gives back the parents.
  std::vector<Cell> a{{15, 15}};
  appendLine({15, 15}, {25, 15}, a);
  const auto b = cells({{15, 15},
                        {16, 15},
                        {17, 16},
                        {18, 16},
                        {19, 16},
                        {20, 15},
                        {21, 15},
                        {22, 15},
                        {23, 15},
                        {24, 15},
                        {25, 15}});
  EXPECT_TRUE(ga.cutPoints(a, b).empty());
  std::vector<Cell> c1, c2;
  EXPECT_FALSE(ga.crossover(a, b, c1, c2));
  // The same bow with b turning north-east after (20,15): one cut, at (20,15), index 5
  // in both. (16,15), index 1 in both, lies in the shared prefix {(15,15), (16,15)}.
  const auto b2 =
      cells({{15, 15}, {16, 15}, {17, 16}, {18, 16}, {19, 16}, {20, 15}, {21, 16}, {22, 17}});
  const auto& cuts = ga.cutPoints(a, b2);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0].i, 5);
  EXPECT_EQ(cuts[0].j, 5);
  ASSERT_TRUE(ga.crossover(a, b2, c1, c2));
  EXPECT_EQ(
      c1, cells({{15, 15}, {16, 15}, {17, 15}, {18, 15}, {19, 15}, {20, 15}, {21, 16}, {22, 17}}));
  EXPECT_EQ(c2, cells({{15, 15},
                       {16, 15},
                       {17, 16},
                       {18, 16},
                       {19, 16},
                       {20, 15},
                       {21, 15},
                       {22, 15},
                       {23, 15},
                       {24, 15},
                       {25, 15}}));
  // Only the start in common (east and west): nothing; a path with itself: nothing.
  std::vector<Cell> west{{15, 15}};
  appendLine({15, 15}, {5, 15}, west);
  EXPECT_TRUE(ga.cutPoints(a, west).empty());
  EXPECT_TRUE(ga.cutPoints(a, a).empty());
}

TEST(GaCut, PathsThatCrossDiagonallyBetweenCellsAreCut) {
  GaPlanner ga;
  ga.initialise(open());
  // a climbs the main diagonal; b's move (17,16) -> (16,17) crosses a's move
  // (16,16) -> (17,17) inside the block with low corner (16,16). They share no cell
  // but the start.
  const auto a = cells({{15, 15}, {16, 16}, {17, 17}, {18, 18}});
  const auto b = cells({{15, 15}, {16, 15}, {17, 16}, {16, 17}, {15, 18}});
  const auto& cuts = ga.cutPoints(a, b);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0].i, 1);  // after a[1] = (16,16)
  EXPECT_EQ(cuts[0].j, 2);  // after b[2] = (17,16)
  std::vector<Cell> c1, c2;
  ASSERT_TRUE(ga.crossover(a, b, c1, c2));
  // a[0..1] + b[3..] and b[0..2] + a[2..]: (16,16)-(16,17) and (17,16)-(17,17) are
  // 4-neighbours, so both children are 8-connected.
  EXPECT_EQ(c1, cells({{15, 15}, {16, 16}, {16, 17}, {15, 18}}));
  EXPECT_EQ(c2, cells({{15, 15}, {16, 15}, {17, 16}, {17, 17}, {18, 18}}));
  // Two moves along the same diagonal share their cells: that is a cell cut, counted once.
  const auto b3 = cells({{15, 15}, {15, 16}, {16, 16}, {17, 17}, {17, 18}});
  const auto& same = ga.cutPoints(a, b3);
  // Shared (16,16): a index 1, b index 2. Shared (17,17): a 2, b 3. Both new paths.
  ASSERT_EQ(same.size(), 2u);
  EXPECT_EQ(same[0].i, 1);
  EXPECT_EQ(same[0].j, 2);
  EXPECT_EQ(same[1].i, 2);
  EXPECT_EQ(same[1].j, 3);
}

void expectValidPath(const std::vector<Cell>& p, const LocalMap& m) {
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front(), m.centre());
  EXPECT_TRUE(isEightConnected(p));
  EXPECT_TRUE(noRepeatedCell(p));
  for (const Cell c : p) EXPECT_TRUE(m.inside(c));
}

TEST(GaCut, ChildrenOfAFreshPopulationAreNewValidPaths) {
  Busy b;
  std::vector<Cell> c1, c2;
  int crossed = 0, pairs = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GaPlanner ga(GaParams{}, seed);
    ga.initialise(b.pr);
    const auto& pop = ga.population();
    for (std::size_t i = 0; i < pop.size(); ++i) {
      for (std::size_t j = i + 1; j < pop.size(); ++j) {
        ++pairs;
        if (!ga.crossover(pop[i].cells, pop[j].cells, c1, c2)) continue;
        ++crossed;
        expectValidPath(c1, *ga.localMap());
        expectValidPath(c2, *ga.localMap());
        // New paths: neither child is a parent (67 % were, before cuts skipped the
        // shared prefix), and each ends where the parent it finishes with did.
        EXPECT_NE(c1, pop[i].cells);
        EXPECT_NE(c1, pop[j].cells);
        EXPECT_NE(c2, pop[i].cells);
        EXPECT_NE(c2, pop[j].cells);
        EXPECT_EQ(c1.back(), pop[j].cells.back());
        EXPECT_EQ(c2.back(), pop[i].cells.back());
      }
    }
  }
  // 10 x 190 pairs. Paths bent to opposite sides of the chord meet only at their ends,
  // so most pairs of a fresh population have no cut (measured: 289 crossed).
  RecordProperty("crossed", crossed);
  EXPECT_GE(crossed, 150);
}

TEST(GaMutation, KeepsBothEndsAndTheStart) {
  Busy b;
  GaPlanner ga(GaParams{}, 5);
  ga.initialise(b.pr);
  std::vector<Cell> m;
  int mutated = 0;
  for (int round = 0; round < 5; ++round) {
    for (const auto& ind : ga.population()) {
      if (!ga.mutate(ind.cells, m)) {
        EXPECT_LT(ind.cells.size(), 3u);  // only a path of under three genes has no middle one
        continue;
      }
      ++mutated;
      expectValidPath(m, *ga.localMap());
      EXPECT_EQ(m.front(), ind.cells.front());
      EXPECT_EQ(m.back(), ind.cells.back());
    }
  }
  EXPECT_EQ(mutated, 100);  // every one of the 20 paths has at least three genes, 5 rounds
}

bool samePath(const GaPlanner::Individual& x, const GaPlanner::Individual& y) {
  return x.delay == y.delay && x.cells == y.cells;
}

TEST(GaPopulation, HoldsNoDuplicatesBeforeOrAfterEvolution) {
  Busy b;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GaPlanner ga(GaParams{}, seed);
    ga.initialise(b.pr);
    for (int g = 0; g <= 25; ++g) {
      const auto& pop = ga.population();
      for (std::size_t i = 0; i < pop.size(); ++i)
        for (std::size_t j = i + 1; j < pop.size(); ++j)
          ASSERT_FALSE(samePath(pop[i], pop[j]))
              << "seed " << seed << " generation " << g << ": " << i << ", " << j;
      ga.generation();
    }
  }
}

TEST(GaSelection, TabooExcludesACrossedParentForKIterations) {
  // The paper: "the parents are taboo for the next k iterations"; step 4 clears taboo
  // at every generation, so k counts selections (MAX_ITER per generation).
  Busy b;
  GaParams p;
  p.taboo = 3;
  p.max_iter = 10;
  int crossed = 0, free_again = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GaPlanner ga(p, seed);
    ga.initialise(b.pr);
    ga.beginGeneration();
    const GaPlanner::Step s0 = ga.select(0);
    if (s0.kind != GaPlanner::Step::kCrossover) continue;
    // A is the best available path and B is no cheaper, so A is the parent kept
    // (unless both children beat B and tie A's cost, which these seeds do not do).
    const int a = s0.a;
    const GaPlanner::Individual kept = ga.population()[a];
    ASSERT_EQ(kept.taboo_until, 1 + 3) << "seed " << seed;
    ++crossed;
    for (int it = 1; it <= 3; ++it) {
      const GaPlanner::Step s = ga.select(it);
      EXPECT_NE(s.a, a) << "seed " << seed << " iteration " << it;
      EXPECT_NE(s.b, a) << "seed " << seed << " iteration " << it;
    }
    // Iteration 4: A is free again; when it is still the best path, it is A again.
    if (samePath(ga.population()[a], kept) && &ga.best() == &ga.population()[a]) {
      EXPECT_EQ(ga.select(4).a, a) << "seed " << seed;
      ++free_again;
    }
  }
  EXPECT_GE(crossed, 5);
  EXPECT_GE(free_again, 1);
}

TEST(GaSelection, CrossoverKeepsTheThreeBestOfFourAndReplacesTheWorst) {
  Busy b;
  GaParams p;
  p.max_wait = 0;  // the wait never mutates, so a twin planner replays the draws exactly
  int crossovers = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    GaPlanner ga(p, seed);
    ga.initialise(b.pr);
    GaPlanner twin(p, seed);
    twin.initialise(b.pr);
    const auto before = ga.population();
    ga.beginGeneration();
    const GaPlanner::Step s = ga.select(0);
    if (s.kind != GaPlanner::Step::kCrossover) continue;
    ++crossovers;
    // The worst path other than A and B, found here by a plain scan (ties: the later).
    int w = -1;
    for (int i = 0; i < static_cast<int>(before.size()); ++i) {
      if (i == s.a || i == s.b) continue;
      if (w < 0 || before[i].cost >= before[w].cost) w = i;
    }
    // The twin draws the same cut and mutations: the four candidates and their costs.
    std::vector<Cell> c[2], m;
    ASSERT_TRUE(twin.crossover(before[s.a].cells, before[s.b].cells, c[0], c[1]));
    std::vector<double> four{before[s.a].cost, before[s.b].cost};
    int fresh = 0;
    for (int q = 0; q < 2; ++q) {
      if (twin.mutate(c[q], m)) c[q] = m;
      // A child that is already a path of the population (or the other child) is no
      // candidate.
      bool copy = q == 1 && c[1] == c[0];
      for (const auto& ind : before) copy = copy || ind.cells == c[q];
      if (!copy) {
        four.push_back(twin.localMap()->pathCost(c[q], 0));
        ++fresh;
      }
    }
    std::sort(four.begin(), four.end());
    if (four.size() == 4) four.pop_back();                 // the worst of the four is left out
    if (four.size() == 2) four.push_back(before[w].cost);  // no new child: the worst stays
    const std::multiset<double> want(four.begin(), four.end());
    const auto& after = ga.population();
    const std::multiset<double> kept{after[s.a].cost, after[s.b].cost, after[w].cost};
    EXPECT_EQ(kept, want) << "seed " << seed;
    EXPECT_EQ(s.replaced, fresh == 0 ? -1 : w);  // a new child always overwrites the worst
    // The rest of the population is untouched.
    for (int i = 0; i < static_cast<int>(after.size()); ++i) {
      if (i == s.a || i == s.b || i == w) continue;
      EXPECT_TRUE(samePath(after[i], before[i]));
    }
  }
  EXPECT_GE(crossovers, 5);
}

TEST(GaSelection, AMutantReplacesItsParentOnlyWhenBetter) {
  // A population of one path per side of the map: east, west, north, south and their
  // mirror images share only the start, so no pair has a cut and every A mutates.
  GaParams p;
  p.population = 4;
  p.elite = 4;
  p.max_iter = 4;
  p.max_wait = 0;
  GaPlanner ga(p, 3);
  ga.initialise(open());
  const Cell c{15, 15};
  const Cell ends[4] = {{30, 15}, {0, 15}, {15, 30}, {15, 0}};
  for (int i = 0; i < 4; ++i) {
    std::vector<Cell> path{c};
    appendLine(c, ends[i], path);
    ga.setPath(i, path);
  }
  const auto before = ga.population();
  ga.beginGeneration();
  for (int it = 0; it < 4; ++it) {
    const GaPlanner::Step s = ga.select(it);
    ASSERT_EQ(s.kind, GaPlanner::Step::kMutation);
    const auto& now = ga.population()[s.a];
    // The straight runs are the cheapest paths to their ends on an empty map, so no
    // mutant beats its parent: every path stays, marked used.
    EXPECT_EQ(s.inserted, 0);
    EXPECT_TRUE(samePath(now, before[s.a]));
    EXPECT_TRUE(now.used);
  }
  EXPECT_EQ(ga.select(4).kind, GaPlanner::Step::kStop);  // all four used
}

TEST(GaAnytime, StopsWhenStalledAtTheDeadlineAndWithoutGenerations) {
  Busy b;
  GaParams p;
  p.stall_generations = 0;
  GaPlanner all(p, 7);
  Plan plan;
  all.plan(b.pr, plan);
  EXPECT_EQ(all.generationsRun(), 25);
  ASSERT_EQ(plan.history.size(), 26u);
  // Stalled: the run stops after 3 generations without a better best, and the history
  // repeats the final population's statistics to 25 generations.
  p.stall_generations = 3;
  GaPlanner stall(p, 7);
  Plan ps;
  stall.plan(b.pr, ps);
  const int run = stall.generationsRun();
  ASSERT_LT(run, 25);
  ASSERT_EQ(ps.history.size(), 26u);
  for (int g = run - 2; g <= run; ++g) EXPECT_EQ(ps.history[g].min, ps.history[run - 3].min);
  for (int g = run + 1; g <= 25; ++g) {
    EXPECT_EQ(ps.history[g].min, ps.history[run].min);
    EXPECT_EQ(ps.history[g].mean, ps.history[run].mean);
  }
  // A deadline already passed: the initial population only (the first unit of work).
  GaPlanner late(GaParams{}, 7);
  Plan pl;
  late.plan(b.pr, Deadline::after(std::chrono::nanoseconds(-1)), pl);
  EXPECT_EQ(late.generationsRun(), 0);
  EXPECT_EQ(pl.history.size(), 1u);
  // generations = 0 turns evolution off: the plan is the initial population's best.
  p.generations = 0;
  GaPlanner off(p, 7);
  Plan po;
  off.plan(b.pr, po);
  EXPECT_EQ(off.generationsRun(), 0);
  ASSERT_EQ(po.history.size(), 1u);
  GaPlanner init(p, 7);
  init.initialise(b.pr);
  EXPECT_EQ(po.cost, init.best().cost);
}

TEST(GaRestart, KeepsTheCheapestPathsAndDrawsTheRestAnew) {
  Busy b;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GaPlanner ga(GaParams{}, seed);
    ga.initialise(b.pr);
    for (int g = 0; g < 3; ++g) ga.generation();
    const std::vector<GaPlanner::Individual> before = ga.population();
    // The 5 cheapest, by cost and then index, worked out here by sorting indices.
    std::vector<int> order(before.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return before[x].cost < before[y].cost || (before[x].cost == before[y].cost && x < y);
    });
    ga.restart(5);
    const auto& after = ga.population();
    ASSERT_EQ(after.size(), before.size());
    for (int r = 0; r < 5; ++r)
      EXPECT_TRUE(samePath(after[order[r]], before[order[r]])) << "seed " << seed;
    int changed = 0;
    for (std::size_t r = 5; r < order.size(); ++r)
      changed += !samePath(after[order[r]], before[order[r]]);
    EXPECT_GE(changed, 10) << "seed " << seed;  // a draw may repeat a path; then the old one stays
    EXPECT_EQ(ga.best().cost, before[order[0]].cost);
    const Cell centre = ga.localMap()->centre();
    for (std::size_t i = 0; i < after.size(); ++i) {
      const auto& ind = after[i];
      EXPECT_EQ(ind.cells.front(), centre);
      EXPECT_TRUE(isEightConnected(ind.cells));
      EXPECT_TRUE(noRepeatedCell(ind.cells));
      EXPECT_TRUE(ga.localMap()->isBorder(ind.cells.back()));
      EXPECT_EQ(ind.cost, ga.localMap()->pathCost(ind.cells, ind.delay));
      for (std::size_t j = i + 1; j < after.size(); ++j) EXPECT_FALSE(samePath(ind, after[j]));
    }
  }
}

TEST(GaRestart, WhenTheBestCostsMoreThanLastCyclesInEveryWorld) {
  // An empty world with the goal east beyond the map: the chord is the cheapest path
  // from the start, so the best never improves and every run of stall_generations
  // generations ends in a stall. A first cycle with the goal 5 cells away costs 5; the
  // second, with the goal 30 away, costs 30 > 5 and restarts after each stall.
  const PlanningProblem near = open({55, 50}), far = open({80, 50});
  GaParams p;
  p.restarts = 3;
  Plan out;
  {
    GaPlanner ga(p, 7);
    ga.plan(near, out);
    EXPECT_EQ(out.cost, 5.0);
    EXPECT_EQ(ga.restartsRun(), 0);  // nothing before the first cycle
    ga.plan(far, out);
    EXPECT_EQ(out.cost, 30.0);
    EXPECT_EQ(ga.restartsRun(), 3);
    EXPECT_EQ(ga.generationsRun(), 4 * p.stall_generations);
    ga.plan(far, out);  // costs no more than the cycle before
    EXPECT_EQ(ga.restartsRun(), 0);
    EXPECT_EQ(ga.generationsRun(), p.stall_generations);
    ga.plan(near, out);
    ga.reset(7);  // forgets the last cycle's cost (5: else the next would restart)
    ga.plan(far, out);
    EXPECT_EQ(ga.restartsRun(), 0);
    EXPECT_EQ(out.history.size(), static_cast<std::size_t>(p.generations) + 1);
  }
  // An obstacle in view whose estimate is uncertain (a tracker's covariance), off the
  // path, and static geometry, however far off: restarts all the same (no behaviour is
  // kept to the worlds it was tuned on).
  std::vector<ObservedObstacle> seen{{1, {50, 60}, {0, 0}, 0.5}};
  seen[0].covariance.pp = 0.01;
  PlanningProblem far_tracked = far;
  far_tracked.obstacles = seen;
  {
    GaPlanner ga(p, 7);
    ga.plan(near, out);
    ga.plan(far_tracked, out);
    EXPECT_EQ(ga.restartsRun(), 3);
  }
  {
    StaticMap walls;
    walls.polygons.push_back({{{95, 95}, {99, 95}, {99, 99}}});
    PlanningProblem far_walls = far;
    far_walls.statics = &walls;
    GaPlanner ga(p, 7);
    ga.plan(near, out);
    ga.plan(far_walls, out);
    EXPECT_EQ(ga.restartsRun(), 3);
  }
  // A restart that would keep every path is none.
  {
    GaParams all = p;
    all.restart_keep = all.population;
    GaPlanner ga(all, 7);
    ga.plan(near, out);
    ga.plan(far, out);
    EXPECT_EQ(ga.restartsRun(), 0);
  }
  // restarts = 0 (the default) never does.
  for (const int restarts : {0, 3}) {
    p.restarts = restarts;
    GaPlanner ga(p, 7);
    ga.plan(near, out);
    ga.plan(far_tracked, out);
    EXPECT_EQ(ga.restartsRun(), restarts);
  }
}

TEST(GaWaitRepair, CutsTheOpeningWaitsAlsoWithAnUncertainObstacle) {
  // A first cycle (no restart) along table1's crossing whose plan the wait repair
  // changes: found by search, so that the test does not hang on one seed's numbers.
  GaParams off, on;
  off.skip_waits = 0;
  on.skip_waits = 1;
  Plan a, b;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario s = table1Scenario(200, seed, 1);
    for (int x = 8; x <= 90; ++x) {
      PlanningProblem pr;
      pr.robot = {double(x), 50.0};
      pr.bounds = s.world.bounds;
      pr.goal.position = s.robot.goal;
      std::vector<ObservedObstacle> seen;
      for (const auto& o : s.obstacles)
        if (distance(o.position, pr.robot) <= pr.sensor_range + o.radius)
          seen.push_back({o.id, o.position, o.velocity, o.radius});
      pr.obstacles = seen;
      GaPlanner(off, 3).plan(pr, a);
      GaPlanner(on, 3).plan(pr, b);
      if (a.path == b.path) continue;
      // The repaired plan's waits were cut: it leaves sooner.
      ASSERT_GE(a.path.size(), 2u);
      EXPECT_EQ(a.path[1], pr.robot);
      // One obstacle in view becomes a track with a covariance too small to move any
      // cell of the map: the repair runs all the same.
      seen.front().covariance.pp = 1e-18;
      pr.obstacles = seen;
      GaPlanner(off, 3).plan(pr, a);
      GaPlanner(on, 3).plan(pr, b);
      EXPECT_NE(a.path, b.path);
      return;
    }
  }
  FAIL() << "no first cycle the wait repair changes";
}

TEST(GaSafety, RefusesAStepIntoADiscThatArrivesMidStepAndKeepsASafeOne) {
  // The robot (a point) plans east from (50,50) to (51,50). A disc of radius 0.2
  // starts at (50.5,49) moving north at 2 per step: relative to it the robot is at
  // (t - 0.5, 1 - 2t), distance sqrt(5) |t - 0.5|, which is 0 at t = 0.5, while at
  // t = 0 and t = 1 both are 1.118 away, and the map's cells (50,50) and (51,50) are
  // clear of the disc in layers 0 and 1 (grown radius 0.3).
  PlanningProblem pr = open({60, 50});
  const std::vector<ObservedObstacle> crossing{{1, {50.5, 49.0}, {0.0, 2.0}, 0.2}};
  pr.obstacles = crossing;
  ASSERT_FALSE(stepIsSafe(pr, {51, 50}, 0.05));
  GaParams p;
  p.safety_filter = false;
  GaPlanner raw(p, 1);
  Plan pr_raw;
  raw.plan(pr, pr_raw);
  ASSERT_GE(pr_raw.path.size(), 2u);
  EXPECT_NEAR(distance(pr_raw.path[1], {51, 50}), 0.0, 1e-9);  // the map saw nothing
  GaPlanner safe(GaParams{}, 1);
  Plan ps;
  safe.plan(pr, ps);
  ASSERT_GE(ps.path.size(), 2u);
  EXPECT_GT(distance(ps.path[1], {51, 50}), 1e-6);
  EXPECT_TRUE(stepIsSafe(pr, ps.path[1], 0.05));
  // Waiting is safe here (closest approach 0.5 at t = 0.5, beyond 0.2 + 0.05), so an
  // admissible step exists and the filter's answer is one.
  EXPECT_TRUE(stepIsSafe(pr, pr.robot, 0.05));
  // With the disc standing still far away, the planned step is kept as it is.
  const std::vector<ObservedObstacle> still{{1, {50.5, 40.0}, {0.0, 0.0}, 0.2}};
  pr.obstacles = still;
  GaPlanner calm(GaParams{}, 1);
  Plan pc;
  calm.plan(pr, pc);
  ASSERT_GE(pc.path.size(), 2u);
  EXPECT_NEAR(distance(pc.path[1], {51, 50}), 0.0, 1e-9);
}

TEST(LocalMapDiscs, EqualABruteForceStampOfEveryDisc) {
  // Brute force: the map without obstacles plus obstacle_cost in every cell whose
  // centre lies strictly inside a grown disc, over each layer's filled window, in the
  // map's own order of obstacles (so the float sums agree bit for bit).
  Busy b;
  CostMapParams cp;
  PlanningProblem empty = b.pr;
  empty.obstacles = std::span<const ObservedObstacle>();
  LocalMap full, bare;
  full.build(b.pr, cp);
  bare.build(empty, cp);
  const int s = full.size(), half = s / 2;
  const Vec2 origin = b.pr.robot - Vec2{half * 1.0, half * 1.0};
  int inside = 0;
  for (int l = 0; l < full.layers(); ++l) {
    const int h = full.layerWindow(l);
    const bool has_obstacles = l < full.layers() - 1;  // beyond_horizon = false
    for (int y = half - h; y <= half + h; ++y) {
      for (int x = half - h; x <= half + h; ++x) {
        float want = bare.cost(l, {x, y});
        if (has_obstacles) {
          for (const auto& o : b.pr.obstacles) {
            const Vec2 q = o.position + o.velocity * double(l) - origin;
            const double rc = o.radius + cp.inflation + cp.prediction_growth * l;
            if (std::hypot(x - q.x, y - q.y) < rc) {
              want += static_cast<float>(cp.obstacle_cost);
              ++inside;
            }
          }
        }
        ASSERT_EQ(full.cost(l, {x, y}), want) << "layer " << l << " cell " << x << "," << y;
      }
    }
  }
  EXPECT_GT(inside, 300);  // the discs do cover cells (measured: 395)
}

TEST(LocalMapEnds, EveryCellsEndCostIsTheStraightLineToTheGoal) {
  // The map stores the border's and the goal cell's and computes the interior's when read:
  // every cell must still read border_weight x its distance to the goal in cells (bit for
  // bit, as a float), the goal cell 0, before and after a cell is overridden.
  const PlanningProblem pr = open({60, 53});  // on the map: cell (25, 18)
  CostMapParams cp;
  LocalMap m;
  m.build(pr, cp);
  ASSERT_TRUE(m.goalCell());
  const Vec2 origin = pr.robot - Vec2{15.0, 15.0};
  auto straight = [&](Cell c) {
    return static_cast<float>(cp.border_weight *
                              distance(origin + Vec2{double(c.x), double(c.y)}, pr.goal.position));
  };
  auto checkAll = [&](Cell skip) {
    for (int y = 0; y < m.size(); ++y)
      for (int x = 0; x < m.size(); ++x) {
        const Cell c{x, y};
        if (c == skip) continue;
        ASSERT_EQ(m.endCost(c), c == *m.goalCell() ? 0.0f : straight(c)) << x << "," << y;
      }
  };
  checkAll({-1, -1});
  m.setEndCost({7, 9}, 5.0f);
  EXPECT_EQ(m.endCost({7, 9}), 5.0f);
  checkAll({7, 9});
}

TEST(GaTurn, AUnicycleScoresTheWholeStepsOfItsTurnAsWaits) {
  // The same paths from the centre cell (15, 15) on the open world, scored for a
  // holonomic robot and for a unicycle heading east that turns 1 rad a step: the
  // difference is the turn to the first move in whole steps (floor), each one step of
  // waiting (step_cost 1; the empty world's start cell costs nothing):
  // east 0, north floor(pi / 2) = 1, west floor(pi) = 3, north-west floor(3 pi / 4) = 2.
  const auto line = [](Cell to) {
    std::vector<Cell> p{{15, 15}};
    appendLine({15, 15}, to, p);
    return p;
  };
  const std::vector<std::vector<Cell>> paths{line({25, 15}), line({15, 25}), line({5, 15}),
                                             line({8, 22})};
  const int want[] = {0, 1, 3, 2};
  GaPlanner holo;
  holo.initialise(open());
  PlanningProblem uni_pr = open();
  uni_pr.model = RobotModel::kUnicycle;
  uni_pr.limits = {1.0, 0.5, 1.0};
  uni_pr.heading = 0.0;
  GaParams on;
  on.turn_cost = 1.0;
  GaPlanner uni(on);
  uni.initialise(uni_pr);
  GaParams off;
  off.turn_cost = 0.0;  // the default
  GaPlanner uni_off(off);
  uni_off.initialise(uni_pr);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    holo.setPath(0, paths[i]);
    uni.setPath(0, paths[i]);
    uni_off.setPath(0, paths[i]);
    EXPECT_DOUBLE_EQ(uni.population()[0].cost - holo.population()[0].cost, want[i]) << i;
    EXPECT_EQ(uni_off.population()[0].cost, holo.population()[0].cost) << i;  // turn_cost 0: off
  }
}

}  // namespace
}  // namespace gaplan
