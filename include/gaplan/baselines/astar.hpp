#pragma once
// A* over the GA's own local map: the best 8-connected path on the same snapshot
// the GA searches with its population, from the robot to a border cell (plus that
// cell's border penalty) or to the goal cell. What the GA would find with an
// exhaustive search of its own cost function.

#include <cstdint>
#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/planner.hpp"

namespace gaplan {

// A plan holds at most this many points (as the GA's, kMaxGaPlanPoints).
inline constexpr std::size_t kMaxAstarPlanPoints = std::size_t{1} << 16;

// What astar will hold at most: its map (one layer) and per cell its search state.
Need astarNeed(const CostMapParams& map, const ProblemShape& shape);

class AstarPlanner final : public Planner {
 public:
  // A default CostMapParams (inflation 0.1, unlike the GA's 0) scored with the paper's snapshot
  // fitness.
  static CostMapParams defaultMap();

  // `map` is the cost map to search; its fitness is forced to the paper's snapshot.
  explicit AstarPlanner(CostMapParams map = defaultMap());

  std::string_view name() const override { return "astar"; }
  void reset(std::uint64_t seed) override;
  void prepare(const PlanningProblem& problem) override;
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;
  const LocalMap* localMap() const override { return &map_; }

  // The cells of the last path found, from the map centre to its end cell.
  const std::vector<Cell>& cells() const { return cells_; }
  // Nodes expanded in the last cycle (for tests and benchmarks).
  std::size_t expanded() const { return expanded_; }

 private:
  struct HeapItem {
    double f;
    int node;
  };
  void ensureBuffers();
  double heuristic(Cell c) const;
  // The least end cost over the end cells, which every end cost is shifted by.
  double endShift() const;
  // The search over map_ (use_h: with the heuristic; without it, Dijkstra): the last
  // cell of the best path found, the last cell expanded when the deadline stopped it
  // (scored without its end penalty), or -1 when no end was reached.
  int search(const Deadline& deadline, bool use_h);
  // The plan along the cells from the centre to `end`: its cost, path and command.
  void writePlan(const PlanningProblem& problem, int end, Plan& out);
  // The static field: at half the map's cells, its clearance known as far as the map's
  // costs reach.
  StaticFieldSpec fieldSpec(const PlanningProblem& problem) const;

  CostMapParams params_;
  LocalMap map_;
  StaticField field_;  // static geometry on the map, the way round as border penalty
  // Per node (S x S cells, then the sink that every end cell leads to): best cost so
  // far, parent, and the stamp of the cycle that last touched it.
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> seen_, closed_;
  std::uint32_t cycle_ = 0;
  std::vector<HeapItem> heap_;
  std::vector<Cell> cells_;
  std::vector<Vec2> polyline_;
  std::size_t expanded_ = 0;
  int buffer_size_ = -1;
};

}  // namespace gaplan
