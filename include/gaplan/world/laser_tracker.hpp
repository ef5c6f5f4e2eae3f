#pragma once
// Tracks of obstacles seen by a laser, whose detections (cluster centres, world/
// scan_clusters.hpp) carry no id: each cycle every track's prediction is paired with at
// most one detection by the optimal assignment (world/assignment.hpp) inside a gate on the
// Mahalanobis distance from the filter's covariance; a paired track is corrected by the
// constant-velocity Kalman filter (world/tracker.hpp), its second detection starting it
// from two points; a detection left over is a tentative track, confirmed after
// confirm_hits detections; a track left over has missed once more, and a tentative one is
// deleted on its first miss, a confirmed one after filter.max_coast + 1 in a row.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/assignment.hpp"
#include "gaplan/world/tracker.hpp"

namespace gaplan {

struct LaserTrackerParams {
  // The filter of each track: measurement_sigma is a cluster centre's error (world units,
  // > 0), max_coast the misses in a row a confirmed track survives (>= 0).
  TrackerParams filter;
  // The gate on d^2 = |z - prediction|^2 / S, S = the prediction's position variance plus
  // measurement_sigma^2 (one axis), > 0; 9.21 holds 99 % of a right prediction's
  // detections (chi-square, 2 degrees of freedom). Wider pairs more and tracks across
  // worse predictions, and lets neighbours swap sooner.
  double gate = 9.21;
  // The gate's radius is at least this, world units, >= 0: a converged filter of a smooth
  // walker must still take the detection of one who turns.
  double min_gate = 0.0;
  // N: detections from birth that confirm a track, [1, 1000]. Larger keeps clutter out
  // longer and sees a newcomer later.
  int confirm_hits = 3;
  // Live tracks at most, [1, 100000]; a detection past it starts none. The buffers and the
  // assignment (rows^2 x columns) are sized by it.
  int capacity = 256;

  std::string validate() const;
};

// A detection: a cluster taken for a disc.
struct LaserDetection {
  Vec2 centre;
  double radius = 0.0;
};

struct LaserTrack {
  std::int64_t id = 0;  // 1, 2, ... in order of birth
  KalmanTrack filter;
  double radius = 0.0;  // the larger of the last detection's and a decaying memory of earlier ones
  int hits = 0;         // detections since birth
  int misses = 0;       // cycles in a row without one
  bool confirmed = false;
};

// reset() sizes every buffer by the capacity and the most detections a step gets (the
// cost matrix: capacity x (capacity + detections) doubles); step() allocates nothing after
// it while a step has at most that many.
class LaserTracker {
 public:
  void reset(const LaserTrackerParams& params, std::size_t max_detections = 0);
  // One cycle at time t (>= the last): the detections of one scan, in any order.
  void step(double t, std::span<const LaserDetection> detections);

  // The live tracks, in order of birth (ascending id).
  std::span<const LaserTrack> tracks() const { return tracks_; }
  // The track detection j of the last step went to (an index into tracks(); a newborn's
  // too), or -1 when it started none (past the capacity).
  int trackOf(std::size_t j) const { return detection_track_[j]; }
  TrackEstimate estimate(const LaserTrack& track, double t) const;
  const LaserTrackerParams& params() const { return params_; }

  // The cost of pairing a track predicted to `predicted` (position variance pp) with
  // detection z: d^2 as the gate reads it (S floored at min_gate^2 / gate, so that the
  // gate's radius is at least min_gate); infinite when z lies outside the gate.
  double pairCost(Vec2 predicted, double pp, Vec2 z) const;

 private:
  LaserTrackerParams params_;
  std::int64_t next_id_ = 1;
  std::vector<LaserTrack> tracks_;
  std::vector<int> detection_track_;
  // Scratch: the cost matrix, the assignment, each track's fate, old to new indices.
  std::vector<double> cost_;
  std::vector<int> row_to_col_, remap_;
  std::vector<std::uint8_t> keep_;
  Assignment solver_;
};

}  // namespace gaplan
