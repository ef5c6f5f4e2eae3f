#include "gaplan/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gaplan/planning/pursuit.hpp"
#include "gaplan/world/contact.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/laser_perception.hpp"
#include "gaplan/world/obstacle_index.hpp"
#include "gaplan/world/tracker.hpp"

namespace gaplan {
namespace {

// How closely the chords follow a unicycle's arc, in steps (max_speed x time_step):
// contacts within it of touching count (world/contact.hpp); 12 chords a step at table1's
// limits (1 rad/s at 1 unit/s), a sweep test each per obstacle in range.
constexpr double kArcTolerance = 1e-3;

// Picks how long one index build serves: obstacles should not move more than half
// a grid cell in that time, so queries stay tight; at most 50 cycles.
double indexWindow(const Scenario& s, double vmax, double cell) {
  const double dt = s.time_step;
  const double whole = (s.max_steps + 1) * dt;
  if (vmax <= 0.0) return whole;
  return std::clamp(0.5 * cell / vmax, dt, std::min(whole, 50.0 * dt));
}

// One run's state and its four verbs: observe (what the sensor returns), plan,
// move, count contacts. Buffers are sized once; a step allocates nothing once they
// have grown.
class Run {
 public:
  Run(const Scenario& sc, Planner& planner, const RunOptions& options)
      : sc_(sc),
        planner_(planner),
        options_(options),
        in_contact_(sc.obstacles.size(), 0),
        touched_(sc.obstacles.size(), -1),
        sensing_(sc.sensing.value_or(SensingSpec{})) {
    double vmax = 0.0;
    for (const auto& o : sc.obstacles) {
      vmax = std::max(vmax, maxSpeed(o));
      any_tracked_ = any_tracked_ || o.tracked();
    }
    laser_ = sc.sensing && sensing_.model == SensingModel::kLaser;
    noisy_ = sc.sensing.has_value() && !laser_;
    estimate_all_ = noisy_ && sensing_.velocity == VelocitySource::kEstimated;
    latency_s_ = sensing_.latency * sc.time_step;
    if (laser_) {
      scanner_.reset(sensing_.laser);
      perception_.reset(static_cast<std::size_t>(sensing_.laser.beams),
                        laserPerceptionParamsOf(sc));
      noise_.reset(sensing_.seed);
      scan_discs_.reserve(sc.obstacles.size());
      visible_.reserve(static_cast<std::size_t>(perception_.params().tracks.capacity));
    } else if (noisy_ || any_tracked_) {
      tracker_.reset(sc.obstacles.size(), trackerParamsOf(sc));
      noise_.reset(sensing_.seed);
      exact_.reserve(sc.obstacles.size());
      sensed_.reserve(sc.obstacles.size());
      robot_at_.reserve(static_cast<std::size_t>(sc.max_steps) + 1);
    }
    cell_ = std::max(sc.robot.sensor_range, 2.0 * sc.step() + sc.robot.radius);
    window_ = indexWindow(sc, vmax, cell_);
    reach_ = std::max(sc.robot.sensor_range, sc.step() + sc.robot.radius);
    if (laser_) reach_ = std::max(reach_, sensing_.laser.max_range);
    res_.plan_ms.reserve(static_cast<std::size_t>(sc.max_steps));
    res_.min_clearance = std::numeric_limits<double>::infinity();
    robot_ = sc.robot.start;
    heading_ = sc.robot.startHeading();
    arc_tolerance_ = kArcTolerance * sc.step();
    const Bounds& b = sc.world.bounds;
    const double r = sc.robot.radius;
    for (double Vec2::*axis : {&Vec2::x, &Vec2::y}) {
      const double lo = b.min.*axis + r, hi = b.max.*axis - r;
      inner_.min.*axis = lo <= hi ? lo : 0.5 * (b.min.*axis + b.max.*axis);
      inner_.max.*axis = lo <= hi ? hi : inner_.min.*axis;
    }
    const StaticMap* m = sc.world.statics.get();
    static_contact_.assign(2 + (m ? m->polygons.size() : 0), 0);
  }

