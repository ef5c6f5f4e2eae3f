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

// How much an uncertain obstacle's radius grows `ahead` seconds from now: `sigmas` of
// its predicted position's sigma, at most a step.
double growth(const PlanningProblem& pr, const ObservedObstacle& o, double sigmas, double ahead) {
  return std::min(pr.step(), sigmas * predictedSigma(o.covariance, ahead));
}

// The least distance between the robot and an obstacle over a piece of time [t0, t1]
// (relative position d0 -> d1), less the obstacle's growth, which is small now and
// larger later: a track just born (its velocity unknown) grows fast, and a robot next
// to one must still be able to step away from it, so each instant gets its own growth
// (in two halves, within which it is taken as linear between its ends: the capped
// growth is not linear) rather than the piece's end's at every instant.
double grownGap(const PlanningProblem& pr, const ObservedObstacle& o, Vec2 d0, Vec2 d1, double t0, double t1,
                double sigmas) {
  const double g0 = growth(pr, o, sigmas, t0), g1 = growth(pr, o, sigmas, t1);
  if (g0 == 0.0 && g1 == 0.0) return sweepMinDistance(d0, d1).distance;  // exact sensing
  const double tm = 0.5 * (t0 + t1), gm = growth(pr, o, sigmas, tm);
  const Vec2 dm = 0.5 * (d0 + d1);
  return std::min(sweepMinGap(d0, dm, g0, gm), sweepMinGap(dm, d1, gm, g1));
}

// Smallest gap to any visible obstacle (grown by `sigmas` of its uncertainty, at most a
// step) over the straight move from -> to during the cycle that starts `t0` seconds
// after the planning time (negative: overlap).
double moveClearance(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double sigmas, double need) {
  double best = std::numeric_limits<double>::infinity();
  const double t1 = t0 + pr.time_step;
  for (const auto& o : pr.obstacles) {
    const Vec2 d0 = o.position + o.velocity * t0 - from;
    const Vec2 d1 = o.position + o.velocity * t1 - to;
    best = std::min(best, grownGap(pr, o, d0, d1, t0, t1, sigmas) - o.radius - pr.robot_radius);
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

constexpr int kPieces = 4;  // chords a cycle (and over the stop) in the command's check

// How a rollout of the command check goes on after the command's cycle: a robot that
// cannot stop or turn at once is only safe in a command from which some way of going on
// stays clear (a robot that stops where a disc is coming is not safe, a robot that could
// still turn away is).
enum class Escape {
  kStop,      // brake at the limit along the command's curvature, then stay at rest
  kStraight,  // speed up to max_speed (unicycle: turning to w = 0; holonomic: straight on)
  kLeft,      // unicycle: full speed, full turn rate to the left; holonomic: 90 deg left
  kRight,     // the same to the right
};
constexpr Escape kEscapes[] = {Escape::kStop, Escape::kStraight, Escape::kLeft, Escape::kRight};

// What a rollout saw: the time of its first piece within `need` (infinity when none)
// and its smallest gap.
struct Rollout {
  double touch = std::numeric_limits<double>::infinity();
  double clearance = std::numeric_limits<double>::infinity();
};

// Gap of the robot's piece prev -> p over times [t0, t1] to the visible obstacles (at
// their observed velocities, grown by `sigmas` of their uncertainty, at most a step:
// grownGap), the boundary and the static geometry (the rollout's first piece by staticGap's
// escape rule).
double pieceGap(const PlanningProblem& pr, Vec2 prev, Vec2 p, double t0, double t1, double sigmas, double need,
                bool first) {
  const double r = pr.robot_radius;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : pr.obstacles) {
    const Vec2 d0 = o.position + o.velocity * t0 - prev, d1 = o.position + o.velocity * t1 - p;
    best = std::min(best, grownGap(pr, o, d0, d1, t0, t1, sigmas) - o.radius - r);
  }
  if (r > 0) best = std::min(best, pr.bounds.inset(p) - r);
  if (pr.statics && !pr.statics->empty()) {
    const double limit = std::isfinite(best) ? std::max(0.0, best + r) : r + pr.step() + 1.0;
    const double gap = first ? staticGap(pr, prev, p, limit, need) : pr.statics->segmentDistance(prev, p, limit);
    best = std::min(best, gap - r);
  }
  return best;
}

// The command's cycle and then `escape` for `cycles` more cycles (kStop: at least until
// the robot is at rest), each cycle's command clamped to the limits from the last one
// as the simulator clamps it. Stops at the first piece within `need` when `early`.
Rollout rollout(const PlanningProblem& pr, const VelocityCommand& c, Escape escape, int cycles, double sigmas,
                double need, bool early) {
  const double dt = pr.time_step;
  const bool uni = pr.model == RobotModel::kUnicycle;
  const double speed = uni ? std::abs(c.v) : norm(c.velocity);
  const double a = pr.limits.max_accel;
  Rollout out;
  Vec2 prev = pr.robot;
  double t_prev = 0.0;
  bool first = true;
  auto piece = [&](Vec2 p, double t) {
    const double gap = pieceGap(pr, prev, p, t_prev, t, sigmas, need, first);
    first = false;
    out.clearance = std::min(out.clearance, gap);
    if (gap <= need && !std::isfinite(out.touch)) out.touch = t;
    prev = p;
    t_prev = t;
    return !(early && std::isfinite(out.touch));
  };
  const RobotPose start{pr.robot, pr.heading};
  for (int k = 1; k <= kPieces; ++k)
    if (!piece(poseAfter(pr.model, start, c, dt * k / kPieces).position, dt * k / kPieces)) return out;
  const RobotPose end = poseAfter(pr.model, start, c, dt);
  const double horizon = dt * (1 + cycles);
  if (escape == Escape::kStop) {
    const double stop = std::isfinite(a) && speed > 0 ? speed / a : 0.0;  // s to rest after the cycle
    if (stop > 0) {
      VelocityCommand unit = c;  // the same curvature at unit speed
      if (uni) {
        unit.v = c.v >= 0 ? 1.0 : -1.0;
        unit.w = c.v != 0 ? c.w / std::abs(c.v) : 0.0;
      } else {
        unit.velocity = c.velocity / speed;
      }
      for (int k = 1; k <= kPieces; ++k) {
        const double u = stop * k / kPieces, s = speed * u - 0.5 * a * u * u;  // distance braked so far
        if (!piece(poseAfter(pr.model, end, unit, s).position, dt + u)) return out;
      }
    }
    // At rest where it stopped, while the discs come on.
    const Vec2 rest = prev;
    for (int k = 1; t_prev < horizon; ++k)
      if (!piece(rest, std::min(horizon, t_prev + dt))) return out;
    return out;
  }
  VelocityCommand target, now = c;
  if (uni) {
    target.v = pr.max_speed;
    const double wmax = std::min(pr.limits.max_angular_speed, std::numbers::pi / dt);
    target.w = escape == Escape::kLeft ? wmax : escape == Escape::kRight ? -wmax : 0.0;
  } else {
    const Vec2 dir = speed > 0 ? c.velocity / speed : Vec2{std::cos(pr.heading), std::sin(pr.heading)};
    const Vec2 side = escape == Escape::kLeft ? Vec2{-dir.y, dir.x} : escape == Escape::kRight ? Vec2{dir.y, -dir.x} : dir;
    target.velocity = side * pr.max_speed;
  }
  RobotPose pose = end;
  for (int cyc = 1; cyc <= cycles; ++cyc) {
    now = clampCommand(pr.model, pr.max_speed, pr.limits, now, target, dt);
    for (int k = 1; k <= kPieces; ++k)
      if (!piece(poseAfter(pr.model, pose, now, dt * k / kPieces).position, dt * cyc + dt * k / kPieces)) return out;
    pose = poseAfter(pr.model, pose, now, dt);
  }
  return out;
}

// The command judged by its best way of going on: admissible when one of them keeps
// more than `need` over the whole horizon; otherwise the latest first touch, then the
// largest gap, ranks it.
Rollout commandRollout(const PlanningProblem& pr, const VelocityCommand& c, const SafetyParams& params, double need) {
  Rollout best;
  best.touch = -1.0;
  best.clearance = -std::numeric_limits<double>::infinity();
  for (const Escape e : kEscapes) {
    if (e != Escape::kStop && params.escape_cycles == 0) break;
    const Rollout r = rollout(pr, c, e, params.escape_cycles, params.command_sigmas, need, true);
    if (!std::isfinite(r.touch)) return r;  // admissible: no need to look further
    if (r.touch > best.touch || (r.touch == best.touch && r.clearance > best.clearance)) best = r;
  }
  return best;
}

}  // namespace

