#include "gaplan/baselines/astar.hpp"

#include "gaplan/planning/pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace gaplan {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
// The goal lies within half a cell diagonal of its cell's centre.
constexpr double kHalfDiagonal = 0.5 * kSqrt2 + 1e-9;

// A min-heap on f; equal f pops the lower node index, so runs are reproducible.
struct HeapLess {
  template <class T>
  bool operator()(const T& a, const T& b) const {
    return a.f > b.f || (a.f == b.f && a.node > b.node);
  }
};

}  // namespace

CostMapParams AstarPlanner::defaultMap() {
  // The GA's map as it was before its inflation went to 0 (GaParams::map): A* has no
  // safety filter, so it keeps the tenth of a cell off the discs.
  CostMapParams m;
  m.fitness = Fitness::kPaper;
  return m;
}

Need astarNeed(const CostMapParams& map, const ProblemShape& s) {
  CostMapParams p = map;
  p.fitness = Fitness::kPaper;
  const MapShape m = mapShape(p, s.step(), s.sensor_range);
  const double n = static_cast<double>(m.size) * m.size + 1;
  // Map: the layer, walls-and-Path and end costs (floats). Per node: g, parent, two
  // stamps, nine heap items (reserved), a path cell and a polyline point.
  const double bytes = n * 12.0 + n * (8 + 4 + 4 + 4 + 9 * 16 + 8 + 16);
  Need need;
  // The plan: at most every cell, a diagonal each, at one point a step.
  need.path_points =
      std::min(static_cast<double>(kMaxAstarPlanPoints), n * kSqrt2 * m.resolution / s.step() + 2);
  need.bytes = bytes + need.path_points * sizeof(Vec2);
  need.what =
      fmt::format("a map of {} x {} cells and its search ({})", m.size, m.size, bytesText(bytes));
  return need;
}

AstarPlanner::AstarPlanner(CostMapParams map) : params_(map) { params_.fitness = Fitness::kPaper; }

void AstarPlanner::reset(std::uint64_t) {
  field_.clear();
  cells_.clear();
  expanded_ = 0;
}

StaticFieldSpec AstarPlanner::fieldSpec(const PlanningProblem& pr) const {
  const double res = mapShape(params_, pr.step(), pr.sensor_range).resolution;
  return {0.5 * res, pr.robot_radius + (params_.inflation + params_.static_inflation + 1.0) * res};
}

void AstarPlanner::prepare(const PlanningProblem& pr) {
  prepareStaticField(field_, pr, fieldSpec(pr));
}

void AstarPlanner::ensureBuffers() {
  const int s = map_.size();
  if (buffer_size_ == s) return;
  buffer_size_ = s;
  const std::size_t n = static_cast<std::size_t>(s) * s + 1;
  g_.assign(n, 0.0);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
  cycle_ = 0;
  // Every node is pushed at most once per improvement; 9 per node bounds it.
  heap_.reserve(9 * n);
  cells_.reserve(n);
  polyline_.reserve(n);
}

double AstarPlanner::heuristic(Cell c) const {
  // Any path on to an end cell e costs at least step_cost |c - e| + border_weight
  // |e - goal|, so at least min(step_cost, border_weight) |c - goal| (less half a
  // cell diagonal when e is the goal cell, whose end cost is 0). Consistent: it
  // changes by at most step_cost per cell of travel.
  const Vec2 gc = (map_.goal() - map_.toWorld({0, 0})) / map_.resolution();
  const double d = distance(Vec2{double(c.x), double(c.y)}, gc);
  const double w = std::min(params_.step_cost, params_.border_weight);
  return w * std::max(0.0, d - kHalfDiagonal);
}

bool AstarPlanner::plan(const PlanningProblem& pr, const Deadline& deadline, Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  cells_.clear();
  expanded_ = 0;
  const bool statics = updateStaticField(field_, pr, fieldSpec(pr), params_.reroute_patience);
  map_.build(pr, params_, statics ? &field_ : nullptr);
  ensureBuffers();
  if (pr.goal.knowledge == GoalKnowledge::kNone) return false;
  const int end = search(deadline, pr.goal.knowledge == GoalKnowledge::kPosition);
  if (end < 0) return false;
  writePlan(pr, end, out);
  return true;
}