  RunResult operator()() {
    planner_.reset(sc_.planner.seed);
    const auto t0 = std::chrono::steady_clock::now();
    planner_.prepare(problem(0.0));
    res_.prepare_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double tol = sc_.goalTolerance();
    for (int k = 0; k < sc_.max_steps; ++k) {
      if (distance(robot_, sc_.robot.goal) <= tol) {
        res_.reached = true;
        break;
      }
      const double t = k * sc_.time_step;
      observe(k, t);
      plan(t);
      const Vec2 next = move();
      const bool contact = countContacts(k, t, next);
      for (std::size_t i = 1; i < sweep_.points.size(); ++i)
        res_.path_length += distance(sweep_.points[i - 1], sweep_.points[i]);
      if (options_.on_step) report(k, t, next, contact);
      robot_ = next;
      heading_ = next_heading_;
      velocity_ = command_;
      res_.steps = k + 1;
    }
    if (!res_.reached && distance(robot_, sc_.robot.goal) <= tol) res_.reached = true;
    if (!res_.reached) res_.steps = sc_.max_steps;
    const double cycles = static_cast<double>(res_.plan_ms.size());
    for (auto& g : res_.convergence) {
      g.min /= cycles;
      g.mean /= cycles;
    }
    res_.final_position = robot_;
    return res_;
  }

 private:
  // What the planner is told of the obstacles at t. The candidates (a superset from
  // the index, in file order) are also what the contact count checks.
  void observe(int k, double t) {
    const auto& obs = sc_.obstacles;
    // With latency the index also covers the detections' time, latency cycles back.
    const double t_meas = t - latency_s_;
    if (!index_.covers(t_meas) || !index_.covers(t + sc_.time_step))
      index_.build(obs, sc_.world, t_meas, window_ + latency_s_, cell_);
    candidates_.clear();
    index_.query(robot_, reach_, candidates_);
    std::sort(candidates_.begin(), candidates_.end());  // file order: deterministic
    visible_.clear();
    if (laser_) {
      scanLaser(t);
      return;
    }
    if (!noisy_ && !any_tracked_) {
      // Exact sensing: what is in range now, as it is.
      for (const std::uint32_t i : candidates_) {
        const auto s = stateAt(obs[i], sc_.world, t);
        if (!s) continue;
        if (distance(s->p, robot_) > sc_.robot.sensor_range + obs[i].radius) continue;
        visible_.push_back({obs[i].id, s->p, s->v, obs[i].radius, {}});
        res_.any_obstacle_seen = true;
      }
      return;
    }
    if (noisy_) {
      robot_at_.push_back(robot_);
      for (const std::uint32_t i : candidates_) {  // the clearance's "in range" is the truth's
        const auto s = stateAt(obs[i], sc_.world, t);
        if (s && distance(s->p, robot_) <= sc_.robot.sensor_range + obs[i].radius)
          res_.any_obstacle_seen = true;
      }
    }
    detect(k, t, t_meas);
    tracker_.endCycle();
    // The exact (or "given") obstacles and the tracks, merged in file order.
    const auto& live = tracker_.live();
    std::size_t a = 0, b = 0;
    while (a < exact_.size() || b < live.size()) {
      if (b == live.size() || (a < exact_.size() && exact_[a].first < live[b])) {
        visible_.push_back(exact_[a++].second);
        continue;
      }
      const std::uint32_t i = live[b++];
      const TrackEstimate e = tracker_.estimate(i, t);
      visible_.push_back({e.id, e.position, e.velocity, obs[i].radius, e.covariance});
    }
  }

