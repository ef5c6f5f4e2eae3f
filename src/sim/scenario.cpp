#include "gaplan/sim/scenario.hpp"

#include <cmath>

namespace gaplan {

double RobotSpec::startHeading() const {
  if (!std::isnan(heading)) return heading;
  const Vec2 d = goal - start;
  return d == Vec2{} ? 0.0 : std::atan2(d.y, d.x);
}

WorldTruth truthOf(const Scenario& s) {
  return {s.obstacles, s.world, s.robot.goal, s.goalTolerance(), s.max_steps};
}

MadePlanner makePlanner(std::string_view name, const ParamSet& params, const Scenario& s) {
  const WorldTruth truth = truthOf(s);  // copied by the planners that keep it
  return makePlanner(name, params, PlannerContext{s.planner.seed, &truth});
}

}  // namespace gaplan
