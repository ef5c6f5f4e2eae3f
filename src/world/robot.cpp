#include "gaplan/world/robot.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan {
namespace {

double finiteOr0(double v) { return std::isfinite(v) ? v : 0.0; }

// x within [lo, hi] of the limit and within `step` of `from` (from is inside the limit).
double clampChange(double x, double from, double step, double limit) {
  const double lo = std::max(-limit, from - step), hi = std::min(limit, from + step);
  return lo <= hi ? std::clamp(x, lo, hi) : std::clamp(from, -limit, limit);
}

}  // namespace

VelocityCommand clampCommand(RobotModel model, double max_speed, const RobotLimits& limits,
                             const VelocityCommand& previous, const VelocityCommand& wanted,
                             double dt) {
  VelocityCommand c;
  if (model == RobotModel::kHolonomic) {
    Vec2 v{finiteOr0(wanted.velocity.x), finiteOr0(wanted.velocity.y)};
    if (std::isfinite(limits.max_accel)) {
      const Vec2 dv = v - previous.velocity;
      const double n = norm(dv), most = limits.max_accel * dt;
      if (n > most) v = previous.velocity + dv * (most / n);
    }
    // A speed within rounding of the limit is left as it is: the tracker's velocity
    // for a full step is exactly the displacement of one (tracker.hpp), so today's
    // moves repeat bit for bit.
    const double speed = norm(v);
    if (speed > max_speed * (1.0 + 1e-12)) v = v * (max_speed / speed);
    c.velocity = v;
    return c;
  }
  c.v = clampChange(finiteOr0(wanted.v), previous.v, limits.max_accel * dt, max_speed);
  c.w = clampChange(finiteOr0(wanted.w), previous.w, limits.max_angular_accel * dt,
                    limits.max_angular_speed);
  return c;
}

RobotPose poseAfter(RobotModel model, const RobotPose& start, const VelocityCommand& c, double s) {
  RobotPose p = start;
  if (model == RobotModel::kHolonomic) {
    p.position = start.position + c.velocity * s;
    if (!(c.velocity == Vec2{})) p.heading = std::atan2(c.velocity.y, c.velocity.x);
    return p;
  }
  const double h0 = start.heading, turn = c.w * s;
  p.heading = h0 + turn;
  if (std::abs(turn) < 1e-9) {
    // The arc's series to second order in the turn (the closed form loses digits).
    const double d = c.v * s;
    p.position = start.position + Vec2{std::cos(h0) - 0.5 * turn * std::sin(h0),
                                       std::sin(h0) + 0.5 * turn * std::cos(h0)} *
                                      d;
    return p;
  }
  const double r = c.v / c.w;
  p.position = start.position +
               Vec2{std::sin(p.heading) - std::sin(h0), std::cos(h0) - std::cos(p.heading)} * r;
  return p;
}

int chordsFor(RobotModel model, const VelocityCommand& c, double dt, double tolerance) {
  if (model == RobotModel::kHolonomic || c.w == 0.0 || c.v == 0.0) return 1;
  // chordError(c, dt / n) <= tolerance: n >= dt sqrt(|v w| / (8 tolerance)).
  const double n =
      tolerance > 0 ? std::ceil(dt * std::sqrt(std::abs(c.v * c.w) / (8.0 * tolerance))) : 4096.0;
  return static_cast<int>(std::clamp(n, 1.0, 4096.0));
}

void sweepOf(RobotModel model, const RobotPose& start, const VelocityCommand& c, double dt,
             double tolerance, RobotSweep& out) {
  const int n = chordsFor(model, c, dt, tolerance);
  out.points.clear();
  out.points.push_back(start.position);
  for (int i = 1; i <= n; ++i)
    out.points.push_back(poseAfter(model, start, c, i == n ? dt : dt * i / n).position);
  out.inflate = n == 1 && (model == RobotModel::kHolonomic || c.w == 0.0 || c.v == 0.0)
                    ? 0.0
                    : chordError(c, dt / n);
}

}  // namespace gaplan
