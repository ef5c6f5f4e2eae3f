// The GA's planning cycle: the map and the population (warm-started from the last
// cycle), evolution until the generation cap, a stall or the deadline (with restarts),
// and the plan's choice: the best path smoothed, the final approach and the wait repair,
// or a driven plan (drive.cpp), then the safety filter.

#include "gaplan/ga/ga_planner.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gaplan/geometry/bezier.hpp"
#include "gaplan/planning/final_approach.hpp"
#include "gaplan/planning/safety.hpp"
#include "gaplan/planning/pursuit.hpp"

namespace gaplan {

Need gaNeed(const GaParams& p, const ProblemShape& s) {
  const MapShape m = mapShape(p.map, s.step(), s.sensor_range);
  const double plane = static_cast<double>(m.size) * m.size;
  // Map: the layers, walls-and-Path and end costs (floats); the stamps: two ints per
  // cell, two ints and a byte per 2 x 2 block (diagonal crossings).
  const double map_bytes = plane * 4.0 * (m.layers + 2) + plane * 17.0;
  // Paths of at most 6 S cells (8 bytes each): the population, two children, five
  // scratch buffers and the cut list (two per cell), the runners-up; per cell a prefix
  // cost and arc (16 bytes).
  const double cells = 6.0 * m.size + 8;
  const double path_bytes = cells * 8.0 * (p.population + 8 + p.warm_start_paths) + cells * 16.0;
  // The plan: waits, then the smoothed path (at most 6 S cells, a diagonal each) at one
  // point a step, cut at kMaxGaPlanPoints.
  Need need;
  need.path_points =
      std::min(static_cast<double>(kMaxGaPlanPoints),
               p.max_wait + cells * 1.4142135623730951 * m.resolution / s.step() + 2);
  need.bytes = map_bytes + path_bytes + need.path_points * 16.0 * (2 + p.warm_start_paths);
  need.what = fmt::format("a map of {} x {} cells x {} layers ({})", m.size, m.size, m.layers,
                          bytesText(map_bytes));
  return need;
}

GaPlanner::GaPlanner(GaParams params, std::uint64_t seed) : params_(params), rng_(seed) {}

void GaPlanner::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  previous_.clear();
  previous_delay_ = 0;
  previous_cost_ = INFINITY;
  runners_up_count_ = 0;
  explore_.reset();
  field_.clear();
  drive_.resting = 0;
}

void GaPlanner::setExplorationEnds(const PlanningProblem& problem) {
  // No goal known: head for unseen places. Each border cell's penalty is its distance to
  // the exploration target, as if that were the goal; cells outside the world already
  // carry the wall cost, so paths that leave it lose.
  explore_.observe(problem);
  const Vec2 target = explore_.target(problem);
  const double w = params_.map.border_weight / map_.resolution();
  for (int k = 0, n = map_.borderCount(); k < n; ++k) {
    const Cell c = map_.borderCell(k);
    map_.setEndCost(c, static_cast<float>(w * distance(map_.toWorld(c), target)));
  }
  map_.updateBestEnd();
}

void GaPlanner::ensureBuffers() {
  const int s = map_.size();
  if (buffer_size_ == s && static_cast<int>(pop_.size()) == params_.population) return;
  buffer_size_ = s;
  const std::size_t cap = maxLength() + 8;
  pop_.resize(params_.population);
  for (auto& ind : pop_) ind.cells.reserve(cap);
  for (auto& c : child_) c.reserve(cap);
  mutant_.reserve(cap);
  scratch_.reserve(cap);
  polyline_.reserve(cap);
  repair_.reserve(ApproachParams::kMaxSteps + 1);
  previous_.reserve(cap);
  drive_points_.reserve(2 * cap);
  trace_.reserve(257);  // rollout_steps is at most 256
  prefix_cost_.reserve(cap);
  prefix_arc_.reserve(cap);
  // Cuts: at most one per cell of b and one per move of b.
  cuts_.reserve(2 * cap);
  order_.resize(params_.population);
  sort_cost_.resize(params_.population);
  const std::size_t plane = static_cast<std::size_t>(s) * s;
  stamp_.assign(plane, CellStamp{});
  diag_.assign(plane, DiagStamp{});
  stamp_id_ = 0;
}

StaticFieldSpec GaPlanner::fieldSpec(const PlanningProblem& problem) const {
  const double res = mapShape(params_.map, problem.step(), problem.sensor_range).resolution;
  return {0.5 * res, problem.robot_radius +
                         (params_.map.inflation + params_.map.static_inflation + 1.0) * res};
}

