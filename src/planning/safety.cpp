#include "gaplan/planning/safety.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <span>

#include "gaplan/geometry/sweep.hpp"
#include "gaplan/planning/escape_rollout.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The robot's centre moving straight from -> to over [t0, t1] seconds after the planning
// time: one cycle of a step, or one chord of a rollout.
struct Move {
  Vec2 from;
  Vec2 to;
  double t0;
  double t1;
};

Move cycleMove(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0) {
  return {from, to, t0, t0 + pr.time_step};
}

// How a check judges gaps: an uncertain obstacle grows by `sigmas` of its predicted
// position's sigma (at most a step), and a move must keep more than `need` (world units).
struct GapRule {
  double sigmas;
  double need;
};

// How far a static geometry query need look: a gap beyond the current best cannot lower it.
double staticLimit(const PlanningProblem& pr, double best) {
  const double r = pr.robot_radius;
  return std::isfinite(best) ? std::max(0.0, best + r) : r + pr.step() + 1.0;
}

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

// The least distance from the straight move from -> to to the problem's static points
// (a laser's clusters that are not moving: LaserPerception), which are static geometry
// of no size. With `need`, the leaving rule of staticGap: a point the robot is already
// within `need` of is judged by the move's second half.
double pointsGap(const PlanningProblem& pr, Vec2 from, Vec2 to, double need = -1.0) {
  const double near = pr.robot_radius + need;
  const Vec2 mid = 0.5 * (from + to);
  double best = kInf;
  for (const Vec2 q : pr.static_points) {
    const Vec2 start = need >= 0.0 && distance(q, from) < near ? mid : from;
    best = std::min(best, sweepMinDistance(q - start, q - to).distance);
  }
  return best;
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

// An obstacle's position relative to the robot at a move's start (d0) and end (d1).
struct Relative {
  Vec2 d0;
  Vec2 d1;
};

Relative relative(const ObservedObstacle& o, const Move& m) {
  return {o.position + o.velocity * m.t0 - m.from, o.position + o.velocity * m.t1 - m.to};
}

// A cheap lower bound: true when the obstacle cannot come nearer than `bound` over the
// move, so it is not looked at closer (it cannot lower a smallest gap under `bound`).
bool beyond(const PlanningProblem& pr, const ObservedObstacle& o, const Relative& d, double bound) {
  return norm(d.d0) - norm(d.d1 - d.d0) - pr.step() - (o.radius + pr.robot_radius) > bound;
}

// The gap to one obstacle over a move, less radii (infinity: it cannot come under `bound`).
double obstacleGap(const PlanningProblem& pr, const ObservedObstacle& o, const Move& m,
                   double sigmas, double bound) {
  const Relative d = relative(o, m);
  if (beyond(pr, o, d, bound)) return kInf;
  return grownGap(pr, o, d.d0, d.d1, m.t0, m.t1, sigmas) - (o.radius + pr.robot_radius);
}

// The same for the first move of a check: a robot already within `need` of the obstacle
// (a disc that came close, a pedestrian that appeared) is judged by the move's second
// half, as staticGap judges static geometry: otherwise every move, away too, starts at
// that gap, all tie, and the first candidate (waiting) is kept.
double obstacleGapLeaving(const PlanningProblem& pr, const ObservedObstacle& o, const Move& m,
                          const GapRule& rule, double bound) {
  const Relative d = relative(o, m);
  const double radii = o.radius + pr.robot_radius;
  if (beyond(pr, o, d, bound)) return kInf;
  if (norm(d.d0) - growth(pr, o, rule.sigmas, m.t0) - radii <= rule.need)
    return grownGap(pr, o, 0.5 * (d.d0 + d.d1), d.d1, 0.5 * (m.t0 + m.t1), m.t1, rule.sigmas) -
           radii;
  return grownGap(pr, o, d.d0, d.d1, m.t0, m.t1, rule.sigmas) - radii;
}

// Smallest gap to any visible obstacle over a check's first move (negative: overlap).
double discsGapLeaving(const PlanningProblem& pr, const Move& m, const GapRule& rule) {
  double best = kInf;
  for (const auto& o : pr.obstacles)
    best = std::min(best, obstacleGapLeaving(pr, o, m, rule, best));
  return best;
}

// The same for a later move.
double discsGap(const PlanningProblem& pr, const Move& m, double sigmas) {
  double best = kInf;
  for (const auto& o : pr.obstacles) best = std::min(best, obstacleGap(pr, o, m, sigmas, best));
  return best;
}

// The smallest gap over a check's first move when every visible obstacle keeps more than
// rule.need (obstacles that cannot come within it count as infinitely far); nullopt at
// the first one that does not.
std::optional<double> discsGapOverNeed(const PlanningProblem& pr, const Move& m,
                                       const GapRule& rule) {
  double best = kInf;
  for (const auto& o : pr.obstacles) {
    best = std::min(best, obstacleGapLeaving(pr, o, m, rule, rule.need));
    if (!(best > rule.need)) return std::nullopt;
  }
  return best;
}

// `best` lowered by the gaps of a check's first move to the world's boundary (a disc
// that touches it is in contact: sim/simulator.cpp) and the static geometry. The
// boundary is a straight wall, so its gap is smallest at an end; a robot already within
// `need` of it is judged by the end, as static geometry is (staticGap).
double withFixedGapsLeaving(const PlanningProblem& pr, Vec2 from, Vec2 to, double need,
                            double best) {
  const double r = pr.robot_radius;
  if (r > 0) {
    const double start = pr.bounds.inset(from), end = pr.bounds.inset(to);
    best = std::min(best, (start < r + need ? end : std::min(start, end)) - r);
  }
  if (pr.hasStatics())
    best = std::min(best, staticGap(pr, from, to, staticLimit(pr, best), need) - r);
  if (!pr.static_points.empty()) best = std::min(best, pointsGap(pr, from, to, need) - r);
  return best;
}

// Smallest gap to the visible obstacles (grown by their uncertainty), the boundary and the
// static geometry over a check's first move (negative: overlap).
double moveClearance(const PlanningProblem& pr, const Move& m, const GapRule& rule) {
  return withFixedGapsLeaving(pr, m.from, m.to, rule.need, discsGapLeaving(pr, m, rule));
}

double stepClearance(const PlanningProblem& pr, Vec2 to, const GapRule& rule) {
  return moveClearance(pr, cycleMove(pr, pr.robot, to, 0.0), rule);
}

}  // namespace

