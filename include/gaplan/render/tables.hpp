#pragma once
// Bench results as text tables (what `gaplan bench` prints): the paper's layout,
// one block per planner, and the per-generation convergence.

#include <string>

#include "gaplan/suite/bench.hpp"

namespace gaplan {

// The suite's header line, the paper's Table 1 beside table1, then every planner's rows.
std::string benchTableText(const BenchResult& result);
// The GA's min and mean cost per generation, per planner and row (planners without
// generations are left out).
std::string convergenceText(const BenchResult& result);

}  // namespace gaplan
