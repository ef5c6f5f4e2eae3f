#include "gaplan/world/laser_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace gaplan {
namespace {
// How a remembered radius decays towards a smaller detection's, per detection.
constexpr double kRadiusMemory = 0.7;
}  // namespace

std::string LaserTrackerParams::validate() const {
  const TrackerParams& f = filter;
  if (!std::isfinite(f.measurement_sigma) || !(f.measurement_sigma > 0.0))
    return fmt::format("measurement_sigma: must be finite and > 0 (got {})", f.measurement_sigma);
  if (!std::isfinite(f.accel_sigma) || f.accel_sigma < 0.0)
    return fmt::format("accel_sigma: must be finite and >= 0 (got {})", f.accel_sigma);
  if (!std::isfinite(f.birth_speed_sigma) || !(f.birth_speed_sigma > 0.0))
    return fmt::format("birth_speed_sigma: must be finite and > 0 (got {})", f.birth_speed_sigma);
  if (f.max_coast < 0) return fmt::format("max_coast: must be >= 0 (got {})", f.max_coast);
  if (!(gate > 0.0 && gate <= 1e6)) return fmt::format("gate: must be in (0, 1e6] (got {})", gate);
  if (!std::isfinite(min_gate) || min_gate < 0.0)
    return fmt::format("min_gate: must be finite and >= 0 (got {})", min_gate);
  if (confirm_hits < 1 || confirm_hits > 1000)
    return fmt::format("confirm_hits: must be in [1, 1000] (got {})", confirm_hits);
  if (capacity < 1 || capacity > 100000)
    return fmt::format("capacity: must be in [1, 100000] (got {})", capacity);
  return {};
}

void LaserTracker::reset(const LaserTrackerParams& params, std::size_t max_detections) {
  params_ = params;
  next_id_ = 1;
  const auto cap = static_cast<std::size_t>(params.capacity);
  tracks_.clear();
  tracks_.reserve(cap);
  detection_track_.clear();
  detection_track_.reserve(std::max(cap, max_detections));
  cost_.reserve(cap * (cap + max_detections));
  solver_.reserve(params.capacity, static_cast<int>(cap + max_detections));
  row_to_col_.reserve(cap);
  remap_.reserve(cap);
  keep_.reserve(cap);
}

double LaserTracker::pairCost(Vec2 predicted, double pp, Vec2 z) const {
  const double r = params_.filter.measurement_sigma * params_.filter.measurement_sigma;
  const double s = std::max(pp + r, params_.min_gate * params_.min_gate / params_.gate);
  const double d2 = norm2(z - predicted) / s;
  return d2 <= params_.gate ? d2 : std::numeric_limits<double>::infinity();
}

void LaserTracker::step(double t, std::span<const LaserDetection> dets) {
  const TrackerParams& fp = params_.filter;
  const std::size_t rows = tracks_.size(), nd = dets.size();
  detection_track_.assign(nd, -1);
  // Rows: the tracks; columns: the detections, then one "missed" column per track (its own,
  // the others forbidden). A track and a detection left apart cost the gate each, so the
  // missed column costs twice the gate: a pair inside the gate always beats leaving both
  // apart, and among assignments of as many pairs the smallest sum of d^2 wins (greedy
  // nearest-first is not that). A forbidden pair costs more than leaving every track
  // unpaired, so the optimum never takes one.
  const std::size_t cols = nd + rows;
  const double forbidden = 4.0 * (static_cast<double>(rows) + 1.0) * params_.gate;
  cost_.assign(rows * cols, forbidden);
  for (std::size_t i = 0; i < rows; ++i) {
    KalmanTrack k = tracks_[i].filter;
    k.predict(t, fp);
    double* row = cost_.data() + i * cols;
    for (std::size_t j = 0; j < nd; ++j) {
      const double c = pairCost(k.position(), k.covariance().pp, dets[j].centre);
      if (std::isfinite(c)) row[j] = c;
    }
    row[nd + i] = 2.0 * params_.gate;
  }
  solver_.solve(cost_, static_cast<int>(rows), static_cast<int>(cols), row_to_col_);

  keep_.assign(rows, 1);
  for (std::size_t i = 0; i < rows; ++i) {
    LaserTrack& tr = tracks_[i];
    const int j = row_to_col_[i];
    if (j >= 0 && static_cast<std::size_t>(j) < nd) {
      const LaserDetection& d = dets[static_cast<std::size_t>(j)];
      if (tr.filter.detections() == 1) {
        tr.filter.startFromTwo(t, d.centre, fp);
      } else {
        tr.filter.predict(t, fp);
        tr.filter.update(d.centre, fp);
      }
      tr.radius = std::max(d.radius, kRadiusMemory * tr.radius + (1.0 - kRadiusMemory) * d.radius);
      ++tr.hits;
      tr.misses = 0;
      tr.confirmed = tr.confirmed || tr.hits >= params_.confirm_hits;
      detection_track_[static_cast<std::size_t>(j)] = static_cast<int>(i);
      continue;
    }
    ++tr.misses;
    if (!tr.confirmed || tr.misses > fp.max_coast) keep_[i] = 0;
  }
  // Delete the dead in place (order kept), then renumber the detections' tracks.
  remap_.assign(rows, -1);
  std::size_t w = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    if (!keep_[i]) continue;
    remap_[i] = static_cast<int>(w);
    if (w != i) tracks_[w] = tracks_[i];
    ++w;
  }
  tracks_.resize(w);
  for (int& k : detection_track_)
    if (k >= 0) k = remap_[static_cast<std::size_t>(k)];
  // Births: every detection left over, while there is room.
  for (std::size_t j = 0; j < nd; ++j) {
    if (detection_track_[j] >= 0 || tracks_.size() >= static_cast<std::size_t>(params_.capacity))
      continue;
    LaserTrack tr;
    tr.id = next_id_++;
    tr.filter.start(t, dets[j].centre, fp);
    tr.radius = dets[j].radius;
    tr.hits = 1;
    tr.confirmed = params_.confirm_hits <= 1;
    detection_track_[j] = static_cast<int>(tracks_.size());
    tracks_.push_back(tr);
  }
}

TrackEstimate LaserTracker::estimate(const LaserTrack& track, double t) const {
  KalmanTrack k = track.filter;
  k.predict(t, params_.filter);
  return {track.id, k.position(), k.velocity(), k.covariance()};
}

}  // namespace gaplan