bool stepIsSafe(const PlanningProblem& pr, Vec2 to, double margin, double sigmas) {
  const GapRule rule{sigmas, margin * pr.step()};
  return stepClearance(pr, to, rule) > rule.need;
}

bool moveIsSafe(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double margin,
                double sigmas) {
  const GapRule rule{sigmas, margin * pr.step()};
  return moveClearance(pr, cycleMove(pr, from, to, t0), rule) > rule.need;
}

namespace {

// True when moving `per_cycle` a cycle from `to` (standing: zero) keeps more than
// rule.need for `cycles` cycles after the step's. A robot that stands where it was clear
// of the boundary and the static geometry stays clear of them: standing is checked
// against the discs only.
bool clearAlong(const PlanningProblem& pr, const GapRule& rule, Vec2 to, Vec2 per_cycle,
                int cycles) {
  const bool stand = per_cycle == Vec2{};
  Vec2 p = to;
  for (int k = 1; k <= cycles; ++k) {
    const Vec2 q = p + per_cycle;
    if (!pr.bounds.contains(q)) return false;
    const std::optional<double> discs =
        discsGapOverNeed(pr, cycleMove(pr, p, q, pr.time_step * k), rule);
    if (!discs) return false;
    if (!stand && !(withFixedGapsLeaving(pr, p, q, rule.need, *discs) > rule.need)) return false;
    p = q;
  }
  return true;
}

// True when, after the move to `to`, some way of going on keeps clear for
// escape_cycles more cycles: standing at `to`, going on in the step's own direction, or
// a full step a cycle along one of `dirs` (the unit headings). A step can be clear over
// its own cycle and still end in a pocket that closes (two discs converging on it, a
// disc faster than the robot coming at it): the receding horizon then has no safe step
// next cycle. A disc that is seen is not a surprise, so such a step is refused like one
// that touches. A robot that cannot step any way at once (a unicycle, an acceleration
// limit) is not judged here: its velocity command's check (shieldCommand) rolls out the
// ways it can go on. Past the caller's deadline the look-ahead is left out (a way on is
// assumed): the step's own check still runs.
bool hasWayOn(const PlanningProblem& pr, const SafetyParams& params, std::span<const Vec2> dirs,
              Vec2 to, double need, const Deadline& until) {
  const int cycles = std::clamp(params.escape_cycles, 0, 1000);  // a negative count reads as 0
  if (cycles == 0 || !pr.stepsAnyWay() || until.passed()) return true;
  const GapRule rule{params.uncertainty_sigmas, need};
  const double step = pr.step();
  if (clearAlong(pr, rule, to, Vec2{}, cycles)) return true;
  const Vec2 d = to - pr.robot;
  const double len = norm(d);
  if (len > 0 && clearAlong(pr, rule, to, d * (step / len), cycles)) return true;
  for (const Vec2 u : dirs) {
    if (until.passed()) break;
    if (clearAlong(pr, rule, to, u * step, cycles)) return true;
  }
  return false;
}

// The first-step filter's candidate steps: waiting, then full and half steps along the
// headings, nearest the planned point first (ties in the order added: a stable insertion
// sort on the stack), so the first clear one with a way on is the answer.
class StepCandidates {
 public:
  struct Candidate {
    Vec2 to;
    double dist;
    int order;
  };

