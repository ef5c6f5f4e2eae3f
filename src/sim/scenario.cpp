#include "gaplan/sim/scenario.hpp"

namespace gaplan {

WorldTruth truthOf(const Scenario& s) {
  return {s.obstacles, s.world, s.robot.goal, s.goalTolerance(), s.max_steps};
}

MadePlanner makePlanner(std::string_view name, const ParamSet& params, const Scenario& s) {
  const WorldTruth truth = truthOf(s);  // copied by the planners that keep it
  return makePlanner(name, params, PlannerContext{s.planner.seed, &truth});
}

}  // namespace gaplan
