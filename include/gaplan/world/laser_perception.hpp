#pragma once
// What a planner makes of a laser scan: the returns the known map explains dropped, the
// rest clustered (world/scan_clusters.hpp); a cluster wider than a disc is static structure;
// every other is a detection for the laser tracker (world/laser_tracker.hpp). A cluster
// whose track is confirmed and moving becomes that track's disc (position, velocity and
// covariance from the filter); the rest (tentative, standing still, wide) are static:
// their returns are the planner's static points, lethal as the static map is.

#include <span>
#include <string>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/laser_tracker.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/scan_clusters.hpp"

namespace gaplan {

struct LaserPerceptionParams {
  ScanClusterParams clusters;
  LaserTrackerParams tracks;
  // A confirmed track at least this fast (its filter's speed) is moving, world units / s,
  // >= 0; a slower one's cluster is static points.
  double static_speed = 0.1;
  // Of a static cluster's returns those closer than this to the last one kept are left
  // out, world units, >= 0 (0 keeps every return). Planners pay per static point.
  double point_spacing = 0.05;

  std::string validate() const;
};

// reset() sizes every buffer; update() allocates nothing after it.
class LaserPerception {
 public:
  void reset(std::size_t beams, const LaserPerceptionParams& params);
  // One scan, taken at t: clusters, association, the planner's view at t.
  void update(const LaserScan& scan, double t, const StaticMap* statics);

  // The moving confirmed tracks at t (detected now or coasting), in order of birth; the
  // radius is the track's.
  std::span<const ObservedObstacle> obstacles() const { return obstacles_; }
  // The static returns not on the known map.
  std::span<const Vec2> staticPoints() const { return static_points_; }
  const ScanClusterer& clusterer() const { return clusterer_; }
  const LaserTracker& tracker() const { return tracker_; }
  const LaserPerceptionParams& params() const { return params_; }

 private:
  void addStatic(std::span<const Vec2> points);

  LaserPerceptionParams params_;
  ScanClusterer clusterer_;
  LaserTracker tracker_;
  std::vector<LaserDetection> detections_;
  std::vector<std::uint8_t> moving_;  // per track of the last step
  std::vector<ObservedObstacle> obstacles_;
  std::vector<Vec2> static_points_;
};

}  // namespace gaplan
