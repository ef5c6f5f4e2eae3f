#include "gaplan/baselines/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "gaplan/baselines/time_to_contact.hpp"
#include "gaplan/geometry/sweep.hpp"
#include "gaplan/planning/pursuit.hpp"

namespace gaplan {

namespace {
using D = DwaParams;
// clang-format off
const ParamTable<DwaParams> kTable{
  numberParam<D>("horizon", [](D& p) -> double& { return p.horizon; }, 0, 100, "s",
                 "rollout horizon; longer sees collisions earlier but rejects more velocities", true),
  intParam<D>("speeds", [](D& p) -> int& { return p.speeds; }, 1, 100, "",
              "candidate speeds in (0, max_speed], plus standing still; cost linear"),
  intParam<D>("headings", [](D& p) -> int& { return p.headings; }, 4, 1440, "",
              "candidate headings around the goal direction; cost linear"),
  numberParam<D>("max_accel", [](D& p) -> double& { return p.max_accel; }, 0, 1e9, "world units/s^2",
                 "largest change of velocity per cycle; 0: unlimited"),
  numberParam<D>("heading_weight", [](D& p) -> double& { return p.heading_weight; }, 0, 1e9, "",
                 "score weight of heading to the goal"),
  numberParam<D>("clearance_weight", [](D& p) -> double& { return p.clearance_weight; }, 0, 1e9, "",
                 "score weight of clearance over the horizon"),
  numberParam<D>("speed_weight", [](D& p) -> double& { return p.speed_weight; }, 0, 1e9, "",
                 "score weight of speed"),
  numberParam<D>("clearance_cap", [](D& p) -> double& { return p.clearance_cap; }, 0, 1e9, "world units",
                 "the clearance that scores full marks", true),
  numberParam<D>("margin", [](D& p) -> double& { return p.margin; }, 0, 100, "world units",
                 "extra clearance added to every obstacle's radius"),
};
// clang-format on
}  // namespace

const ParamTable<DwaParams>& dwaParamTable() { return kTable; }

std::string DwaParams::validate() const { return validateParams(kTable, *this); }

std::string applyDwaParams(const ParamSet& set, DwaParams& p) {
  return applyParams(kTable, set, p, "dwa");
}

Need dwaNeed(const DwaParams& p, const ProblemShape& s) {
  Need need;
  need.path_points =
      1.0 +
      std::min<double>(kMaxDwaPathPoints, std::max(1.0, std::ceil(p.horizon / s.time_step - 1e-9)));
  need.bytes = (need.path_points + 65) * sizeof(Vec2);  // and a unicycle's rollout
  need.what = "its rollout";
  return need;
}

namespace {

constexpr double kNoScore = -std::numeric_limits<double>::infinity();

// Of the candidates offered, the best scored that stays clear over the horizon, and
// failing that the one whose first contact comes latest (ties: the better score).
template <class Command>
struct BestOf {
  struct Best {
    Command c;
    double score = kNoScore;
  } ok, any;
  double any_t = -1.0;

