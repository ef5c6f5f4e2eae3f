#pragma once
// Charts as SVG text: the GA's convergence (the paper's Figure 2) and a suite's
// comparison of planners.

#include <string>
#include <string_view>
#include <vector>

#include "gaplan/planning/planner.hpp"
#include "gaplan/suite/bench.hpp"

namespace gaplan {

// Min and mean cost per generation. An empty history gives a chart that says so.
std::string convergenceSvg(const std::vector<GenerationStats>& history, std::string_view title);

// One panel each for average steps, average collisions and median planning time
// (ms); per row of the suite, one bar per planner (whiskers: + one sample std for
// steps and collisions).
std::string benchSvg(const BenchResult& result);

}  // namespace gaplan
