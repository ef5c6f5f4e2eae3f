#pragma once
// Moving disc obstacles: constant velocity (reflected by bouncing walls) or a
// recorded track of [t, x, y] points followed by linear interpolation.

#include <cstdint>
#include <optional>
#include <span>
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
  // Constant-velocity motion among static geometry (bounceOffStatics): the corners of
  // the bounced path from t = 0, linear between them and on at the last velocity after
  // the last. Derived from position and velocity, never written to a file. Empty: the
  // closed form (the world's walls only).
  std::vector<TrackPoint> bounced;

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

// Precomputes, for every constant-velocity moving obstacle of a world with static
// geometry, its path up to t_end bouncing off that geometry (a mirror reflection about
// the normal at the first touch of its disc) and off the world's walls (as the closed
// form does: its centre reflects at the bounds). An obstacle that starts touching
// static geometry, or a world without any, is left to the closed form (bounced
// cleared). The work is bounded whatever the input: at most kMaxBounceWork substeps (a
// fifth of a disc or a grid cell each) and kMaxBounceWork / 100 corners over all
// obstacles, shared equally; an obstacle past its share goes on straight.
inline constexpr double kMaxBounceWork = 2e7;
void bounceOffStatics(std::vector<Obstacle>& obstacles, const World& w, double t_end);

// One disc's bounced path (bounceOffStatics' for each obstacle): of radius `radius` from
// p at velocity v, off the static geometry m and, when given, the walls at `walls`, up to
// t_end, in at most max_steps substeps and max_corners corners (then on straight).
// Appends its corners to `out` (the first at t = 0, at least two); appends nothing when
// the disc does not move or starts touching m. Allocates only when `out` grows.
void bouncePath(Vec2 p, Vec2 v, double radius, const StaticMap& m, const Bounds* walls,
                double t_end, std::size_t max_steps, std::size_t max_corners,
                std::vector<TrackPoint>& out);

// Where a bounced path (at least two corners) is at t: linear between its corners, on at
// the last velocity after them (before the first: along the first).
ObstacleState bouncedAt(std::span<const TrackPoint> corners, double t);

// Reflects x into [lo, hi] as a ball bouncing between the walls would be; `dir`
// becomes -1 while it travels backwards. Exposed for tests.
double foldCoordinate(double x, double lo, double hi, int& dir);

}  // namespace gaplan
