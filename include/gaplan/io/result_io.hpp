#pragma once
// Results and traces as JSON.

#include <cstdio>
#include <string>

#include "gaplan/sim/simulator.hpp"

namespace gaplan {

// The object `gaplan run --json` prints.
std::string runResultToJson(const Scenario& s, std::string_view planner, const RunResult& r);

// One JSON line per step: time, robot, planned path, visible obstacles, contact.
// No wall-clock timings, so the same seed gives the same bytes.
std::string traceLine(const StepRecord& rec);

}  // namespace gaplan
