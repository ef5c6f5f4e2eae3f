#include "gaplan/baselines/straight.hpp"

#include "gaplan/planning/pursuit.hpp"

namespace gaplan {

bool StraightPlanner::plan(const PlanningProblem& pr, const Deadline& /*one unit of work*/,
                           Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  const auto heading = goalHeading(pr);
  if (!heading) return false;  // nothing to drive at
  const Vec2 dir = heading->dir;
  const double dist =
      std::min(heading->distance, pr.sensor_range);  // a bearing: one sensor range on
  const double step = pr.step();
  for (double s = step; s < dist + step; s += step)
    out.path.push_back(pr.robot + dir * std::min(s, dist));
  out.command = trackPath(pr, out.path);
  return true;
}

}  // namespace gaplan
