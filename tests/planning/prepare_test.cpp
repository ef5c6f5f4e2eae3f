// Planner::prepare: the static field built before the first cycle gives the same cycles
// as a planner that builds it in its first cycle, for every planner.
#include <gtest/gtest.h>

#include <vector>

#include "gaplan/registry/registry.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/clutter.hpp"
#include "gaplan/world/obstacle.hpp"

namespace gaplan {
namespace {

// What the simulator tells a planner at t with exact sensing (sim/simulator.cpp).
PlanningProblem problemAt(const Scenario& s, Vec2 robot, double t,
                          std::vector<ObservedObstacle>& seen) {
  seen.clear();
  for (const Obstacle& o : s.obstacles) {
    const auto st = stateAt(o, s.world, t);
    if (st && distance(st->p, robot) <= s.robot.sensor_range + o.radius)
      seen.push_back({o.id, st->p, st->v, o.radius, {}});
  }
  PlanningProblem pr;
  pr.time = t;
  pr.robot = robot;
  pr.robot_radius = s.robot.radius;
  pr.max_speed = s.robot.max_speed;
  pr.time_step = s.time_step;
  pr.sensor_range = s.robot.sensor_range;
  pr.bounds = s.world.bounds;
  pr.obstacles = seen;
  pr.statics = s.world.statics.get();
  pr.goal.knowledge = GoalKnowledge::kPosition;
  pr.goal.position = s.robot.goal;
  pr.goal.tolerance = s.goalTolerance();
  return pr;
}

TEST(Prepare, EveryPlannersCyclesAreTheSameWithOrWithoutIt) {
  // A clutter corridor (a grid map) with six moving discs, eight cycles.
  const Scenario s = clutterScenario(2, 31337, 3, 6);
  for (const std::string& name : plannerNames()) {
    MadePlanner prepared = makePlanner(name, {}, s), lazy = makePlanner(name, {}, s);
    ASSERT_TRUE(prepared.planner && lazy.planner) << name;
    prepared.planner->reset(s.planner.seed);
    lazy.planner->reset(s.planner.seed);
    std::vector<ObservedObstacle> seen;
    Vec2 robot = s.robot.start;
    prepared.planner->prepare(problemAt(s, robot, 0.0, seen));
    for (int k = 0; k < 8; ++k) {
      const PlanningProblem pr = problemAt(s, robot, k * s.time_step, seen);
      Plan a, b;
      const bool ok_a = prepared.planner->plan(pr, a), ok_b = lazy.planner->plan(pr, b);
      EXPECT_EQ(ok_a, ok_b) << name << ", cycle " << k;
      EXPECT_EQ(a.path, b.path) << name << ", cycle " << k;
      EXPECT_EQ(a.cost, b.cost) << name << ", cycle " << k;
      if (a.path.size() > 1) robot = a.path[1];
    }
  }
}

}  // namespace
}  // namespace gaplan
