#pragma once
// A whole task: the world, the robot, the obstacles and the planner to use.

#include <cstdint>
#include <string>
#include <vector>

#include "gaplan/planning/params.hpp"
#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

struct RobotSpec {
  Vec2 start{5.5, 50.0};
  Vec2 goal{94.5, 50.0};
  double max_speed = 1.0;     // world units per s
  double radius = 0.0;        // world units
  double sensor_range = 15.0; // world units
  double goal_tolerance = -1; // world units; < 0: half a step
  GoalKnowledge goal_knowledge = GoalKnowledge::kPosition;
};

struct PlannerSpec {
  std::string name = "ga";
  std::uint64_t seed = 1;
  ParamSet params;
};

struct Scenario {
  std::string name;
  World world;
  double time_step = 1.0;  // s per cycle
  int max_steps = 1000;
  RobotSpec robot;
  std::vector<Obstacle> obstacles;
  PlannerSpec planner;

  double step() const { return robot.max_speed * time_step; }
  double goalTolerance() const { return robot.goal_tolerance >= 0 ? robot.goal_tolerance : 0.5 * step(); }
};

}  // namespace gaplan