  // Laser sensing: the scan from the robot now among the obstacles where they are now,
  // and what the perception makes of it (never the truth). The clearance's "in range"
  // is the truth's, as with noisy sensing.
  void scanLaser(double t) {
    const auto& obs = sc_.obstacles;
    scan_discs_.clear();
    const double range = sensing_.laser.max_range;
    for (const std::uint32_t i : candidates_) {
      const auto s = stateAt(obs[i], sc_.world, t);
      if (!s) continue;
      const double d = distance(s->p, robot_);
      if (d <= sc_.robot.sensor_range + obs[i].radius) res_.any_obstacle_seen = true;
      if (d <= range + obs[i].radius) scan_discs_.push_back({s->p, obs[i].radius});
    }
    const StaticMap* statics = sc_.world.hasStatics() ? sc_.world.statics.get() : nullptr;
    scanner_.scan(robot_, heading_, scan_discs_, statics, noise_, scan_);
    perception_.update(scan_, t, statics);
    const auto seen = perception_.obstacles();
    visible_.assign(seen.begin(), seen.end());
  }

  // The detections that reach the planner at t, taken at t_meas from where the robot
  // was then: given ones into exact_ (slot order), estimated ones into the tracker.
  void detect(int k, double t, double t_meas) {
    const auto& obs = sc_.obstacles;
    exact_.clear();
    const int lag = noisy_ ? sensing_.latency : 0;
    if (k < lag) return;  // nothing has arrived yet
    const Vec2 from = noisy_ ? robot_at_[static_cast<std::size_t>(k - lag)] : robot_;
    const std::vector<std::uint32_t>* near = &candidates_;
    if (lag > 0) {
      sensed_.clear();
      index_.query(from, reach_, sensed_);
      std::sort(sensed_.begin(), sensed_.end());
      near = &sensed_;
    }
    const double sigma = sensing_.position_noise;
    for (const std::uint32_t i : *near) {
      const auto s = stateAt(obs[i], sc_.world, t_meas);
      if (!s) continue;
      if (distance(s->p, from) > sc_.robot.sensor_range + obs[i].radius) continue;
      if (!noisy_) res_.any_obstacle_seen = true;
      if (noisy_ && noise_.dropped(sensing_.dropout)) continue;
      const Vec2 z = noisy_ ? s->p + noise_.jitter(sigma) : s->p;
      if (estimate_all_ || obs[i].tracked()) {
        tracker_.measure(i, obs[i].id, t_meas, z);
      } else {
        // Given velocities: the late detection carried on at its true velocity.
        const AxisCovariance c{sigma * sigma, 0.0, 0.0};
        exact_.emplace_back(
            i, ObservedObstacle{obs[i].id, z + s->v * (t - t_meas), s->v, obs[i].radius, c});
      }
    }
  }

  // What the planner is told at t: the robot, the visible obstacles, the goal as known.
  PlanningProblem problem(double t) const {
    PlanningProblem pr;
    pr.time = t;
    pr.robot = robot_;
    pr.robot_radius = sc_.robot.radius;
    pr.max_speed = sc_.robot.max_speed;
    pr.time_step = sc_.time_step;
    pr.sensor_range = sc_.robot.sensor_range;
    pr.bounds = sc_.world.bounds;
    pr.obstacles = visible_;
    if (sc_.world.hasStatics()) pr.statics = sc_.world.statics.get();
    if (laser_) pr.static_points = perception_.staticPoints();
    pr.model = sc_.robot.model;
    pr.limits = sc_.robot.limits;
    pr.heading = heading_;
    pr.velocity = velocity_;
    const double to_goal = distance(robot_, sc_.robot.goal);
    pr.goal.knowledge = sc_.robot.goal_knowledge;
    if (pr.goal.knowledge != GoalKnowledge::kPosition && to_goal <= sc_.robot.sensor_range)
      pr.goal.knowledge = GoalKnowledge::kPosition;  // the goal is in sight
    if (pr.goal.knowledge == GoalKnowledge::kPosition) pr.goal.position = sc_.robot.goal;
    pr.goal.tolerance = sc_.goalTolerance();
    if (pr.goal.knowledge == GoalKnowledge::kBearing)
      pr.goal.bearing = (sc_.robot.goal - robot_) / to_goal;
    return pr;
  }