VelocityCommand shieldCommand(const PlanningProblem& pr, const SafetyParams& params, const VelocityCommand& wanted) {
  const double dt = pr.time_step, need = params.margin * pr.step();
  const RobotLimits& l = pr.limits;
  const VelocityCommand c0 = clampCommand(pr.model, pr.max_speed, l, pr.velocity, wanted, dt);
  if (pr.obstacles.empty() && !pr.statics && pr.robot_radius <= 0) return c0;
  if (!std::isfinite(commandRollout(pr, c0, params, need).touch)) return c0;
  VelocityCommand best_ok = c0, fallback = c0;
  double best_d = std::numeric_limits<double>::infinity();
  Rollout fallback_seen;
  fallback_seen.touch = -1.0;
  fallback_seen.clearance = -std::numeric_limits<double>::infinity();
  auto consider = [&](const VelocityCommand& want) {
    const VelocityCommand c = clampCommand(pr.model, pr.max_speed, l, pr.velocity, want, dt);
    const Rollout seen = commandRollout(pr, c, params, need);
    if (!std::isfinite(seen.touch)) {
      // Nearest in the robot's own units: speed over max_speed, turn over the window.
      const double d = pr.model == RobotModel::kUnicycle
                           ? std::hypot((c.v - c0.v) / pr.max_speed, (c.w - c0.w) * dt)
                           : norm(c.velocity - c0.velocity) / pr.max_speed;
      if (d < best_d) {
        best_d = d;
        best_ok = c;
      }
    } else if (seen.touch > fallback_seen.touch ||
               (seen.touch == fallback_seen.touch && seen.clearance > fallback_seen.clearance)) {
      fallback_seen = seen;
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
