#include "gaplan/planning/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gaplan/geometry/sweep.hpp"

namespace gaplan {
namespace {

// An uncertain estimate (sensing, tracks: ObservedObstacle::covariance) counts this many
// standard deviations of its position at the step's end larger, at most one step: the
// filter keeps the executed step clear of where the obstacle may well be, not only of
// where it is expected. Exact sensing has no covariance, so nothing changes there.
constexpr double kUncertaintySigmas = 2.0;

// Smallest gap to any visible obstacle over the move (negative: overlap).
double stepClearance(const PlanningProblem& pr, Vec2 to) {
  double best = std::numeric_limits<double>::infinity();
  const double most = pr.step();
  for (const auto& o : pr.obstacles) {
    const Vec2 d0 = o.position - pr.robot;
    const Vec2 d1 = o.position + o.velocity * pr.time_step - to;
    const double grow = std::min(most, kUncertaintySigmas * predictedSigma(o.covariance, pr.time_step));
    best = std::min(best, sweepMinDistance(d0, d1).distance - o.radius - pr.robot_radius - grow);
  }
  // Static geometry and the boundary do not move: a robot that already touches them
  // (a disc pushed it there) is judged by where the move ends, or every move, out of
  // contact too, would be as bad as staying and it would never leave.
  const double r = pr.robot_radius;
  if (r > 0) {
    // The world's boundary: a disc that touches it is in contact (sim/simulator.cpp).
    const double start = pr.bounds.inset(pr.robot), end = pr.bounds.inset(to);
    best = std::min(best, (start <= r ? end : std::min(start, end)) - r);
  }
  if (pr.statics && !pr.statics->empty()) {
    // Looked at only as far as it could matter: a gap beyond the current best cannot lower it.
    const double limit = std::isfinite(best) ? std::max(0.0, best + r) : r + pr.step() + 1.0;
    const double here = pr.statics->distance(pr.robot, r + 1.0);
    const bool touching = here < r || (r == 0 && here == 0);
    const double gap = touching ? pr.statics->distance(to, limit) : pr.statics->segmentDistance(pr.robot, to, limit);
    best = std::min(best, gap - r);
  }
  return best;
}

}  // namespace

bool stepIsSafe(const PlanningProblem& pr, Vec2 to, double margin) {
  return stepClearance(pr, to) > margin * pr.step();
}

bool shieldFirstStep(const PlanningProblem& pr, const SafetyParams& params, std::vector<Vec2>& path) {
  if (path.size() < 2 || (pr.obstacles.empty() && !pr.statics && pr.robot_radius <= 0)) return false;
  const Vec2 planned = path[1];
  if (stepIsSafe(pr, planned, params.margin)) return false;
  const double step = pr.step();
  Vec2 best = pr.robot;
  double best_dist = std::numeric_limits<double>::infinity();
  Vec2 fallback = pr.robot;
  double fallback_clear = stepClearance(pr, pr.robot);
  auto consider = [&](Vec2 to) {
    if (!pr.bounds.contains(to)) return;
    const double clear = stepClearance(pr, to);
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

}  // namespace gaplan