  void plan(double t) {
    const PlanningProblem pr = problem(t);
    const Deadline deadline = options_.plan_budget_ms > 0
                                  ? Deadline::after(std::chrono::nanoseconds(
                                        static_cast<long long>(options_.plan_budget_ms * 1e6)))
                                  : Deadline::none();
    const auto t0 = std::chrono::steady_clock::now();
    planner_.plan(pr, deadline, plan_);
    const auto t1 = std::chrono::steady_clock::now();
    if (!plan_.command) plan_.command = trackPath(pr, plan_.path);
    res_.plan_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (plan_.history.empty()) return;
    if (res_.convergence.size() < plan_.history.size())
      res_.convergence.resize(plan_.history.size());
    for (std::size_t g = 0; g < plan_.history.size(); ++g) {
      res_.convergence[g].min += plan_.history[g].min;
      res_.convergence[g].mean += plan_.history[g].mean;
    }
  }

  // The plan's command within the robot's limits, driven over the step (world/robot.hpp:
  // a line or an arc, cut into chords within arc_tolerance_). The robot's whole disc
  // stays in the world: each chord end is clamped to the bounds shrunk by the radius
  // (or to their middle where the world is narrower than the disc), so a robot that
  // drives into the boundary slides along it.
  Vec2 move() {
    const RobotSpec& rs = sc_.robot;
    command_ =
        clampCommand(rs.model, rs.max_speed, rs.limits, velocity_, *plan_.command, sc_.time_step);
    const RobotPose start{robot_, heading_};
    sweepOf(rs.model, start, command_, sc_.time_step, arc_tolerance_, sweep_);
    if (rs.model == RobotModel::kHolonomic) {
      // The tracker's command for the planned step (tracker.hpp) drives exactly that step:
      // v dt and the step differ by rounding only (not every step is v dt of a double v),
      // and so today's runs repeat bit for bit.
      const Vec2 d = stepTowards(robot_, plan_.path, sc_.step());
      if (velocityFor(d, sc_.time_step) == command_.velocity) sweep_.points[1] = robot_ + d;
    }
    for (std::size_t i = 1; i < sweep_.points.size(); ++i)
      sweep_.points[i] = inner_.clamp(sweep_.points[i]);
    next_heading_ = poseAfter(rs.model, start, command_, sc_.time_step).heading;
    return sweep_.points.back();
  }

  // Contacts with the static structures over the step: the world's boundary (touching
  // it counts: the disc may reach it, never cross it), each polygon and the occupancy
  // grid (as one structure: cells of one wall touch each other). Each structure counts
  // an episode when a contact begins, as an obstacle does.
  bool countStaticContacts(Vec2 next) {
    const double r = sc_.robot.radius;
    const Bounds& b = sc_.world.bounds;
    // The swept disc is convex along each chord, so its gap to a wall is smallest at a
    // chord's end (less the arc's distance from its chords).
    const std::vector<Vec2>& pts = sweep_.points;
    const double end_gap = b.inset(next);
    double wall_gap = end_gap;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) wall_gap = std::min(wall_gap, b.inset(pts[i]));
    wall_gap -= sweep_.inflate;
    bool any = r > 0 && wall_gap <= r;
    countEpisode(0, any, r > 0 && end_gap <= r);
    const StaticMap* m = sc_.world.statics.get();
    if (!m || m->empty()) return any;
    // A disc of radius 0 touches what its centre reaches.
    auto hits = [r](double gap) { return gap < r || (r == 0 && gap == 0); };
    auto swept = [&](auto&& gap) {
      double g = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) g = std::min(g, gap(pts[i], pts[i + 1]));
      return g - sweep_.inflate;
    };
    auto structure = [&](std::size_t k, auto&& gap) {
      const bool hit = hits(swept(gap));
      countEpisode(k, hit, hit && hits(gap(next, next)));
      any = any || hit;
    };
    const double limit = r + 1.0;
    if (!m->grid.empty())
      structure(1, [&](Vec2 a, Vec2 b) { return m->gridSegmentDistance(a, b, limit); });
    for (std::size_t i = 0; i < m->polygons.size(); ++i)
      structure(2 + i, [&](Vec2 a, Vec2 b) { return m->polygonSegmentDistance(i, a, b, limit); });
    return any;
  }

