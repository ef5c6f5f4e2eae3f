// Driven plans: the plan's choice for a robot that cannot step any way at once. The
// GA's paths are cells, scored as if the robot could follow any of them at full speed;
// a unicycle turns, speeds up and brakes within its limits, so the cheapest cells need
// not be the best drive. The cheapest paths are rolled out with the robot's own model
// from its present state at a few speed profiles and the cheapest rollout is the plan,
// its first control the command (GaParams::drive).

#include <algorithm>
#include <array>
#include <cmath>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/geometry/bezier.hpp"

namespace gaplan {
namespace {

// Full speed; slower throughout; stopping at once (turning towards the path); stopping
// or halving the speed a few cycles on; backing up.
constexpr std::array<GaPlanner::Profile, 8> kProfiles{{
    {1.0, -1, 0.0, false},
    {0.5, -1, 0.0, false},
    {0.0, -1, 0.0, false},
    {1.0, 2, 0.0, false},
    {1.0, 4, 0.0, false},
    {1.0, 2, 0.5, false},
    {1.0, 5, 0.5, false},
    {0.5, -1, 0.0, true},
}};

// The last of points[prog..] the robot has come to: on while the next one is no farther.
std::size_t progressOn(std::span<const Vec2> points, Vec2 at, std::size_t prog) {
  while (prog + 1 < points.size() && distance(at, points[prog + 1]) <= distance(at, points[prog]))
    ++prog;
  return prog;
}

// The pursuit's lookahead point: the first of points[prog + 1..] at least `look` away,
// else the last.
Vec2 aimPoint(std::span<const Vec2> points, Vec2 at, std::size_t prog, double look) {
  for (std::size_t j = prog + 1; j < points.size(); ++j)
    if (distance(at, points[j]) >= look) return points[j];
  return points.back();
}

}  // namespace

std::span<const GaPlanner::Profile> GaPlanner::profiles() { return kProfiles; }

int GaPlanner::rolloutSteps() const {
  if (params_.rollout_steps > 0) return params_.rollout_steps;
  // As far as the map predicts: its last layer with obstacles.
  const double cycles = std::round((map_.layers() - 1) * map_.stepsPerLayer());
  return static_cast<int>(std::clamp(cycles, 1.0, 256.0));
}

SafetyParams GaPlanner::safetyParams() const {
  SafetyParams s;
  s.margin = params_.safety_margin;
  s.uncertainty_sigmas = params_.safety_sigmas;
  s.command_sigmas = params_.command_sigmas;
  s.escape_cycles = params_.escape_cycles;
  return s;
}

void GaPlanner::setDriveState(const PlanningProblem& problem) {
  drive_.on = params_.drive && !problem.stepsAnyWay();
  drive_.steer.model = problem.model;
  drive_.steer.max_speed = problem.max_speed;
  drive_.steer.limits = problem.limits;
  drive_.steer.dt = problem.time_step;
  drive_.pose = {problem.robot, problem.heading};
  drive_.velocity = problem.velocity;
  drive_.step = problem.step();
  near_.clear();
  // Held in place: moving less than a hundredth of a step a cycle (turning on the spot
  // counts as held: the tracker's turn is undone by the next driven plan's otherwise).
  const double creep = 0.01 * problem.step() / problem.time_step;
  const bool at_rest = problem.model == RobotModel::kUnicycle
                           ? std::abs(problem.velocity.v) < creep
                           : norm(problem.velocity.velocity) < creep;
  drive_.resting = at_rest ? drive_.resting + 1 : 0;
  if (!drive_.on) return;
  // Room for twice the most obstacles seen, so that a few more in view later do not
  // allocate in the planning loop.
  if (near_.capacity() < problem.obstacles.size()) near_.reserve(2 * problem.obstacles.size());
  const double horizon = rolloutSteps() * problem.time_step;
  const double band =
      params_.clearance * problem.step() + params_.map.uncertainty_cap * map_.resolution();
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const ObservedObstacle& o = problem.obstacles[i];
    const double radii = o.radius + problem.robot_radius;
    // Out of reach: even heading straight at each other, no rollout comes within the band
    // (and the obstacle's reachable disc, when it has one).
    const double reach = params_.map.reach_time * std::sqrt(std::max(0.0, o.covariance.vv));
    const double gap = distance(o.position, problem.robot) - radii - band - reach;
    if (gap > (problem.max_speed + norm(o.velocity)) * horizon) continue;
    near_.push_back({i, o.position, o.velocity, norm(o.velocity), radii, o.covariance,
                     reachSquared(radii, o.covariance, horizon)});
  }
  // Stalled among static things (GaParams::drive_patience): the tracker plans.
  if (near_.empty() && params_.drive_patience > 0 && drive_.resting > params_.drive_patience)
    drive_.on = false;
}