  StepCandidates(const PlanningProblem& pr, Vec2 planned, std::span<const Vec2> dirs) {
    add(pr, planned, pr.robot);
    for (const double frac : {1.0, 0.5})
      for (const Vec2 u : dirs) add(pr, planned, pr.robot + u * (pr.step() * frac));
  }
  std::span<const Candidate> sorted() const { return {c_.data(), static_cast<std::size_t>(n_)}; }

 private:
  void add(const PlanningProblem& pr, Vec2 planned, Vec2 to) {
    if (!pr.bounds.contains(to)) return;
    const Candidate v{to, distance(to, planned), n_};
    int j = n_++ - 1;
    for (; j >= 0 && v.dist < c_[static_cast<std::size_t>(j)].dist; --j)
      c_[static_cast<std::size_t>(j + 1)] = c_[static_cast<std::size_t>(j)];
    c_[static_cast<std::size_t>(j + 1)] = v;
  }

  std::array<Candidate, 2 * kMaxFilterHeadings + 1> c_;
  int n_ = 0;
};

// The first of the candidates in three tiers: clear with a way on, nearest to the
// planned point; else clear for this cycle, nearest (the planned step itself when it
// is); else the largest clearance (the first candidate of the largest; waiting when
// none is larger than its own).
Vec2 chooseStep(const PlanningProblem& pr, const SafetyParams& params, std::span<const Vec2> dirs,
                Vec2 planned, bool planned_clear, const Deadline& until) {
  const GapRule rule{params.uncertainty_sigmas, params.margin * pr.step()};
  const StepCandidates candidates(pr, planned, dirs);
  std::optional<Vec2> clear_only;
  if (planned_clear) clear_only = planned;
  Vec2 fallback = pr.robot;
  double fallback_clear = stepClearance(pr, pr.robot, rule);
  int fallback_order = -1;
  for (const auto& k : candidates.sorted()) {
    const double clear = stepClearance(pr, k.to, rule);
    if (clear > rule.need) {
      if (hasWayOn(pr, params, dirs, k.to, rule.need, until)) return k.to;
      if (!clear_only) clear_only = k.to;
    } else if (clear > fallback_clear || (clear == fallback_clear && k.order < fallback_order)) {
      fallback_clear = clear;
      fallback = k.to;
      fallback_order = k.order;
    }
  }
  return clear_only ? *clear_only : fallback;
}

}  // namespace