double AstarPlanner::endShift() const {
  // Every path ends exactly once, so shifting all end costs by their minimum keeps
  // the order of paths and makes the last edge non-negative (the bearing penalty
  // can be negative at the corners), as Dijkstra and A* need.
  const auto goal_cell = map_.goalCell();
  float min_end = goal_cell ? map_.endCost(*goal_cell) : std::numeric_limits<float>::infinity();
  for (int k = 0, n = map_.borderCount(); k < n; ++k)
    min_end = std::min(min_end, map_.endCost(map_.borderCell(k)));
  return min_end;
}

int AstarPlanner::search(const Deadline& deadline, bool use_h) {
  const int s = map_.size();
  const int sink = s * s;
  if (++cycle_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    cycle_ = 1;
  }
  const auto goal_cell = map_.goalCell();
  auto index = [s](Cell c) { return c.y * s + c.x; };
  auto relax = [&](int node, int from, double g, double h) {
    if (closed_[node] == cycle_) return;
    if (seen_[node] == cycle_ && g_[node] <= g) return;
    seen_[node] = cycle_;
    g_[node] = g;
    parent_[node] = from;
    heap_.push_back({g + h, node});
    std::push_heap(heap_.begin(), heap_.end(), HeapLess{});
  };
  const double shift = endShift();
  auto h = [&](Cell c) { return use_h ? std::max(0.0, heuristic(c) - shift) : 0.0; };

  heap_.clear();
  const Cell start = map_.centre();
  relax(index(start), -1, 0.0, h(start));
  int last = -1;  // the last cell expanded: A*'s most promising so far
  while (!heap_.empty()) {
    // Out of time: the path to the last cell expanded, scored without its end penalty.
    if ((expanded_ & 255) == 255 && deadline.passed()) return last;
    std::pop_heap(heap_.begin(), heap_.end(), HeapLess{});
    const int node = heap_.back().node;
    heap_.pop_back();
    if (closed_[node] == cycle_) continue;
    closed_[node] = cycle_;
    ++expanded_;
    if (node == sink) return parent_[sink];
    last = node;
    const Cell c{node % s, node / s};
    const double g = g_[node];
    const bool is_goal = goal_cell && c == *goal_cell;
    // An end cell leads to the sink at its border penalty (0 for the goal cell).
    if (is_goal || map_.isBorder(c)) relax(sink, node, g + (map_.endCost(c) - shift), 0.0);
    if (is_goal) continue;  // a path that enters the goal cell stops there
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!map_.inside(n)) continue;
        const double d = (dx != 0 && dy != 0) ? kSqrt2 : 1.0;
        // The same sum as LocalMap::pathCost, term by term.
        relax(index(n), node, g + (params_.step_cost * d + map_.cost(0, n)), h(n));
      }
    }
  }
  return -1;
}

void AstarPlanner::writePlan(const PlanningProblem& pr, int end, Plan& out) {
  const int s = map_.size();
  const auto goal_cell = map_.goalCell();
  for (int node = end; node >= 0; node = parent_[node]) cells_.push_back({node % s, node / s});
  std::reverse(cells_.begin(), cells_.end());
  // The same sum as LocalMap::pathCost: the path's cells, then its end penalty.
  out.cost = g_[end] + map_.endCost(cells_.back());
  polyline_.clear();
  polyline_.push_back(pr.robot);
  for (std::size_t k = 1; k < cells_.size(); ++k) polyline_.push_back(map_.toWorld(cells_[k]));
  if (goal_cell && cells_.back() == *goal_cell) {
    if (cells_.size() > 1)
      polyline_.back() = map_.goal();
    else
      polyline_.push_back(map_.goal());
  }
  out.path.clear();
  resampleAtSteps(polyline_, pr.step(), out.path, kMaxAstarPlanPoints);
  out.command = trackPath(pr, out.path);
}

}  // namespace gaplan
