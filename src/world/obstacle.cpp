#include "gaplan/world/obstacle.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan {

double foldCoordinate(double x, double lo, double hi, int& dir) {
  const double len = hi - lo;
  double m = std::fmod(x - lo, 2.0 * len);
  if (m < 0.0) m += 2.0 * len;
  if (m <= len) {
    dir = 1;
    return lo + m;
  }
  dir = -1;
  return lo + 2.0 * len - m;
}

std::optional<ObstacleState> stateAt(const Obstacle& o, const World& w, double t) {
  if (!o.tracked()) {
    const Vec2 free = o.position + o.velocity * t;
    if (w.walls == Walls::kOpen) return ObstacleState{free, o.velocity};
    int dx = 1, dy = 1;
    const Vec2 p{foldCoordinate(free.x, w.bounds.min.x, w.bounds.max.x, dx),
                 foldCoordinate(free.y, w.bounds.min.y, w.bounds.max.y, dy)};
    return ObstacleState{p, {o.velocity.x * dx, o.velocity.y * dy}};
  }
  const auto& tr = o.track;
  if (t < tr.front().t || t > tr.back().t) return std::nullopt;
  if (tr.size() == 1) return ObstacleState{tr.front().p, {}};
  // First point strictly after t (the segment that starts at t moves forwards).
  auto it = std::upper_bound(tr.begin(), tr.end(), t,
                             [](double v, const TrackPoint& q) { return v < q.t; });
  if (it == tr.end()) it = tr.end() - 1;  // t == last time: use the last segment
  const TrackPoint& b = *it;
  const TrackPoint& a = *(it - 1);
  const double f = (t - a.t) / (b.t - a.t);
  const Vec2 v = (b.p - a.p) / (b.t - a.t);
  return ObstacleState{a.p + (b.p - a.p) * f, v};
}

double maxSpeed(const Obstacle& o) {
  if (!o.tracked()) return norm(o.velocity);
  double best = 0.0;
  for (std::size_t i = 1; i < o.track.size(); ++i) {
    const auto& a = o.track[i - 1];
    const auto& b = o.track[i];
    best = std::max(best, distance(a.p, b.p) / (b.t - a.t));
  }
  return best;
}

namespace {

void appendAxisBounces(double x0, double v, double lo, double hi, double t0, double t1,
                       std::vector<double>& out) {
  if (v == 0.0) return;
  const double len = hi - lo;
  // Unfolded coordinate u(t) = x0 - lo + v t hits a wall whenever u is a multiple of len.
  const double u0 = x0 - lo + v * t0, u1 = x0 - lo + v * t1;
  const double a = std::min(u0, u1) / len, b = std::max(u0, u1) / len;
  for (double k = std::floor(a) + 1.0; k < b; k += 1.0) {
    const double t = (k * len - (x0 - lo)) / v;
    if (t > t0 && t < t1) out.push_back(t);
  }
}

}  // namespace

void appendBreakpoints(const Obstacle& o, const World& w, double t0, double t1,
                       std::vector<double>& out) {
  const std::size_t first = out.size();
  if (o.tracked()) {
    for (const auto& q : o.track) {
      if (q.t > t0 && q.t < t1) out.push_back(q.t);
    }
  } else if (w.walls == Walls::kBounce) {
    appendAxisBounces(o.position.x, o.velocity.x, w.bounds.min.x, w.bounds.max.x, t0, t1, out);
    appendAxisBounces(o.position.y, o.velocity.y, w.bounds.min.y, w.bounds.max.y, t0, t1, out);
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace gaplan
