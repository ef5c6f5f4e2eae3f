#include "gaplan/baselines/straight.hpp"

namespace gaplan {

bool StraightPlanner::plan(const PlanningProblem& pr, Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  Vec2 dir;
  double dist = 0.0;
  if (pr.goal.knowledge == GoalKnowledge::kPosition) {
    dir = pr.goal.position - pr.robot;
    dist = norm(dir);
    if (dist > 0) dir = dir / dist;
  } else if (pr.goal.knowledge == GoalKnowledge::kBearing) {
    dir = pr.goal.bearing;
    dist = pr.sensor_range;
  } else {
    return false;  // nothing to drive at
  }
  const double step = pr.step();
  for (double s = step; s < dist + step; s += step) out.path.push_back(pr.robot + dir * std::min(s, dist));
  return true;
}

}  // namespace gaplan
