#pragma once
// Cluttered corridors (the `clutter` and `clutter-dynamic` suites): the obstacle
// fields of Perille et al., "Benchmarking Metric Ground Navigation" (BARN, 2020),
// drawn by their cellular automaton, as a static occupancy grid the robot knows.

#include <cstdint>
#include <memory>
#include <vector>

#include "gaplan/geometry/random.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/harness.hpp"

namespace gaplan {

// The cellular automaton of BARN: a field of `cols` x `rows` cells whose two side
// columns are walls; every other cell is filled with probability `fill`; then
// `smoothing` times, all cells at once, a cell with more than 4 of its 8 neighbours
// filled becomes filled and one with fewer than 2 becomes empty (beyond the side
// walls counts as filled, beyond the two open ends as empty). More fill, fewer
// smoothing passes: narrower, more tortuous gaps. Row 0 is the field's entry.
std::vector<std::uint8_t> clutterField(int cols, int rows, double fill, int smoothing, Rng& rng);
// One smoothing pass of that rule over a field (row-major, `cols` x `rows`).
void clutterSmooth(std::vector<std::uint8_t>& field, int cols, int rows);

// The set-up of the benchmark: a 0.2 m disc robot at 2 m/s, time step 0.05 s
// (0.1 m a step), sensor 3 m (a local map of 61 x 61 cells), in a corridor 4.5 m wide
// (30 cells of 0.15 m) and 11.1 m long: 3.3 m open, the 4.5 m field, 3.3 m open;
// from (2.25, 0.55) to (2.25, 10.55), 10 m (100 steps) straight.
struct ClutterLayout {
  static constexpr double kCell = 0.15;
  static constexpr int kCols = 30;
  static constexpr int kRows = 74;      // the whole corridor
  static constexpr int kFieldRow = 22;  // the field's first row
  static constexpr int kFieldRows = 30;
  static constexpr double kRobotRadius = 0.2;
  static constexpr double kSpeed = 2.0;
  static constexpr double kTimeStep = 0.05;
  static constexpr double kSensorRange = 3.0;
  static constexpr int kMaxSteps = 600;
  // Fields whose corridor has no path for the robot's disc are drawn again (BARN
  // drops them too); after this many the run fails loudly instead of looping.
  static constexpr int kMaxAttempts = 1000;
};

// The rows: difficulty graded by the initial fill (BARN's 0.15 to 0.30); the
// smoothing passes go 2, 3, 4 with the run index.
inline constexpr double kClutterFills[] = {0.15, 0.20, 0.25, 0.30};
inline constexpr int kClutterDynamicDiscs = 6;

// Run `run` of row `level` (an index into kClutterFills). With `moving` discs (the
// clutter-dynamic suite), discs of radius 0.2 m at 0.3 to 0.8 m/s start in free space
// (clear of the grid by their radius, 1.5 m or more from start and goal), heading
// across the corridor within 30 degrees. Deterministic in its arguments; the grid
// kept only when the robot's disc has a path (shortestPath finds one).
Scenario clutterScenario(int level, std::uint64_t seed, int run, int moving = 0);

// An all-free occupancy grid of `cols` x `rows` cells of side `cell` from `origin` (the
// static suites' known map, filled in by the caller).
std::shared_ptr<StaticMap> freeGridMap(Vec2 origin, double cell, int cols, int rows);

SuiteDef clutterSuite(std::uint64_t seed, bool dynamic);

// `--robot unicycle` in the static suites (clutter, clutter-dynamic, rooms): a
// Jackal-like base at their 2 m/s, 0.05 s steps: 3 rad/s, 4 m/s^2 (full speed from rest
// in 10 steps), 30 rad/s^2 (the turn rate's limit within two steps).
inline constexpr RobotLimits kJackalLimits{3.0, 4.0, 30.0};

}  // namespace gaplan
