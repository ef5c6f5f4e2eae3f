#pragma once
// Makes any planner by name: the GA and every baseline.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/planning/planner.hpp"
#include "gaplan/sim/scenario.hpp"

namespace gaplan {

struct MadePlanner {
  std::unique_ptr<Planner> planner;
  std::string error;  // "" on success, else "key: what is wrong" or an unknown name
};

// The names `makePlanner` knows, in the order tables show them.
const std::vector<std::string>& plannerNames();

// `scenario` is given for planners that may know more than the robot sees (the
// oracle); it must outlive the planner.
MadePlanner makePlanner(std::string_view name, const ParamSet& params, const Scenario& scenario);

}  // namespace gaplan
