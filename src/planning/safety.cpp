#include "gaplan/planning/safety.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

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
  if (here < r + need || (r == 0 && here == 0))
    return pr.statics->segmentDistance(0.5 * (from + to), to, limit);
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
// rather than the piece's end's at every instant. sigmas x sigma(t) is convex in t (the
// root of a quadratic with a positive semi-definite form), so its chord lies above it:
// one chord is conservative. The cap of one step breaks that, so a piece that crosses
// the cap is split where the growth reaches it: the chord on one side, the cap on the other.
double grownGap(const PlanningProblem& pr, const ObservedObstacle& o, Vec2 d0, Vec2 d1, double t0,
                double t1, double sigmas) {
  const double cap = pr.step();
  const double g0 = growth(pr, o, sigmas, t0), g1 = growth(pr, o, sigmas, t1);
  if (g0 == 0.0 && g1 == 0.0) return sweepMinDistance(d0, d1).distance;  // exact sensing
  // Convex: below the cap at both ends means below it in between.
  if ((g0 < cap) == (g1 < cap) || !(t1 > t0)) return sweepMinGap(d0, d1, g0, g1);
  // sigma(t)^2 = (cap / sigmas)^2: vv t^2 + 2 pv t + pp - (cap / sigmas)^2 = 0, the root
  // where the growth rises through the cap (g0 below) or falls through it (g0 at it).
  const AxisCovariance& c = o.covariance;
  const double a = c.vv, b = 2.0 * c.pv, q = c.pp - (cap / sigmas) * (cap / sigmas);
  double tc;
  if (a == 0.0) {
    tc = -q / b;
  } else {
    const double sq = std::sqrt(std::max(0.0, b * b - 4.0 * a * q));
    tc = g0 < cap ? (-b + sq) / (2.0 * a) : (-b - sq) / (2.0 * a);
  }
  const double u = std::isfinite(tc) ? std::clamp((tc - t0) / (t1 - t0), 0.0, 1.0) : 0.5;
  const Vec2 dc = d0 + (d1 - d0) * u;
  return g0 < cap ? std::min(sweepMinGap(d0, dc, g0, cap), sweepMinGap(dc, d1, cap, cap))
                  : std::min(sweepMinGap(d0, dc, cap, cap), sweepMinGap(dc, d1, cap, g1));
}

// The gap to one obstacle over a move of the robot (relative position d0 -> d1 over
// [t0, t1]) less radii. At the start of a check (`first`) a robot already within `need`
// of it (a disc that came close, a pedestrian that appeared) is judged by the move's
// second half, as staticGap judges static geometry: otherwise every move, away too,
// starts at that gap, all tie, and the first candidate (waiting) is kept. A cheap lower
// bound first: an obstacle that cannot come nearer than `best` is not looked at closer
// (infinity: it cannot lower a smallest gap).
double obstacleGap(const PlanningProblem& pr, const ObservedObstacle& o, Vec2 d0, Vec2 d1,
                   double t0, double t1, double sigmas, double need, bool first, double best) {
  const double radii = o.radius + pr.robot_radius;
  if (norm(d0) - norm(d1 - d0) - pr.step() - radii > best)
    return std::numeric_limits<double>::infinity();
  if (first && norm(d0) - growth(pr, o, sigmas, t0) - radii <= need)
    return grownGap(pr, o, 0.5 * (d0 + d1), d1, 0.5 * (t0 + t1), t1, sigmas) - radii;
  return grownGap(pr, o, d0, d1, t0, t1, sigmas) - radii;
}

