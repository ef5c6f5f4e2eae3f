#pragma once
// The planning problem the baseline tests start from: a 1-step robot in a 100 x 100
// world heading for a known goal.

#include "gaplan/world/observation.hpp"

namespace gaplan::testing {

inline PlanningProblem crossing(Vec2 robot, Vec2 goal) {
  PlanningProblem pr;
  pr.robot = robot;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.bounds = {{0, 0}, {100, 100}};
  pr.goal.knowledge = GoalKnowledge::kPosition;
  pr.goal.position = goal;
  return pr;
}

}  // namespace gaplan::testing
