#pragma once
// Moving disc obstacles: constant velocity (reflected by bouncing walls) or a
// recorded track of [t, x, y] points followed by linear interpolation.

#include <cstdint>
#include <optional>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

struct TrackPoint {
  double t = 0.0;
  Vec2 p;
};

struct Obstacle {
  std::int64_t id = 0;
  double radius = 0.0;
  // Constant-velocity motion from `position` at t = 0 (when `track` is empty).
  Vec2 position;
  Vec2 velocity;
  // Recorded motion: exists only between track.front().t and track.back().t.
  std::vector<TrackPoint> track;

  bool tracked() const { return !track.empty(); }
};

struct ObstacleState {
  Vec2 p;
  Vec2 v;  // the true velocity at that instant (one-sided at track points)
};

// Where the obstacle is at time t, or nothing when a track obstacle does not exist then.
std::optional<ObstacleState> stateAt(const Obstacle& o, const World& w, double t);

// The largest speed the obstacle ever has.
double maxSpeed(const Obstacle& o);

// Appends the instants in (t0, t1) where the motion changes direction (wall
// reflections, track points), ascending. Between them the motion is linear.
void appendBreakpoints(const Obstacle& o, const World& w, double t0, double t1,
                       std::vector<double>& out);

// Reflects x into [lo, hi] as a ball bouncing between the walls would be; `dir`
// becomes -1 while it travels backwards. Exposed for tests.
double foldCoordinate(double x, double lo, double hi, int& dir);

}  // namespace gaplan
