#pragma once
// The replay page: one self-contained HTML file (inline script and data, nothing
// fetched) that plays a run back with play, pause, step, a time slider and
// toggles for the planned path, the sensor range, the cost map and, when the planner
// was told estimates (noisy sensing, tracks), the obstacles as it believed them.

#include <string>
#include <string_view>

#include "gaplan/render/recorder.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan {

// `recording` should hold the plans (RecorderOptions::plans) and, for the cost-map
// toggle, maps (RecorderOptions::map_budget).
std::string replayHtml(const Scenario& scenario, const Recording& recording,
                       const RunResult& result, std::string_view title);

}  // namespace gaplan