  void countEpisode(std::size_t k, bool hit, bool at_end) {
    if (hit && !static_contact_[k]) ++res_.collisions_static;
    static_contact_[k] = at_end ? 1 : 0;
  }

  // Contacts over the whole step k (world/contact.hpp), as episodes per obstacle.
  bool countContacts(int k, double t, Vec2 next) {
    bool any = false;
    next_contacts_.clear();
    for (const std::uint32_t i : candidates_) {
      const Obstacle& o = sc_.obstacles[i];
      touched_[i] = k;
      const StepContact c =
          stepContact(o, sc_.world, sweep_.points, sweep_.inflate, t, sc_.time_step,
                      sc_.robot.radius + o.radius, in_contact_[i] != 0, breaks_);
      if (!c.exists) continue;
      res_.min_clearance = std::min(res_.min_clearance, c.min_gap);
      res_.collisions_moving += c.episodes;
      any = any || c.any;
      in_contact_[i] = c.at_end ? 1 : 0;
      if (c.at_end) next_contacts_.push_back(i);
    }
    // Obstacles in contact last step that were not looked at have drifted away.
    for (const std::uint32_t i : contact_list_)
      if (touched_[i] != k) in_contact_[i] = 0;
    contact_list_.swap(next_contacts_);
    if (countStaticContacts(next)) any = true;
    res_.collisions = res_.collisions_moving + res_.collisions_static;
    if (any) ++res_.collision_steps;
    return any;
  }

  void report(int k, double t, Vec2 next, bool contact) const {
    StepRecord rec;
    rec.step = k;
    rec.time = t;
    rec.robot = robot_;
    rec.next = next;
    rec.model = sc_.robot.model;
    rec.heading = heading_;
    rec.next_heading = next_heading_;
    rec.command = command_;
    rec.plan = &plan_;
    rec.visible = visible_;
    rec.contact = contact;
    options_.on_step(rec);
  }

  const Scenario& sc_;
  Planner& planner_;
  const RunOptions& options_;
  RunResult res_;
  Vec2 robot_;
  double heading_ = 0.0, next_heading_ = 0.0;
  VelocityCommand velocity_, command_;  // driven over the last step; this step's
  RobotSweep sweep_;                    // this step's motion
  double arc_tolerance_ = 0.0;
  double cell_ = 1.0, window_ = 0.0, reach_ = 0.0;
  ObstacleIndex index_;
  // Per obstacle: in contact at the end of the last step; the step that last looked
  // at it.
  std::vector<std::uint8_t> in_contact_;
  std::vector<int> touched_;
  std::vector<std::uint32_t> candidates_, contact_list_, next_contacts_;
  // Sensing: the scenario's (or exact), the tracker of estimated obstacles, the
  // sensor's draws, the given detections of a cycle, the robot at every cycle (for
  // late detections) and the obstacles near where it was.
  SensingSpec sensing_;
  bool noisy_ = false, any_tracked_ = false, estimate_all_ = false;
  double latency_s_ = 0.0;
  Tracker tracker_;
  SensingNoise noise_;
  std::vector<std::pair<std::uint32_t, ObservedObstacle>> exact_;
  std::vector<Vec2> robot_at_;
  std::vector<std::uint32_t> sensed_;
  std::vector<ObservedObstacle> visible_;
  // Laser sensing: the scanner, its scan, the discs it can hit, what is made of it.
  bool laser_ = false;
  LaserScanner scanner_;
  LaserScan scan_;
  std::vector<ScanDisc> scan_discs_;
  LaserPerception perception_;
  std::vector<double> breaks_;
  Plan plan_;
  Bounds inner_;  // where the robot's centre may be
  // Per static structure (0: the boundary, 1: the grid, 2 + i: polygon i): in contact
  // at the end of the last step.
  std::vector<std::uint8_t> static_contact_;
};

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

