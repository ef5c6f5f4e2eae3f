#pragma once
// The resource budget: what one run may take. Before anything is allocated, each
// planner (its registry entry's `estimate`, registry.hpp) and the run (sim:
// checkRunBudget) compute from the problem's shape what they will need, and a run
// that would need more than the budget is refused with one message that names the
// limit and the value (docs/bad-inputs.md#the-resource-budget).

#include <cstddef>
#include <cstdint>
#include <string>

#include "gaplan/world/world.hpp"

namespace gaplan {

// 2 GB (decimal): what a run may hold in memory, and the largest output file it may write.
inline constexpr std::uint64_t kDefaultMemoryBudget = 2'000'000'000;
// Steps one run may take (its max_steps). The real suites need at most 400
// (table1, scale) and 120 (crowds); 20,000 steps of the GA at table1's density take
// about 20 s.
inline constexpr std::int64_t kDefaultStepBudget = 20000;

struct ResourceBudget {
  std::uint64_t bytes = kDefaultMemoryBudget;  // memory of one run, and each output's size
  std::int64_t steps = kDefaultStepBudget;     // max_steps of one run
};

// What a planner's structures depend on, known before the run.
struct ProblemShape {
  Bounds bounds;
  double time_step = 1.0;     // s per cycle
  double max_speed = 1.0;     // robot, world units per s
  double robot_radius = 0.0;  // world units
  double sensor_range = 15.0;
  std::size_t obstacles = 0;
  double max_obstacle_radius = 0.0;
  double max_obstacle_speed = 0.0;
  int max_steps = 1000;

  double step() const { return max_speed * time_step; }
};

// What a planner will need: an upper bound of the memory it holds at once, and of
// the points one plan holds (traces and the replay page keep them).
struct Need {
  double bytes = 0.0;  // double: an estimate of an absurd input must not wrap
  double path_points = 1.0;
  std::string what;  // its largest part with the numbers behind it, for messages
};

// "1.5 GB" style, for messages (decimal units; the exact byte count is given beside it).
std::string bytesText(double bytes);

}  // namespace gaplan
