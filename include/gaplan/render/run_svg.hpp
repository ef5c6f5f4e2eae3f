#pragma once
// The picture of one run: the world, every obstacle's trail, the robot's path
// coloured by time, contacts, start and goal, and optionally one step's local
// cost map as a heat map. Returns SVG text; writing it is the caller's business.

#include <string>

#include "gaplan/render/recorder.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan {

struct RunSvgOptions {
  std::string title;           // "" : the scenario's name and the planner
  int width = 760;             // px of the world's longer side
  int map_step = -1;           // draw the recorded cost map of this step (< 0: none)
  int max_trail_points = 400;  // per obstacle; longer runs are subsampled
};

std::string runSvg(const Scenario& scenario, const Recording& recording, const RunResult& result,
                   const RunSvgOptions& options = {});

}  // namespace gaplan
