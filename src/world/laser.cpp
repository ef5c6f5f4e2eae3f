#include "gaplan/world/laser.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace gaplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Sectors are widened by this (rad) so that a beam on a sector's edge is tested; the
// exact test decides.
constexpr double kSectorSlack = 1e-9;

// a wrapped into [-pi, pi).
double wrap(double a) {
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - std::numbers::pi;
}

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = norm2(d);
  const double s = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + d * s);
}

}  // namespace

std::string LaserSpec::validate() const {
  if (beams < 1 || beams > kMaxLaserBeams)
    return fmt::format("beams: must be in [1, {}] (got {})", kMaxLaserBeams, beams);
  if (!(fov > 0.0) || !(fov <= kTwoPi))
    return fmt::format("fov: must be > 0 and <= 2 pi rad (got {})", fov);
  if (!std::isfinite(range_noise) || range_noise < 0.0)
    return fmt::format("range_noise: must be finite and >= 0 (got {})", range_noise);
  if (!std::isfinite(max_range) || !(max_range > 0.0))
    return fmt::format("max_range: must be finite and > 0 (got {})", max_range);
  return {};
}

double rayDisc(Vec2 o, Vec2 u, Vec2 centre, double radius) {
  const Vec2 m = o - centre;
  const double c = norm2(m) - radius * radius;
  if (c <= 0.0) return 0.0;  // inside
  const double b = dot(m, u);
  if (b >= 0.0) return kInf;  // outside and heading away
  const double disc = b * b - c;
  if (disc < 0.0) return kInf;
  return std::max(0.0, -b - std::sqrt(disc));
}

double raySegment(Vec2 o, Vec2 u, Vec2 a, Vec2 b) {
  const Vec2 d = b - a, w = a - o;
  const double den = cross(u, d);
  if (den == 0.0) {  // parallel: only a collinear segment ahead is met, at its nearer end
    if (cross(w, u) != 0.0) return kInf;
    const double t0 = dot(w, u), t1 = dot(b - o, u);
    if (std::max(t0, t1) < 0.0) return kInf;
    return std::min(t0, t1) <= 0.0 ? 0.0 : std::min(t0, t1);
  }
  const double t = cross(w, d) / den, s = cross(w, u) / den;
  if (t < 0.0 || s < 0.0 || s > 1.0) return kInf;
  return t;
}

double rayGrid(Vec2 o, Vec2 u, const OccupancyGrid& g, double limit) {
  if (g.empty() || !(g.resolution > 0.0)) return kInf;
  // In cell units: cell (x, y) is [x, x + 1] x [y, y + 1].
  const double res = g.resolution;
  const Vec2 q = (o - g.origin) / res;
  const double lim = limit / res;
  // The ray's stretch inside the grid's box (slabs).
  double t0 = 0.0, t1 = lim;
  const double ext[2] = {static_cast<double>(g.width), static_cast<double>(g.height)};
  const double qa[2] = {q.x, q.y}, ua[2] = {u.x, u.y};
  for (int a = 0; a < 2; ++a) {
    if (ua[a] == 0.0) {
      if (qa[a] < 0.0 || qa[a] > ext[a]) return kInf;
      continue;
    }
    double ta = (0.0 - qa[a]) / ua[a], tb = (ext[a] - qa[a]) / ua[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return kInf;
  const Vec2 p = q + u * t0;
  int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, g.width - 1);
  int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, g.height - 1);
  const int sx = u.x > 0 ? 1 : -1, sy = u.y > 0 ? 1 : -1;
  // The ray's t (from o) where it crosses the next vertical and horizontal cell line.
  double next_x = u.x > 0 ? (x + 1 - q.x) / u.x : u.x < 0 ? (x - q.x) / u.x : kInf;
  double next_y = u.y > 0 ? (y + 1 - q.y) / u.y : u.y < 0 ? (y - q.y) / u.y : kInf;
  const double dx = u.x != 0 ? 1.0 / std::abs(u.x) : kInf;
  const double dy = u.y != 0 ? 1.0 / std::abs(u.y) : kInf;
  double t = t0;
  for (;;) {
    if (g.at(x, y)) return t * res;
    if (next_x < next_y) {
      t = next_x;
      x += sx;
      next_x += dx;
    } else {
      t = next_y;
      y += sy;
      next_y += dy;
    }
    if (t > t1 || x < 0 || y < 0 || x >= g.width || y >= g.height) return kInf;
  }
}

void LaserScanner::reset(const LaserSpec& spec) {
  spec_ = spec;
  const auto n = static_cast<std::size_t>(spec.beams);
  base_.resize(n);
  dirs_.resize(n);
  truth_.resize(n);
  const double a0 = spec.angleMin(), inc = spec.increment();
  for (std::size_t k = 0; k < n; ++k) {
    const double a = a0 + static_cast<double>(k) * inc;
    base_[k] = {std::cos(a), std::sin(a)};
  }
}