bool shieldFirstStep(const PlanningProblem& pr, const SafetyParams& params, std::vector<Vec2>& path,
                     const Deadline& until) {
  if (path.size() < 2 ||
      (pr.obstacles.empty() && !pr.statics && pr.static_points.empty() && pr.robot_radius <= 0))
    return false;
  const Vec2 planned = path[1];
  const GapRule rule{params.uncertainty_sigmas, params.margin * pr.step()};
  // The unit headings, for the candidates and the ways on, worked out once a call.
  std::array<Vec2, kMaxFilterHeadings> dir_store;
  const int headings = std::clamp(params.headings, 0, kMaxFilterHeadings);
  for (int h = 0; h < headings; ++h) {
    const double a = 2.0 * std::numbers::pi * h / headings;
    dir_store[static_cast<std::size_t>(h)] = Vec2{std::cos(a), std::sin(a)};
  }
  const std::span<const Vec2> dirs(dir_store.data(), static_cast<std::size_t>(headings));
  const bool planned_clear = stepClearance(pr, planned, rule) > rule.need;
  if (planned_clear && hasWayOn(pr, params, dirs, planned, rule.need, until)) return false;
  const Vec2 to = chooseStep(pr, params, dirs, planned, planned_clear, until);
  if (to == planned) return false;
  path.resize(2);
  path[1] = to;
  return true;
}

namespace {

constexpr int kPieces = 4;           // chords a cycle (and over the stop) in the command's check
constexpr int kMaxBrakeCycles = 64;  // a robot not at rest after these has no way on that stops

bool atRest(RobotModel model, const VelocityCommand& c) {
  return model == RobotModel::kUnicycle ? c.v == 0.0 && c.w == 0.0 : c.velocity == Vec2{};
}

// The command an escape heads for after the cycle of `c` (clamped to the limits a cycle
// at a time on the way): full speed, straight on, or turned fully (a unicycle) or by 90
// degrees (holonomic) to a side.
VelocityCommand escapeTarget(const PlanningProblem& pr, const VelocityCommand& c, Escape escape) {
  VelocityCommand target;
  if (pr.model == RobotModel::kUnicycle) {
    target.v = pr.max_speed;
    const double wmax = std::min(pr.limits.max_angular_speed, std::numbers::pi / pr.time_step);
    target.w = escape == Escape::kLeft ? wmax : escape == Escape::kRight ? -wmax : 0.0;
    return target;
  }
  const double speed = norm(c.velocity);
  const Vec2 dir =
      speed > 0 ? c.velocity / speed : Vec2{std::cos(pr.heading), std::sin(pr.heading)};
  const Vec2 side = escape == Escape::kLeft    ? Vec2{-dir.y, dir.x}
                    : escape == Escape::kRight ? Vec2{dir.y, -dir.x}
                                               : dir;
  target.velocity = side * pr.max_speed;
  return target;
}

// A robot that starts in contact with the fixed geometry (the boundary, the static
// map and points: a disc pushed it there) is held to the gap it has, not to `need`:
// a way out may take many cycles at the acceleration limit, and judged by `need` every
// command, the way out too, would touch at once (the first chord's leaving rule looks
// a quarter cycle on), all would tie, and the robot would turn on the spot in
// contact. Going deeper still touches. The relief is that shortfall (and a millionth
// of a step, for the rounding of standing still). A robot within `need` but clear is
// held to `need`: one of its moves regains it (the leaving rule). The same for every
// rollout of one check, so shieldCommand works it out once.
double fixedRelief(const PlanningProblem& pr, double need) {
  if (!pr.hasStatics() && pr.static_points.empty() && pr.robot_radius <= 0) return 0.0;
  const double here = withFixedGapsLeaving(pr, pr.robot, pr.robot, need, kInf);
  return here < 0.0 ? need - here + 1e-6 * pr.step() : 0.0;
}

// One rollout (rolloutEscape) as it goes: the robot's pose and command, the chord it is
// at, and what it has seen so far. Each step returns false once a chord touched.
class EscapeRoller {
 public:
  EscapeRoller(const PlanningProblem& pr, const RolloutParams& params, double relief)
      : pr_(pr), params_(params), relief_(relief), prev_(pr.robot), pose_{pr.robot, pr.heading} {}

  EscapeRollout run(const VelocityCommand& c, Escape escape) {
    if (!drive(c)) return out_;
    now_ = c;
    cycle_ = 1;
    if (escape == Escape::kStop) {
      brakeThenStand();
    } else if (headFor(escapeTarget(pr_, c, escape))) {
      brakeShortOfTheWalls();
    }
    return out_;
  }