// Smallest gap to any visible obstacle (grown by `sigmas` of its uncertainty, at most a
// step) over the straight move from -> to during the cycle that starts `t0` seconds
// after the planning time (negative: overlap).
// `check_fixed`: also the boundary and the static geometry (a robot that stands where it
// was clear of them stays clear: the way-on check's standing leaves them out). `cutoff`
// (finite) asks only whether the gap exceeds it: obstacles that cannot come within it
// are skipped and the first gap at or under it is returned at once.
double moveClearance(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double sigmas,
                     double need, bool check_fixed = true,
                     double cutoff = std::numeric_limits<double>::infinity()) {
  double best = std::numeric_limits<double>::infinity();
  const double t1 = t0 + pr.time_step;
  const bool yes_no = std::isfinite(cutoff);
  for (const auto& o : pr.obstacles) {
    const Vec2 d0 = o.position + o.velocity * t0 - from;
    const Vec2 d1 = o.position + o.velocity * t1 - to;
    best = std::min(best,
                    obstacleGap(pr, o, d0, d1, t0, t1, sigmas, need, true, std::min(best, cutoff)));
    if (yes_no && !(best > cutoff)) return best;
  }
  if (!check_fixed) return best;
  const double r = pr.robot_radius;
  if (r > 0) {
    // The world's boundary (a disc that touches it is in contact: sim/simulator.cpp), a
    // straight wall: the gap is smallest at an end; one already within `need` is judged
    // by the end, as static geometry is (staticGap).
    const double start = pr.bounds.inset(from), end = pr.bounds.inset(to);
    best = std::min(best, (start < r + need ? end : std::min(start, end)) - r);
  }
  if (pr.hasStatics()) {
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

bool moveIsSafe(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double margin,
                double sigmas) {
  return moveClearance(pr, from, to, t0, sigmas, margin * pr.step()) > margin * pr.step();
}

namespace {

// True when, after the move to `to`, some way of going on keeps clear for `cycles` more
// cycles: standing at `to`, going on in the step's own direction, or a full step a cycle
// along one of `headings` directions. A step can be clear over its own cycle and still
// end in a pocket that closes (two discs converging on it, a disc faster than the robot
// coming at it): the receding horizon then has no safe step next cycle. A disc that is
// seen is not a surprise, so such a step is refused like one that touches.
// A robot that cannot step any way at once (a unicycle, an acceleration limit) is not
// judged here: its velocity command's check (shieldCommand) rolls out the ways it can go on.
// Past the caller's deadline the look-ahead is left out (a way on is assumed): the
// step's own check still runs.
// `dirs`: the unit headings (shieldFirstStep's, worked out once a call).
bool hasWayOn(const PlanningProblem& pr, const SafetyParams& params, std::span<const Vec2> dirs,
              Vec2 to, double need, const Deadline& until) {
  const int cycles = std::clamp(params.escape_cycles, 0, 1000);  // a negative count reads as 0
  if (cycles == 0 || !pr.stepsAnyWay() || until.passed()) return true;
  const double dt = pr.time_step, step = pr.step();
  auto clearAlong = [&](Vec2 per_cycle) {
    const bool stand = per_cycle == Vec2{};
    Vec2 p = to;
    for (int k = 1; k <= cycles; ++k) {
      const Vec2 q = p + per_cycle;
      if (!pr.bounds.contains(q)) return false;
      if (!(moveClearance(pr, p, q, dt * k, params.uncertainty_sigmas, need, !stand, need) > need))
        return false;
      p = q;
    }
    return true;
  };
  if (clearAlong(Vec2{})) return true;
  const Vec2 d = to - pr.robot;
  const double len = norm(d);
  if (len > 0 && clearAlong(d * (step / len))) return true;
  for (const Vec2 u : dirs) {
    if (until.passed()) break;
    if (clearAlong(u * step)) return true;
  }
  return false;
}

}  // namespace

bool shieldFirstStep(const PlanningProblem& pr, const SafetyParams& params, std::vector<Vec2>& path,
                     const Deadline& until) {
  if (path.size() < 2 || (pr.obstacles.empty() && !pr.statics && pr.robot_radius <= 0))
    return false;
  const Vec2 planned = path[1];
  const double step = pr.step();
  const double need = params.margin * step;
  // The unit headings, for the candidates and the ways on.
  std::array<Vec2, kMaxFilterHeadings> dir_store;
  const int headings = std::clamp(params.headings, 0, kMaxFilterHeadings);
  for (int h = 0; h < headings; ++h) {
    const double a = 2.0 * std::numbers::pi * h / headings;
    dir_store[static_cast<std::size_t>(h)] = Vec2{std::cos(a), std::sin(a)};
  }
  const std::span<const Vec2> dirs(dir_store.data(), static_cast<std::size_t>(headings));
  const bool planned_clear = stepClearance(pr, planned, params.uncertainty_sigmas, need) > need;
  if (planned_clear && hasWayOn(pr, params, dirs, planned, need, until)) return false;
  // The candidates: waiting, then full and half steps along `headings` directions,
  // nearest the planned point first (ties in that order: a stable insertion sort on the
  // stack), so the first clear one with a way on is the answer.
  struct Candidate {
    Vec2 to;
    double dist;
    int order;
  };
  std::array<Candidate, 2 * kMaxFilterHeadings + 1> c;
  int n = 0;
  auto add = [&](Vec2 to) {
    if (!pr.bounds.contains(to)) return;
    Candidate v{to, distance(to, planned), n};
    int j = n++ - 1;
    for (; j >= 0 && v.dist < c[static_cast<std::size_t>(j)].dist; --j)
      c[static_cast<std::size_t>(j + 1)] = c[static_cast<std::size_t>(j)];
    c[static_cast<std::size_t>(j + 1)] = v;
  };
  add(pr.robot);
  for (const double frac : {1.0, 0.5})
    for (const Vec2 u : dirs) add(pr.robot + u * (step * frac));
  // Three tiers: clear with a way on, nearest to the planned point; else clear for this
  // cycle, nearest (the planned step itself when it is); else the largest clearance
  // (the first candidate of the largest; waiting when none is larger than its own).
  const Vec2* clear_only = planned_clear ? &planned : nullptr;
  Vec2 fallback = pr.robot;
  double fallback_clear = stepClearance(pr, pr.robot, params.uncertainty_sigmas, need);
  int fallback_order = -1;
  const Vec2* chosen = nullptr;
  for (int i = 0; i < n && !chosen; ++i) {
    const Candidate& k = c[static_cast<std::size_t>(i)];
    const double clear = stepClearance(pr, k.to, params.uncertainty_sigmas, need);
    if (clear > need) {
      if (hasWayOn(pr, params, dirs, k.to, need, until))
        chosen = &k.to;
      else if (!clear_only)
        clear_only = &k.to;
    } else if (clear > fallback_clear || (clear == fallback_clear && k.order < fallback_order)) {
      fallback_clear = clear;
      fallback = k.to;
      fallback_order = k.order;
    }
  }
  const Vec2 to = chosen ? *chosen : clear_only ? *clear_only : fallback;
  if (to == planned) return false;
  path.resize(2);
  path[1] = to;
  return true;
}

namespace {

constexpr int kPieces = 4;  // chords a cycle (and over the stop) in the command's check

// How a rollout of the command check goes on after the command's cycle: a robot that
// cannot stop or turn at once is only safe in a command from which some way of going on
// stays clear (a robot that stops where a disc is coming is not safe, a robot that could
// still turn away is).
enum class Escape {
  kStop,      // brake at the limits (speed and turn to 0), then stay at rest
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
// grownGap; left out when not `discs`), the boundary and the static geometry (the
// rollout's first piece by staticGap's escape rule).
double pieceGap(const PlanningProblem& pr, Vec2 prev, Vec2 p, double t0, double t1, double sigmas,
                double need, bool first, bool discs = true) {
  const double r = pr.robot_radius;
  double best = std::numeric_limits<double>::infinity();
  if (discs) {
    for (const auto& o : pr.obstacles) {
      const Vec2 d0 = o.position + o.velocity * t0 - prev, d1 = o.position + o.velocity * t1 - p;
      best = std::min(best, obstacleGap(pr, o, d0, d1, t0, t1, sigmas, need, first, best));
    }
  }
  if (r > 0) best = std::min(best, pr.bounds.inset(p) - r);
  if (pr.hasStatics()) {
    const double limit = std::isfinite(best) ? std::max(0.0, best + r) : r + pr.step() + 1.0;
    const double gap =
        first ? staticGap(pr, prev, p, limit, need) : pr.statics->segmentDistance(prev, p, limit);
    best = std::min(best, gap - r);
  }
  return best;
}

// The command's cycle and then `escape` for `cycles` more cycles (kStop: at least until
// the robot is at rest, at most 64 cycles more), each cycle's command clamped to the
// limits from the last one as the simulator clamps and holds it. A unicycle's piece
// counts its arc's distance from the chord (chordError). Stops at the first piece
// within `need` when `early`.
Rollout rollout(const PlanningProblem& pr, const VelocityCommand& c, Escape escape, int cycles,
                double sigmas, double need, bool early) {
  const double dt = pr.time_step;
  const bool uni = pr.model == RobotModel::kUnicycle;
  Rollout out;
  Vec2 prev = pr.robot;
  double t_prev = 0.0;
  bool first = true;
  auto piece = [&](Vec2 p, double t, double bow, bool discs = true) {
    const double gap = pieceGap(pr, prev, p, t_prev, t, sigmas, need, first, discs) - bow;
    first = false;
    out.clearance = std::min(out.clearance, gap);
    if (!(gap > need) && !std::isfinite(out.touch)) out.touch = t;  // NaN counts as touching
    prev = p;
    t_prev = t;
    return !(early && std::isfinite(out.touch));
  };
  // One cycle of `now` from `pose` starting at t0, in kPieces chords.
  auto drive = [&](const RobotPose& pose, const VelocityCommand& now, double t0,
                   bool discs = true) {
    const double bow = uni ? chordError(now, dt / kPieces) : 0.0;
    for (int k = 1; k <= kPieces; ++k)
      if (!piece(poseAfter(pr.model, pose, now, dt * k / kPieces).position, t0 + dt * k / kPieces,
                 bow, discs))
        return false;
    return true;
  };
  const RobotPose start{pr.robot, pr.heading};
  if (!drive(start, c, 0.0)) return out;
  RobotPose pose = poseAfter(pr.model, start, c, dt);
  VelocityCommand target, now = c;
  int cyc = 1;
  // Brake at the limits from cycle `cyc` on, a held command a cycle as the simulator
  // drives it, driving at most `most` cycles (pieces judged against the discs when
  // `discs`); `cyc` ends at the first cycle at rest.
  enum class Braked { kAtRest, kStillMoving, kDone };  // kDone: the rollout touched (early)
  auto brake = [&](int most, bool discs) {
    for (int k = 0;; ++k, ++cyc) {
      now = clampCommand(pr.model, pr.max_speed, pr.limits, now, VelocityCommand{}, dt);
      if (uni ? now.v == 0.0 && now.w == 0.0 : now.velocity == Vec2{}) return Braked::kAtRest;
      if (k == most) return Braked::kStillMoving;
      if (!drive(pose, now, dt * cyc, discs)) return Braked::kDone;
      pose = poseAfter(pr.model, pose, now, dt);
    }
  };
  if (escape == Escape::kStop) {
    // Brake, then stand where it stopped while the discs come on.
    if (brake(cycles + 64, true) == Braked::kDone) return out;
    for (; cyc <= cycles; ++cyc)
      if (!piece(pose.position, dt * (cyc + 1), 0.0)) return out;
    return out;
  }
  const double speed = uni ? std::abs(c.v) : norm(c.velocity);
  if (uni) {
    target.v = pr.max_speed;
    const double wmax = std::min(pr.limits.max_angular_speed, std::numbers::pi / dt);
    target.w = escape == Escape::kLeft ? wmax : escape == Escape::kRight ? -wmax : 0.0;
  } else {
    const Vec2 dir =
        speed > 0 ? c.velocity / speed : Vec2{std::cos(pr.heading), std::sin(pr.heading)};
    const Vec2 side = escape == Escape::kLeft    ? Vec2{-dir.y, dir.x}
                      : escape == Escape::kRight ? Vec2{dir.y, -dir.x}
                                                 : dir;
    target.velocity = side * pr.max_speed;
  }
  for (; cyc <= cycles; ++cyc) {
    now = clampCommand(pr.model, pr.max_speed, pr.limits, now, target, dt);
    if (!drive(pose, now, dt * cyc)) return out;
    pose = poseAfter(pr.model, pose, now, dt);
  }
  // And then brake to rest short of the walls and the static geometry: a way on must be
  // able to stop before them. Without it a short horizon ends before the wall a robot
  // at speed can no longer miss (the static suites: 3 cycles of 0.05 s against 0.5 s of
  // braking from 2 m/s). The discs are left out past the horizon: where they will be by
  // then is a guess, and standing is no escape from them. A robot not at rest after 64
  // cycles of braking has no way on that stops: that counts as touching.
  if (!pr.statics && pr.robot_radius <= 0) return out;
  if (brake(64, false) == Braked::kStillMoving && !std::isfinite(out.touch)) out.touch = dt * cyc;
  return out;
}

// The ranking of rollouts that touch: the later first touch, then the larger gap.
bool touchesLater(const Rollout& a, const Rollout& b) {
  return a.touch > b.touch || (a.touch == b.touch && a.clearance > b.clearance);
}

// The command judged by its best way of going on: admissible when one of them keeps
// more than `need` over the whole horizon; otherwise the latest first touch, then the
// largest gap, ranks it.
// Past the caller's deadline only the cycle and the stop are looked at.
Rollout commandRollout(const PlanningProblem& pr, const VelocityCommand& c,
                       const SafetyParams& params, double need, const Deadline& until) {
  Rollout best;
  best.touch = -1.0;
  best.clearance = -std::numeric_limits<double>::infinity();
  // A negative count reads as 0.
  const int cycles = until.passed() ? 0 : std::clamp(params.escape_cycles, 0, 1000);
  for (const Escape e : kEscapes) {
    if (e != Escape::kStop && cycles == 0) break;
    const Rollout r = rollout(pr, c, e, cycles, params.command_sigmas, need, true);
    if (!std::isfinite(r.touch)) return r;  // admissible: no need to look further
    if (touchesLater(r, best)) best = r;
  }
  return best;
}

}  // namespace

VelocityCommand shieldCommand(const PlanningProblem& pr, const SafetyParams& params,
                              const VelocityCommand& wanted, const Deadline& until) {
  const double dt = pr.time_step, need = params.margin * pr.step();
  const RobotLimits& l = pr.limits;
  const VelocityCommand c0 = clampCommand(pr.model, pr.max_speed, l, pr.velocity, wanted, dt);
  if (pr.obstacles.empty() && !pr.statics && pr.robot_radius <= 0) return c0;
  // The wanted command is the fallback to beat: a candidate replaces it only when it
  // touches later, or as late with more room.
  Rollout fallback_seen = commandRollout(pr, c0, params, need, until);
  if (!std::isfinite(fallback_seen.touch)) return c0;
  VelocityCommand best_ok = c0, fallback = c0;
  double best_d = std::numeric_limits<double>::infinity();
  auto consider = [&](const VelocityCommand& want) {
    const VelocityCommand c = clampCommand(pr.model, pr.max_speed, l, pr.velocity, want, dt);
    const Rollout seen = commandRollout(pr, c, params, need, until);
    if (!std::isfinite(seen.touch)) {
      // Nearest in the robot's own units: speed over max_speed, turn over the window.
      const double d = pr.model == RobotModel::kUnicycle
                           ? std::hypot((c.v - c0.v) / pr.max_speed, (c.w - c0.w) * dt)
                           : norm(c.velocity - c0.velocity) / pr.max_speed;
      if (d < best_d) {
        best_d = d;
        best_ok = c;
      }
    } else if (touchesLater(seen, fallback_seen)) {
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
