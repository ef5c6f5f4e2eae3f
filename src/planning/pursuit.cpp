#include "gaplan/planning/pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gaplan {
namespace {

double exactRate(double d, double dt) {
  double v = d / dt;
  for (int k = 0; k < 8 && v * dt != d; ++k)
    v = std::nextafter(v, v * dt < d ? std::numeric_limits<double>::infinity()
                                     : -std::numeric_limits<double>::infinity());
  return v * dt == d ? v : d / dt;
}

// The largest scale s in [0, 1] with s x within [lo, hi]; -1 when none.
double largestScale(double x, double lo, double hi) {
  if (x == 0.0) return lo <= 0.0 && 0.0 <= hi ? 1.0 : -1.0;
  double a = lo / x, b = hi / x;
  if (a > b) std::swap(a, b);
  a = std::max(a, 0.0);
  b = std::min(b, 1.0);
  return a <= b ? b : -1.0;
}

VelocityCommand trackUnicycle(const PlanningProblem& pr, std::span<const Vec2> path,
                              const PursuitParams& params) {
  const Vec2 p = pr.robot;
  const double dt = pr.time_step, step = pr.step();
  // The plan's speed this cycle, and the lookahead point (the first point at least
  // `lookahead` steps away, else the last one that moves at all).
  const double speed =
      path.size() > 1 && isFinite(path[1]) ? std::min(distance(path[1], p), step) / dt : 0.0;
  const double look = params.lookahead * step;
  Vec2 target = p;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!isFinite(path[i])) break;
    if (!(path[i] == p)) target = path[i];
    if (distance(path[i], p) >= look) break;
  }
  const Steering s{RobotModel::kUnicycle, pr.max_speed, pr.limits, dt, params.rotate_angle};
  return steerTowards(s, {p, pr.heading}, pr.velocity, target, speed);
}

}  // namespace

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

VelocityCommand steerTowards(const Steering& s, const RobotPose& pose, const VelocityCommand& was,
                             Vec2 target, double speed) {
  const double dt = s.dt;
  const RobotLimits& l = s.limits;
  VelocityCommand want;
  const Vec2 d = target - pose.position;
  const double dist = norm(d);
  if (s.model == RobotModel::kHolonomic) {
    // Straight at the target, no further than it in one cycle.
    if (dist > 0.0) want.velocity = d * (std::min(speed, dist / dt) / dist);
    return clampCommand(RobotModel::kHolonomic, s.max_speed, l, was, want, dt);
  }
  if (dist > 0.0) {
    const double alpha = wrapAngle(std::atan2(d.y, d.x) - pose.heading);
    if (speed == 0.0 || std::abs(alpha) > s.rotate_angle) {
      want.w = alpha / dt;  // turn on the spot towards it
    } else {
      want.v = speed;
      want.w = speed * 2.0 * std::sin(alpha) / dist;  // pure pursuit: the arc through the target
    }
  }
  // Along the arc (same curvature) to the limits, then to what one cycle can reach.
  double k = largestScale(want.v, -s.max_speed, s.max_speed);
  k = std::min(k, largestScale(want.w, -l.max_angular_speed, l.max_angular_speed));
  k = std::min(k, largestScale(want.v, was.v - l.max_accel * dt, was.v + l.max_accel * dt));
  k = std::min(
      k, largestScale(want.w, was.w - l.max_angular_accel * dt, was.w + l.max_angular_accel * dt));
  if (k >= 0.0) {
    want.v *= k;
    want.w *= k;
  }
  return clampCommand(RobotModel::kUnicycle, s.max_speed, l, was, want, dt);
}

Vec2 stepTowards(Vec2 robot, std::span<const Vec2> path, double step) {
  Vec2 target = path.size() > 1 ? path[1] : robot;
  if (!isFinite(target)) target = robot;
  Vec2 d = target - robot;
  const double len = norm(d);
  if (len > step) d = d * (step / len);
  return d;
}

Vec2 velocityFor(Vec2 d, double dt) { return {exactRate(d.x, dt), exactRate(d.y, dt)}; }

VelocityCommand trackPath(const PlanningProblem& pr, std::span<const Vec2> path,
                          const PursuitParams& params) {
  if (pr.model == RobotModel::kUnicycle) return trackUnicycle(pr, path, params);
  VelocityCommand want;
  want.velocity = velocityFor(stepTowards(pr.robot, path, pr.step()), pr.time_step);
  if (!std::isfinite(pr.limits.max_accel)) return want;
  return clampCommand(RobotModel::kHolonomic, pr.max_speed, pr.limits, pr.velocity, want,
                      pr.time_step);
}

}  // namespace gaplan
