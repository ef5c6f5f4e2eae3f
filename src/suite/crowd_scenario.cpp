#include "gaplan/suite/crowd_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gaplan/planning/problem_check.hpp"

namespace gaplan {
namespace {

// A pedestrian "walks" in a window when its net displacement there is at least this, m.
constexpr double kMinWalk = 0.5;
constexpr double kMaxCoordinate = ProblemLimits::kMaxCoordinate;  // as scenario files

// Position on a track at t, inside [front.t, back.t]; exact at the track's own points.
Vec2 interpolate(const std::vector<TrackPoint>& tr, double t) {
  auto it = std::lower_bound(tr.begin(), tr.end(), t,
                             [](const TrackPoint& q, double v) { return q.t < v; });
  if (it == tr.end()) return tr.back().p;
  if (it->t == t || it == tr.begin()) return it->p;
  const TrackPoint& a = *(it - 1);
  const TrackPoint& b = *it;
  const double f = (t - a.t) / (b.t - a.t);
  return a.p + (b.p - a.p) * f;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The parameter interval [s0, s1] where c + s u lies inside b; false when it misses.
bool chord(const Bounds& b, Vec2 c, Vec2 u, double& s0, double& s1) {
  s0 = -std::numeric_limits<double>::infinity();
  s1 = std::numeric_limits<double>::infinity();
  const double cs[2] = {c.x, c.y}, us[2] = {u.x, u.y};
  const double lo[2] = {b.min.x, b.min.y}, hi[2] = {b.max.x, b.max.y};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(us[k]) < 1e-12) {
      if (cs[k] < lo[k] || cs[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - cs[k]) / us[k], z = (hi[k] - cs[k]) / us[k];
    if (a > z) std::swap(a, z);
    s0 = std::max(s0, a);
    s1 = std::min(s1, z);
  }
  return s1 > s0;
}

// The clipped tracks of a window (pedestrians absent from it left out).
struct WindowTracks {
  std::vector<std::int64_t> ids;
  std::vector<std::vector<TrackPoint>> tracks;  // t = 0 at the window's start
};

WindowTracks windowTracks(const PedestrianRecording& rec, double from, double to) {
  WindowTracks w;
  for (const auto& p : rec.tracks) {
    auto c = clipTrack(p.points, from, to);
    if (c.empty()) continue;
    w.ids.push_back(p.id);
    w.tracks.push_back(std::move(c));
  }
  return w;
}

// The longest stretch (s, counted in samples of dt) that one pedestrian stays within
// `reach` of p, sampling t = i dt in [t0, t1]; 0 when nobody comes that close. A track
// longer than kMaxSamples samples is sampled that many times, evenly (a window of days
// would otherwise be sampled for hours; a recorded window is a few hundred samples).
double occupiedFor(const WindowTracks& w, Vec2 p, double reach, double t0, double t1, double step) {
  constexpr double kMaxSamples = 65536;
  double longest = 0.0;
  for (const auto& tr : w.tracks) {
    const double a = std::max(t0, tr.front().t), b = std::min(t1, tr.back().t);
    if (b < a) continue;
    const double dt = std::max(step, (b - a) / kMaxSamples);
    int run = 0;  // consecutive samples in reach
    for (auto i = static_cast<long long>(std::ceil(a / dt)); static_cast<double>(i) * dt <= b;
         ++i) {
      const bool in = distance(interpolate(tr, static_cast<double>(i) * dt), p) < reach;
      run = in ? run + 1 : 0;
      longest = std::max(longest, run * dt);
    }
  }
  return longest;
}

}  // namespace

std::vector<TrackPoint> clipTrack(const std::vector<TrackPoint>& tr, double from, double to) {
  std::vector<TrackPoint> out;
  if (tr.empty() || to < from || tr.back().t < from || tr.front().t > to) return out;
  const double a = std::max(tr.front().t, from), b = std::min(tr.back().t, to);
  out.push_back({a - from, interpolate(tr, a)});
  for (const auto& q : tr)
    if (q.t > a && q.t < b) out.push_back({q.t - from, q.p});
  if (b > a) out.push_back({b - from, interpolate(tr, b)});
  return out;
}

std::string validateWindow(const PedestrianRecording& rec, const CrowdWindow& w) {
  if (!std::isfinite(w.from) || !std::isfinite(w.to)) return "the window's ends must be finite";
  if (!(w.to > w.from))
    return fmt::format("the window must end after it starts (from {:g} to {:g})", w.from, w.to);
  if (w.to < rec.begin || w.from > rec.end)
    return fmt::format(
        "the window [{:g}, {:g}] s is outside the recording, which runs from {:g} to {:g} s",
        w.from, w.to, rec.begin, rec.end);
  if (w.start.has_value() != w.goal.has_value())
    return "give both the robot's start and goal, or neither";
  if (w.start) {
    if (!isFinite(*w.start) || !isFinite(*w.goal))
      return "the robot's start and goal must be finite";
    // The world's margin round them must fit within the coordinate limit too.
    const double lim = kMaxCoordinate - CrowdParams::kWorldMargin;
    if (std::abs(w.start->x) > lim || std::abs(w.start->y) > lim || std::abs(w.goal->x) > lim ||
        std::abs(w.goal->y) > lim)
      return fmt::format("the robot's start and goal must be within {:.0f} m of 0", lim);
    if (*w.start == *w.goal) return "the robot's start and goal must differ";
  }
  // A scenario's times start at the window's: they must fit the coordinate limit (and
  // the robot placement samples them).
  if (!(std::min(w.to, rec.end) - w.from <= kMaxCoordinate))
    return fmt::format(
        "the window starts {} s before the recording's last time it covers; at most {:g} s",
        std::min(w.to, rec.end) - w.from, kMaxCoordinate);
  // max_steps is kTimeSlack x the straight crossing: it must fit a scenario's limit.
  const Vec2 far = w.start ? *w.goal - *w.start : rec.extent.size();
  const double steps =
      CrowdParams::kTimeSlack * norm(far) / (CrowdParams::kMaxSpeed * CrowdParams::kTimeStep);
  if (!(steps <= Scenario::kMaxSteps))
    return fmt::format(
        "the robot's crossing ({:g} m) would take more than {} steps, a scenario's most", norm(far),
        Scenario::kMaxSteps);
  return {};
}

FlowDirection flowDirection(const PedestrianRecording& rec, double from, double to) {
  FlowDirection f;
  // One vote per walker: the second moment of the unit displacement directions.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  std::vector<Vec2> dirs;
  for (const auto& p : rec.tracks) {
    const auto c = clipTrack(p.points, from, to);
    if (c.size() < 2) continue;
    const Vec2 d = c.back().p - c.front().p;
    const double len = norm(d);
    if (len < kMinWalk) continue;
    const Vec2 u = d / len;
    sxx += u.x * u.x;
    sxy += u.x * u.y;
    syy += u.y * u.y;
    dirs.push_back(u);
  }
  f.walkers = static_cast<int>(dirs.size());
  if (dirs.empty()) {
    const Vec2 size = rec.extent.size();
    f.axis = size.y > size.x ? Vec2{0.0, 1.0} : Vec2{1.0, 0.0};
    return f;
  }
  // Principal eigenvector of [[sxx, sxy], [sxy, syy]].
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  f.axis = {std::cos(theta), std::sin(theta)};
  double sum = 0.0;
  for (const Vec2 u : dirs) {
    const double s = dot(u, f.axis);
    f.with += s > 0.0;
    f.against += s < 0.0;
    sum += s;
  }
  if (f.against > f.with || (f.against == f.with && sum < 0.0)) {
    f.axis = f.axis * -1.0;
    std::swap(f.with, f.against);
  }
  return f;
}

namespace {

struct StartGoal {
  Vec2 start, goal;
};

// The robot's way when the window names none: across the busy middle against the main
// flow, at the first lateral offset 0, +1, -1, +2, ... steps whose start is clear at
// t = 0 and whose goal nobody occupies for long (else the first offset that fits).
StartGoal chooseStartGoal(const PedestrianRecording& rec, const CrowdWindow& w,
                          const WindowTracks& wt, double step) {
  using P = CrowdParams;
  const double duration = w.to - w.from;
  const FlowDirection flow = flowDirection(rec, w.from, w.to);
  const Vec2 u = flow.axis * -1.0;  // against the majority
  const Vec2 n{-u.y, u.x};
  // The busy middle: medians of where pedestrians are, along and across the axis.
  std::vector<double> along, across;
  for (const auto& tr : wt.tracks)
    for (const auto& q : tr) {
      along.push_back(dot(q.p, u));
      across.push_back(dot(q.p, n));
    }
  Vec2 c = u * median(along) + n * median(across);
  if (wt.tracks.empty()) c = (rec.extent.min + rec.extent.max) * 0.5;
  const double reach = P::kPedestrianRadius + P::kRobotRadius + step;
  bool chosen = false;
  Vec2 best_start, best_goal;
  bool have_fallback = false;
  for (int k = 0; k <= 10 && !chosen; ++k) {
    const int ring = (k + 1) / 2;  // 0, 1, 1, 2, 2, ...
    const double off = (k % 2 ? 1.0 : -1.0) * ring * step;
    const Vec2 ck = c + n * off;
    double s0 = 0.0, s1 = 0.0;
    if (!chord(rec.extent, ck, u, s0, s1)) continue;
    const double lo = s0 + P::kEndMargin, hi = s1 - P::kEndMargin;
    if (hi - lo < 2.0 * step) continue;
    const double len = std::min(hi - lo, P::kMaxSpeed * duration / P::kTimeSlack);
    const double mid = std::clamp(0.0, lo + 0.5 * len, hi - 0.5 * len);
    const Vec2 st = ck + u * (mid - 0.5 * len), gl = ck + u * (mid + 0.5 * len);
    if (!have_fallback) {
      best_start = st;
      best_goal = gl;
      have_fallback = true;
    }
    const bool start_clear =
        occupiedFor(wt, st, reach, 0.0, 2.0 * P::kTimeStep, P::kTimeStep) == 0.0;
    const bool goal_free = occupiedFor(wt, gl, reach, 0.0, duration, P::kTimeStep) < 5.0;
    if (start_clear && goal_free) {
      best_start = st;
      best_goal = gl;
      chosen = true;
    }
  }
  if (!have_fallback) {  // a degenerate scene: cross its extent's middle along u
    const Vec2 mid = (rec.extent.min + rec.extent.max) * 0.5;
    best_start = mid - u * step;
    best_goal = mid + u * step;
  }
  return {best_start, best_goal};
}

// The recording's extent grown to hold the start and the goal, plus the world margin.
Bounds crowdWorld(const Bounds& extent, Vec2 start, Vec2 goal) {
  using P = CrowdParams;
  Bounds b = extent;
  for (const Vec2 p : {start, goal}) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  }
  // The margin stops at the coordinate limit, as a scenario file's world must.
  const Vec2 lo{std::max(b.min.x - P::kWorldMargin, -kMaxCoordinate),
                std::max(b.min.y - P::kWorldMargin, -kMaxCoordinate)};
  const Vec2 hi{std::min(b.max.x + P::kWorldMargin, kMaxCoordinate),
                std::min(b.max.y + P::kWorldMargin, kMaxCoordinate)};
  return {lo, hi};
}

}  // namespace

Scenario crowdScenario(const PedestrianRecording& rec, const CrowdWindow& w) {
  using P = CrowdParams;
  Scenario s;
  s.name = fmt::format("crowds-{}-t{:g}-{:g}", rec.name, w.from, w.to);
  s.time_step = P::kTimeStep;
  s.robot.radius = P::kRobotRadius;
  s.robot.max_speed = P::kMaxSpeed;
  s.robot.sensor_range = P::kSensorRange;
  s.world.walls = Walls::kOpen;
  s.planner.name = "ga";
  s.planner.seed = 1;

  const WindowTracks wt = windowTracks(rec, w.from, w.to);
  s.obstacles.reserve(wt.tracks.size());
  for (std::size_t i = 0; i < wt.tracks.size(); ++i) {
    Obstacle o;
    o.id = wt.ids[i];
    o.radius = P::kPedestrianRadius;
    o.track = wt.tracks[i];
    s.obstacles.push_back(std::move(o));
  }

  const double step = s.step();
  if (w.start && w.goal) {
    s.robot.start = *w.start;
    s.robot.goal = *w.goal;
  } else {
    const StartGoal sg = chooseStartGoal(rec, w, wt, step);
    s.robot.start = sg.start;
    s.robot.goal = sg.goal;
  }
  s.world.bounds = crowdWorld(rec.extent, s.robot.start, s.robot.goal);
  // In double before the cast (validateWindow keeps it within the limit).
  const double straight_steps = distance(s.robot.start, s.robot.goal) / step;
  s.max_steps = static_cast<int>(std::clamp(std::ceil(P::kTimeSlack * straight_steps), 10.0,
                                            static_cast<double>(Scenario::kMaxSteps)));
  return s;
}

}  // namespace gaplan
