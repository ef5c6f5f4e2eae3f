#pragma once
// The one planner interface: the GA and every baseline implement it; the
// simulator and the benchmark know only this.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

class LocalMap;

// The min and mean cost of one GA generation (the data of the paper's Figure 2).
struct GenerationStats {
  double min = 0.0;
  double mean = 0.0;
};

struct Plan {
  // path[0] is the robot; path[k] is where the robot plans to be after k cycles.
  // Consecutive points are at most one step (max_speed x time_step) apart; a
  // repeated point is a wait. The simulator executes path[1].
  std::vector<Vec2> path;
  double cost = 0.0;                     // the planner's own score of the path (lower is better)
  std::vector<GenerationStats> history;  // per generation, for planners that have them

  void clear() {
    path.clear();
    history.clear();
    cost = 0.0;
  }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string_view name() const = 0;
  // Forget everything from an earlier run and reseed the planner's own generator.
  virtual void reset(std::uint64_t seed) = 0;
  // Plans one cycle into `out` (cleared first). Returns false when it has no path,
  // in which case out.path holds just the robot (stay).
  virtual bool plan(const PlanningProblem& problem, Plan& out) = 0;
  // The cost map of the last cycle, for planners that build one (pictures, replay).
  virtual const LocalMap* localMap() const { return nullptr; }
};

// Appends to `out` the points of the polyline `points` at arc lengths 0, step,
// 2 step, ... and finally its end (so the last gap may be shorter).
void resampleAtSteps(const std::vector<Vec2>& points, double step, std::vector<Vec2>& out);

}  // namespace gaplan
