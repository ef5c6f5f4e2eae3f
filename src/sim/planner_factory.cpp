#include "gaplan/sim/planner_factory.hpp"

#include <fmt/format.h>

#include "gaplan/baselines/straight.hpp"
#include "gaplan/ga/ga_planner.hpp"

namespace gaplan {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"ga", "ga-paper", "straight"};
  return names;
}

MadePlanner makePlanner(std::string_view name, const ParamSet& params, const Scenario& scenario) {
  (void)scenario;
  MadePlanner m;
  if (name == "ga" || name == "ga-paper") {
    GaParams p;
    if (name == "ga-paper") p.map.fitness = Fitness::kPaper;
    m.error = applyGaParams(params, p);
    if (m.error.empty()) m.planner = std::make_unique<GaPlanner>(p, scenario.planner.seed);
    return m;
  }
  if (!params.empty()) {
    m.error = fmt::format("{}: unknown parameter of planner {}", params.front().key, name);
    return m;
  }
  if (name == "straight") {
    m.planner = std::make_unique<StraightPlanner>();
    return m;
  }
  m.error = fmt::format("unknown planner \"{}\" (known: {})", name, fmt::join(plannerNames(), ", "));
  return m;
}

}  // namespace gaplan
