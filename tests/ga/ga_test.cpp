#include <gtest/gtest.h>

#include "gaplan/geometry/bezier.hpp"
#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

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

void expectValidPath(const std::vector<Cell>& p, const LocalMap& m) {
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front(), m.centre());
  EXPECT_TRUE(isEightConnected(p));
  for (const Cell c : p) EXPECT_TRUE(m.inside(c));
}

TEST(Ga, InitialPopulationIsValidBezierPaths) {
  Busy b;
  GaPlanner ga(GaParams{}, 3);
  ga.initialise(b.pr);
  ASSERT_EQ(ga.population().size(), 20u);
  for (const auto& ind : ga.population()) {
    expectValidPath(ind.cells, *ga.localMap());
    const Cell e = ind.cells.back();
    EXPECT_TRUE(ga.localMap()->isBorder(e) ||
                (ga.localMap()->goalCell() && e == *ga.localMap()->goalCell()));
    EXPECT_DOUBLE_EQ(ind.cost, ga.localMap()->pathCost(ind.cells, ind.delay));
  }
}

TEST(Ga, TheSharedStartIsNoCutPoint) {
  Busy b;
  GaPlanner ga(GaParams{}, 4);
  ga.initialise(b.pr);
  const Cell c = ga.localMap()->centre();
  // One path east, one west: only the centre in common.
  std::vector<Cell> east{c}, west{c}, c1, c2;
  appendLine(c, {30, c.y}, east);
  appendLine(c, {0, c.y}, west);
  EXPECT_FALSE(ga.crossover(east, west, c1, c2));
  // East, and east to (20, 15) then north-east: they share a prefix and never meet
  // again, so every cut would give back the parents (GaCut tests the cuts that do not).
  std::vector<Cell> bend{c};
  appendLine(c, {20, c.y}, bend);
  appendLine({20, c.y}, {30, 25}, bend);
  EXPECT_FALSE(ga.crossover(east, bend, c1, c2));
}

TEST(Ga, EvolutionImprovesOnTheInitialPopulation) {
  Busy b;
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GaParams p;
    p.stall_generations = 0;  // all 25 generations
    GaPlanner ga(p, seed);
    ga.initialise(b.pr);
    const double best0 = ga.best().cost;
    for (int g = 0; g < 25; ++g) ga.generation();
    EXPECT_LE(ga.best().cost, best0);
    if (ga.best().cost < best0 - 1e-9) ++improved;
    Plan plan;
    ga.reset(seed);
    ga.plan(b.pr, plan);
    ASSERT_EQ(plan.history.size(), 26u);  // the initial population and 25 generations
    EXPECT_EQ(plan.path.front(), b.pr.robot);
    for (std::size_t k = 1; k < plan.path.size(); ++k)
      EXPECT_LE(distance(plan.path[k - 1], plan.path[k]), b.pr.step() + 1e-9);
  }
  // The search finds a cheaper path than any initial one in most of these cycles
  // (measured: 7 of 10).
  RecordProperty("improved", improved);
  EXPECT_GE(improved, 5);
}

// Evolution earns its cost only if its operators find what the initial population lacks.
// On busy table1 cycles (200 obstacles, 10 GA seeds, all 25 generations), every time a
// selection lowers the best cost it is put down to the operator that made the new best:
// a mutation of A (step 5.3) or a crossover with its children's mutations (step 5.4).
// Both must lower it somewhere: with crossover off every selection is a mutation, and
// with mutation off (no mutant is ever made) step 5.3 never inserts a path.
TEST(Ga, TheBestImprovesOnGenerationZeroByCrossoverAndByMutation) {
  Busy b;
  int improved_cycles = 0, by_mutation = 0, by_crossover = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GaParams p;
    p.stall_generations = 0;
    GaPlanner ga(p, seed);
    ga.initialise(b.pr);
    const double best0 = ga.best().cost;
    for (int g = 0; g < p.generations; ++g) {
      ga.beginGeneration();
      for (int it = 0; it < p.max_iter; ++it) {
        const double before = ga.best().cost;
        const GaPlanner::Step step = ga.select(it);
        if (step.kind == GaPlanner::Step::kStop) break;
        ASSERT_LE(ga.best().cost, before);  // the best is never lost
        if (ga.best().cost < before) {
          by_mutation += step.kind == GaPlanner::Step::kMutation;
          by_crossover += step.kind == GaPlanner::Step::kCrossover;
        }
      }
    }
    improved_cycles += ga.best().cost < best0;
  }
  RecordProperty("improved_cycles", improved_cycles);
  RecordProperty("by_mutation", by_mutation);
  RecordProperty("by_crossover", by_crossover);
  EXPECT_GE(improved_cycles, 5);
  EXPECT_GT(by_mutation, 0);
  EXPECT_GT(by_crossover, 0);
}

