#include "gaplan/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gaplan/planning/pursuit.hpp"
#include "gaplan/sim/episode.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/laser_perception.hpp"
#include "gaplan/world/obstacle_index.hpp"
#include "gaplan/world/tracker.hpp"

namespace gaplan {
namespace {

// One run: the world's side (Episode: the robot's motion, the obstacles, contacts) and
// the planner's, in four verbs: observe (what the sensor returns), plan, move, count
// contacts. Buffers are sized once; a step allocates nothing once they have grown.
class Run {
 public:
  Run(const Scenario& sc, Planner& planner, const RunOptions& options)
      : sc_(sc),
        planner_(planner),
        options_(options),
        sensing_(sc.sensing.value_or(SensingSpec{})),
        laser_(sc.sensing && sensing_.model == SensingModel::kLaser),
        world_(sc, laser_ ? sensing_.laser.max_range : 0.0),
        res_(world_.result()) {
    for (const auto& o : sc.obstacles) any_tracked_ = any_tracked_ || o.tracked();
    noisy_ = sc.sensing.has_value() && !laser_;
    estimate_all_ = noisy_ && sensing_.velocity == VelocitySource::kEstimated;
    latency_s_ = sensing_.latency * sc.time_step;
    if (laser_) {
      scanner_.reset(sensing_.laser);
      perception_.reset(static_cast<std::size_t>(sensing_.laser.beams),
                        laserPerceptionParamsOf(sc));
      noise_.reset(sensing_.seed);
      visible_.reserve(static_cast<std::size_t>(perception_.params().tracks.capacity));
    } else if (noisy_ || any_tracked_) {
      tracker_.reset(sc.obstacles.size(), trackerParamsOf(sc));
      noise_.reset(sensing_.seed);
      exact_.reserve(sc.obstacles.size());
      sensed_.reserve(sc.obstacles.size());
      robot_at_.reserve(static_cast<std::size_t>(sc.max_steps) + 1);
    }
  }

  RunResult operator()() {
    planner_.reset(sc_.planner.seed);
    const auto t0 = std::chrono::steady_clock::now();
    planner_.prepare(problem(0.0));
    res_.prepare_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double tol = sc_.goalTolerance();
    for (int k = 0; k < sc_.max_steps; ++k) {
      if (distance(world_.robot(), sc_.robot.goal) <= tol) {
        res_.reached = true;
        break;
      }
      const double t = k * sc_.time_step;
      observe(k, t);
      plan(t);
      world_.drive(*plan_.command, sc_.time_step, plan_.path);
      const bool contact = world_.countContacts(k, t, sc_.time_step);
      if (options_.on_step) report(k, t, contact);
      world_.commit();
      res_.steps = k + 1;
    }
    const Vec2 robot = world_.robot();
    if (!res_.reached && distance(robot, sc_.robot.goal) <= tol) res_.reached = true;
    if (!res_.reached) res_.steps = sc_.max_steps;
    const double cycles = static_cast<double>(res_.plan_ms.size());
    for (auto& g : res_.convergence) {
      g.min /= cycles;
      g.mean /= cycles;
    }
    res_.final_position = robot;
    return res_;
  }