void GaPlanner::prepare(const PlanningProblem& problem) {
  prepareStaticField(field_, problem, fieldSpec(problem));
}

void GaPlanner::evolve(const Deadline& until, std::vector<GenerationStats>& history) {
  history.push_back(populationStats());
  generations_run_ = 0;
  restarts_run_ = 0;
  // A restart that keeps the whole population would only add generations.
  const bool may_restart = params_.restarts > 0 && params_.restart_keep < params_.population;
  int stalled = 0;
  bool converged = false;
  for (int g = 0; g < params_.generations && !until.passed(); ++g) {
    const double before = history.back().min;
    history.push_back(generation());
    ++generations_run_;
    // The minimum never rises (the best path is never overwritten), so "not lower"
    // means "no better path found".
    stalled = history.back().min < before ? 0 : stalled + 1;
    if (params_.stall_generations > 0 && stalled >= params_.stall_generations) {
      // Not when no generation can follow (the cap or the deadline): its new paths
      // would never be evolved.
      if (may_restart && restarts_run_ < params_.restarts && history.back().min > previous_cost_ &&
          g + 1 < params_.generations && !until.passed()) {
        restart(params_.restart_keep);
        ++restarts_run_;
        stalled = 0;
        continue;
      }
      converged = true;
      break;
    }
  }
  // After a stall the population is taken as final: the generations skipped repeat its
  // last statistics, so the convergence figure averages every cycle at every generation
  // (a deadline's cut stays visible: the history then ends where the GA stopped).
  if (converged)
    while (static_cast<int>(history.size()) < params_.generations + 1)
      history.push_back(history.back());
}

bool GaPlanner::plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) {
  out.clear();
  // The GA's own budget, when it has one, ends the cycle too; whichever comes first.
  Deadline until = deadline;
  if (params_.budget_ms > 0) {
    const auto own = Deadline::Clock::now() +
                     std::chrono::nanoseconds(static_cast<long long>(params_.budget_ms * 1e6));
    if (!deadline.limited() || own < deadline.time()) until = Deadline::at(own);
  }
  initialise(problem);
  // The caller's plan is sized once for the longest plan of this map (a path of at most
  // maxLength() cells, a diagonal each, after the waits), so later cycles reuse it.
  out.history.reserve(static_cast<std::size_t>(params_.generations) + 1);
  const double longest = params_.max_wait + 2 * rolloutSteps() +
                         maxLength() * 1.5 * map_.resolution() / problem.step() + 4;
  out.path.reserve(
      static_cast<std::size_t>(std::min(static_cast<double>(kMaxGaPlanPoints), longest)));
  evolve(until, out.history);
  const Individual& b = best();
  bool approached = false;
  std::size_t chosen = static_cast<std::size_t>(&b - pop_.data());
  if (drive_.on) {
    chosen = chooseDriven(problem, out);
  } else {
    buildPolyline(b, problem);
    for (int w = 0; w < b.delay; ++w) out.path.push_back(problem.robot);  // waits
    resampleAtSteps(polyline_, problem.step(), out.path, kMaxGaPlanPoints - out.path.size());
    approached = finalSteps(problem, until, out.path) || skipWaits(problem, until, out.path);
    // The filter answers to the caller's deadline, not the GA's own budget (a search
    // budget): past the deadline it leaves out its look-ahead, not its checks.
    if (params_.safety_filter) shieldFirstStep(problem, safetyParams(), out.path, deadline);
    out.command = trackPath(problem, out.path);
  }
  out.cost = b.cost;
  // The GA's own best, whatever the final approach, the wait repair, the drive or the
  // filter made of it: the next cycle's restart compares its best with this.
  previous_cost_ = b.cost;
  if (approached) {
    // The next cycle starts from the searched approach (its waits are repeated points).
    previous_.assign(out.path.begin(), out.path.end());
    previous_delay_ = 0;
  } else {
    // The path driven (polyline_ holds it).
    previous_.assign(polyline_.begin(), polyline_.end());
    previous_delay_ = pop_[chosen].delay;
  }
  if (params_.warm_start) rememberRunnersUp(chosen);
  const SafetyParams safety = safetyParams();
  // A robot that cannot stop or turn at once: the command itself (its cycle and a way on
  // after it: braking, or speeding up straight, left or right) is checked, as the first
  // step is above.
  if (params_.safety_filter && !problem.stepsAnyWay()) {
    const VelocityCommand wanted = *out.command;
    out.command = shieldCommand(problem, safety, wanted, deadline);
    // Held at rest when the tracker wants to go: the tracker aims past the plan's first
    // points, and a unicycle next to a wall may only leave by turning first. Turn on the
    // spot towards the plan's first point that is a move away, when that is safe (else a
    // robot that stopped short of a corner stays there).
    if (problem.model == RobotModel::kUnicycle && out.command->v == 0.0 && wanted.v > 0.0 &&
        problem.velocity.v == 0.0) {
      for (std::size_t k = 1; k < out.path.size(); ++k) {
        const Vec2 d = out.path[k] - problem.robot;
        if (norm(d) < 0.5 * problem.step()) continue;
        const double turn =
            std::remainder(std::atan2(d.y, d.x) - problem.heading, 2.0 * std::numbers::pi);
        VelocityCommand spin;
        spin.w = turn / problem.time_step;
        const VelocityCommand c = shieldCommand(problem, safety, spin, deadline);
        if (c.v == 0.0 && c.w != 0.0) out.command = c;
        break;
      }
    }
  }
  return true;
}

