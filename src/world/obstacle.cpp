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

ObstacleState bouncedAt(std::span<const TrackPoint> c, double t) {
  auto it = std::upper_bound(c.begin(), c.end(), t,
                             [](double v, const TrackPoint& q) { return v < q.t; });
  if (it == c.begin()) it = c.begin() + 1;
  if (it == c.end()) {
    const TrackPoint& a = c[c.size() - 2];
    const TrackPoint& b = c.back();
    const Vec2 v = (b.p - a.p) / (b.t - a.t);
    return {b.p + v * (t - b.t), v};
  }
  const TrackPoint& b = *it;
  const TrackPoint& a = *(it - 1);
  const Vec2 v = (b.p - a.p) / (b.t - a.t);
  return {a.p + v * (t - a.t), v};
}

std::optional<ObstacleState> stateAt(const Obstacle& o, const World& w, double t) {
  if (!o.tracked() && o.bounced.size() >= 2) return bouncedAt(o.bounced, t);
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
  } else if (o.bounced.size() >= 2) {
    for (const auto& q : o.bounced) {
      if (q.t > t0 && q.t < t1) out.push_back(q.t);
    }
  } else if (w.walls == Walls::kBounce) {
    appendAxisBounces(o.position.x, o.velocity.x, w.bounds.min.x, w.bounds.max.x, t0, t1, out);
    appendAxisBounces(o.position.y, o.velocity.y, w.bounds.min.y, w.bounds.max.y, t0, t1, out);
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

namespace {

// The unit normal of the static geometry at p (its distance's gradient, by central
// differences over `h`), pointing away from it; zero where it is flat.
Vec2 staticNormal(const StaticMap& m, Vec2 p, double h, double limit) {
  const double dx = m.distance(p + Vec2{h, 0}, limit) - m.distance(p - Vec2{h, 0}, limit);
  const double dy = m.distance(p + Vec2{0, h}, limit) - m.distance(p - Vec2{0, h}, limit);
  const Vec2 g{dx, dy};
  const double n = norm(g);
  return n > 0 ? g / n : Vec2{};
}

}  // namespace

void bouncePath(Vec2 p, Vec2 v, double rho, const StaticMap& m, const Bounds* walls, double t_end,
                std::size_t max_steps, std::size_t max_corners, std::vector<TrackPoint>& out) {
  const std::size_t first = out.size();
  const double speed = norm(v);
  if (!(speed > 0) || !(t_end > 0)) return;
  // Substeps of a fifth of the disc (or of a grid cell), so no wall is jumped over.
  const double cell = m.grid.empty() ? rho : std::min(rho, m.grid.resolution);
  const double len = std::max(1e-3, 0.2 * std::max(cell, 1e-3));
  const double h = len / speed;
  auto touches = [&](Vec2 q) {
    return m.distance(q, rho + len) < rho || (rho == 0 && m.distance(q, len) == 0);
  };
  if (touches(p)) return;  // starts in a wall: the closed form, as before
  double t = 0.0;
  out.push_back({0.0, p});
  for (std::size_t k = 0; t < t_end && k < max_steps && out.size() - first < max_corners; ++k) {
    double dt = std::min(h, t_end - t);
    Vec2 q = p + v * dt;
    // The world's walls, as the closed form: the centre reflects at the bounds.
    bool wall = false;
    if (walls) {
      for (double Vec2::*axis : {&Vec2::x, &Vec2::y}) {
        const double lo = walls->min.*axis, hi = walls->max.*axis;
        const double vel = v.*axis;
        if (vel > 0 && q.*axis > hi) dt = std::min(dt, (hi - p.*axis) / vel), wall = true;
        if (vel < 0 && q.*axis < lo) dt = std::min(dt, (lo - p.*axis) / vel), wall = true;
      }
      if (wall) q = p + v * dt;
    }
    if (touches(q)) {
      // The first touch, by bisection within the substep; reflect there.
      double lo = 0.0, hi = dt;
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (touches(p + v * mid))
          hi = mid;
        else
          lo = mid;
      }
      t += lo;
      p = p + v * lo;
      const Vec2 n = staticNormal(m, p, 0.25 * len, rho + 2 * len);
      if (dot(v, n) < 0)
        v = v - n * (2.0 * dot(v, n));
      else
        v = v * -1.0;  // no usable normal (a corner): back the way it came
      out.push_back({t, p});
      continue;
    }
    t += dt;
    p = q;
    if (wall) {
      for (double Vec2::*axis : {&Vec2::x, &Vec2::y}) {
        if ((v.*axis > 0 && p.*axis >= walls->max.*axis) ||
            (v.*axis < 0 && p.*axis <= walls->min.*axis))
          v.*axis = -(v.*axis);
      }
      out.push_back({t, p});
    }
  }
  // The last corner and where it heads: the path goes on straight after it.
  if (t > out.back().t)
    out.push_back({t, p});
  else
    out.push_back({t + h, p + v * h});
}

void bounceOffStatics(std::vector<Obstacle>& obstacles, const World& w, double t_end) {
  std::size_t moving = 0;
  for (const Obstacle& o : obstacles) moving += !o.tracked() && !(o.velocity == Vec2{});
  const double share = kMaxBounceWork / static_cast<double>(std::max<std::size_t>(1, moving));
  const auto max_steps = static_cast<std::size_t>(std::max(10.0, share));
  const auto max_corners = static_cast<std::size_t>(std::max(4.0, share / 100));
  for (Obstacle& o : obstacles) {
    o.bounced.clear();
    if (o.tracked() || !w.hasStatics() || o.velocity == Vec2{} || !(t_end > 0)) continue;
    bouncePath(o.position, o.velocity, o.radius, *w.statics,
               w.walls == Walls::kBounce ? &w.bounds : nullptr, t_end, max_steps, max_corners,
               o.bounced);
  }
}

}  // namespace gaplan
