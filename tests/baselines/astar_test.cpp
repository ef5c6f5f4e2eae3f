#include "gaplan/baselines/astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gaplan/geometry/random.hpp"

namespace gaplan {
namespace {

PlanningProblem openField(Vec2 robot, Vec2 goal) {
  PlanningProblem pr;
  pr.robot = robot;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.sensor_range = 15.0;  // S = 31, one cell per step
  pr.bounds = {{0, 0}, {100, 100}};
  pr.goal.knowledge = GoalKnowledge::kPosition;
  pr.goal.position = goal;
  return pr;
}

void expectStepContract(const Plan& plan, Vec2 robot, double step) {
  ASSERT_FALSE(plan.path.empty());
  EXPECT_EQ(plan.path.front(), robot);
  for (std::size_t k = 1; k < plan.path.size(); ++k)
    EXPECT_LE(distance(plan.path[k - 1], plan.path[k]), step + 1e-9) << "at " << k;
}

// The cheapest cost to the sink by Bellman-Ford over the whole grid: every cell's
// cost relaxed until nothing changes, then every end cell plus its penalty.
double bruteForceCost(const LocalMap& m, double step_cost) {
  const int s = m.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(static_cast<std::size_t>(s) * s, inf);
  const Cell c0 = m.centre();
  g[static_cast<std::size_t>(c0.y) * s + c0.x] = 0.0;
  const auto goal = m.goalCell();
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < s; ++y) {
      for (int x = 0; x < s; ++x) {
        const double gc = g[static_cast<std::size_t>(y) * s + x];
        if (gc == inf || (goal && Cell{x, y} == *goal)) continue;  // paths stop at the goal cell
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const Cell n{x + dx, y + dy};
            if ((dx == 0 && dy == 0) || !m.inside(n)) continue;
            const double d = dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0;
            const double v = gc + step_cost * d + m.cost(0, n);
            double& gn = g[static_cast<std::size_t>(n.y) * s + n.x];
            if (v < gn - 1e-12) {
              gn = v;
              changed = true;
            }
          }
        }
      }
    }
  }
  double best = inf;
  for (int y = 0; y < s; ++y) {
    for (int x = 0; x < s; ++x) {
      const Cell c{x, y};
      if (m.isBorder(c) || (goal && c == *goal))
        best = std::min(best, g[static_cast<std::size_t>(y) * s + x] + m.endCost(c));
    }
  }
  return best;
}

TEST(Astar, EmptyMapGoesStraightToTheBorder) {
  AstarPlanner astar{CostMapParams{}};
  const PlanningProblem pr = openField({50, 50}, {80, 50});
  Plan plan;
  ASSERT_TRUE(astar.plan(pr, plan));
  // 15 cells east to the border cell (65, 50): 15 x step_cost 1, every cell costs 0,
  // then the border penalty |(65, 50) - (80, 50)| = 15. Any other end cell costs more,
  // e.g. (65, 51): 14 + sqrt 2 + sqrt 226 = 30.45.
  EXPECT_DOUBLE_EQ(plan.cost, 30.0);
  EXPECT_DOUBLE_EQ(astar.localMap()->pathCost(astar.cells()), plan.cost);
  ASSERT_EQ(plan.path.size(), 16u);
  for (std::size_t k = 0; k < plan.path.size(); ++k) {
    EXPECT_DOUBLE_EQ(plan.path[k].x, 50.0 + k);
    EXPECT_DOUBLE_EQ(plan.path[k].y, 50.0);
  }
}

TEST(Astar, GoalOnTheMapEndsOnTheGoal) {
  AstarPlanner astar{CostMapParams{}};
  const PlanningProblem pr = openField({50, 50}, {57, 53});
  Plan plan;
  ASSERT_TRUE(astar.plan(pr, plan));
  // Octile distance to the goal cell: 3 diagonals and 4 straight cells, end cost 0.
  EXPECT_NEAR(plan.cost, 4.0 + 3.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(plan.path.back(), (Vec2{57, 53}));
  expectStepContract(plan, pr.robot, pr.step());
  // Resampled at whole steps: ceil(8.24) = 9 moves.
  EXPECT_EQ(plan.path.size(), 10u);
}

TEST(Astar, MatchesBruteForceAmongObstacles) {
  Rng rng(12345);
  for (int trial = 0; trial < 20; ++trial) {
    PlanningProblem pr = openField({rng.uniform(5, 95), rng.uniform(5, 95)},
                                   {rng.uniform(0, 100), rng.uniform(0, 100)});
    if (trial % 4 == 3) {
      pr.goal.knowledge = GoalKnowledge::kBearing;
      pr.goal.bearing = Vec2{0.6, -0.8};
    }
    std::vector<ObservedObstacle> obs;
    for (int i = 0; i < 12; ++i) {
      obs.push_back({i,
                     pr.robot + Vec2{rng.uniform(-15, 15), rng.uniform(-15, 15)},
                     {rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)},
                     rng.uniform(0.5, 2.5)});
    }
    pr.obstacles = obs;
    AstarPlanner astar{CostMapParams{}};
    Plan plan;
    ASSERT_TRUE(astar.plan(pr, plan));
    const LocalMap& m = *astar.localMap();
    EXPECT_NEAR(plan.cost, bruteForceCost(m, 1.0), 1e-6) << "trial " << trial;
    EXPECT_DOUBLE_EQ(m.pathCost(astar.cells()), plan.cost) << "trial " << trial;
    expectStepContract(plan, pr.robot, pr.step());
    // The cells form an 8-connected path from the centre.
    ASSERT_FALSE(astar.cells().empty());
    EXPECT_EQ(astar.cells().front(), m.centre());
    for (std::size_t k = 1; k < astar.cells().size(); ++k)
      EXPECT_EQ(chebyshev(astar.cells()[k - 1], astar.cells()[k]), 1);
  }
}

TEST(Astar, NoGoalKnowledgeHasNoPath) {
  AstarPlanner astar;
  PlanningProblem pr = openField({50, 50}, {80, 50});
  pr.goal.knowledge = GoalKnowledge::kNone;
  Plan plan;
  EXPECT_FALSE(astar.plan(pr, plan));
  ASSERT_EQ(plan.path.size(), 1u);
  EXPECT_EQ(plan.path[0], pr.robot);
}

TEST(Astar, UsesTheGaMapWithThePaperFitness) {
  AstarPlanner astar;
  PlanningProblem pr = openField({50, 50}, {80, 50});
  Plan plan;
  ASSERT_TRUE(astar.plan(pr, plan));
  EXPECT_EQ(astar.localMap()->layers(), 1);
}

}  // namespace
}  // namespace gaplan
