#pragma once
// A laser scan's returns cut into clusters (neighbouring beams whose points lie close),
// each taken for a disc, after the returns the known static map explains are dropped
// (so a person beside a wall is not dropped with it): what the laser tracker
// (world/laser_tracker.hpp) and a planner's static points are made from.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {

struct ScanClusterParams {
  // Neighbouring returns belong to one cluster when their points are at most gap +
  // gap_beams x range x increment apart (the nearer one's range): gap > 0 world units,
  // gap_beams >= 0 (a surface at range r is hit every r x increment, more where it is
  // oblique). Larger merges neighbours sooner; no effect on cost.
  double gap = 0.1;
  double gap_beams = 3.0;
  // A return within this of the known static map is the map's, and dropped, world units,
  // >= 0 (the range noise's few sigmas plus the map's own error).
  double map_tolerance = 0.05;
  // The disc a cluster is taken for has a radius in [min_radius, max_radius] (world units,
  // 0 < min_radius <= max_radius); a cluster whose end points lie farther apart than
  // 2 x max_radius is wide: structure, not a disc.
  double min_radius = 0.05;
  double max_radius = 1.0;

  std::string validate() const;
};

struct ScanCluster {
  std::uint32_t first = 0, count = 0;  // its returns: points()[first, first + count)
  // The disc it is taken for: the radius from the chord between its end points (plus half
  // a beam's spacing each side), the centre that far behind its nearest return, on the
  // bearing of the chord's middle.
  Vec2 centre;
  double radius = 0.0;
  bool wide = false;  // wider than any disc: static structure
};

// Extracts the clusters of scans of up to `beams` beams. reset() sizes the buffers;
// extract() allocates nothing after it. Cost: one pass over the beams, plus a distance
// query to the map (within map_tolerance) per return.
class ScanClusterer {
 public:
  void reset(std::size_t beams);
  void extract(const LaserScan& scan, const StaticMap* statics, const ScanClusterParams& p);

  // The returns off the map, cluster by cluster, each cluster's in beam order.
  std::span<const Vec2> points() const { return points_; }
  std::span<const ScanCluster> clusters() const { return clusters_; }
  std::span<const Vec2> pointsOf(const ScanCluster& c) const {
    return std::span<const Vec2>(points_).subspan(c.first, c.count);
  }
  // Returns of the last scan the map explained (dropped).
  std::size_t onMap() const { return on_map_; }

 private:
  void close(const LaserScan& scan, const ScanClusterParams& p);

  std::vector<Vec2> points_;
  std::vector<ScanCluster> clusters_;
  std::vector<std::uint8_t> keep_;  // per beam: a return off the map
  std::size_t on_map_ = 0;
  double near_ = 0.0;  // the open cluster's nearest range
  bool open_ = false;
};

}  // namespace gaplan
