#pragma once
// The robot's kinematic model, its limits and the velocity command that drives it:
// a holonomic disc (any velocity, today's robot) or a unicycle (differential drive:
// an arc at constant forward speed v and turn rate w over each step). The simulator
// executes commands with these functions and the planners' tracker aims within them,
// so both judge a command the same way.

#include <limits>
#include <vector>

#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

enum class RobotModel { kHolonomic, kUnicycle };

// Limits besides max_speed (which the planning problem has always had). Infinity:
// no limit (the default: today's robot changes velocity at will).
struct RobotLimits {
  double max_angular_speed = std::numeric_limits<double>::infinity();  // rad/s, |w|; unicycle
  double max_accel = std::numeric_limits<double>::infinity();  // units/s^2, |dv|/dt; both models
  double max_angular_accel = std::numeric_limits<double>::infinity();  // rad/s^2, |dw|/dt; unicycle
};

// What a planner asks the robot to do over the next cycle, held constant over it.
struct VelocityCommand {
  Vec2 velocity;   // holonomic: (vx, vy), world frame, units/s
  double v = 0.0;  // unicycle: forward speed along the heading, units/s
  double w = 0.0;  // unicycle: turn rate, rad/s, counter-clockwise
};

struct RobotPose {
  Vec2 position;
  double heading = 0.0;  // rad
};

// The command the robot executes: `wanted` clamped to the limits, from the velocity
// it had over the last cycle (`previous`; at rest at the start). Holonomic: the
// change of velocity is cut to max_accel dt (keeping its direction), then the speed
// to max_speed (a projection onto the disc, so the change stays within its limit).
// Unicycle: v within [-max_speed, max_speed] and previous.v +- max_accel dt, w within
// [-max_angular_speed, max_angular_speed] and previous.w +- max_angular_accel dt.
// Non-finite parts of `wanted` read as 0.
VelocityCommand clampCommand(RobotModel model, double max_speed, const RobotLimits& limits,
                             const VelocityCommand& previous, const VelocityCommand& wanted,
                             double dt);

// Where the command takes the robot after time s, in closed form: holonomic, a
// straight line (the heading turns to the direction of travel when it moves);
// unicycle, the arc x' = v cos(h), y' = v sin(h), h' = w.
RobotPose poseAfter(RobotModel model, const RobotPose& start, const VelocityCommand& c, double s);

// The deviation of the unicycle's arc over a time piece ds from its chord (the
// sagitta's bound |v| |w| ds^2 / 8: the chord interpolates a curve of acceleration
// |v w| in time, whose error is at most that).
inline double chordError(const VelocityCommand& c, double ds) {
  const double e = c.v * c.w * ds * ds / 8.0;
  return e < 0 ? -e : e;
}

// How many equal-time chords follow the arc of `c` over dt within `tolerance`
// (>= 1; 1 for a holonomic robot or a straight unicycle move; at most 4096).
int chordsFor(RobotModel model, const VelocityCommand& c, double dt, double tolerance);

// The robot's sweep over one step: `points` at equal times from the step's start to
// its end (two points for a straight move); the robot stays within `inflate` of the
// polyline's position at each time (0 when the move is straight).
struct RobotSweep {
  std::vector<Vec2> points;
  double inflate = 0.0;
};

// How closely the simulator's chords follow a unicycle's arc, in steps (max_speed x
// time_step): contacts within it of touching count (world/contact.hpp); 12 chords a step
// at table1's limits (1 rad/s at 1 unit/s), a sweep test each per obstacle in range. A
// planner that sweeps its drives the same way lands where the simulator puts the robot.
inline constexpr double kSweepTolerance = 1e-3;

// Fills `out` with the sweep of `c` from `start` over dt, within `tolerance`: the
// chords' ends on the arc (allocates nothing once out.points has grown).
void sweepOf(RobotModel model, const RobotPose& start, const VelocityCommand& c, double dt,
             double tolerance, RobotSweep& out);

}  // namespace gaplan
