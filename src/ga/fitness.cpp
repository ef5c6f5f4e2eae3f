// How a path is scored (the paper's fitness, in space-time): the map along its cells at
// their time layers with its waits (LocalMap::pathCost), a unicycle's turn to its first
// move when asked (turn_cost), and the smoothing of the returned path, which never
// raises that cost.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/geometry/bezier.hpp"

namespace gaplan {

int GaPlanner::turnDelay(const std::vector<Cell>& cells) const {
  if (turn_per_step_ <= 0.0 || cells.size() < 2) return 0;
  // The first move's direction: two cells ahead when there are, so that a path bending
  // off its first diagonal is not read as a 45 degree turn.
  const Cell a = cells.front(), b = cells[std::min<std::size_t>(2, cells.size() - 1)];
  const double want = std::atan2(b.y - a.y, b.x - a.x);
  const double turn = std::abs(std::remainder(want - heading_, 2.0 * std::numbers::pi));
  // Whole steps of turning only: a part of a step's turn is made while moving on. Cut in
  // double before the cast (a turn rate near 0 would overflow int), at 64 steps: each
  // wait is a loop step of the path's cost, and a turn that long is no way anyway.
  const double steps = std::min(turn / turn_per_step_ * params_.turn_cost, 64.0);
  return static_cast<int>(steps);
}

double GaPlanner::score(const std::vector<Cell>& cells, int delay) const {
  return map_.pathCost(cells, delay + turnDelay(cells));
}

double GaPlanner::segmentCost(Cell a, Cell b, double arc0, double& arc_out) {
  // The map along the straight run a -> b, each cell at its time layer.
  scratch_.clear();
  scratch_.push_back(a);
  appendLine(a, b, scratch_);
  double total = 0.0, arc = arc0;
  for (std::size_t k = 1; k < scratch_.size(); ++k) {
    const Cell p = scratch_[k - 1], c = scratch_[k];
    arc += (p.x != c.x && p.y != c.y) ? 1.4142135623730951 : 1.0;
    total += map_.cost(map_.layerAt(arc), c);
  }
  arc_out = arc;
  return total;
}

void GaPlanner::buildPolyline(const Individual& b, const PlanningProblem& problem) {
  const std::size_t len = map_.effectiveLength(b.cells);
  const bool at_goal = map_.goalCell() && b.cells[len - 1] == *map_.goalCell();
  polyline_.clear();
  polyline_.push_back(problem.robot);
  if (len == 1) {
    // The robot already stands in the goal's cell: step onto the goal.
    if (at_goal) polyline_.push_back(map_.goal());
    return;
  }
  // Map cost and arc length up to each cell of the path (after the wait).
  prefix_cost_.assign(len, 0.0);
  prefix_arc_.assign(len, b.delay / (map_.resolution() / problem.step()));
  for (std::size_t k = 1; k < len; ++k) {
    const Cell p = b.cells[k - 1], c = b.cells[k];
    prefix_arc_[k] = prefix_arc_[k - 1] + ((p.x != c.x && p.y != c.y) ? 1.4142135623730951 : 1.0);
    prefix_cost_[k] = prefix_cost_[k - 1] + map_.cost(map_.layerAt(prefix_arc_[k]), c);
  }
  // Greedy shortcuts: from cell i, jump to the farthest j whose straight run costs no
  // more on the map than the cells it replaces (so smoothing never adds risk).
  std::size_t i = 0;
  const std::size_t look = static_cast<std::size_t>(params_.smooth_lookahead);
  while (i + 1 < len) {
    std::size_t next = i + 1;
    for (std::size_t j = std::min(len - 1, i + look); j > i + 1; --j) {
      double arc_end = 0.0;
      const double c = segmentCost(b.cells[i], b.cells[j], prefix_arc_[i], arc_end);
      if (c <= prefix_cost_[j] - prefix_cost_[i] + 1e-6) {
        next = j;
        break;
      }
    }
    polyline_.push_back(map_.toWorld(b.cells[next]));
    i = next;
  }
  if (at_goal) polyline_.back() = map_.goal();
}

}  // namespace gaplan
