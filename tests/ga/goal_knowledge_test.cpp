// Goal knowledge "bearing" and "none": the border penalties the GA plans with, and
// whole runs on an empty 100 x 100 world (fixed seeds, so a failure replays).

#include <gtest/gtest.h>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

PlanningProblem emptyProblem(Vec2 robot, GoalKnowledge k) {
  PlanningProblem pr;
  pr.robot = robot;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.sensor_range = 15.0;  // map S = 31, half 15
  pr.bounds = {{0.0, 0.0}, {100.0, 100.0}};
  pr.goal.knowledge = k;
  pr.goal.bearing = {1.0, 0.0};
  return pr;
}

TEST(GoalKnowledge, BearingBestEndLiesOnTheBearing) {
  GaPlanner ga;
  Plan plan;
  ga.plan(emptyProblem({50.0, 50.0}, GoalKnowledge::kBearing), plan);
  const LocalMap& m = *ga.localMap();
  // Straight ahead, (30, 15): 15 - 30 + |(15,0) - (30,0)| = 0. Same side, 2 cells off:
  // 15 - 30 + sqrt(15^2 + 2^2) = 0.133. Behind, (0, 15): 15 - 30 + 45 = 30.
  EXPECT_EQ(m.bestEnd(), (Cell{30, 15}));
  EXPECT_NEAR(m.endCost({30, 15}), 0.0, 1e-4);
  EXPECT_NEAR(m.endCost({30, 17}), 0.1327, 1e-3);
  EXPECT_NEAR(m.endCost({0, 15}), 30.0, 1e-4);
}

TEST(GoalKnowledge, NoneEndCostsFavourUnseenArea) {
  GaPlanner ga;
  ga.reset(7);
  Plan plan;
  // Drive the planner along y = 50 from x = 5 to x = 20: the sensor has covered
  // x <= 35, and the heading is +x.
  for (double x = 5.0; x <= 20.0; x += 1.0)
    ga.plan(emptyProblem({x, 50.0}, GoalKnowledge::kNone), plan);
  const ExplorationMemory& e = ga.exploration();
  EXPECT_TRUE(e.seen({5.0, 50.0}));
  EXPECT_TRUE(e.seen({20.0, 60.0}));
  EXPECT_FALSE(e.seen({90.0, 50.0}));
  const LocalMap& m = *ga.localMap();
  // The left border (x = 5) faces seen ground, the right one (x = 35) unseen ground.
  EXPECT_GT(m.endCost({0, 15}), m.endCost({30, 15}) + 20.0);
  const Cell b = m.bestEnd();
  EXPECT_EQ(b.x, 30);  // the best end lies on the right border
  ga.reset(7);
  EXPECT_FALSE(ga.exploration().seen({5.0, 50.0}));  // reset forgets the run
}

TEST(GoalKnowledge, NoneAvoidsLeavingTheWorld) {
  GaPlanner ga;
  Plan plan;
  // In the world's lower-left corner nothing is seen except around the robot; every
  // border cell outside the world carries the wall cost, so the best end is inside.
  ga.plan(emptyProblem({3.0, 3.0}, GoalKnowledge::kNone), plan);
  const LocalMap& m = *ga.localMap();
  const Vec2 w = m.toWorld(m.bestEnd());
  EXPECT_GE(w.x, 0.0);
  EXPECT_GE(w.y, 0.0);
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_TRUE((Bounds{{0.0, 0.0}, {100.0, 100.0}}).contains(plan.path[1]));
}

Scenario emptyWorld(GoalKnowledge k) {
  Scenario s = table1Scenario(0, 1, 0);  // 100 x 100, (5.5, 50) -> (94.5, 50): 89 steps
  s.robot.goal_knowledge = k;
  s.max_steps = 2500;
  return s;
}

TEST(GoalKnowledge, BearingOnAnEmptyWorldTakesTheStraightLine) {
  GaPlanner ga;
  const RunResult r = simulate(emptyWorld(GoalKnowledge::kBearing), ga);
  ASSERT_TRUE(r.reached);
  // 89 steps of length 1. Slack of 1 step: the smoothed path follows cell centres,
  // which a rounding of the bearing may put half a cell to the side (measured: 89).
  EXPECT_LE(r.steps, 90);
  EXPECT_EQ(r.collisions, 0);
}

TEST(GoalKnowledge, NoneOnAnEmptyWorldFindsTheGoal) {
  GaPlanner ga;
  const RunResult r = simulate(emptyWorld(GoalKnowledge::kNone), ga);
  EXPECT_TRUE(r.reached);
  RecordProperty("steps", r.steps);
  // A frontier search of a 100 x 100 world seen 15 around: well below max_steps (2500).
  // Measured: 154 steps (267 before crossover made new paths); the bound is about 3x that.
  EXPECT_LE(r.steps, 500);
}

}  // namespace
}  // namespace gaplan
