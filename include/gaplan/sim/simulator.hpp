#pragma once
// The receding-horizon loop: observe, plan, move one step, let obstacles move,
// count contacts over the whole step (world/contact.hpp).

#include <functional>
#include <span>
#include <vector>

#include "gaplan/planning/planner.hpp"
#include "gaplan/sim/scenario.hpp"

namespace gaplan {

struct RunResult {
  bool reached = false;
  int steps = 0;             // cycles taken (max_steps when the goal was not reached)
  double path_length = 0.0;  // world units driven
  int collisions = 0;        // contact episodes, per obstacle
  int collision_steps = 0;   // steps with any contact
  // Smallest gap between the robot's and an obstacle's disc over the run, over the
  // obstacles in sensor range (< 0: overlap; infinite when none was ever in range).
  double min_clearance = 0;
  bool any_obstacle_seen = false;
  std::vector<double> plan_ms;               // wall-clock time of each planning cycle
  std::vector<GenerationStats> convergence;  // per generation, averaged over the cycles
  Vec2 final_position;
};

// What the simulator reports after each step (for traces and pictures).
struct StepRecord {
  int step = 0;
  double time = 0.0;  // when the plan was made
  Vec2 robot;         // where the robot was then
  Vec2 next;          // where it was at the end of the step
  const Plan* plan = nullptr;
  std::span<const ObservedObstacle> visible;
  bool contact = false;
};

struct RunOptions {
  // Called after every step (traces, pictures: render/recorder.hpp). Optional.
  std::function<void(const StepRecord&)> on_step;
  // Each planning cycle's deadline, ms after it starts; 0: none. A deadline makes
  // the run depend on the machine's speed, so the same seed no longer repeats it
  // exactly; benchmarks and tests leave it at 0.
  double plan_budget_ms = 0.0;
};

// Drives `scenario` with `planner` (reset with the scenario's seed first).
RunResult simulate(const Scenario& scenario, Planner& planner, const RunOptions& options = {});

// Summary statistics of plan_ms.
struct Timing {
  double median = 0.0, p99 = 0.0, max = 0.0;
};
Timing timingOf(std::vector<double> samples);

}  // namespace gaplan
