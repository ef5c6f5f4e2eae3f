#include "gaplan/sim/episode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gaplan/planning/pursuit.hpp"
#include "gaplan/world/contact.hpp"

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

Episode::Episode(const Scenario& sc, double laser_range)
    : sc_(sc), in_contact_(sc.obstacles.size(), 0), touched_(sc.obstacles.size(), -1) {
  double vmax = 0.0;
  for (const auto& o : sc.obstacles) vmax = std::max(vmax, maxSpeed(o));
  cell_ = std::max(sc.robot.sensor_range, 2.0 * sc.step() + sc.robot.radius);
  window_ = indexWindow(sc, vmax, cell_);
  reach_ = std::max({sc.robot.sensor_range, sc.step() + sc.robot.radius, laser_range});
  scan_discs_.reserve(sc.obstacles.size());
  res_.plan_ms.reserve(static_cast<std::size_t>(sc.max_steps));
  res_.min_clearance = std::numeric_limits<double>::infinity();
  robot_ = sc.robot.start;
  heading_ = sc.robot.startHeading();
  sweep_.points = {robot_, robot_};
  arc_tolerance_ = kSweepTolerance * sc.step();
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

void Episode::look(double from, double t, double dt, double latency) {
  if (!index_.covers(from) || !index_.covers(t + dt))
    index_.build(sc_.obstacles, sc_.world, from, window_ + latency, cell_);
  candidates_.clear();
  index_.query(robot_, reach_, candidates_);
  std::sort(candidates_.begin(), candidates_.end());  // file order: deterministic
}

void Episode::discsAt(double t, double range, std::vector<ScanDisc>& out) {
  const auto& obs = sc_.obstacles;
  out.clear();
  for (const std::uint32_t i : candidates_) {
    const auto s = stateAt(obs[i], sc_.world, t);
    if (!s) continue;
    const double d = distance(s->p, robot_);
    if (d <= sc_.robot.sensor_range + obs[i].radius) res_.any_obstacle_seen = true;
    if (d <= range + obs[i].radius) out.push_back({s->p, obs[i].radius});
  }
}

void Episode::castScan(double t, LaserScanner& scanner, SensingNoise& noise, LaserScan& out) {
  discsAt(t, scanner.spec().max_range, scan_discs_);
  const StaticMap* statics = sc_.world.hasStatics() ? sc_.world.statics.get() : nullptr;
  scanner.scan(robot_, heading_, scan_discs_, statics, noise, out);
}

// The robot's whole disc stays in the world: each chord end is clamped to the bounds
// shrunk by the radius (or to their middle where the world is narrower than the disc),
// so a robot that drives into the boundary slides along it.
void Episode::drive(const VelocityCommand& wanted, double dt, std::span<const Vec2> plan_path) {
  const RobotSpec& rs = sc_.robot;
  command_ = clampCommand(rs.model, rs.max_speed, rs.limits, velocity_, wanted, dt);
  const RobotPose start{robot_, heading_};
  sweepOf(rs.model, start, command_, dt, arc_tolerance_, sweep_);
  if (rs.model == RobotModel::kHolonomic && !plan_path.empty()) {
    // The tracker's command for the planned step (tracker.hpp) drives exactly that step:
    // v dt and the step differ by rounding only (not every step is v dt of a double v),
    // and so today's runs repeat bit for bit.
    const Vec2 d = stepTowards(robot_, plan_path, sc_.step());
    if (velocityFor(d, sc_.time_step) == command_.velocity) sweep_.points[1] = robot_ + d;
  }
  for (std::size_t i = 1; i < sweep_.points.size(); ++i)
    sweep_.points[i] = inner_.clamp(sweep_.points[i]);
  next_heading_ = poseAfter(rs.model, start, command_, dt).heading;
}

void Episode::commit() {
  for (std::size_t i = 1; i < sweep_.points.size(); ++i)
    res_.path_length += distance(sweep_.points[i - 1], sweep_.points[i]);
  robot_ = sweep_.points.back();
  heading_ = next_heading_;
  velocity_ = command_;
}

// Contacts with the static structures over the drive: the world's boundary (touching it
// counts: the disc may reach it, never cross it), each polygon and the occupancy grid (as
// one structure: cells of one wall touch each other). Each structure counts an episode
// when a contact begins, as an obstacle does.
bool Episode::countStaticContacts(Vec2 next) {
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

void Episode::countEpisode(std::size_t k, bool hit, bool at_end) {
  if (hit && !static_contact_[k]) ++res_.collisions_static;
  static_contact_[k] = at_end ? 1 : 0;
}

bool Episode::countContacts(int k, double t, double dt) {
  bool any = false;
  next_contacts_.clear();
  for (const std::uint32_t i : candidates_) {
    const Obstacle& o = sc_.obstacles[i];
    touched_[i] = k;
    const StepContact c = stepContact(o, sc_.world, sweep_.points, sweep_.inflate, t, dt,
                                      sc_.robot.radius + o.radius, in_contact_[i] != 0, breaks_);
    if (!c.exists) continue;
    res_.min_clearance = std::min(res_.min_clearance, c.min_gap);
    res_.collisions_moving += c.episodes;
    any = any || c.any;
    in_contact_[i] = c.at_end ? 1 : 0;
    if (c.at_end) next_contacts_.push_back(i);
  }
  // Obstacles in contact last drive that were not looked at have drifted away.
  for (const std::uint32_t i : contact_list_)
    if (touched_[i] != k) in_contact_[i] = 0;
  contact_list_.swap(next_contacts_);
  if (countStaticContacts(next())) any = true;
  res_.collisions = res_.collisions_moving + res_.collisions_static;
  if (any) ++res_.collision_steps;
  return any;
}

}  // namespace gaplan
