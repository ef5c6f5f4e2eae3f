#include "gaplan/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "gaplan/geometry/sweep.hpp"
#include "gaplan/world/obstacle_index.hpp"

namespace gaplan {
namespace {

// Picks how long one index build serves: obstacles should not move more than half
// a grid cell in that time, so queries stay tight; at most 50 cycles.
double indexWindow(const Scenario& s, double vmax, double cell) {
  const double dt = s.time_step;
  const double whole = (s.max_steps + 1) * dt;
  if (vmax <= 0.0) return whole;
  return std::clamp(0.5 * cell / vmax, dt, std::min(whole, 50.0 * dt));
}

}  // namespace

Timing timingOf(std::vector<double> v) {
  Timing t;
  if (v.empty()) return t;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  t.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  t.p99 = v[std::min(n - 1, static_cast<std::size_t>(std::ceil(0.99 * n)) - 1)];
  t.max = v.back();
  return t;
}

RunResult simulate(const Scenario& sc, Planner& planner, const RunOptions& options) {
  RunResult res;
  planner.reset(sc.planner.seed);
  const World& world = sc.world;
  const auto& obs = sc.obstacles;
  const double dt = sc.time_step, step = sc.step();
  const double R = sc.robot.radius;
  const double tol = sc.goalTolerance();

  double vmax = 0.0, rmax = 0.0;
  for (const auto& o : obs) {
    vmax = std::max(vmax, maxSpeed(o));
    rmax = std::max(rmax, o.radius);
  }
  const double cell = std::max(sc.robot.sensor_range, 2.0 * step + R);
  const double window = indexWindow(sc, vmax, cell);
  ObstacleIndex index;

  // Per obstacle: in contact at the end of the last step; when and where last seen.
  std::vector<std::uint8_t> in_contact(obs.size(), 0);
  std::vector<int> touched(obs.size(), -1);
  std::vector<double> seen_t(obs.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<Vec2> seen_p(obs.size());
  std::vector<std::uint32_t> candidates, contact_list, next_contacts;
  std::vector<ObservedObstacle> visible;
  std::vector<double> breaks;
  Plan plan;
  res.plan_ms.reserve(static_cast<std::size_t>(sc.max_steps));

  Vec2 robot = sc.robot.start;
  res.min_clearance = std::numeric_limits<double>::infinity();
  const double reach = std::max(sc.robot.sensor_range, step + R);

  for (int k = 0; k < sc.max_steps; ++k) {
    if (distance(robot, sc.robot.goal) <= tol) {
      res.reached = true;
      break;
    }
    const double t = k * dt;
    if (!index.covers(t) || !index.covers(t + dt)) index.build(obs, world, t, window, cell);
    candidates.clear();
    index.query(robot, reach, candidates);
    std::sort(candidates.begin(), candidates.end());  // file order: deterministic

    // Observe: what is within sensor range now, with estimated velocities.
    visible.clear();
    for (const std::uint32_t i : candidates) {
      const auto s = stateAt(obs[i], world, t);
      if (!s) continue;
      if (distance(s->p, robot) > sc.robot.sensor_range + obs[i].radius) continue;
      Vec2 v = s->v;
      if (obs[i].tracked()) {
        // Tracks: the velocity is a finite difference of what was seen before.
        v = std::isnan(seen_t[i]) || seen_t[i] >= t ? Vec2{} : (s->p - seen_p[i]) / (t - seen_t[i]);
      }
      seen_t[i] = t;
      seen_p[i] = s->p;
      visible.push_back({obs[i].id, s->p, v, obs[i].radius});
      res.any_obstacle_seen = true;
    }

    PlanningProblem pr;
    pr.time = t;
    pr.robot = robot;
    pr.robot_radius = R;
    pr.max_speed = sc.robot.max_speed;
    pr.time_step = dt;
    pr.sensor_range = sc.robot.sensor_range;
    pr.bounds = world.bounds;
    pr.obstacles = visible;
    const double to_goal = distance(robot, sc.robot.goal);
    pr.goal.knowledge = sc.robot.goal_knowledge;
    if (pr.goal.knowledge != GoalKnowledge::kPosition && to_goal <= sc.robot.sensor_range)
      pr.goal.knowledge = GoalKnowledge::kPosition;  // the goal is in sight
    if (pr.goal.knowledge == GoalKnowledge::kPosition) pr.goal.position = sc.robot.goal;
    if (pr.goal.knowledge == GoalKnowledge::kBearing) pr.goal.bearing = (sc.robot.goal - robot) / to_goal;

    const auto t0 = std::chrono::steady_clock::now();
    planner.plan(pr, plan);
    const auto t1 = std::chrono::steady_clock::now();
    res.plan_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (!plan.history.empty()) {
      if (res.convergence.size() < plan.history.size()) res.convergence.resize(plan.history.size());
      for (std::size_t g = 0; g < plan.history.size(); ++g) {
        res.convergence[g].min += plan.history[g].min;
        res.convergence[g].mean += plan.history[g].mean;
      }
    }

    // Move: towards path[1], never faster than max_speed, never out of the world.
    Vec2 target = plan.path.size() > 1 ? plan.path[1] : robot;
    if (!isFinite(target)) target = robot;
    Vec2 d = target - robot;
    const double len = norm(d);
    if (len > step) d = d * (step / len);
    const Vec2 next = world.bounds.clamp(robot + d);

    // Contacts over the whole step: both bodies move linearly between breakpoints.
    bool any_contact = false;
    next_contacts.clear();
    for (const std::uint32_t i : candidates) {
      const Obstacle& o = obs[i];
      touched[i] = k;
      double a = t, b = t + dt;
      if (o.tracked()) {
        a = std::max(a, o.track.front().t);
        b = std::min(b, o.track.back().t);
        if (a >= b) continue;
      }
      breaks.clear();
      breaks.push_back(a);
      appendBreakpoints(o, world, a, b, breaks);
      breaks.push_back(b);
      bool cur = in_contact[i] && a == t;
      const double contact_reach = R + o.radius;
      for (std::size_t q = 1; q < breaks.size(); ++q) {
        const double ta = breaks[q - 1], tb = breaks[q];
        const Vec2 ra = robot + (next - robot) * ((ta - t) / dt);
        const Vec2 rb = robot + (next - robot) * ((tb - t) / dt);
        const Vec2 d0 = stateAt(o, world, ta)->p - ra, d1 = stateAt(o, world, tb)->p - rb;
        res.min_clearance = std::min(res.min_clearance, sweepMinDistance(d0, d1).distance - contact_reach);
        const auto iv = sweepContact(d0, d1, contact_reach);
        if (iv) {
          if (!cur || iv->lo > 0.0) ++res.collisions;
          cur = iv->hi >= 1.0;
          any_contact = true;
        } else {
          cur = false;
        }
      }
      if (b < t + dt) cur = false;  // the track ends within the step
      in_contact[i] = cur ? 1 : 0;
      if (cur) next_contacts.push_back(i);
    }
    // Obstacles in contact last step that were not looked at have drifted away.
    for (const std::uint32_t i : contact_list)
      if (touched[i] != k) in_contact[i] = 0;
    contact_list.swap(next_contacts);
    if (any_contact) ++res.collision_steps;

    res.path_length += distance(robot, next);
    if (options.on_step) {
      StepRecord rec;
      rec.step = k;
      rec.time = t;
      rec.robot = robot;
      rec.next = next;
      rec.plan = &plan;
      rec.visible = visible;
      rec.contact = any_contact;
      options.on_step(rec);
    }
    robot = next;
    res.steps = k + 1;
  }
  if (!res.reached && distance(robot, sc.robot.goal) <= tol) res.reached = true;
  if (!res.reached) res.steps = sc.max_steps;
  const double cycles = static_cast<double>(res.plan_ms.size());
  for (auto& g : res.convergence) {
    g.min /= cycles;
    g.mean /= cycles;
  }
  res.final_position = robot;
  return res;
}

}  // namespace gaplan