TEST(Ga, SameSeedSamePlan) {
  Busy b;
  GaPlanner a(GaParams{}, 9), c(GaParams{}, 9);
  Plan pa, pc;
  a.plan(b.pr, pa);
  c.plan(b.pr, pc);
  EXPECT_EQ(pa.path, pc.path);
  EXPECT_EQ(pa.cost, pc.cost);
}

TEST(Ga, ParamsAreValidatedByName) {
  GaParams p;
  EXPECT_EQ(applyGaParams({{"population", 3.0}}, p), "population: must be in [4, 1000] (got 3)");
  EXPECT_EQ(applyGaParams({{"fitness", std::string("nope")}}, p),
            "fitness: must be \"paper\" or \"spacetime\"");
  EXPECT_EQ(applyGaParams({{"populaton", 30.0}}, p).substr(0, 51),
            "populaton: unknown parameter of planner ga (known: ");
  EXPECT_EQ(applyGaParams({{"elite", 50.0}}, p), "elite: must be <= population (20) (got 50)");
  // The message names where the value came from.
  EXPECT_EQ(applyGaParams({{"population", 2.0, "s.json: /planner/params/population"}}, p),
            "s.json: /planner/params/population: must be in [4, 1000] (got 2)");
  EXPECT_EQ(applyGaParams({{"elite", 50.0, "--param elite=50"}}, p),
            "--param elite=50: must be <= population (20) (got 50)");
  p = GaParams{};
  EXPECT_TRUE(applyGaParams({{"population", 20.0}, {"warm_start", false}}, p).empty());
  EXPECT_EQ(p.population, 20);
  EXPECT_FALSE(p.warm_start);
  // validate() checks every declared field (safety_margin was once left out).
  p = GaParams{};
  p.safety_margin = 11;
  EXPECT_EQ(p.validate(), "safety_margin: must be in [0, 10] (got 11)");
  p = GaParams{};
  p.approach_steps = 17;
  EXPECT_EQ(p.validate(), "approach_steps: must be in [0, 16] (got 17)");
  p = GaParams{};
  p.map.size = 8;
  EXPECT_EQ(p.validate(), "size: must be 0 or odd (got 8)");
}

TEST(Ga, TheFinalApproachStopsAtTheArrivalDisc) {
  // 1.3 from the goal with 0.5 of tolerance: one step arrives. The GA's grid path ends
  // at the goal (two points after the robot); the approach stops a step in.
  PlanningProblem pr;
  pr.robot = {50, 50};
  pr.goal.position = {51.3, 50};
  pr.goal.tolerance = 0.5;
  GaParams params;
  Plan plan;
  GaPlanner ga(params, 1);
  ga.plan(pr, plan);
  ASSERT_EQ(plan.path.size(), 2u);
  EXPECT_NEAR(plan.path[1].x, 51.0, 1e-12);
  EXPECT_NEAR(plan.path[1].y, 50.0, 1e-12);
  params.approach_steps = 0;
  GaPlanner off(params, 1);
  off.plan(pr, plan);
  ASSERT_EQ(plan.path.size(), 3u);
  EXPECT_NEAR(plan.path[2].x, 51.3, 1e-9);
}

}  // namespace
}  // namespace gaplan
