#include "gaplan/world/laser_perception.hpp"

#include <cmath>

#include <fmt/format.h>

namespace gaplan {

std::string LaserPerceptionParams::validate() const {
  if (auto e = clusters.validate(); !e.empty()) return "clusters." + e;
  if (auto e = tracks.validate(); !e.empty()) return "tracks." + e;
  if (!std::isfinite(static_speed) || static_speed < 0.0)
    return fmt::format("static_speed: must be finite and >= 0 (got {})", static_speed);
  if (!std::isfinite(point_spacing) || point_spacing < 0.0)
    return fmt::format("point_spacing: must be finite and >= 0 (got {})", point_spacing);
  return {};
}

void LaserPerception::reset(std::size_t beams, const LaserPerceptionParams& params) {
  params_ = params;
  clusterer_.reset(beams);
  tracker_.reset(params.tracks, beams);
  detections_.clear();
  detections_.reserve(beams);
  const auto cap = static_cast<std::size_t>(params.tracks.capacity);
  moving_.clear();
  moving_.reserve(cap);
  obstacles_.clear();
  obstacles_.reserve(cap);
  static_points_.clear();
  static_points_.reserve(beams);
}

void LaserPerception::addStatic(std::span<const Vec2> points) {
  const double s2 = params_.point_spacing * params_.point_spacing;
  bool first = true;
  Vec2 last;
  for (const Vec2 p : points) {
    if (!first && norm2(p - last) < s2) continue;
    static_points_.push_back(p);
    last = p;
    first = false;
  }
}

void LaserPerception::update(const LaserScan& scan, double t, const StaticMap* statics) {
  clusterer_.extract(scan, statics, params_.clusters);
  const auto clusters = clusterer_.clusters();
  detections_.clear();
  for (const ScanCluster& c : clusters)
    if (!c.wide) detections_.push_back({c.centre, c.radius});
  tracker_.step(t, detections_);

  const auto tracks = tracker_.tracks();
  moving_.assign(tracks.size(), 0);
  obstacles_.clear();
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (!tracks[i].confirmed) continue;
    const TrackEstimate e = tracker_.estimate(tracks[i], t);
    if (norm(e.velocity) < params_.static_speed) continue;
    moving_[i] = 1;
    obstacles_.push_back({e.id, e.position, e.velocity, tracks[i].radius, e.covariance});
  }
  static_points_.clear();
  std::size_t j = 0;  // detections follow the clusters' order
  for (const ScanCluster& c : clusters) {
    if (!c.wide) {
      const int k = tracker_.trackOf(j++);
      if (k >= 0 && moving_[static_cast<std::size_t>(k)]) continue;
    }
    addStatic(clusterer_.pointsOf(c));
  }
}

}  // namespace gaplan
