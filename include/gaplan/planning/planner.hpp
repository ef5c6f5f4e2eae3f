#pragma once
// The one planner interface: the GA and every baseline implement it; the
// simulator and the benchmark know only this.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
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
  // repeated point is a wait.
  std::vector<Vec2> path;
  // What the robot is to do over the next cycle (world/robot.hpp): the simulator
  // executes it, clamped to the robot's limits. Planners that plan paths set it with
  // the shared tracker (planning/pursuit.hpp); a plan without one is tracked by the
  // simulator (for a holonomic robot without acceleration limit: towards path[1], at
  // most one step, as before commands).
  std::optional<VelocityCommand> command;
  double cost = 0.0;                     // the planner's own score of the path (lower is better)
  std::vector<GenerationStats> history;  // per generation, for planners that have them

  void clear() {
    path.clear();
    history.clear();
    command.reset();
    cost = 0.0;
  }
};

// When a planning cycle must end (OMPL's termination condition, reduced to a time):
// a robot's control loop has a period. Planners check it between units of work (a
// GA generation, a batch of A* expansions, a ring of candidate velocities) and then
// return their best answer so far; the first unit always runs, so a plan exists.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  // No limit: the planner does all its work (the simulator's default, so runs
  // repeat bit for bit whatever the machine's speed).
  static Deadline none() { return Deadline(); }
  static Deadline at(Clock::time_point t) { return Deadline(t); }
  static Deadline after(std::chrono::nanoseconds budget) { return Deadline(Clock::now() + budget); }

  bool limited() const { return limited_; }
  // Reads the clock only when limited.
  bool passed() const { return limited_ && Clock::now() >= at_; }
  Clock::time_point time() const { return at_; }

 private:
  Deadline() = default;
  explicit Deadline(Clock::time_point t) : at_(t), limited_(true) {}
  Clock::time_point at_{};
  bool limited_ = false;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string_view name() const = 0;
  // Forget everything from an earlier run and reseed the planner's own generator.
  virtual void reset(std::uint64_t seed) = 0;
  // Builds what the planner derives from the problem's static map before its first
  // cycle (its static field: the clearance, the cells the robot's disc may stand on,
  // the navigation function when the goal's position is known), so that no cycle pays
  // for it. Call it after reset() with the first cycle's problem, and again when a new
  // map is given. Optional: a planner not prepared builds the same in its first cycle,
  // and the runs are the same either way. Planners without a static field do nothing.
  virtual void prepare(const PlanningProblem& problem) { (void)problem; }
  // Plans one cycle into `out` (cleared first), stopping at `deadline` with the best
  // plan so far. Returns false when it has no path, in which case out.path holds
  // just the robot (stay).
  virtual bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) = 0;
  // Without a deadline. (Derived classes say `using Planner::plan;` to keep it.)
  bool plan(const PlanningProblem& problem, Plan& out) {
    return plan(problem, Deadline::none(), out);
  }
  // The cost map of the last cycle, for planners that build one (pictures, replay).
  virtual const LocalMap* localMap() const { return nullptr; }
};

// The most points resampleAtSteps appends (64 MiB). At the default map resolution (one
// cell a step) a path through every cell of the largest map (1001 x 1001) stays below
// it; a longer one (a coarse resolution over a tiny step, a step under the precision
// of the coordinates) is cut there, every gap still within one step.
inline constexpr std::size_t kMaxResampledPoints = std::size_t{1} << 22;

// Appends to `out` the points of the polyline `points` at arc lengths 0, step,
// 2 step, ... and finally its end (so the last gap may be shorter). Appends at most
// kMaxResampledPoints points (the first ones: every gap stays at most one step); a
// step that is not a positive finite number appends just the first point (stay).
// `max_points` lowers that cap (a planner that bounds its plans, planning/budget.hpp).
void resampleAtSteps(const std::vector<Vec2>& points, double step, std::vector<Vec2>& out,
                     std::size_t max_points = kMaxResampledPoints);

}  // namespace gaplan