 private:
  enum class Braked { kAtRest, kStillMoving, kTouched };

  // The gap of the chord from the last point to `p` ending at time t. The first chord
  // judges a robot already within `need` by its second half (the leaving rules); past
  // the horizon the discs are left out (fixed_only_).
  double chordGap(Vec2 p, double t) const {
    const Move m{prev_, p, t_prev_, t};
    const double r = pr_.robot_radius;
    double discs = kInf, fixed = kInf;
    if (!fixed_only_)
      discs = first_ ? discsGapLeaving(pr_, m, {params_.sigmas, params_.need})
                     : discsGap(pr_, m, params_.sigmas);
    if (r > 0) fixed = pr_.bounds.inset(p) - r;
    if (pr_.hasStatics()) {
      const double limit = staticLimit(pr_, std::min(discs - relief_, fixed));
      const double gap = first_ ? staticGap(pr_, prev_, p, limit, params_.need)
                                : pr_.statics->segmentDistance(prev_, p, limit);
      fixed = std::min(fixed, gap - r);
    }
    if (!pr_.static_points.empty())
      fixed = std::min(
          fixed, (first_ ? pointsGap(pr_, prev_, p, params_.need) : pointsGap(pr_, prev_, p)) - r);
    return std::min(discs, fixed + relief_);
  }

  // One chord to `p` at time t whose arc bows `bow` off it; false once touched.
  bool chord(Vec2 p, double t, double bow) {
    const double gap = chordGap(p, t) - bow;
    first_ = false;
    out_.clearance = std::min(out_.clearance, gap);
    if (!(gap > params_.need) && !std::isfinite(out_.touch)) out_.touch = t;  // NaN touches
    prev_ = p;
    t_prev_ = t;
    return !std::isfinite(out_.touch);
  }

  // The cycle `cycle_` of `now` from pose_ in kPieces chords, then pose_ at its end.
  bool drive(const VelocityCommand& now) {
    const double dt = pr_.time_step, t0 = dt * cycle_;
    const double bow = pr_.model == RobotModel::kUnicycle ? chordError(now, dt / kPieces) : 0.0;
    for (int k = 1; k <= kPieces; ++k)
      if (!chord(poseAfter(pr_.model, pose_, now, dt * k / kPieces).position, t0 + dt * k / kPieces,
                 bow))
        return false;
    pose_ = poseAfter(pr_.model, pose_, now, dt);
    return true;
  }

  // Brakes at the limits from cycle_ on, a held command a cycle as the simulator drives
  // it, for at most `most` cycles; cycle_ ends at the first cycle at rest.
  Braked brake(int most) {
    for (int k = 0;; ++k, ++cycle_) {
      now_ = clampCommand(pr_.model, pr_.max_speed, pr_.limits, now_, VelocityCommand{},
                          pr_.time_step);
      if (atRest(pr_.model, now_)) return Braked::kAtRest;
      if (k == most) return Braked::kStillMoving;
      if (!drive(now_)) return Braked::kTouched;
    }
  }

  // kStop: brake, then stand where it stopped while the discs come on.
  void brakeThenStand() {
    if (brake(params_.cycles + kMaxBrakeCycles) == Braked::kTouched) return;
    for (; cycle_ <= params_.cycles; ++cycle_)
      if (!chord(pose_.position, pr_.time_step * (cycle_ + 1), 0.0)) return;
  }

  // The other escapes: towards `target` at the limits to the horizon; false once touched.
  bool headFor(const VelocityCommand& target) {
    for (; cycle_ <= params_.cycles; ++cycle_) {
      now_ = clampCommand(pr_.model, pr_.max_speed, pr_.limits, now_, target, pr_.time_step);
      if (!drive(now_)) return false;
    }
    return true;
  }

  // And then brake to rest short of the walls and the static geometry: a way on must be
  // able to stop before them. Without it a short horizon ends before the wall a robot
  // at speed can no longer miss (the static suites: 3 cycles of 0.05 s against 0.5 s of
  // braking from 2 m/s). The discs are left out past the horizon: where they will be by
  // then is a guess, and standing is no escape from them.
  void brakeShortOfTheWalls() {
    if (!pr_.statics && pr_.static_points.empty() && pr_.robot_radius <= 0) return;
    fixed_only_ = true;
    if (brake(kMaxBrakeCycles) == Braked::kStillMoving && !std::isfinite(out_.touch))
      out_.touch = pr_.time_step * cycle_;
  }