  void offer(Command c, double s, double first, double horizon) {
    if (first > horizon) {
      if (s > ok.score) ok = {c, s};
    } else if (first > any_t || (first == any_t && s > any.score)) {
      any = {c, s};
      any_t = first;
    }
  }
  bool clear() const { return ok.score > kNoScore; }
  Command choice() const { return clear() ? ok.c : any.c; }
  double score() const { return clear() ? ok.score : any.score; }
};

// A rollout's least clearance to everything seen and the time of its first contact
// (infinite when none).
struct RolloutClearance {
  double clearance = std::numeric_limits<double>::infinity();
  double first = std::numeric_limits<double>::infinity();
};

// The score of a candidate: heading to the goal (0 .. 1), clearance up to the cap and
// speed up to the one that arrives this cycle, weighted.
double dwaScore(const DwaParams& p, double heading, double clearance, double speed, double arrive,
                double vmax) {
  return p.heading_weight * heading +
         p.clearance_weight * std::min(clearance, p.clearance_cap) / p.clearance_cap +
         p.speed_weight * std::min(speed, arrive) / vmax;
}

// Clearance and first contact over the straight rollout at v for the horizon, in closed
// form: relative motion is linear.
RolloutClearance straightClearance(const PlanningProblem& pr, Vec2 v, const DwaParams& p,
                                   bool statics) {
  const double H = p.horizon, r = pr.robot_radius;
  RolloutClearance out;
  for (const auto& o : pr.obstacles) {
    const double reach = r + o.radius + p.margin;
    const Vec2 d0 = o.position - pr.robot, w = v - o.velocity;
    out.clearance = std::min(out.clearance, sweepMinDistance(d0, d0 - w * H).distance - reach);
    out.first = std::min(out.first, timeToContact(d0, w, reach));
  }
  for (const Vec2 q : pr.static_points) {  // a laser's static returns: obstacles of no size
    const double reach = r + p.margin;
    const Vec2 d0 = q - pr.robot;
    out.clearance = std::min(out.clearance, sweepMinDistance(d0, d0 - v * H).distance - reach);
    out.first = std::min(out.first, timeToContact(d0, v, reach));
  }
  if (statics) {
    // Static geometry as the simulator sees it: the rollout's gap, and when it touches, when.
    const double reach = r + p.margin;
    const double gap =
        pr.statics->segmentDistance(pr.robot, pr.robot + v * H, reach + p.clearance_cap) - reach;
    out.clearance = std::min(out.clearance, gap);
    if (gap <= 0)
      out.first = std::min(out.first, staticTimeToContact(*pr.statics, pr.robot, v, reach, H));
  }
  return out;
}

// Clearance and first contact along a unicycle's rollout (points ds apart in time), each
// chord swept against every obstacle's motion over it and widened by `inflate` (the
// chords' distance from the arc); contact after the first found is not looked for.
RolloutClearance arcClearance(const PlanningProblem& pr, std::span<const Vec2> rollout, double ds,
                              double inflate, const DwaParams& p) {
  const double r = pr.robot_radius;
  const bool statics = pr.hasStatics();
  const int chords = static_cast<int>(rollout.size()) - 1;
  RolloutClearance out;
  for (int k = 0; k < chords && out.first > k * ds; ++k) {
    const Vec2 a = rollout[static_cast<std::size_t>(k)],
               b = rollout[static_cast<std::size_t>(k) + 1];
    const double ta = k * ds, tb = ta + ds;
    for (const auto& o : pr.obstacles) {
      const double reach = r + o.radius + p.margin + inflate;
      const Vec2 d0 = o.position + o.velocity * ta - a, d1 = o.position + o.velocity * tb - b;
      out.clearance = std::min(out.clearance, sweepMinDistance(d0, d1).distance - reach);
      if (const auto iv = sweepContact(d0, d1, reach))
        out.first = std::min(out.first, ta + iv->lo * ds);
    }
    for (const Vec2 q : pr.static_points) {  // a laser's static returns: obstacles of no size
      const double reach = r + p.margin + inflate;
      const Vec2 d0 = q - a, d1 = q - b;
      out.clearance = std::min(out.clearance, sweepMinDistance(d0, d1).distance - reach);
      if (const auto iv = sweepContact(d0, d1, reach))
        out.first = std::min(out.first, ta + iv->lo * ds);
    }
    if (statics) {
      const double reach = r + p.margin + inflate;
      const double gap = pr.statics->segmentDistance(a, b, reach + p.clearance_cap) - reach;
      out.clearance = std::min(out.clearance, gap);
      if (gap <= 0) out.first = std::min(out.first, ta);
    }
  }
  return out;
}

// The plan's points: one a cycle over the horizon, at least one, at most kMaxDwaPathPoints.
int pathSteps(double horizon, double dt) {
  return std::clamp(
      static_cast<int>(std::min(std::ceil(horizon / dt - 1e-9), double{kMaxDwaPathPoints})), 1,
      kMaxDwaPathPoints);
}

}  // namespace

DwaPlanner::DwaPlanner(DwaParams params) : params_(params) {}

void DwaPlanner::reset(std::uint64_t) {
  last_velocity_ = Vec2{};
  field_.clear();
}

bool DwaPlanner::plan(const PlanningProblem& pr, const Deadline& deadline, Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  const bool statics = updateStaticField(field_, pr, headingFieldSpec(pr));
  const auto heading = statics ? guidedHeading(pr, field_, pr.sensor_range) : goalHeading(pr);
  if (!heading) {
    last_velocity_ = Vec2{};
    return false;
  }
  const Vec2 dir = heading->dir;
  const double dist = heading->distance;
  if (dist == 0.0) {
    last_velocity_ = Vec2{};
    out.command = VelocityCommand{};  // stop (as fast as the limits allow)
    return true;
  }
  if (pr.model == RobotModel::kUnicycle) return planUnicycle(pr, dir, dist, deadline, out);
  const double dt = pr.time_step, H = params_.horizon, vmax = pr.max_speed;
  const double goal_angle = std::atan2(dir.y, dir.x);
  // The window: velocities reachable from the last one within one cycle.
  const double dv =
      params_.max_accel > 0 ? params_.max_accel * dt : std::numeric_limits<double>::infinity();
  const Bounds& b = pr.bounds;
  const double r = pr.robot_radius;
  const double arrive = dist / dt;  // the speed that stops on the goal this cycle

  BestOf<Vec2> best;
  auto score = [&](Vec2 v) {
    if (norm(v - last_velocity_) > dv + 1e-12) return;  // outside the dynamic window
    const Vec2 next = pr.robot + v * dt;
    if (!(v == Vec2{}) && (next.x < b.min.x + r || next.x > b.max.x - r || next.y < b.min.y + r ||
                           next.y > b.max.y - r))
      return;
    const double speed = norm(v);
    const RolloutClearance rc = straightClearance(pr, v, params_, statics);
    const double heading = speed > 0 ? 0.5 * (1.0 + dot(v / speed, dir)) : 0.0;
    best.offer(v, dwaScore(params_, heading, rc.clearance, speed, arrive, vmax), rc.first, H);
  };
  score(Vec2{});
  const int ns = params_.speeds, nh = params_.headings;
  for (int i = 1; i <= ns && !deadline.passed(); ++i) {  // a ring at a time
    // Never faster than stops on the goal this cycle, when it is that close.
    const double speed = std::min(vmax * i / ns, arrive);
    for (int j = 0; j < nh; ++j) {
      const double a = goal_angle + 2.0 * std::numbers::pi * j / nh;
      score(Vec2{std::cos(a), std::sin(a)} * speed);
    }
    if (speed == arrive) break;  // the faster rings would repeat this one
  }
  const Vec2 v = best.choice();
  last_velocity_ = v;

  // The rollout, one point per cycle, stopping at the goal.
  const double speed = norm(v);
  const int steps = pathSteps(H, dt);
  for (int k = 1; k <= steps; ++k) {
    const Vec2 p = pr.robot + v * (k * dt);
    out.path.push_back(b.clamp(p));
    if (speed == 0.0 || k * dt * speed >= dist) break;
  }
  out.cost = -best.score();
  return true;
}

bool DwaPlanner::planUnicycle(const PlanningProblem& pr, Vec2 dir, double dist,
                              const Deadline& deadline, Plan& out) {
  const double dt = pr.time_step, H = std::max(params_.horizon, dt), vmax = pr.max_speed;
  const RobotLimits& l = pr.limits;
  const VelocityCommand& was = pr.velocity;
  // The window: what one cycle reaches from the last command (a turn rate without
  // limit is sampled within half a turn a cycle). Forward only.
  const double wmax = std::min(l.max_angular_speed, std::numbers::pi / dt);
  const double v_lo = std::max(0.0, std::min(vmax, was.v - l.max_accel * dt));
  const double v_hi = std::min(vmax, std::max(0.0, was.v + l.max_accel * dt));
  const double w_lo = std::max(-wmax, std::min(wmax, was.w - l.max_angular_accel * dt));
  const double w_hi = std::min(wmax, std::max(-wmax, was.w + l.max_angular_accel * dt));
  const double goal_angle = std::atan2(dir.y, dir.x);
  const double arrive = dist / dt;
  const double r = pr.robot_radius;
  // Chords: at least two a cycle, at most 64 over the horizon.
  const int chords = static_cast<int>(std::clamp(2.0 * std::ceil(H / dt - 1e-9), 4.0, 64.0));
  const double ds = H / chords;
  rollout_.resize(static_cast<std::size_t>(chords) + 1);
  const RobotPose start{pr.robot, pr.heading};
  Bounds inner = pr.bounds;
  inner.min = inner.min + Vec2{r, r};
  inner.max = inner.max - Vec2{r, r};

  BestOf<VelocityCommand> best;
  auto score = [&](double v, double w) {
    VelocityCommand c;
    c.v = v;
    c.w = w;
    for (int k = 0; k <= chords; ++k)
      rollout_[static_cast<std::size_t>(k)] =
          poseAfter(RobotModel::kUnicycle, start, c, k * ds).position;
    if (v > 0 && !inner.contains(poseAfter(RobotModel::kUnicycle, start, c, dt).position)) return;
    const RolloutClearance rc = arcClearance(pr, rollout_, ds, chordError(c, ds), params_);
    const double heading = 0.5 * (1.0 + std::cos(wrapAngle(pr.heading + w * dt - goal_angle)));
    best.offer(c, dwaScore(params_, heading, rc.clearance, v, arrive, vmax), rc.first, H);
  };
  const int nv = params_.speeds, nw = params_.headings;
  for (int i = nv; i >= 0 && (i == nv || !deadline.passed());
       --i) {  // the fastest ring first; it always runs
    const double v = std::min(v_lo + (v_hi - v_lo) * i / nv, std::max(v_lo, arrive));
    for (int j = 0; j < nw; ++j)
      score(v, nw > 1 ? w_lo + (w_hi - w_lo) * j / (nw - 1) : 0.5 * (w_lo + w_hi));
  }
  const VelocityCommand c = best.choice();
  out.command = c;
  // The arc, one point per cycle, stopping at the goal.
  const int steps = pathSteps(H, dt);
  for (int k = 1; k <= steps; ++k) {
    out.path.push_back(
        pr.bounds.clamp(poseAfter(RobotModel::kUnicycle, start, c, k * dt).position));
    if (c.v == 0.0 || k * dt * c.v >= dist) break;
  }
  out.cost = -best.score();
  return true;
}

}  // namespace gaplan
