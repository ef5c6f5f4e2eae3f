#include "gaplan/planning/problem_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace gaplan {
namespace {

using L = ProblemLimits;

// "" when lo < v <= hi (lo_open) or lo <= v <= hi, else the message for `field`.
std::string checkNumber(const std::string& field, double v, double lo, double hi, bool lo_open) {
  if (!std::isfinite(v)) return fmt::format("{}: must be finite (got {})", field, v);
  if (v < lo || v > hi || (lo_open && v == lo))
    return fmt::format("{}: must be {} {} and <= {} (got {})", field, lo_open ? ">" : ">=", lo, hi,
                       v);
  return {};
}

std::string checkPoint(const std::string& field, Vec2 p) {
  if (!isFinite(p)) return fmt::format("{}: must be finite (got [{}, {}])", field, p.x, p.y);
  if (std::abs(p.x) > L::kMaxCoordinate || std::abs(p.y) > L::kMaxCoordinate)
    return fmt::format("{}: |x| and |y| must be <= {} (got [{}, {}])", field, L::kMaxCoordinate,
                       p.x, p.y);
  return {};
}

// The robot's own numbers: where it is, its size, its speed and its sensor.
std::string checkRobotBody(const PlanningProblem& pr) {
  std::string e;
  if (!(e = checkPoint("robot", pr.robot)).empty()) return e;
  if (!(e = checkNumber("robot_radius", pr.robot_radius, 0.0, L::kMaxCoordinate, false)).empty())
    return e;
  if (!(e = checkNumber("max_speed", pr.max_speed, 0.0, L::kMaxSpeed, true)).empty()) return e;
  return checkNumber("sensor_range", pr.sensor_range, 0.0, L::kMaxCoordinate, true);
}

// The cycle's numbers, and the step they make with the robot's speed: the local map's
// size and the coordinates' precision both scale with it.
std::string checkCycle(const PlanningProblem& pr) {
  std::string e;
  if (!(e = checkNumber("time", pr.time, 0.0, L::kMaxTime, false)).empty()) return e;
  if (!(e = checkNumber("time_step", pr.time_step, 0.0, L::kMaxTimeStep, true)).empty()) return e;
  const double step = pr.step();
  const double half_cells = pr.sensor_range / step;
  if (!(half_cells <= L::kMaxMapHalfCells))
    return fmt::format(
        "sensor_range: sensor_range / (max_speed x time_step) is {:.3g}; at most {} (the local "
        "map would be too large)",
        half_cells, L::kMaxMapHalfCells);
  const double scale = std::max({1.0, std::abs(pr.robot.x), std::abs(pr.robot.y)});
  if (!(step >= L::kMinStepFraction * scale))
    return fmt::format(
        "max_speed: max_speed x time_step is {:.3g}; at least {:.3g} for a robot at [{}, {}] "
        "(smaller steps fall under the precision of its coordinates)",
        step, L::kMinStepFraction * scale, pr.robot.x, pr.robot.y);
  return {};
}

std::string checkBounds(const PlanningProblem& pr) {
  std::string e;
  if (!(e = checkPoint("bounds.min", pr.bounds.min)).empty()) return e;
  if (!(e = checkPoint("bounds.max", pr.bounds.max)).empty()) return e;
  if (!(pr.bounds.min.x < pr.bounds.max.x) || !(pr.bounds.min.y < pr.bounds.max.y))
    return fmt::format("bounds: min must be below max on both axes (got [{}, {}] to [{}, {}])",
                       pr.bounds.min.x, pr.bounds.min.y, pr.bounds.max.x, pr.bounds.max.y);
  if (!pr.bounds.contains(pr.robot))
    return fmt::format("robot: must be inside the bounds (got [{}, {}])", pr.robot.x, pr.robot.y);
  return {};
}

// The goal as far as it is known (a position, a bearing, or nothing).
std::string checkGoal(const PlanningProblem& pr) {
  switch (pr.goal.knowledge) {
    case GoalKnowledge::kPosition: {
      std::string e = checkPoint("goal.position", pr.goal.position);
      if (!e.empty()) return e;
      if (!pr.bounds.contains(pr.goal.position))
        return fmt::format("goal.position: must be inside the bounds (got [{}, {}])",
                           pr.goal.position.x, pr.goal.position.y);
      return {};
    }
    case GoalKnowledge::kBearing:
      if (!isFinite(pr.goal.bearing) || !(std::abs(norm(pr.goal.bearing) - 1.0) <= 1e-6))
        return fmt::format("goal.bearing: must be a finite unit vector (got [{}, {}])",
                           pr.goal.bearing.x, pr.goal.bearing.y);
      return {};
    case GoalKnowledge::kNone:
      return {};
    default:
      return "goal.knowledge: must be position, bearing or none";
  }
}

// How close counts as arrived: the robot's own (a scenario's goal_tolerance).
std::string checkGoalTolerance(const PlanningProblem& pr) {
  if (!(pr.goal.tolerance >= 0.0) || !std::isfinite(pr.goal.tolerance))
    return fmt::format("goal.tolerance: must be finite and >= 0 (got {})", pr.goal.tolerance);
  return {};
}

// The robot model (world/robot.hpp): a finite heading and velocity, limits > 0
// (infinity: none).
std::string checkRobotModel(const PlanningProblem& pr) {
  if (pr.model != RobotModel::kHolonomic && pr.model != RobotModel::kUnicycle)
    return "model: must be holonomic or unicycle";
  std::string e = checkNumber("heading", pr.heading, -1e3, 1e3, false);
  if (!e.empty()) return e;
  if (!isFinite(pr.velocity.velocity) || !std::isfinite(pr.velocity.v) ||
      !std::isfinite(pr.velocity.w))
    return "velocity: must be finite";
  for (const auto& [name, value] :
       {std::pair{"limits.max_angular_speed", pr.limits.max_angular_speed},
        std::pair{"limits.max_accel", pr.limits.max_accel},
        std::pair{"limits.max_angular_accel", pr.limits.max_angular_accel}})
    if (!(value > 0)) return fmt::format("{}: must be > 0 (got {})", name, value);
  return {};
}

// The first bad field of obstacle i (one that failed the quick test).
std::string obstacleError(const ObservedObstacle& o, std::size_t i) {
  const std::string at = fmt::format("obstacles[{}]", i);
  std::string e = checkPoint(at + ".position", o.position);
  if (!e.empty()) return e;
  if (!isFinite(o.velocity) || !(norm(o.velocity) <= L::kMaxSpeed))
    return fmt::format("{}.velocity: must be finite with a speed <= {} (got [{}, {}])", at,
                       L::kMaxSpeed, o.velocity.x, o.velocity.y);
  if (!(e = checkNumber(at + ".radius", o.radius, 0.0, L::kMaxCoordinate, true)).empty()) return e;
  const AxisCovariance& c = o.covariance;
  return fmt::format("{}.covariance: must be finite with variances >= 0 (got pp {}, pv {}, vv {})",
                     at, c.pp, c.pv, c.vv);
}

std::string checkObstacles(const PlanningProblem& pr) {
  if (pr.obstacles.size() > L::kMaxObstacles)
    return fmt::format("obstacles: {} of them, more than the limit {}", pr.obstacles.size(),
                       L::kMaxObstacles);
  for (std::size_t i = 0; i < pr.obstacles.size(); ++i) {
    const ObservedObstacle& o = pr.obstacles[i];
    // The quick test first, so a valid list of millions builds no names.
    const bool ok = isFinite(o.position) && std::abs(o.position.x) <= L::kMaxCoordinate &&
                    std::abs(o.position.y) <= L::kMaxCoordinate && isFinite(o.velocity) &&
                    norm(o.velocity) <= L::kMaxSpeed && o.radius > 0 &&
                    o.radius <= L::kMaxCoordinate && o.covariance.pp >= 0 && o.covariance.vv >= 0 &&
                    std::isfinite(o.covariance.pp) && std::isfinite(o.covariance.pv) &&
                    std::isfinite(o.covariance.vv);
    if (!ok) return obstacleError(o, i);
  }
  return {};
}

}  // namespace

std::string validateProblem(const PlanningProblem& pr) {
  // In this order: a message names the first bad field as a reader of the struct meets it.
  for (auto* check : {checkRobotBody, checkCycle, checkBounds, checkGoalTolerance, checkGoal,
                      checkRobotModel, checkObstacles})
    if (std::string e = check(pr); !e.empty()) return e;
  return {};
}

std::string validateRobot(const PlanningProblem& pr) {
  for (auto* check : {checkRobotBody, checkGoalTolerance, checkRobotModel})
    if (std::string e = check(pr); !e.empty()) return e;
  return {};
}

}  // namespace gaplan
