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
  VelocityCommand want;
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
  if (!(target == p)) {
    const Vec2 d = target - p;
    const double alpha = wrapAngle(std::atan2(d.y, d.x) - pr.heading);
    if (speed == 0.0 || std::abs(alpha) > params.rotate_angle) {
      want.w = alpha / dt;  // turn on the spot towards it
    } else {
      want.v = speed;
      want.w = speed * 2.0 * std::sin(alpha) / norm(d);  // pure pursuit: the arc through the target
    }
  }
  // Along the arc (same curvature) to the limits, then to what one cycle can reach.
  const RobotLimits& l = pr.limits;
  const VelocityCommand& was = pr.velocity;
  double s = largestScale(want.v, -pr.max_speed, pr.max_speed);
  s = std::min(s, largestScale(want.w, -l.max_angular_speed, l.max_angular_speed));
  s = std::min(s, largestScale(want.v, was.v - l.max_accel * dt, was.v + l.max_accel * dt));
  s = std::min(
      s, largestScale(want.w, was.w - l.max_angular_accel * dt, was.w + l.max_angular_accel * dt));
  if (s >= 0.0) {
    want.v *= s;
    want.w *= s;
  }
  return clampCommand(RobotModel::kUnicycle, pr.max_speed, l, was, want, dt);
}

}  // namespace

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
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