ApproachParams GaPlanner::approachParams() const {
  // The searched moves keep the safety filter's clearance.
  ApproachParams a;
  a.margin = params_.safety_margin;
  a.sigmas = params_.safety_sigmas;
  return a;
}

bool GaPlanner::finalSteps(const PlanningProblem& problem, const Deadline& until,
                           std::vector<Vec2>& path) const {
  // A holonomic robot that can stop at once: a robot that cannot follows its command's
  // own check (shieldCommand), which these moves do not model.
  if (params_.approach_steps == 0 || problem.goal.knowledge != GoalKnowledge::kPosition ||
      !problem.stepsAnyWay())
    return false;
  // The GA's plan arrives at its first point within the tolerance; the search must do
  // no worse to replace it.
  const Vec2 goal = problem.goal.position;
  int bound = params_.approach_steps;
  for (int k = 1; k < static_cast<int>(path.size()) && k < bound; ++k) {
    if (distance(path[static_cast<std::size_t>(k)], goal) <= problem.goal.tolerance) {
      bound = k;
      break;
    }
  }
  if (distance(problem.robot, goal) - problem.goal.tolerance > bound * problem.step()) return false;
  ApproachParams a = approachParams();
  a.max_steps = params_.approach_steps;
  return finalApproach(problem, a, bound, path, until) > 0;
}

bool GaPlanner::skipWaits(const PlanningProblem& problem, const Deadline& until,
                          std::vector<Vec2>& path) {
  // As the final approach: a robot that can step any way at once (the search's moves
  // model no other).
  if (params_.skip_waits == 0 || !problem.stepsAnyWay()) return false;
  return shortenWaits(problem, approachParams(), params_.skip_waits, path, repair_, until);
}

void GaPlanner::rememberRunnersUp(std::size_t best_index) {
  const int want = params_.warm_start_paths;
  if (static_cast<int>(runners_up_.size()) < want) {
    runners_up_.resize(want);
    runners_up_delay_.resize(want);
    for (auto& r : runners_up_) r.reserve(maxLength() + 8);
  }
  // The `want` cheapest paths after the best, by cost then index (no sort needed for a few).
  runners_up_count_ = 0;
  std::size_t last = best_index;
  for (int r = 0; r < want; ++r) {
    std::size_t pick = pop_.size();
    for (std::size_t i = 0; i < pop_.size(); ++i) {
      if (i == best_index) continue;
      const bool after_last =
          r == 0 || pop_[i].cost > pop_[last].cost || (pop_[i].cost == pop_[last].cost && i > last);
      if (!after_last) continue;
      if (pick == pop_.size() || pop_[i].cost < pop_[pick].cost) pick = i;
    }
    if (pick == pop_.size()) break;
    auto& poly = runners_up_[runners_up_count_];
    poly.clear();
    const std::size_t len = map_.effectiveLength(pop_[pick].cells);
    for (std::size_t k = 0; k < len; ++k) poly.push_back(map_.toWorld(pop_[pick].cells[k]));
    runners_up_delay_[runners_up_count_++] = pop_[pick].delay;
    last = pick;
  }
}

}  // namespace gaplan
