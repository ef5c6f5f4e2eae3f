#include "gaplan/baselines/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gaplan/baselines/time_to_contact.hpp"
#include "gaplan/geometry/sweep.hpp"

namespace gaplan {

std::string DwaParams::validate() const {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!(in(horizon, 0, 100) && horizon > 0)) return "horizon: must be in (0, 100]";
  if (speeds < 1 || speeds > 100) return "speeds: must be in [1, 100]";
  if (headings < 4 || headings > 1440) return "headings: must be in [4, 1440]";
  if (!in(max_accel, 0, 1e9)) return "max_accel: must be >= 0 (0 = unlimited)";
  if (!in(heading_weight, 0, 1e9)) return "heading_weight: must be >= 0";
  if (!in(clearance_weight, 0, 1e9)) return "clearance_weight: must be >= 0";
  if (!in(speed_weight, 0, 1e9)) return "speed_weight: must be >= 0";
  if (!(in(clearance_cap, 0, 1e9) && clearance_cap > 0)) return "clearance_cap: must be > 0";
  if (!in(margin, 0, 100)) return "margin: must be in [0, 100]";
  return {};
}

std::string applyDwaParams(const ParamSet& set, DwaParams& p) {
  for (const auto& q : set) {
    std::string e;
    if (q.key == "horizon") e = readNumber(q, 1e-9, 100, p.horizon);
    else if (q.key == "speeds") e = readInt(q, 1, 100, p.speeds);
    else if (q.key == "headings") e = readInt(q, 4, 1440, p.headings);
    else if (q.key == "max_accel") e = readNumber(q, 0, 1e9, p.max_accel);
    else if (q.key == "heading_weight") e = readNumber(q, 0, 1e9, p.heading_weight);
    else if (q.key == "clearance_weight") e = readNumber(q, 0, 1e9, p.clearance_weight);
    else if (q.key == "speed_weight") e = readNumber(q, 0, 1e9, p.speed_weight);
    else if (q.key == "clearance_cap") e = readNumber(q, 1e-9, 1e9, p.clearance_cap);
    else if (q.key == "margin") e = readNumber(q, 0, 100, p.margin);
    else e = q.key + ": unknown parameter of planner dwa";
    if (!e.empty()) return e;
  }
  return p.validate();
}

DwaPlanner::DwaPlanner(DwaParams params) : params_(params) {}

void DwaPlanner::reset(std::uint64_t) { last_velocity_ = Vec2{}; }

bool DwaPlanner::plan(const PlanningProblem& pr, Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  const auto heading = goalHeading(pr);
  if (!heading) {
    last_velocity_ = Vec2{};
    return false;
  }
  const Vec2 dir = heading->dir;
  const double dist = heading->distance;
  if (dist == 0.0) {
    last_velocity_ = Vec2{};
    return true;
  }
  const double dt = pr.time_step, H = params_.horizon, vmax = pr.max_speed;
  const double goal_angle = std::atan2(dir.y, dir.x);
  // The window: velocities reachable from the last one within one cycle.
  const double dv = params_.max_accel > 0 ? params_.max_accel * dt : std::numeric_limits<double>::infinity();
  const Bounds& b = pr.bounds;
  const double r = pr.robot_radius;
  const double arrive = dist / dt;  // the speed that stops on the goal this cycle

  struct Best {
    Vec2 v;
    double score = -std::numeric_limits<double>::infinity();
  } ok, any;
  double any_t = -1.0;
  auto score = [&](Vec2 v) {
    if (norm(v - last_velocity_) > dv + 1e-12) return;  // outside the dynamic window
    const Vec2 next = pr.robot + v * dt;
    if (!(v == Vec2{}) && (next.x < b.min.x + r || next.x > b.max.x - r || next.y < b.min.y + r ||
                           next.y > b.max.y - r))
      return;
    const double speed = norm(v);
    // Clearance and first contact over the rollout, in closed form: relative motion is linear.
    double clearance = std::numeric_limits<double>::infinity();
    double first = std::numeric_limits<double>::infinity();
    for (const auto& o : pr.obstacles) {
      const double reach = r + o.radius + params_.margin;
      const Vec2 d0 = o.position - pr.robot, w = v - o.velocity;
      clearance = std::min(clearance, sweepMinDistance(d0, d0 - w * H).distance - reach);
      first = std::min(first, timeToContact(d0, w, reach));
    }
    const double heading = speed > 0 ? 0.5 * (1.0 + dot(v / speed, dir)) : 0.0;
    const double s = params_.heading_weight * heading +
                     params_.clearance_weight * std::min(clearance, params_.clearance_cap) / params_.clearance_cap +
                     params_.speed_weight * std::min(speed, arrive) / vmax;
    if (first > H) {
      if (s > ok.score) ok = {v, s};
    } else if (first > any_t || (first == any_t && s > any.score)) {
      any = {v, s};
      any_t = first;
    }
  };
  score(Vec2{});
  const int ns = params_.speeds, nh = params_.headings;
  for (int i = 1; i <= ns; ++i) {
    // Never faster than stops on the goal this cycle, when it is that close.
    const double speed = std::min(vmax * i / ns, arrive);
    for (int j = 0; j < nh; ++j) {
      const double a = goal_angle + 2.0 * std::numbers::pi * j / nh;
      score(Vec2{std::cos(a), std::sin(a)} * speed);
    }
    if (speed == arrive) break;  // the faster rings would repeat this one
  }
  const Vec2 v = ok.score > -std::numeric_limits<double>::infinity() ? ok.v : any.v;
  last_velocity_ = v;

  // The rollout, one point per cycle, stopping at the goal.
  const double speed = norm(v);
  const int steps = std::max(1, static_cast<int>(std::ceil(H / dt - 1e-9)));
  for (int k = 1; k <= steps; ++k) {
    const Vec2 p = pr.robot + v * (k * dt);
    out.path.push_back(b.clamp(p));
    if (speed == 0.0 || k * dt * speed >= dist) break;
  }
  out.cost = -(ok.score > -std::numeric_limits<double>::infinity() ? ok.score : any.score);
  return true;
}

}  // namespace gaplan
