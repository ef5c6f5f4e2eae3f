#pragma once
// What a scenario knows that the robot does not: every obstacle's whole motion and
// where the goal is. Only a planner that is told the future (the oracle) sees it.

#include <span>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

struct WorldTruth {
  std::span<const Obstacle> obstacles;  // every obstacle; must outlive whoever keeps this
  World world;
  Vec2 goal;                  // where the goal is, whatever the robot is told
  double goal_tolerance = 0;  // reached within this distance, world units
  int max_steps = 1000;       // the run's length, cycles
};

}  // namespace gaplan