double GaPlanner::reachSquared(double radii, const AxisCovariance& c, double horizon) const {
  // discGrowth is at most the largest of its terms over the horizon: the fixed rate at
  // the last cycle, the cap, and the reachable disc's.
  const CostMapParams& m = params_.map;
  const double res = map_.resolution();
  double grow =
      std::max({0.0, m.prediction_growth * (horizon / drive_.steer.dt + 1.0), m.uncertainty_cap});
  if (m.reach_time > 0.0 && c.vv > 0.0) grow = std::max(grow, std::sqrt(c.vv) * m.reach_time / res);
  const bool clear = params_.clearance_cost > 0.0 && params_.clearance * drive_.step > 0.0;
  const double band = clear ? params_.clearance * drive_.step : 0.0;
  const double reach = (radii + (m.inflation + grow) * res + band) * (1.0 + 1e-9) + 1e-9;
  return reach * reach;
}

double GaPlanner::movingCost(Vec2 p, double k) const {
  const CostMapParams& m = params_.map;
  const double res = map_.resolution();
  const double t = k * drive_.steer.dt;
  const double band = params_.clearance * drive_.step;
  const bool clear = params_.clearance_cost > 0.0 && band > 0.0;
  double inside = 0.0, near = 0.0;
  for (const Near& o : near_) {
    const Vec2 at = map_.predictedAt(o.index, o.position, o.velocity, t);
    const Vec2 d = p - at;
    if (d.x * d.x + d.y * d.y > o.reach2) continue;  // it pays nothing here
    // The disc as the map grows it.
    const double grow = discGrowth(m, o.covariance, o.speed, t, m.prediction_growth * k, res);
    const double gap = distance(p, at) - o.radii - (m.inflation + grow) * res;
    if (gap < 0.0) inside += 1.0;
    if (clear && gap < band) {
      const double f = gap > 0.0 ? 1.0 - gap / band : 1.0;
      near += f * f;
    }
  }
  return m.obstacle_cost * inside + params_.clearance_cost * near;
}

