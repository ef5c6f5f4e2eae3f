#include "gaplan/planning/final_approach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace gaplan {
namespace {

class Approach {
 public:
  Approach(const PlanningProblem& pr, const ApproachParams& p, const Deadline& until)
      : pr_(pr),
        p_(p),
        until_(until),
        goal_(pr.goal.position),
        tol_(pr.goal.tolerance),
        step_(pr.step()) {
    headings_ = std::clamp(p.headings, 4, ApproachParams::kMaxHeadings);
  }

  // Steps still needed from q at best: straight at the disc, a full step each.
  int stepsLeft(Vec2 q) const {
    const double d = distance(q, goal_) - tol_;
    return d <= 0 ? 0 : static_cast<int>(std::ceil(d / step_ - 1e-9));
  }
  bool arrived(Vec2 q) const { return distance(q, goal_) <= tol_ * (1.0 - 1e-9); }

  // Iterative deepening: the first limit that finds an arrival is the fewest steps.
  int run(int bound) {
    at_[0] = pr_.robot;
    if (arrived(pr_.robot)) return 0;
    for (int limit = std::max(1, stepsLeft(pr_.robot)); limit <= bound; ++limit) {
      if (search(0, limit)) return limit;
      if (moves_ > p_.max_moves || late_) return 0;
    }
    return 0;
  }
  Vec2 at(int k) const { return at_[static_cast<std::size_t>(k)]; }

 private:
  struct Candidate {
    Vec2 q;
    double left;  // distance to the goal after the move
  };

  bool search(int depth, int limit) {
    const Vec2 from = at_[static_cast<std::size_t>(depth)];
    std::array<Candidate, 2 * ApproachParams::kMaxHeadings + 2> c;
    int n = 0;
    auto add = [&](Vec2 q) {
      // Only moves that can still arrive within the limit, and inside the world (the
      // simulator would clamp a move out of it, so it would not drive the move checked;
      // the check sees the bounds only for a robot with a radius).
      if (depth + 1 + stepsLeft(q) > limit || !pr_.bounds.contains(q)) return;
      c[static_cast<std::size_t>(n++)] = {q, distance(q, goal_)};
    };
    const Vec2 d = goal_ - from;
    const double dist = norm(d);
    add(dist <= step_ ? goal_ : from + d * (step_ / dist));  // straight at the goal
    for (int h = 0; h < headings_; ++h) {
      const double a = 2.0 * std::numbers::pi * h / headings_;
      add(from + Vec2{std::cos(a), std::sin(a)} * step_);
    }
    if (tol_ > 0 && dist - tol_ < step_) {
      // Points inside the disc that counts as arrival, beside the goal itself (which
      // a passing obstacle may cover while the rest of the disc is free).
      for (int h = 0; h < headings_; ++h) {
        const double a = 2.0 * std::numbers::pi * h / headings_;
        const Vec2 q = goal_ + Vec2{std::cos(a), std::sin(a)} * (0.9 * tol_);
        if (distance(q, from) <= step_) add(q);
      }
    }
    add(from);  // waiting
    // Nearest the goal first, ties in the order added: the first arrival found is also
    // the most direct (an insertion sort: std::stable_sort may allocate).
    for (int i = 1; i < n; ++i) {
      const Candidate v = c[static_cast<std::size_t>(i)];
      int j = i - 1;
      for (; j >= 0 && v.left < c[static_cast<std::size_t>(j)].left; --j)
        c[static_cast<std::size_t>(j + 1)] = c[static_cast<std::size_t>(j)];
      c[static_cast<std::size_t>(j + 1)] = v;
    }
    const double t0 = depth * pr_.time_step;
    for (int i = 0; i < n; ++i) {
      if (++moves_ > p_.max_moves) return false;
      // The planning deadline, read every 64 moves (a clock read costs about a move).
      if (moves_ % 64 == 0 && until_.passed()) {
        late_ = true;
        return false;
      }
      const Vec2 q = c[static_cast<std::size_t>(i)].q;
      if (!moveIsSafe(pr_, from, q, t0, p_.margin, p_.sigmas)) continue;
      at_[static_cast<std::size_t>(depth + 1)] = q;
      if (arrived(q) || (depth + 1 < limit && search(depth + 1, limit))) return true;
    }
    return false;
  }

  const PlanningProblem& pr_;
  const ApproachParams& p_;
  const Deadline& until_;
  bool late_ = false;
  Vec2 goal_;
  double tol_, step_;
  int headings_ = 16;
  int moves_ = 0;
  std::array<Vec2, ApproachParams::kMaxSteps + 1> at_{};
};

}  // namespace

int finalApproach(const PlanningProblem& pr, const ApproachParams& params, int bound,
                  std::vector<Vec2>& path, const Deadline& until) {
  if (pr.goal.knowledge != GoalKnowledge::kPosition) return 0;
  bound = std::min({bound, params.max_steps, ApproachParams::kMaxSteps});
  if (bound < 1) return 0;
  Approach a(pr, params, until);
  const int k = a.run(bound);
  if (k == 0) return 0;
  path.resize(static_cast<std::size_t>(k) + 1);
  for (int i = 0; i <= k; ++i) path[static_cast<std::size_t>(i)] = a.at(i);
  return k;
}

bool shortenWaits(const PlanningProblem& pr, const ApproachParams& params, int moves,
                  std::vector<Vec2>& path, std::vector<Vec2>& scratch, const Deadline& until) {
  if (moves < 1) return false;
  std::size_t w = 0;
  while (w + 1 < path.size() && path[w + 1] == pr.robot) ++w;
  if (w == 0) return false;
  const std::size_t j = w + static_cast<std::size_t>(moves);  // the point to reach, at step j
  if (j >= path.size() || j - 1 > static_cast<std::size_t>(ApproachParams::kMaxSteps)) return false;
  PlanningProblem to_point = pr;
  to_point.goal.knowledge = GoalKnowledge::kPosition;
  to_point.goal.position = path[j];
  to_point.goal.tolerance = 0.0;
  ApproachParams a = params;
  a.max_steps = static_cast<int>(j - 1);
  scratch.assign(1, pr.robot);
  const int k = finalApproach(to_point, a, a.max_steps, scratch, until);
  if (k == 0) return false;
  for (std::size_t i = 0; i < 3 && j + i + 1 < path.size(); ++i)
    if (!moveIsSafe(pr, path[j + i], path[j + i + 1], (k + static_cast<double>(i)) * pr.time_step,
                    params.margin, params.sigmas))
      return false;
  // The search's steps (their last is path[j]), then the plan after path[j].
  const std::size_t head = scratch.size(), tail = path.size() - (j + 1);
  for (std::size_t i = 0; i < head; ++i) path[i] = scratch[i];
  for (std::size_t i = 0; i < tail; ++i)
    path[head + i] = path[j + 1 + i];  // head <= j: forward copy
  path.resize(head + tail);
  return true;
}

}  // namespace gaplan
