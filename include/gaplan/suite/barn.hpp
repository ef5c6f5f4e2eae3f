#pragma once
// The `barn` suite: the static worlds of the BARN data set (Perille, Truong, Xiao and
// Stone, "Benchmarking Metric Ground Navigation", SSRR 2020; data/barn/README.md), as
// the BARN Challenge runs them: from (-2.25, 3.0) to (-2.25, 13.0) through tight
// cylinder clutter, within 100 s. The robot is the clutter suites' (a 0.2 m disc at
// 2 m/s, 0.05 s steps, a 3 m sensor; as a unicycle, kJackalLimits).

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/harness.hpp"

namespace gaplan {

// One BARN world: its index in the BARN set (0-299) and its occupied cells
// (column, row) on the grid below.
struct BarnWorld {
  int index = 0;
  std::vector<std::pair<int, int>> cells;
};

struct BarnLayout {
  // The grid of data/barn/worlds.json: cell (col, row) has its centre at
  // (kOriginX + kCell (col + 0.5), kCell (row + 0.5)) and holds a cylinder of radius
  // kCell / 2. Here each occupied cell is a solid square of side kCell: it covers its
  // cylinder, and a diagonal gap between two cylinders is 6 cm wider than between
  // their squares, so the grid is a little harder than the Gazebo world, never easier.
  static constexpr double kCell = 0.15;
  static constexpr double kOriginX = -4.5;
  static constexpr int kCols = 30;  // columns 0 and 29 are walls, as is row 0
  // The data's rows end below y = 9.6; the world goes on, open, past the goal.
  static constexpr int kRows = 94;  // 14.1 m
  static constexpr double kStartX = -2.25, kStartY = 3.0;
  static constexpr double kGoalX = -2.25, kGoalY = 13.0;
  static constexpr int kMaxSteps = 2000;  // the challenge's 100 s at 0.05 s
};

// The split: worlds are tuned on (`tune`, BARN index % 3 == 1) or reported on
// (`report`, index % 3 == 2). The file holds no index divisible by 3: those BARN
// worlds are held back by whoever checks the results.
enum class BarnSplit { kTune = 0, kReport = 1 };
inline bool inBarnSplit(int index, BarnSplit split) {
  return index % 3 == (split == BarnSplit::kTune ? 1 : 2);
}

// The scenario of one world (its name "barn-<index>"). Cells outside the grid are an
// error of the reader's, not checked here.
Scenario barnScenario(const BarnWorld& world, std::uint64_t seed);

// Rows `tune` and `report`; run k of a row is the row's k-th world by BARN index, so
// `--runs 100` runs all 100 of each (with fewer worlds, run k wraps round).
SuiteDef barnSuite(const std::shared_ptr<const std::vector<BarnWorld>>& worlds, std::uint64_t seed);

}  // namespace gaplan