 private:
  // What the planner is told of the obstacles at t. The candidates (a superset from
  // the index, in file order) are also what the contact count checks.
  void observe(int k, double t) {
    const auto& obs = sc_.obstacles;
    const Vec2 robot = world_.robot();
    // With latency the index also covers the detections' time, latency cycles back.
    const double t_meas = t - latency_s_;
    world_.look(t_meas, t, sc_.time_step, latency_s_);
    const auto& candidates = world_.candidates();
    visible_.clear();
    if (laser_) {
      // The scan from the robot now among the obstacles where they are now, and what the
      // perception makes of it (never the truth). The clearance's "in range" is the
      // truth's, as with noisy sensing.
      world_.castScan(t, scanner_, noise_, scan_);
      const StaticMap* statics = sc_.world.hasStatics() ? sc_.world.statics.get() : nullptr;
      perception_.update(scan_, t, statics);
      const auto seen = perception_.obstacles();
      visible_.assign(seen.begin(), seen.end());
      return;
    }
    if (!noisy_ && !any_tracked_) {
      // Exact sensing: what is in range now, as it is.
      for (const std::uint32_t i : candidates) {
        const auto s = stateAt(obs[i], sc_.world, t);
        if (!s) continue;
        if (distance(s->p, robot) > sc_.robot.sensor_range + obs[i].radius) continue;
        visible_.push_back({obs[i].id, s->p, s->v, obs[i].radius, {}});
        res_.any_obstacle_seen = true;
      }
      return;
    }
    if (noisy_) {
      robot_at_.push_back(robot);
      for (const std::uint32_t i : candidates) {  // the clearance's "in range" is the truth's
        const auto s = stateAt(obs[i], sc_.world, t);
        if (s && distance(s->p, robot) <= sc_.robot.sensor_range + obs[i].radius)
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

  // The detections that reach the planner at t, taken at t_meas from where the robot
  // was then: given ones into exact_ (slot order), estimated ones into the tracker.
  void detect(int k, double t, double t_meas) {
    const auto& obs = sc_.obstacles;
    exact_.clear();
    const int lag = noisy_ ? sensing_.latency : 0;
    if (k < lag) return;  // nothing has arrived yet
    const Vec2 from = noisy_ ? robot_at_[static_cast<std::size_t>(k - lag)] : world_.robot();
    const std::vector<std::uint32_t>* near = &world_.candidates();
    if (lag > 0) {
      sensed_.clear();
      world_.near(from, sensed_);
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
    pr.robot = world_.robot();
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
    pr.heading = world_.heading();
    pr.velocity = world_.velocity();
    const double to_goal = distance(pr.robot, sc_.robot.goal);
    pr.goal.knowledge = sc_.robot.goal_knowledge;
    if (pr.goal.knowledge != GoalKnowledge::kPosition && to_goal <= sc_.robot.sensor_range)
      pr.goal.knowledge = GoalKnowledge::kPosition;  // the goal is in sight
    if (pr.goal.knowledge == GoalKnowledge::kPosition) pr.goal.position = sc_.robot.goal;
    pr.goal.tolerance = sc_.goalTolerance();
    if (pr.goal.knowledge == GoalKnowledge::kBearing)
      pr.goal.bearing = (sc_.robot.goal - pr.robot) / to_goal;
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

  void report(int k, double t, bool contact) const {
    StepRecord rec;
    rec.step = k;
    rec.time = t;
    rec.robot = world_.robot();
    rec.next = world_.next();
    rec.model = sc_.robot.model;
    rec.heading = world_.heading();
    rec.next_heading = world_.nextHeading();
    rec.command = world_.command();
    rec.plan = &plan_;
    rec.visible = visible_;
    if (laser_) rec.scan = &scan_;
    rec.contact = contact;
    options_.on_step(rec);
  }

  const Scenario& sc_;
  Planner& planner_;
  const RunOptions& options_;
  // Sensing: the scenario's (or exact), the tracker of estimated obstacles, the
  // sensor's draws, the given detections of a cycle, the robot at every cycle (for
  // late detections) and the obstacles near where it was.
  SensingSpec sensing_;
  bool laser_ = false;
  Episode world_;
  RunResult& res_;  // world_'s, which counts the contacts
  bool noisy_ = false, any_tracked_ = false, estimate_all_ = false;
  double latency_s_ = 0.0;
  Tracker tracker_;
  SensingNoise noise_;
  std::vector<std::pair<std::uint32_t, ObservedObstacle>> exact_;
  std::vector<Vec2> robot_at_;
  std::vector<std::uint32_t> sensed_;
  std::vector<ObservedObstacle> visible_;
  // Laser sensing: the scanner, its scan, what is made of it.
  LaserScanner scanner_;
  LaserScan scan_;
  LaserPerception perception_;
  Plan plan_;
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

TrackerParams trackerParamsFor(double max_speed, double time_step, double position_noise) {
  TrackerParams p;
  const double step = max_speed * time_step;
  p.measurement_sigma = std::max(position_noise, kTrackerNoiseFloor * step);
  // Capped so that its square (the process noise) stays a finite double whatever the step.
  p.accel_sigma = std::min(kTrackerAccel * step / (time_step * time_step), 1e150);
  p.birth_speed_sigma = max_speed;
  p.max_coast = kTrackerCoast;
  return p;
}

TrackerParams trackerParamsOf(const Scenario& s) {
  return trackerParamsFor(s.robot.max_speed, s.time_step,
                          s.sensing ? s.sensing->position_noise : 0.0);
}

LaserPerceptionParams laserPerceptionParamsFor(const LaserSpec& laser, double max_speed,
                                               double time_step, double position_noise) {
  const double range = laser.max_range, sigma = laser.range_noise;
  LaserPerceptionParams p;
  p.clusters.gap = std::max(3.0 * sigma, kLaserGap * range);
  p.clusters.gap_beams = 3.0;
  p.clusters.map_tolerance = std::max(3.0 * sigma, kLaserFine * range);
  p.clusters.min_radius = kLaserFine * range;
  p.clusters.max_radius = kLaserWidest * range;
  p.tracks.filter = trackerParamsFor(max_speed, time_step, position_noise);
  p.tracks.filter.measurement_sigma =
      std::max({sigma, kLaserFine * range, p.tracks.filter.measurement_sigma});
  p.tracks.min_gate = 0.5 * max_speed * time_step;
  p.tracks.confirm_hits = kLaserConfirmHits;
  p.tracks.capacity = kLaserTracks;
  p.static_speed = kLaserStaticSpeed * max_speed;
  p.point_spacing = kLaserFine * range;
  return p;
}

LaserPerceptionParams laserPerceptionParamsOf(const Scenario& s) {
  return laserPerceptionParamsFor(s.sensing ? s.sensing->laser : LaserSpec{}, s.robot.max_speed,
                                  s.time_step, s.sensing ? s.sensing->position_noise : 0.0);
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
