#include "gaplan/planning/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gaplan/geometry/sweep.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {
namespace {

// The gap between the robot's disc and the static geometry over the straight move
// from -> to, looked at up to `limit`. Static geometry does not move: a robot that
// already touches it or is within `need` of it (a disc pushed it there) is judged by the
// move's second half, or every move, out of it too, would be as bad as staying and it
// would never leave (the first half is where it is now; the second still keeps it from
// passing through a wall thinner than a step).
double staticGap(const PlanningProblem& pr, Vec2 from, Vec2 to, double limit, double need) {
  const double r = pr.robot_radius;
  const double here = pr.statics->distance(from, r + need + 1.0);
  if (here < r + need || (r == 0 && here == 0)) return pr.statics->segmentDistance(0.5 * (from + to), to, limit);
  return pr.statics->segmentDistance(from, to, limit);
}

// Smallest gap to any visible obstacle (grown by `sigmas` of its uncertainty, at most a
// step) over the straight move from -> to during the cycle that starts `t0` seconds
// after the planning time (negative: overlap).
double moveClearance(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double sigmas, double need) {
  double best = std::numeric_limits<double>::infinity();
  const double most = pr.step();
  const double t1 = t0 + pr.time_step;
  for (const auto& o : pr.obstacles) {
    const Vec2 d0 = o.position + o.velocity * t0 - from;
    const Vec2 d1 = o.position + o.velocity * t1 - to;
    const double grow = std::min(most, sigmas * predictedSigma(o.covariance, t1));
    best = std::min(best, sweepMinDistance(d0, d1).distance - o.radius - pr.robot_radius - grow);
  }
  const double r = pr.robot_radius;
  if (r > 0) {
    // The world's boundary (a disc that touches it is in contact: sim/simulator.cpp), a
    // straight wall: the gap is smallest at an end; one already within `need` is judged
    // by the end, as static geometry is (staticGap).
    const double start = pr.bounds.inset(from), end = pr.bounds.inset(to);
    best = std::min(best, (start < r + need ? end : std::min(start, end)) - r);
  }
  if (pr.statics && !pr.statics->empty()) {
    // Looked at only as far as it could matter: a gap beyond the current best cannot lower it.
    const double limit = std::isfinite(best) ? std::max(0.0, best + r) : r + pr.step() + 1.0;
    best = std::min(best, staticGap(pr, from, to, limit, need) - r);
  }
  return best;
}

double stepClearance(const PlanningProblem& pr, Vec2 to, double sigmas, double need) {
  return moveClearance(pr, pr.robot, to, 0.0, sigmas, need);
}

}  // namespace

bool stepIsSafe(const PlanningProblem& pr, Vec2 to, double margin, double sigmas) {
  return stepClearance(pr, to, sigmas, margin * pr.step()) > margin * pr.step();
}

bool moveIsSafe(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double margin, double sigmas) {
  return moveClearance(pr, from, to, t0, sigmas, margin * pr.step()) > margin * pr.step();
}

bool shieldFirstStep(const PlanningProblem& pr, const SafetyParams& params, std::vector<Vec2>& path) {
  if (path.size() < 2 || (pr.obstacles.empty() && !pr.statics && pr.robot_radius <= 0)) return false;
  const Vec2 planned = path[1];
  if (stepIsSafe(pr, planned, params.margin, params.uncertainty_sigmas)) return false;
  const double step = pr.step();
  Vec2 best = pr.robot;
  double best_dist = std::numeric_limits<double>::infinity();
  Vec2 fallback = pr.robot;
  const double need = params.margin * pr.step();
  double fallback_clear = stepClearance(pr, pr.robot, params.uncertainty_sigmas, need);
  auto consider = [&](Vec2 to) {
    if (!pr.bounds.contains(to)) return;
    const double clear = stepClearance(pr, to, params.uncertainty_sigmas, need);
    if (clear > params.margin * step) {
      const double d = distance(to, planned);
      if (d < best_dist) {
        best_dist = d;
        best = to;
      }
    } else if (clear > fallback_clear) {
      fallback_clear = clear;
      fallback = to;
    }
  };
  consider(pr.robot);  // waiting
  for (const double frac : {1.0, 0.5}) {
    for (int h = 0; h < params.headings; ++h) {
      const double a = 2.0 * std::numbers::pi * h / params.headings;
      consider(pr.robot + Vec2{std::cos(a), std::sin(a)} * (step * frac));
    }
  }
  path.resize(2);
  path[1] = std::isfinite(best_dist) ? best : fallback;
  return true;
}