  const PlanningProblem& pr_;
  const RolloutParams params_;
  const double relief_;  // added to the fixed geometry's gaps (fixedRelief)
  EscapeRollout out_;
  Vec2 prev_;            // the last chord's end
  double t_prev_ = 0.0;  // and its time
  bool first_ = true;    // no chord judged yet
  bool fixed_only_ = false;
  RobotPose pose_;       // at the start of cycle_
  VelocityCommand now_;  // the command held in the last cycle
  int cycle_ = 0;
};

}  // namespace

EscapeRollout rolloutEscape(const PlanningProblem& pr, const VelocityCommand& c, Escape escape,
                            const RolloutParams& params) {
  return EscapeRoller(pr, params, fixedRelief(pr, params.need)).run(c, escape);
}

namespace {

constexpr Escape kEscapes[] = {Escape::kStop, Escape::kStraight, Escape::kLeft, Escape::kRight};

// The ranking of rollouts that touch: the later first touch, then the larger gap.
bool touchesLater(const EscapeRollout& a, const EscapeRollout& b) {
  return a.touch > b.touch || (a.touch == b.touch && a.clearance > b.clearance);
}

// The command judged by its best way of going on: admissible when one of them keeps
// more than `need` over the whole horizon; otherwise the latest first touch, then the
// largest gap, ranks it.
// Past the caller's deadline only the cycle and the stop are looked at. `relief`:
// fixedRelief(pr, need).
EscapeRollout commandRollout(const PlanningProblem& pr, const VelocityCommand& c,
                             const SafetyParams& params, double need, double relief,
                             const Deadline& until) {
  EscapeRollout best;
  best.touch = -1.0;
  best.clearance = -kInf;
  // A negative count reads as 0.
  const int cycles = until.passed() ? 0 : std::clamp(params.escape_cycles, 0, 1000);
  for (const Escape e : kEscapes) {
    if (e != Escape::kStop && cycles == 0) break;
    const EscapeRollout r =
        EscapeRoller(pr, {cycles, params.command_sigmas, need}, relief).run(c, e);
    if (!std::isfinite(r.touch)) return r;  // admissible: no need to look further
    if (touchesLater(r, best)) best = r;
  }
  return best;
}

// The grid of reachable commands shieldCommand tries, in the order it tries them.
constexpr int kUnicycleSpeeds = 5, kUnicycleTurns = 9;        // speeds x turn rates
constexpr int kHolonomicSpeeds = 4, kHolonomicHeadings = 16;  // besides standing
constexpr int kMaxCandidateCommands =
    std::max(kUnicycleSpeeds * kUnicycleTurns, 1 + kHolonomicSpeeds * kHolonomicHeadings);
using CandidateCommands = std::array<VelocityCommand, kMaxCandidateCommands>;

// A unicycle: forward speeds from the least to the most the acceleration reaches this
// cycle, by turn rates across the window.
int unicycleCandidates(const PlanningProblem& pr, CandidateCommands& out) {
  const RobotLimits& l = pr.limits;
  const double dt = pr.time_step;
  const double wmax = std::min(l.max_angular_speed, std::numbers::pi / dt);
  const double v_lo = std::max(-pr.max_speed, pr.velocity.v - l.max_accel * dt);
  const double v_hi = std::min(pr.max_speed, pr.velocity.v + l.max_accel * dt);
  const double w_lo = std::max(-wmax, pr.velocity.w - l.max_angular_accel * dt);
  const double w_hi = std::min(wmax, pr.velocity.w + l.max_angular_accel * dt);
  int n = 0;
  for (int i = 0; i < kUnicycleSpeeds; ++i)
    for (int j = 0; j < kUnicycleTurns; ++j) {
      VelocityCommand& c = out[static_cast<std::size_t>(n++)];
      c = VelocityCommand{};
      c.v = std::max(0.0, v_lo) +
            (std::max(0.0, v_hi) - std::max(0.0, v_lo)) * i / (kUnicycleSpeeds - 1.0);
      c.w = w_lo + (w_hi - w_lo) * j / (kUnicycleTurns - 1.0);
    }
  return n;
}

// A holonomic robot: standing, then quarter to full speed along 16 headings (clamped to
// the acceleration when tried).
int holonomicCandidates(const PlanningProblem& pr, CandidateCommands& out) {
  int n = 0;
  out[static_cast<std::size_t>(n++)] = VelocityCommand{};
  for (int i = 1; i <= kHolonomicSpeeds; ++i)
    for (int h = 0; h < kHolonomicHeadings; ++h) {
      const double ang = 2.0 * std::numbers::pi * h / kHolonomicHeadings;
      VelocityCommand& c = out[static_cast<std::size_t>(n++)];
      c = VelocityCommand{};
      c.velocity = Vec2{std::cos(ang), std::sin(ang)} * (pr.max_speed * i / kHolonomicSpeeds);
    }
  return n;
}

// The choice among candidate commands: the admissible one nearest the wanted command
// (clamped: c0); when none is, the one whose best way on touches latest, then with
// the largest gap. The wanted command is the fallback to beat: a candidate replaces it
// only when it touches later, or as late with more room.
class CommandChoice {
 public:
  CommandChoice(const PlanningProblem& pr, const SafetyParams& params, double need, double relief,
                const Deadline& until, const VelocityCommand& c0, const EscapeRollout& c0_seen)
      : pr_(pr),
        params_(params),
        need_(need),
        relief_(relief),
        until_(until),
        c0_(c0),
        best_ok_(c0),
        fallback_(c0),
        fallback_seen_(c0_seen) {}