namespace {
// trackerParamsOf's constants (simulator.hpp says how they were chosen).
constexpr double kTrackerNoiseFloor = 0.02, kTrackerAccel = 0.05;
constexpr int kTrackerCoast = 3;
// laserPerceptionParamsOf's constants (simulator.hpp).
constexpr double kLaserGap = 0.02, kLaserFine = 0.01, kLaserWidest = 0.25, kLaserStaticSpeed = 0.1;
constexpr int kLaserConfirmHits = 3, kLaserTracks = 256;
}  // namespace

TrackerParams trackerParamsOf(const Scenario& s) {
  TrackerParams p;
  const double step = s.step();
  p.measurement_sigma =
      std::max(s.sensing ? s.sensing->position_noise : 0.0, kTrackerNoiseFloor * step);
  // Capped so that its square (the process noise) stays a finite double whatever the step.
  p.accel_sigma = std::min(kTrackerAccel * step / (s.time_step * s.time_step), 1e150);
  p.birth_speed_sigma = s.robot.max_speed;
  p.max_coast = kTrackerCoast;
  return p;
}

LaserPerceptionParams laserPerceptionParamsOf(const Scenario& s) {
  const LaserSpec laser = s.sensing ? s.sensing->laser : LaserSpec{};
  const double range = laser.max_range, sigma = laser.range_noise;
  LaserPerceptionParams p;
  p.clusters.gap = std::max(3.0 * sigma, kLaserGap * range);
  p.clusters.gap_beams = 3.0;
  p.clusters.map_tolerance = std::max(3.0 * sigma, kLaserFine * range);
  p.clusters.min_radius = kLaserFine * range;
  p.clusters.max_radius = kLaserWidest * range;
  p.tracks.filter = trackerParamsOf(s);
  p.tracks.filter.measurement_sigma =
      std::max({sigma, kLaserFine * range, p.tracks.filter.measurement_sigma});
  p.tracks.min_gate = 0.5 * s.step();
  p.tracks.confirm_hits = kLaserConfirmHits;
  p.tracks.capacity = kLaserTracks;
  p.static_speed = kLaserStaticSpeed * s.robot.max_speed;
  p.point_spacing = kLaserFine * range;
  return p;
}

ProblemShape shapeOf(const Scenario& s) {
  ProblemShape p;
  p.bounds = s.world.bounds;
  p.time_step = s.time_step;
  p.max_speed = s.robot.max_speed;
  p.robot_radius = s.robot.radius;
  p.sensor_range = s.robot.sensor_range;
  p.obstacles = s.obstacles.size();
  for (const auto& o : s.obstacles) {
    p.max_obstacle_radius = std::max(p.max_obstacle_radius, o.radius);
    p.max_obstacle_speed = std::max(p.max_obstacle_speed, maxSpeed(o));
  }
  p.max_steps = s.max_steps;
  return p;
}