double GaPlanner::rollout(std::span<const Vec2> points, const std::vector<Cell>& cells, int delay,
                          const Profile& profile, std::vector<Vec2>* trace, VelocityCommand* first,
                          double bound) const {
  const double res = map_.resolution();
  const double dt = drive_.steer.dt, top = drive_.steer.max_speed;
  const double look = PursuitParams{}.lookahead * drive_.step;
  const std::optional<Cell> goal = map_.goalCell();
  const int last = map_.layers() - 1;
  // A cycle's time, as pathCost counts a cell of travel: a path driven at full speed
  // scores about as its cells do.
  const double tick = params_.map.step_cost * drive_.step / res;
  RobotPose pose = drive_.pose;
  VelocityCommand was = drive_.velocity;
  std::size_t prog = 0;
  double total = 0.0;
  for (int k = 1, steps = rolloutSteps(); k <= steps; ++k) {
    VelocityCommand c;
    if (profile.reverse && drive_.steer.model == RobotModel::kUnicycle) {
      VelocityCommand back;
      back.v = -profile.speed * top;
      c = clampCommand(RobotModel::kUnicycle, top, drive_.steer.limits, was, back, dt);
    } else {
      double speed = k <= delay ? 0.0 : profile.speed * top;
      if (profile.slow_at >= 0 && k > delay + profile.slow_at) speed = profile.slow * top;
      prog = progressOn(points, pose.position, prog);
      // At the path's end (the map's border or the goal) the rest is its end cost.
      if (prog + 1 == points.size() && distance(pose.position, points.back()) < 0.5 * drive_.step)
        break;
      const Vec2 aim = aimPoint(points, pose.position, prog, look);
      c = steerTowards(drive_.steer, pose, was, aim, speed);
    }
    if (k == 1 && first) *first = c;
    const Vec2 from = pose.position;
    pose = poseAfter(drive_.steer.model, pose, c, dt);
    was = c;
    // The cycle's middle (its chord's, within chordError of the arc) and its end: the
    // static part of the map there, and the moving obstacles exactly (the map's cells
    // would see a move between two cells' centres as a touch of the disc beside them).
    const Vec2 mid = 0.5 * (from + pose.position);
    double here = 0.5 * (map_.staticCostAt(mid) + map_.staticCostAt(pose.position));
    if (!near_.empty()) here += 0.5 * (movingCost(mid, k - 0.5) + movingCost(pose.position, k));
    total += tick + here;
    // Every term is >= 0: a rollout already at the bound cannot end below it.
    if (total >= bound) return total;
    if (trace) trace->push_back(pose.position);
    if (goal && map_.toCell(pose.position) == *goal) return total;
  }
  // The rest of the path from its cell nearest to where the rollout ended.
  const std::size_t n = map_.effectiveLength(cells);
  std::size_t j = 0;
  double near = distance(map_.toWorld(cells[0]), pose.position);
  for (std::size_t i = 1; i < n; ++i) {
    const double d = distance(map_.toWorld(cells[i]), pose.position);
    if (d <= near) {  // a tie: the cell further on
      j = i;
      near = d;
    }
  }
  total += params_.map.step_cost * near / res;
  // The way there is a straight run, and the cells it crosses are paid as the path's
  // are: an escape arc that ends behind a wall from the path (in a hall beside the
  // goal's room, the room's path cells nearest across the wall) is not scored as if it
  // stepped through the wall. A rollout ending beside its path crosses none.
  const Cell to = cells[j];
  bool over = false;
  forEachLineCell(map_.toCell(pose.position), to, [&](Cell c) {
    if (c == to) return false;  // the path's own cell: the rest below
    total += map_.inside(c) ? map_.cost(last, c) : params_.map.obstacle_cost;
    over = total >= bound;
    return !over;
  });
  if (over) return total;
  for (std::size_t i = j + 1; i < n; ++i) {
    const Cell a = cells[i - 1], c = cells[i];
    const double d = (a.x != c.x && a.y != c.y) ? 1.4142135623730951 : 1.0;
    total += params_.map.step_cost * d + map_.cost(last, c);
    if (goal && c == *goal) return total;
  }
  return total + map_.endCost(cells[n - 1]);
}

namespace {
// The escape arcs' turns over a rollout (GaParams::drive_arcs takes the first n).
constexpr double kPi = 3.141592653589793;
constexpr std::array<double, 8> kArcTurns{0.25 * kPi,  -0.25 * kPi,  0.5 * kPi, -0.5 * kPi,
                                          0.125 * kPi, -0.125 * kPi, kPi,       -kPi};
}  // namespace

double GaPlanner::arcHeading(const PlanningProblem& problem) const {
  // The way the robot faces; a holonomic robot: its cheapest path's first move
  // (drive_points_ holding that path's points).
  if (problem.model != RobotModel::kUnicycle && drive_points_.size() > 1)
    return std::atan2(drive_points_[1].y - problem.robot.y, drive_points_[1].x - problem.robot.x);
  return problem.heading;
}

void GaPlanner::arcPoints(const PlanningProblem& problem, std::size_t arc, double h) {
  // Turning steadily from heading h, a step apart, a few points past the rollout's reach.
  const int steps = rolloutSteps();
  const double turn = kArcTurns[arc] / steps;
  const double step = problem.step();
  arc_points_.clear();
  arc_points_.push_back(problem.robot);
  for (int i = 0; i < steps + 3; ++i) {
    h += turn;
    arc_points_.push_back(arc_points_.back() + Vec2{std::cos(h), std::sin(h)} * step);
  }
}

