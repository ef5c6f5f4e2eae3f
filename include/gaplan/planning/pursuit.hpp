#pragma once
// The shared path tracker (pure pursuit): turns a plan's path (where the robot means to be after
// each cycle) into the velocity command of the next cycle, within the robot's limits
// (world/robot.hpp). ga, vo, astar, straight and the oracle plan paths and drive them
// with it; dwa chooses its command itself.
//
// Holonomic: the velocity that reaches path[1] in one cycle (at most one step), so a
// robot without acceleration limit moves exactly as it always has. Unicycle:
// regulated pure pursuit. The speed is the plan's own (the distance to path[1] over
// a cycle: a wait plans 0), the curvature the arc's through a lookahead point on the
// path; a heading error past `rotate_angle` turns on the spot first, and a wait turns
// towards where the path goes next. The (v, w) pair is then shortened along its arc
// (same curvature) to the speed, turn-rate and acceleration limits; when no point of
// that arc is reachable within one cycle, each part is clamped on its own.

#include <span>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {

struct PursuitParams {
  // Distance of the lookahead point along the path, steps (max_speed x time_step), > 0:
  // longer cuts corners and smooths the turns, shorter follows the path closer (and
  // turns more sharply). Run time unchanged (BENCHMARKS.md, "Where the defaults come
  // from").
  double lookahead = 2.0;
  // Heading error, rad, in (0, pi], beyond which a unicycle turns on the spot instead of
  // driving an arc: smaller turns on the spot more often and swings wide less.
  double rotate_angle = 0.7853981633974483;
};

// How a command is steered towards a point: the robot and one cycle.
struct Steering {
  RobotModel model = RobotModel::kHolonomic;
  double max_speed = 1.0;  // units/s, > 0
  RobotLimits limits;
  double dt = 1.0;                                     // s, > 0
  double rotate_angle = PursuitParams{}.rotate_angle;  // rad: past it a unicycle turns on the spot
};

// The command of one cycle from `pose` (having driven `was`) towards `target` at
// `speed` (units/s, >= 0), within the limits: holonomic, straight at it and no further
// than it; unicycle, the pure-pursuit arc through it, or a turn on the spot towards it
// when it lies more than rotate_angle off the heading or the speed is 0, shortened
// along its arc to the limits (each part clamped on its own when no point of the arc
// is reachable). The tracker and the GA's rollouts steer with it.
VelocityCommand steerTowards(const Steering& s, const RobotPose& pose, const VelocityCommand& was,
                             Vec2 target, double speed);

// The command for the next cycle (allocates nothing; reads path[0..] only as far as
// the lookahead point).
VelocityCommand trackPath(const PlanningProblem& pr, std::span<const Vec2> path,
                          const PursuitParams& params = {});

// The holonomic move of one cycle towards path[1], at most `step` long (none when the
// path has no finite path[1]): the move before velocity commands.
Vec2 stepTowards(Vec2 robot, std::span<const Vec2> path, double step);

// The velocity v with v * dt == d exactly in each coordinate when one is within a few
// units in the last place of d / dt (the holonomic command for a displacement d).
Vec2 velocityFor(Vec2 d, double dt);

// An angle in (-pi, pi].
double wrapAngle(double a);

}  // namespace gaplan