  void consider(const VelocityCommand& want) {
    const double dt = pr_.time_step;
    const VelocityCommand c =
        clampCommand(pr_.model, pr_.max_speed, pr_.limits, pr_.velocity, want, dt);
    const EscapeRollout seen = commandRollout(pr_, c, params_, need_, relief_, until_);
    if (!std::isfinite(seen.touch)) {
      // Nearest in the robot's own units: speed over max_speed, turn over the window.
      const double d = pr_.model == RobotModel::kUnicycle
                           ? std::hypot((c.v - c0_.v) / pr_.max_speed, (c.w - c0_.w) * dt)
                           : norm(c.velocity - c0_.velocity) / pr_.max_speed;
      if (d < best_d_) {
        best_d_ = d;
        best_ok_ = c;
      }
    } else if (touchesLater(seen, fallback_seen_)) {
      fallback_seen_ = seen;
      fallback_ = c;
    }
  }
  VelocityCommand chosen() const { return std::isfinite(best_d_) ? best_ok_ : fallback_; }

 private:
  const PlanningProblem& pr_;
  const SafetyParams& params_;
  const double need_, relief_;  // the margin, and fixedRelief of it
  const Deadline& until_;
  VelocityCommand c0_, best_ok_, fallback_;
  EscapeRollout fallback_seen_;
  double best_d_ = kInf;
};

}  // namespace

VelocityCommand shieldCommand(const PlanningProblem& pr, const SafetyParams& params,
                              const VelocityCommand& wanted, const Deadline& until) {
  const double need = params.margin * pr.step();
  const VelocityCommand c0 =
      clampCommand(pr.model, pr.max_speed, pr.limits, pr.velocity, wanted, pr.time_step);
  if (pr.obstacles.empty() && !pr.statics && pr.static_points.empty() && pr.robot_radius <= 0)
    return c0;
  // Where the robot is now does not change between the candidates' rollouts.
  const double relief = fixedRelief(pr, need);
  const EscapeRollout c0_seen = commandRollout(pr, c0, params, need, relief, until);
  if (!std::isfinite(c0_seen.touch)) return c0;
  CandidateCommands candidates;
  const int n = pr.model == RobotModel::kUnicycle ? unicycleCandidates(pr, candidates)
                                                  : holonomicCandidates(pr, candidates);
  CommandChoice choice(pr, params, need, relief, until, c0, c0_seen);
  for (int i = 0; i < n; ++i) choice.consider(candidates[static_cast<std::size_t>(i)]);
  return choice.chosen();
}

}  // namespace gaplan