void GaPlanner::rollPaths(const PlanningProblem& problem, int paths, DriveChoice& best) {
  for (int r = 0; r < paths; ++r) {
    const Individual& ind = pop_[order_[r]];
    buildPolyline(ind, problem);
    drive_points_.clear();
    resampleAtSteps(polyline_, problem.step(), drive_points_, kMaxGaPlanPoints);
    if (r == 0) best.arc_heading = arcHeading(problem);
    for (std::size_t q = 0; q < std::min<std::size_t>(kProfiles.size(), params_.drive_profiles);
         ++q) {
      // Backing up is a unicycle's: a holonomic robot's rollout of it would be the
      // half-speed profile again.
      if (kProfiles[q].reverse && problem.model != RobotModel::kUnicycle) continue;
      const double c =
          rollout(drive_points_, ind.cells, ind.delay, kProfiles[q], nullptr, nullptr, best.cost);
      if (c < best.cost) best = {c, order_[r], q, -1, best.arc_heading};
    }
  }
}

void GaPlanner::rollArcs(const PlanningProblem& problem, DriveChoice& best) {
  // The rest of an arc is scored along the cheapest path, from its cell nearest to
  // where the arc's rollout ended; the arcs start at rollPaths' arc_heading.
  const Individual& ind = pop_[order_[0]];
  const std::size_t arcs = std::min<std::size_t>(kArcTurns.size(), params_.drive_arcs);
  for (std::size_t a = 0; a < arcs; ++a) {
    arcPoints(problem, a, best.arc_heading);
    for (std::size_t q = 0; q < 2; ++q) {  // full and half speed
      const double c =
          rollout(arc_points_, ind.cells, 0, kProfiles[q], nullptr, nullptr, best.cost);
      if (c < best.cost) best = {c, order_[0], q, static_cast<int>(a), best.arc_heading};
    }
  }
}

std::size_t GaPlanner::chooseDriven(const PlanningProblem& problem, Plan& out) {
  const int n = params_.population;
  for (int i = 0; i < n; ++i) order_[i] = i;
  const int paths = std::min(params_.drive_paths, n);
  std::partial_sort(order_.begin(), order_.begin() + paths, order_.begin() + n, [&](int x, int y) {
    return pop_[x].cost < pop_[y].cost || (pop_[x].cost == pop_[y].cost && x < y);
  });
  // The cheapest path at full speed first: a tie keeps what the cells chose.
  DriveChoice best{INFINITY, order_[0], 0, -1};
  rollPaths(problem, paths, best);
  if (params_.drive_arcs > 0) rollArcs(problem, best);
  // The winner again, with its positions and first command; then drive_points_ holds
  // the winner's path (an arc's too: the plan goes on along the path it was scored by).
  const Individual& w = pop_[best.path];
  buildPolyline(w, problem);
  drive_points_.clear();
  resampleAtSteps(polyline_, problem.step(), drive_points_, kMaxGaPlanPoints);
  trace_.clear();
  VelocityCommand first;
  if (best.arc >= 0) {
    arcPoints(problem, static_cast<std::size_t>(best.arc), best.arc_heading);
    rollout(arc_points_, w.cells, 0, kProfiles[best.profile], &trace_, &first);
  } else {
    rollout(drive_points_, w.cells, w.delay, kProfiles[best.profile], &trace_, &first);
  }
  out.path.push_back(problem.robot);
  out.path.insert(out.path.end(), trace_.begin(), trace_.end());
  out.command = first;
  // Then the path on from its point nearest to where the rollout ended (one step apart).
  if (trace_.empty()) return static_cast<std::size_t>(best.path);
  std::size_t near = 0;
  for (std::size_t i = 1; i < drive_points_.size(); ++i)
    if (distance(drive_points_[i], trace_.back()) < distance(drive_points_[near], trace_.back()))
      near = i;
  // The rollout may end off the path (it cuts corners, backs up): the way to the path is
  // filled in with points a step apart, as Plan's points are.
  const double step = problem.step();
  for (std::size_t i = near + 1; i < drive_points_.size() && out.path.size() < kMaxGaPlanPoints;
       ++i) {
    for (double gap = distance(out.path.back(), drive_points_[i]);
         gap > step && out.path.size() < kMaxGaPlanPoints; gap -= step)
      out.path.push_back(out.path.back() + (drive_points_[i] - out.path.back()) * (step / gap));
    out.path.push_back(drive_points_[i]);
  }
  return static_cast<std::size_t>(best.path);
}

}  // namespace gaplan
