#pragma once
// The genetic algorithm of Koryakovskiy, Nguyen and Lee with a local map: a
// population of 3-point Bezier paths from the robot to the map's border, evolved
// by crossover where two paths intersect, Bezier mutation and taboo.

#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/ga/exploration.hpp"
#include "gaplan/ga/ga_params.hpp"
#include "gaplan/geometry/random.hpp"
#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/planner.hpp"

namespace gaplan {

// A plan holds at most this many points (the simulator executes the first; a path
// over the largest default map has fewer than 9,000): a coarse map over a tiny step,
// one cell 10^9 steps, would otherwise give kMaxResampledPoints (64 MiB) a cycle.
inline constexpr std::size_t kMaxGaPlanPoints = std::size_t{1} << 16;

// What the GA will hold at most on a problem of this shape: its map (S x S cells,
// per time layer), the population's paths and the plan's points.
Need gaNeed(const GaParams& p, const ProblemShape& shape);

class GaPlanner final : public Planner {
 public:
  explicit GaPlanner(GaParams params = {}, std::uint64_t seed = 1);

  std::string_view name() const override { return "ga"; }
  void reset(std::uint64_t seed) override;
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;
  const LocalMap* localMap() const override { return &map_; }

  const GaParams& params() const { return params_; }
  // Goal knowledge "none": what the planner has seen so far (reset by reset()).
  const ExplorationMemory& exploration() const { return explore_; }

  // The pieces of the algorithm, public so that tests can check each one.
  struct Individual {
    std::vector<Cell> cells;  // from the map centre to an end cell, 8-connected
    int delay = 0;  // steps to wait in the centre before setting off
    double cost = 0.0;
    bool used = false;
    int taboo_until = -1;  // taboo while the iteration counter is below this
  };
  // Builds the map and the initial population (steps 1 and 2).
  void initialise(const PlanningProblem& problem);
  // One generation (steps 4 and 5); returns its min and mean cost.
  GenerationStats generation();
  const std::vector<Individual>& population() const { return pop_; }
  const Individual& best() const;
  // Crossover at a random common cell other than the start; false when none.
  bool crossover(const std::vector<Cell>& a, const std::vector<Cell>& b, std::vector<Cell>& c1,
                 std::vector<Cell>& c2);
  // Bezier mutation of a middle gene; false when the path is too short.
  bool mutate(const std::vector<Cell>& in, std::vector<Cell>& out);

 private:
  void ensureBuffers();
  void setExplorationEnds(const PlanningProblem& problem);
  void buildPolyline(const Individual& best, const PlanningProblem& problem);
  double segmentCost(Cell a, Cell b, double arc0, double& arc_out);
  int mutateDelay(int delay);
  void randomPath(Cell end, std::vector<Cell>& out);
  // The cells of a path of the previous cycle (world points), continued from the
  // robot's new position to the border.
  bool seedFrom(const std::vector<Vec2>& previous, std::vector<Cell>& out);
  void rememberRunnersUp(std::size_t best_index);
  void removeLoops(std::vector<Cell>& path);
  bool intersects(const std::vector<Cell>& a, const std::vector<Cell>& b);
  void markCells(const std::vector<Cell>& a);
  std::size_t maxLength() const { return static_cast<std::size_t>(6 * map_.size()); }
  Vec2 clampToMap(Vec2 p) const;

  GaParams params_;
  Rng rng_;
  LocalMap map_;
  StaticField field_;  // the static map's clearance and way round, rebuilt only when it changes
  std::vector<Individual> pop_;
  std::vector<int> order_;
  std::vector<Cell> child_[2], mutant_, scratch_;
  std::vector<Vec2> polyline_;
  std::vector<double> prefix_cost_, prefix_arc_;  // along the best path, for smoothing
  std::vector<std::pair<int, int>> cuts_;
  std::vector<int> stamp_, stamp_index_;
  int stamp_id_ = 0;
  int iteration_ = 0;
  // Warm start: the previous best path, in world coordinates.
  std::vector<Vec2> previous_;
  int previous_delay_ = 0;
  // The next best paths of the previous cycle (world points of their cells) and waits.
  std::vector<std::vector<Vec2>> runners_up_;
  std::vector<int> runners_up_delay_;
  int runners_up_count_ = 0;
  int buffer_size_ = -1;
  ExplorationMemory explore_;
};

}  // namespace gaplan
