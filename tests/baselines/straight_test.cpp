#include "gaplan/baselines/straight.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gaplan {
namespace {

PlanningProblem towards(Vec2 goal) {
  PlanningProblem pr;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;  // a step is 1
  pr.sensor_range = 15.0;
  pr.bounds = {{-100, -100}, {100, 100}};
  pr.goal.knowledge = GoalKnowledge::kPosition;
  pr.goal.position = goal;
  return pr;
}

TEST(Straight, StepsAlongTheLineAndEndsOnTheGoal) {
  // The goal 2.5 steps away on +x: whole steps, then the goal itself (not a step past it).
  StraightPlanner p;
  Plan out;
  ASSERT_TRUE(p.plan(towards({2.5, 0.0}), out));
  EXPECT_EQ(out.path, (std::vector<Vec2>{{0, 0}, {1, 0}, {2, 0}, {2.5, 0}}));
}

TEST(Straight, ABearingGoesOneSensorRangeOn) {
  // Only the bearing (+y): 15 steps of 1 to (0, 15), the sensor range.
  PlanningProblem pr = towards({});
  pr.goal.knowledge = GoalKnowledge::kBearing;
  pr.goal.bearing = {0.0, 1.0};
  StraightPlanner p;
  Plan out;
  ASSERT_TRUE(p.plan(pr, out));
  ASSERT_EQ(out.path.size(), 16u);
  for (std::size_t k = 0; k < out.path.size(); ++k)
    EXPECT_EQ(out.path[k], (Vec2{0.0, static_cast<double>(k)})) << k;
}

TEST(Straight, NoGoalNoPlan) {
  PlanningProblem pr = towards({});
  pr.goal.knowledge = GoalKnowledge::kNone;
  StraightPlanner p;
  Plan out;
  EXPECT_FALSE(p.plan(pr, out));
  EXPECT_EQ(out.path, (std::vector<Vec2>{{0, 0}}));
}

}  // namespace
}  // namespace gaplan
