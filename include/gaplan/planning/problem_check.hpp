#pragma once
// Checks a PlanningProblem built by a front end (the Python module, a ROS node)
// before any planner sees it: every number finite and inside the same limits a
// scenario file has, so a hostile or broken caller gets one message instead of
// a crash, a hang or memory without end. The simulator builds its problems from
// a checked scenario and does not call this.

#include <cstddef>
#include <string>

#include "gaplan/world/observation.hpp"

namespace gaplan {

// The limits. io's ScenarioLimits holds the same numbers for files (a test
// checks that they agree; planning may not include io).
struct ProblemLimits {
  static constexpr double kMaxCoordinate = 1e9;    // |x|, |y| of every point; radii, sensor_range
  static constexpr double kMaxSpeed = 1e6;         // max_speed and every obstacle's speed
  static constexpr double kMaxTimeStep = 1e6;      // s
  static constexpr double kMaxTime = 1e12;         // s (a file's max_steps x time_step)
  static constexpr double kMaxMapHalfCells = 500;  // sensor_range / (max_speed x time_step)
  static constexpr std::size_t kMaxObstacles = 5'000'000;
  // One step must be at least this fraction of the largest |coordinate| of the
  // robot (and of 1): below it the local map's cells fall under the doubles'
  // precision there.
  static constexpr double kMinStepFraction = 1e-9;
};

// "" when the problem is valid, else "field: what is wrong (got value)", naming
// the first bad field as PlanningProblem spells it ("obstacles[3].radius").
std::string validateProblem(const PlanningProblem& pr);

// The part of validateProblem that is the robot's own and not the cycle's: robot,
// robot_radius, max_speed, sensor_range, goal.tolerance, model, heading, velocity and
// limits (not time, time_step and the step they make, the bounds, the goal's position or
// the obstacles). A front end that keeps a robot between cycles checks it once with this.
std::string validateRobot(const PlanningProblem& pr);

}  // namespace gaplan
