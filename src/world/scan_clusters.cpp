#include "gaplan/world/scan_clusters.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace gaplan {

std::string ScanClusterParams::validate() const {
  auto bad = [](double v, bool positive) {
    return !std::isfinite(v) || (positive ? !(v > 0.0) : v < 0.0);
  };
  if (bad(gap, true)) return fmt::format("gap: must be finite and > 0 (got {})", gap);
  if (bad(gap_beams, false))
    return fmt::format("gap_beams: must be finite and >= 0 (got {})", gap_beams);
  if (bad(map_tolerance, false))
    return fmt::format("map_tolerance: must be finite and >= 0 (got {})", map_tolerance);
  if (bad(min_radius, true))
    return fmt::format("min_radius: must be finite and > 0 (got {})", min_radius);
  if (bad(max_radius, true) || max_radius < min_radius)
    return fmt::format("max_radius: must be finite and >= min_radius (got {})", max_radius);
  return {};
}

void ScanClusterer::reset(std::size_t beams) {
  points_.clear();
  points_.reserve(beams);
  clusters_.clear();
  clusters_.reserve(beams);
  keep_.reserve(beams);
}

void ScanClusterer::close(const LaserScan& scan, const ScanClusterParams& p) {
  if (!open_) return;
  open_ = false;
  ScanCluster& c = clusters_.back();
  c.count = static_cast<std::uint32_t>(points_.size()) - c.first;
  const auto pts = pointsOf(c);
  const Vec2 a = pts.front(), b = pts.back();
  const double chord = distance(a, b);
  c.wide = chord > 2.0 * p.max_radius;
  c.radius = std::clamp(0.5 * chord + 0.5 * near_ * scan.increment, p.min_radius, p.max_radius);
  const Vec2 mid = 0.5 * (a + b) - scan.origin;
  const double m = norm(mid);
  const Vec2 u = m > 0 ? mid / m : Vec2{1.0, 0.0};
  c.centre = scan.origin + u * (near_ + c.radius);
}

void ScanClusterer::extract(const LaserScan& scan, const StaticMap* statics,
                            const ScanClusterParams& p) {
  points_.clear();
  clusters_.clear();
  open_ = false;
  on_map_ = 0;
  const std::size_t n = scan.ranges.size();
  keep_.assign(n, 0);
  const bool map = statics && !statics->empty();
  const double limit = p.map_tolerance + 1e-9;
  for (std::size_t k = 0; k < n; ++k) {
    if (!scan.hit(k)) continue;
    if (map && statics->distance(scan.points[k], limit) <= p.map_tolerance) {
      ++on_map_;
      continue;
    }
    keep_[k] = 1;
  }
  if (n == 0) return;
  auto linked = [&](std::size_t i, std::size_t j) {
    if (!keep_[i] || !keep_[j]) return false;
    const double near = std::min(scan.ranges[i], scan.ranges[j]);
    const double gap = p.gap + p.gap_beams * near * scan.increment;
    return norm2(scan.points[i] - scan.points[j]) <= gap * gap;
  };
  // Round a full circle the first cluster starts where a return is not linked to the beam
  // before it, so that no cluster is cut at the seam (a ring linked all round starts at 0).
  std::size_t start = 0;
  if (scan.full_circle && n > 1)
    for (std::size_t k = 0; k < n; ++k)
      if (keep_[k] && !linked((k + n - 1) % n, k)) {
        start = k;
        break;
      }
  std::size_t prev = n;
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = (start + m) % n;
    if (!keep_[k]) {
      close(scan, p);
      prev = n;
      continue;
    }
    if (!(open_ && linked(prev, k))) {
      close(scan, p);
      ScanCluster c;
      c.first = static_cast<std::uint32_t>(points_.size());
      clusters_.push_back(c);
      open_ = true;
      near_ = scan.ranges[k];
    }
    near_ = std::min(near_, scan.ranges[k]);
    points_.push_back(scan.points[k]);
    prev = k;
  }
  close(scan, p);
}

}  // namespace gaplan
