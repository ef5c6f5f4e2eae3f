#include "gaplan/baselines/vo.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "gaplan/baselines/time_to_contact.hpp"
#include "gaplan/planning/pursuit.hpp"

namespace gaplan {

namespace {
using V = VoParams;
// clang-format off
const ParamTable<VoParams> kTable{
  numberParam<V>("time_horizon", [](V& p) -> double& { return p.time_horizon; }, 0, 1000, "s",
                 "a velocity is admissible when its first contact is further away; longer dodges earlier and wider",
                 true),
  intParam<V>("speeds", [](V& p) -> int& { return p.speeds; }, 1, 100, "",
              "candidate speeds in (0, max_speed], plus standing still; cost linear"),
  intParam<V>("headings", [](V& p) -> int& { return p.headings; }, 4, 1440, "",
              "candidate headings around the preferred one; cost linear"),
  numberParam<V>("margin", [](V& p) -> double& { return p.margin; }, 0, 100, "world units",
                 "extra clearance added to every obstacle's radius (covers turns at walls)"),
  intParam<V>("static_horizon", [](V& p) -> int& { return p.static_horizon; }, 1, 1000, "cycles",
              "only a contact with static geometry within this many cycles makes a velocity inadmissible"),
  intParam<V>("path_steps", [](V& p) -> int& { return p.path_steps; }, 1, 1000, "steps",
              "steps of the chosen velocity written into the plan"),
};
// clang-format on
}  // namespace

const ParamTable<VoParams>& voParamTable() { return kTable; }

std::string VoParams::validate() const { return validateParams(kTable, *this); }

std::string applyVoParams(const ParamSet& set, VoParams& p) {
  return applyParams(kTable, set, p, "vo");
}

VoPlanner::VoPlanner(VoParams params) : params_(params) {}

double VoPlanner::timeToFirstContact(const PlanningProblem& pr, Vec2 v) const {
  double first = std::numeric_limits<double>::infinity();
  for (const auto& o : pr.obstacles) {
    const double t = timeToContact(o.position - pr.robot, v - o.velocity,
                                   pr.robot_radius + o.radius + params_.margin);
    first = std::min(first, t);
  }
  // Static geometry: walls and clutter are obstacles that never move. Beyond its own
  // horizon a wall is no contact at all (the moving obstacles' horizon decides).
  const double h = params_.static_horizon * pr.time_step;
  for (const Vec2 p : pr.static_points) {  // a laser's static returns: walls of no size
    const double t = timeToContact(p - pr.robot, v, pr.robot_radius + params_.margin);
    if (t <= h) first = std::min(first, t);
  }
  if (pr.hasStatics()) {
    first = std::min(
        first, staticTimeToContact(*pr.statics, pr.robot, v, pr.robot_radius + params_.margin, h));
  }
  return first;
}

bool VoPlanner::plan(const PlanningProblem& pr, const Deadline& deadline, Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  chosen_ = preferred_ = Vec2{};
  const bool statics = updateStaticField(field_, pr, headingFieldSpec(pr));
  const auto heading = statics ? guidedHeading(pr, field_, pr.sensor_range) : goalHeading(pr);
  if (!heading) return false;  // nothing to head for
  const Vec2 dir = heading->dir;
  const double dist = heading->distance;
  if (dist == 0.0) return true;
  // At max_speed towards the goal, slowing so as to stop on it.
  const double pref_speed = std::min(pr.max_speed, dist / pr.time_step);
  preferred_ = dir * pref_speed;
  const double pref_angle = std::atan2(dir.y, dir.x);
  const Bounds& b = pr.bounds;
  const double r = pr.robot_radius;
  auto stays_inside = [&](Vec2 v) {
    const Vec2 p = pr.robot + v * pr.time_step;
    return p.x >= b.min.x + r && p.x <= b.max.x - r && p.y >= b.min.y + r && p.y <= b.max.y - r;
  };

  // Candidates in a fixed order (the preferred velocity first, then standing still,
  // then speed rings), so equal scores keep the first: deterministic.
  bool have_admissible = false;
  Vec2 best_ok, best_any;
  double best_ok_d2 = std::numeric_limits<double>::infinity();
  double best_any_t = -1.0, best_any_d2 = std::numeric_limits<double>::infinity();
  auto consider = [&](Vec2 v) {
    if (!stays_inside(v) && !(v == Vec2{})) return;
    const double d2 = norm2(v - preferred_);
    if (have_admissible && d2 >= best_ok_d2) return;  // cannot win: skip the obstacle loop
    const double t = timeToFirstContact(pr, v);
    if (t > params_.time_horizon) {
      have_admissible = true;
      best_ok = v;
      best_ok_d2 = d2;
    } else if (!have_admissible && (t > best_any_t || (t == best_any_t && d2 < best_any_d2))) {
      best_any = v;
      best_any_t = t;
      best_any_d2 = d2;
    }
  };
  consider(preferred_);
  consider(Vec2{});
  const int ns = params_.speeds, nh = params_.headings;
  for (int i = ns; i >= 1 && !deadline.passed(); --i) {  // a ring at a time
    const double speed = pr.max_speed * i / ns;
    for (int j = 0; j < nh; ++j) {
      const double a = pref_angle + 2.0 * std::numbers::pi * j / nh;
      consider(Vec2{std::cos(a), std::sin(a)} * speed);
    }
  }
  chosen_ = have_admissible ? best_ok : best_any;

  // The chosen velocity held for path_steps steps, stopping at the goal.
  const double speed = norm(chosen_);
  const double len = std::min(speed * pr.time_step * params_.path_steps, dist);
  if (speed > 0.0) {
    const Vec2 u = chosen_ / speed;
    const double step = speed * pr.time_step;
    for (int k = 1; k <= params_.path_steps; ++k) {
      const double s = std::min(k * step, len);
      out.path.push_back(b.clamp(pr.robot + u * s));
      if (s >= len) break;
    }
  } else {
    out.path.push_back(pr.robot);  // a wait
  }
  out.cost = have_admissible ? std::sqrt(best_ok_d2) : -best_any_t;
  out.command = trackPath(pr, out.path);
  return true;
}

}  // namespace gaplan
