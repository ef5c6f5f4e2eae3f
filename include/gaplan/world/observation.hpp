#pragma once
// What a planner is given at each cycle: the robot, what it knows of the goal,
// and the obstacles its sensor sees now (present position and velocity only).

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/robot.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

// The covariance of an estimate's [position, velocity] on one axis; the other axis has
// the same and the two do not correlate (world/tracker.hpp says why).
struct AxisCovariance {
  double pp = 0.0;  // position variance, units^2
  double pv = 0.0;  // position-velocity covariance, units^2 / s
  double vv = 0.0;  // velocity variance, units^2 / s^2
};

// The standard deviation, on one axis, of a position predicted `ahead` seconds on
// from an estimate with covariance c (no process noise added): sqrt(pp + 2 pv a + vv a^2).
inline double predictedSigma(const AxisCovariance& c, double ahead) {
  const double var = c.pp + 2.0 * c.pv * ahead + c.vv * ahead * ahead;
  return var > 0.0 ? std::sqrt(var) : 0.0;
}

struct ObservedObstacle {
  std::int64_t id = 0;
  Vec2 position;  // at the planning time (a late detection predicted to it)
  Vec2 velocity;  // the true velocity (exact or "given" sensing) or the tracker's estimate
  double radius = 0.0;
  // The uncertainty of position and velocity: zero with exact sensing, the position
  // noise with "given" velocities, the tracker's covariance when estimated
  // (sensing, world/sensing.hpp; pedestrian tracks always).
  AxisCovariance covariance{};

  // Known exactly: no uncertainty at all (exact sensing).
  bool exact() const {
    return covariance.pp == 0.0 && covariance.pv == 0.0 && covariance.vv == 0.0;
  }
};

enum class GoalKnowledge {
  kPosition,  // the planner knows where the goal is
  kBearing,   // only the direction towards it, never the distance
  kNone,      // nothing until it comes within sensor range
};

struct GoalInfo {
  // What the planner is told this cycle (kNone turns into kPosition once the goal is seen).
  GoalKnowledge knowledge = GoalKnowledge::kPosition;
  Vec2 position;  // valid for kPosition
  // The goal counts as reached within this distance of `position` (world units, >= 0;
  // 0: only at the position itself), as the simulator judges arrival.
  double tolerance = 0.0;
  Vec2 bearing;  // unit vector, valid for kBearing
};

struct PlanningProblem {
  double time = 0.0;         // s since the start of the run
  Vec2 robot;                // robot centre, world units
  double robot_radius = 0;   // >= 0
  double max_speed = 1.0;    // world units per s, > 0
  double time_step = 1.0;    // s per plan-and-move cycle, > 0
  double sensor_range = 15;  // world units, > 0
  Bounds bounds;             // the robot may not leave them
  GoalInfo goal;
  std::span<const ObservedObstacle> obstacles;
  // The static map, known beforehand (as a robot's map is); null when there is none.
  const StaticMap* statics = nullptr;
  // Points a range sensor returned that are not on the static map and not on anything
  // tracked as moving (laser sensing, world/laser_perception.hpp): lethal as the static
  // map is, each a solid of no size. Empty with every other sensing.
  std::span<const Vec2> static_points;
  // The robot's model and limits (world/robot.hpp), its heading (rad) and the velocity
  // it drove over the last cycle (at rest at the start): a plan's command is clamped
  // to what is reachable from it.
  RobotModel model = RobotModel::kHolonomic;
  RobotLimits limits;
  double heading = 0.0;
  VelocityCommand velocity;

  double step() const { return max_speed * time_step; }  // the longest move of one cycle
  bool hasStatics() const { return statics && !statics->empty(); }
  // A robot that can step any way at once (holonomic, no acceleration limit): its plan's
  // next point is its move. Any other is driven by its velocity command.
  bool stepsAnyWay() const {
    return model == RobotModel::kHolonomic && !std::isfinite(limits.max_accel);
  }
};

// Where to head for with what the planner is told: the unit direction and the
// distance (infinite when only the bearing is known). Nothing when the goal is unknown.
struct GoalHeading {
  Vec2 dir;
  double distance = 0.0;
};
inline std::optional<GoalHeading> goalHeading(const PlanningProblem& pr) {
  if (pr.goal.knowledge == GoalKnowledge::kBearing)
    return GoalHeading{pr.goal.bearing, std::numeric_limits<double>::infinity()};
  if (pr.goal.knowledge != GoalKnowledge::kPosition) return std::nullopt;
  const Vec2 d = pr.goal.position - pr.robot;
  const double dist = norm(d);
  return GoalHeading{dist > 0 ? d / dist : Vec2{}, dist};
}

}  // namespace gaplan
