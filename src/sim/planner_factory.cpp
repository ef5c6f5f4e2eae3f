#include "gaplan/sim/planner_factory.hpp"

#include <fmt/format.h>

#include "gaplan/baselines/astar.hpp"
#include "gaplan/baselines/dwa.hpp"
#include "gaplan/baselines/oracle.hpp"
#include "gaplan/baselines/straight.hpp"
#include "gaplan/baselines/vo.hpp"
#include "gaplan/ga/ga_planner.hpp"

namespace gaplan {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"ga", "ga-paper", "straight", "astar",
                                              "dwa", "vo", "oracle"};
  return names;
}

MadePlanner makePlanner(std::string_view name, const ParamSet& params, const Scenario& scenario) {
  (void)scenario;
  MadePlanner m;
  if (name == "ga" || name == "ga-paper") {
    GaParams p = name == "ga-paper" ? GaParams::paper() : GaParams{};
    m.error = applyGaParams(params, p);
    if (m.error.empty()) m.planner = std::make_unique<GaPlanner>(p, scenario.planner.seed);
    return m;
  }
  if (name == "dwa") {
    DwaParams p;
    m.error = applyDwaParams(params, p);
    if (m.error.empty()) m.planner = std::make_unique<DwaPlanner>(p);
    return m;
  }
  if (name == "vo") {
    VoParams p;
    m.error = applyVoParams(params, p);
    if (m.error.empty()) m.planner = std::make_unique<VoPlanner>(p);
    return m;
  }
  if (name == "oracle") {
    OracleParams p;
    m.error = applyOracleParams(params, p);
    const OracleKnowledge know{scenario.obstacles, scenario.world, scenario.robot.goal,
                               scenario.goalTolerance(), scenario.max_steps};
    if (m.error.empty()) m.planner = std::make_unique<OraclePlanner>(know, p);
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
  if (name == "astar") {
    m.planner = std::make_unique<AstarPlanner>();
    return m;
  }
  m.error = fmt::format("unknown planner \"{}\" (known: {})", name, fmt::join(plannerNames(), ", "));
  return m;
}

}  // namespace gaplan