namespace {

// Smallest gap to any visible obstacle (at its observed velocity) and to the static
// geometry over the command's cycle and the stop after it.
double commandClearance(const PlanningProblem& pr, const VelocityCommand& c, double sigmas, double need) {
  constexpr int kPieces = 4;  // chords over the cycle and over the stop
  const double dt = pr.time_step, r = pr.robot_radius;
  const RobotPose start{pr.robot, pr.heading};
  const bool uni = pr.model == RobotModel::kUnicycle;
  const double speed = uni ? std::abs(c.v) : norm(c.velocity);
  const double a = pr.limits.max_accel;
  const double stop = std::isfinite(a) && speed > 0 ? speed / a : 0.0;  // s to rest after the cycle
  const RobotPose end = poseAfter(pr.model, start, c, dt);
  // Where the robot is at time tau in [0, dt + stop].
  auto at = [&](double tau) {
    if (tau <= dt) return poseAfter(pr.model, start, c, tau).position;
    const double u = tau - dt, s = speed * u - 0.5 * a * u * u;  // distance braked so far
    VelocityCommand unit = c;  // the same curvature at unit speed
    if (uni) {
      unit.v = c.v >= 0 ? 1.0 : -1.0;
      unit.w = c.v != 0 ? c.w / std::abs(c.v) : 0.0;
    } else {
      unit.velocity = c.velocity / speed;
    }
    return poseAfter(pr.model, end, unit, s).position;
  };
  double best = std::numeric_limits<double>::infinity();
  const int pieces = stop > 0 ? 2 * kPieces : kPieces;
  Vec2 prev = pr.robot;
  double t_prev = 0.0;
  for (int k = 1; k <= pieces; ++k) {
    const double t = k <= kPieces ? dt * k / kPieces : dt + stop * (k - kPieces) / kPieces;
    const Vec2 p = at(t);
    for (const auto& o : pr.obstacles) {
      const Vec2 d0 = o.position + o.velocity * t_prev - prev, d1 = o.position + o.velocity * t - p;
      // Grown by the uncertainty at the piece's end, as stepClearance grows it.
      const double grow = std::min(pr.step(), sigmas * predictedSigma(o.covariance, t));
      best = std::min(best, sweepMinDistance(d0, d1).distance - o.radius - r - grow);
    }
    if (r > 0) best = std::min(best, pr.bounds.inset(p) - r);
    if (pr.statics && !pr.statics->empty()) {
      const double limit = std::isfinite(best) ? std::max(0.0, best + r) : r + pr.step() + 1.0;
      // The first piece starts where the robot is: staticGap's escape rule.
      const double gap = k == 1 ? staticGap(pr, prev, p, limit, need) : pr.statics->segmentDistance(prev, p, limit);
      best = std::min(best, gap - r);
    }
    prev = p;
    t_prev = t;
  }
  return best;
}

}  // namespace

VelocityCommand shieldCommand(const PlanningProblem& pr, const SafetyParams& params, const VelocityCommand& wanted) {
  const double dt = pr.time_step, need = params.margin * pr.step();
  const RobotLimits& l = pr.limits;
  const VelocityCommand c0 = clampCommand(pr.model, pr.max_speed, l, pr.velocity, wanted, dt);
  if (pr.obstacles.empty() && !pr.statics && pr.robot_radius <= 0) return c0;
  if (commandClearance(pr, c0, params.command_sigmas, need) > need) return c0;
  VelocityCommand best_ok = c0, fallback = c0;
  double best_d = std::numeric_limits<double>::infinity(), fallback_clear = -std::numeric_limits<double>::infinity();
  auto consider = [&](const VelocityCommand& want) {
    const VelocityCommand c = clampCommand(pr.model, pr.max_speed, l, pr.velocity, want, dt);
    const double clear = commandClearance(pr, c, params.command_sigmas, need);
    if (clear > need) {
      // Nearest in the robot's own units: speed over max_speed, turn over the window.
      const double d = pr.model == RobotModel::kUnicycle
                           ? std::hypot((c.v - c0.v) / pr.max_speed, (c.w - c0.w) * dt)
                           : norm(c.velocity - c0.velocity) / pr.max_speed;
      if (d < best_d) {
        best_d = d;
        best_ok = c;
      }
    } else if (clear > fallback_clear) {
      fallback_clear = clear;
      fallback = c;
    }
  };
  if (pr.model == RobotModel::kUnicycle) {
    const double wmax = std::min(l.max_angular_speed, std::numbers::pi / dt);
    const double v_lo = std::max(-pr.max_speed, pr.velocity.v - l.max_accel * dt);
    const double v_hi = std::min(pr.max_speed, pr.velocity.v + l.max_accel * dt);
    const double w_lo = std::max(-wmax, pr.velocity.w - l.max_angular_accel * dt);
    const double w_hi = std::min(wmax, pr.velocity.w + l.max_angular_accel * dt);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 9; ++j) {
        VelocityCommand c;
        c.v = std::max(0.0, v_lo) + (std::max(0.0, v_hi) - std::max(0.0, v_lo)) * i / 4.0;
        c.w = w_lo + (w_hi - w_lo) * j / 8.0;
        consider(c);
      }
  } else {
    consider(VelocityCommand{});
    for (int i = 1; i <= 4; ++i)
      for (int h = 0; h < 16; ++h) {
        const double ang = 2.0 * std::numbers::pi * h / 16;
        VelocityCommand c;
        c.velocity = Vec2{std::cos(ang), std::sin(ang)} * (pr.max_speed * i / 4.0);
        consider(c);
      }
  }
  return std::isfinite(best_d) ? best_ok : fallback;
}

}  // namespace gaplan
