// Plans with gaplan's GA from the robot's own control loop, without gaplan's
// simulator: each cycle, fill a PlanningProblem from what the sensors report,
// call plan(), and drive towards path[1]. A ROS node would do the same in its
// timer callback, with the obstacles from its tracker.

#include <cstdio>
#include <vector>

#include <gaplan/gaplan.hpp>

int main() {
  gaplan::GaParams params;  // the defaults; see docs/api.md for each field
  params.population = 40;
  if (const std::string bad = params.validate(); !bad.empty()) {
    std::fprintf(stderr, "bad parameters: %s\n", bad.c_str());
    return 1;
  }
  gaplan::GaPlanner planner(params, /*seed=*/7);

  // The robot's world: two discs crossing its way (the "tracker" output).
  struct Disc {
    gaplan::Vec2 p, v;
    double r;
  };
  std::vector<Disc> discs{{{20, 56}, {0, -0.6}, 2.0}, {{30, 42}, {0, 0.5}, 2.5}};
  gaplan::Vec2 robot{5, 50};
  const gaplan::Vec2 goal{45, 50};
  const double dt = 1.0, max_speed = 1.0;

  std::vector<gaplan::ObservedObstacle> seen;  // reused every cycle
  gaplan::Plan plan;
  int cycle = 0;
  for (; cycle < 200 && gaplan::distance(robot, goal) > 0.5; ++cycle) {
    seen.clear();
    for (std::size_t i = 0; i < discs.size(); ++i)
      seen.push_back({static_cast<std::int64_t>(i), discs[i].p, discs[i].v, discs[i].r});

    gaplan::PlanningProblem problem;
    problem.time = cycle * dt;
    problem.robot = robot;
    problem.robot_radius = 0.5;
    problem.max_speed = max_speed;
    problem.time_step = dt;
    problem.sensor_range = 15;
    problem.bounds = {{0, 0}, {50, 100}};
    problem.goal.position = goal;  // knowledge defaults to kPosition
    problem.obstacles = seen;
    if (!planner.plan(problem, plan)) std::fprintf(stderr, "cycle %d: no path, staying\n", cycle);

    // Drive: path[1] is at most one step away. Then the world moves on.
    if (plan.path.size() > 1) robot = plan.path[1];
    for (auto& d : discs) d.p += d.v * dt;
  }
  std::printf("gaplan %s: %s after %d cycles at (%.2f, %.2f), last plan cost %.1f\n",
              std::string(gaplan::version()).c_str(),
              gaplan::distance(robot, goal) <= 0.5 ? "reached the goal" : "stopped", cycle, robot.x,
              robot.y, plan.cost);
  return gaplan::distance(robot, goal) <= 0.5 ? 0 : 1;
}