template <class F>
void LaserScanner::forBeamsIn(double a0, double a1, F&& test) const {
  const double amin = spec_.angleMin(), inc = spec_.increment();
  const int n = spec_.beams;
  if (n == 1 || inc <= 0.0) {
    const double off = wrap(amin - a0);
    if (off >= 0.0 && off <= a1 - a0) test(std::size_t{0});
    return;
  }
  const double w = a1 - a0;
  const double s = wrap(a0);
  // The sector and its copy one turn down: together they hold every beam of the sector.
  for (const double lo : {s, s - kTwoPi}) {
    const double k0 = std::ceil((lo - amin) / inc), k1 = std::floor((lo + w - amin) / inc);
    const int b0 = static_cast<int>(std::max(k0, 0.0));
    const int b1 = static_cast<int>(std::min(k1, static_cast<double>(n - 1)));
    for (int k = b0; k <= b1; ++k) test(static_cast<std::size_t>(k));
  }
}

void LaserScanner::scan(Vec2 o, double heading, std::span<const ScanDisc> discs,
                        const StaticMap* statics, SensingNoise& noise, LaserScan& out) {
  const auto n = static_cast<std::size_t>(spec_.beams);
  const double max_range = spec_.max_range;
  out.origin = o;
  out.heading = heading;
  out.angle_min = spec_.angleMin();
  out.increment = spec_.increment();
  out.max_range = max_range;
  out.full_circle = spec_.fullCircle();
  out.ranges.assign(n, kInf);
  out.points.resize(n);
  const double c = std::cos(heading), s = std::sin(heading);
  for (std::size_t k = 0; k < n; ++k)
    dirs_[k] = {c * base_[k].x - s * base_[k].y, s * base_[k].x + c * base_[k].y};
  double* r = truth_.data();
  std::fill(truth_.begin(), truth_.end(), kInf);
  auto all = [&](auto&& test) {
    for (std::size_t k = 0; k < n; ++k) test(k);
  };

  for (const ScanDisc& d : discs) {
    const Vec2 rel = d.centre - o;
    const double dist = norm(rel);
    if (dist - d.radius > max_range) continue;
    auto test = [&](std::size_t k) {
      r[k] = std::min(r[k], rayDisc(o, dirs_[k], d.centre, d.radius));
    };
    if (dist <= d.radius) {
      all(test);
      continue;
    }
    const double phi = std::atan2(rel.y, rel.x) - heading;
    const double half = std::asin(std::min(1.0, d.radius / dist)) + kSectorSlack;
    forBeamsIn(phi - half, phi + half, test);
  }
  if (statics) {
    for (const Polygon& poly : statics->polygons) {
      const auto& v = poly.vertices;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % v.size()];
        if (pointSegmentDistance(o, a, b) > max_range) continue;
        auto test = [&](std::size_t k) { r[k] = std::min(r[k], raySegment(o, dirs_[k], a, b)); };
        const double pa = std::atan2(a.y - o.y, a.x - o.x) - heading;
        const double delta = wrap(std::atan2(b.y - o.y, b.x - o.x) - heading - pa);
        if (std::abs(delta) >= std::numbers::pi - kSectorSlack) {
          all(test);  // o on the edge's line, between its ends
          continue;
        }
        const double lo = delta >= 0 ? pa : pa + delta;
        forBeamsIn(lo - kSectorSlack, lo + std::abs(delta) + kSectorSlack, test);
      }
    }
    if (!statics->grid.empty())
      for (std::size_t k = 0; k < n; ++k)
        r[k] = std::min(r[k], rayGrid(o, dirs_[k], statics->grid, std::min(r[k], max_range)));
  }

  // Noise on every return, in beam order, two beams a draw (the polar method's pair).
  const double sigma = spec_.range_noise;
  std::size_t pending = n;  // a return waiting for the second value of a pair
  for (std::size_t k = 0; k < n; ++k) {
    if (!(r[k] <= max_range)) continue;
    out.ranges[k] = r[k];
    if (!(sigma > 0.0)) continue;
    if (pending == n) {
      pending = k;
      continue;
    }
    const Vec2 e = noise.jitter(sigma);
    out.ranges[pending] = std::max(0.0, out.ranges[pending] + e.x);
    out.ranges[k] = std::max(0.0, out.ranges[k] + e.y);
    pending = n;
  }
  if (pending != n)
    out.ranges[pending] = std::max(0.0, out.ranges[pending] + noise.jitter(sigma).x);
  for (std::size_t k = 0; k < n; ++k)
    if (out.hit(k)) out.points[k] = o + dirs_[k] * out.ranges[k];
}

}  // namespace gaplan
