#pragma once
// A whole task: the world, the robot, the obstacles and the planner to use.

#include <cstdint>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "gaplan/planning/params.hpp"
#include "gaplan/registry/registry.hpp"
#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/sensing.hpp"
#include "gaplan/world/robot.hpp"
#include "gaplan/world/truth.hpp"

namespace gaplan {

struct RobotSpec {
  Vec2 start{5.5, 50.0};
  Vec2 goal{94.5, 50.0};
  double max_speed = 1.0;      // world units per s
  double radius = 0.0;         // world units
  double sensor_range = 15.0;  // world units
  double goal_tolerance = -1;  // world units; < 0: half a step
  GoalKnowledge goal_knowledge = GoalKnowledge::kPosition;
  // The kinematic model (world/robot.hpp): holonomic, today's robot, by default.
  RobotModel model = RobotModel::kHolonomic;
  // rad at the start; NaN: towards the goal.
  double heading = std::numeric_limits<double>::quiet_NaN();
  RobotLimits limits;  // infinite by default: no limit besides max_speed

  // The heading at the start: `heading`, or towards the goal (0 when on it).
  double startHeading() const;
};

struct PlannerSpec {
  std::string name = "ga";
  std::uint64_t seed = 1;
  ParamSet params;
};

struct Scenario {
  // The most steps a run may have (a scenario file's max_steps is in [1, this]).
  static constexpr int kMaxSteps = 10'000'000;

  std::string name;
  World world;
  // The scenario file's "static_map" as written (a map_server YAML, relative to the
  // scenario file), for writing it back; "" when none. The grid it names is in
  // world.statics (with the "static_polygons").
  std::string static_map;
  double time_step = 1.0;  // s per cycle
  int max_steps = 1000;
  RobotSpec robot;
  std::vector<Obstacle> obstacles;
  PlannerSpec planner;
  // The file's "sensing" (world/sensing.hpp); none: exact positions and velocities
  // (pedestrian tracks' velocities are estimated all the same).
  std::optional<SensingSpec> sensing;

  double step() const { return robot.max_speed * time_step; }
  double goalTolerance() const {
    return robot.goal_tolerance >= 0 ? robot.goal_tolerance : 0.5 * step();
  }
};

// The scenario's truth (for planners that know the future); refers to its obstacles.
WorldTruth truthOf(const Scenario& s);

// A planner made for `s` through the registry, with s's planner seed (the oracle
// gets the scenario's truth). `s` must outlive the planner.
MadePlanner makePlanner(std::string_view name, const ParamSet& params, const Scenario& s);
// The scenario's own planner.
inline MadePlanner makePlanner(const Scenario& s) {
  return makePlanner(s.planner.name, s.planner.params, s);
}

}  // namespace gaplan