RunNeed runNeed(const Scenario& s, const RunRecording& recording) {
  RunNeed r;
  r.steps = s.max_steps;
  r.planner = plannerNeed(s.planner.name, s.planner.params, shapeOf(s));
  const double n = static_cast<double>(s.obstacles.size());
  double track_points = 0;
  for (const auto& o : s.obstacles) track_points += static_cast<double>(o.track.size());
  const double steps = s.max_steps;
  // The scenario; per obstacle the simulator's state (contact flag, stamp), its candidates (three
  // lists) and what it sees; the index (world/ obstacle_index.cpp: cells of the run's pitch, at
  // most 2048 a side, of two offsets; per obstacle at most 16 cells, a range and a stamp); a time
  // per step.
  const double scenario = n * sizeof(Obstacle) + track_points * sizeof(TrackPoint);
  // With sensing or tracks, the tracker's slot per obstacle (a filter, an id, a count,
  // two flags, a live entry), a given detection, a sensed index, and the robot per step.
  const double tracking =
      s.sensing || track_points > 0
          ? n * (sizeof(KalmanTrack) + 8 + 4 + 2 + 4 + 4 + sizeof(ObservedObstacle) + 8) +
                steps * sizeof(Vec2)
          : 0.0;
  // With a laser, per beam its direction twice, a range, a point, a cluster, a static point and
  // a detection; per track its state, a flag, an estimate and its row of the cost matrix.
  double laser = 0.0;
  if (s.sensing && s.sensing->model == SensingModel::kLaser) {
    const double beams = s.sensing->laser.beams, tracks = kLaserTracks;
    const double per_beam =
        4.0 * sizeof(Vec2) + 2 * 8 + sizeof(ScanCluster) + sizeof(LaserDetection) + 4 + 1;
    const double per_track =
        sizeof(LaserTrack) + 1 + sizeof(ObservedObstacle) + 12.0 + (beams + tracks) * 8;
    laser = beams * per_beam + tracks * per_track + n * sizeof(ScanDisc);
  }
  const double simulator =
      n * (1 + 4 + 3 * 4 + sizeof(ObservedObstacle)) + steps * 8 + tracking + laser;
  const double cell = std::max(s.robot.sensor_range, 2.0 * s.step() + s.robot.radius);  // as Run's
  const Vec2 size = s.world.bounds.size();
  const double index = std::min(2048.0, std::ceil(size.x / cell) + 1) *
                           std::min(2048.0, std::ceil(size.y / cell) + 1) * 8 +
                       n * (16 * 4 + 16 + 8);
  const double own = scenario + simulator + index;
  const double record =
      recording.plans ? steps * (kRecordBytesPerStep + kRecordBytesPerPoint * r.planner.path_points)
                      : 0.0;
  r.memory = own + r.planner.bytes + record;
  if (recording.trace)
    r.trace_bytes = steps * (kTraceBytesPerStep + kTraceBytesPerPoint * r.planner.path_points);
  // The message names the largest part.
  if (record >= r.planner.bytes && record >= own)
    r.what = fmt::format(
        "the recording for pictures and the replay page: {} steps of up to {:.0f} plan points ({})",
        s.max_steps, r.planner.path_points, bytesText(record));
  else if (own > r.planner.bytes)
    r.what = fmt::format("the scenario and the simulator: {} obstacles ({})", s.obstacles.size(),
                         bytesText(own));
  else
    r.what = r.planner.what;
  return r;
}

std::string checkRunBudget(const Scenario& s, const ResourceBudget& budget,
                           const RunRecording& recording) {
  if (s.max_steps > budget.steps)
    return fmt::format("/max_steps: {} steps, more than the step budget of {}", s.max_steps,
                       budget.steps);
  const RunNeed r = runNeed(s, recording);
  const auto limit = static_cast<double>(budget.bytes);
  if (r.memory > limit)
    return fmt::format(
        "the run would need up to {:.0f} bytes ({}; {}), more than the memory budget of {} bytes",
        r.memory, bytesText(r.memory), r.what, budget.bytes);
  if (r.trace_bytes > limit)
    return fmt::format(
        "the trace would take up to {:.0f} bytes ({} steps of {:.0f} plan points), more than the "
        "output limit of {} bytes",
        r.trace_bytes, s.max_steps, r.planner.path_points, budget.bytes);
  return {};
}

RunResult simulate(const Scenario& sc, Planner& planner, const RunOptions& options) {
  return Run(sc, planner, options)();
}

}  // namespace gaplan
