#pragma once
// A 2D laser scanner as a lidar is: beams evenly spaced over a field of view centred on
// the robot's heading, each returning the range to the first surface it meets (a moving
// disc, a polygon's edge, an occupied grid cell) within max_range, with Gaussian noise
// on the range from the sensor's own generator. Extraction (world/scan_clusters.hpp) and
// tracking (world/laser_tracker.hpp) turn a scan into what a planner sees.

#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/sensing.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {

// One scan: ranges[k] for the beam at heading + angle_min + k increment from `origin`;
// infinite where nothing was within max_range; points[k] where beam k returned (only
// meaningful where hit(k)).
struct LaserScan {
  Vec2 origin;
  double heading = 0.0;
  double angle_min = 0.0, increment = 0.0;
  double max_range = 0.0;
  bool full_circle = true;
  std::vector<double> ranges;
  std::vector<Vec2> points;

  bool hit(std::size_t k) const { return std::isfinite(ranges[k]); }
  Vec2 direction(std::size_t k) const {
    const double a = heading + angle_min + static_cast<double>(k) * increment;
    return {std::cos(a), std::sin(a)};
  }
};

// A disc a scan can hit (a moving obstacle where it is at the scan's time).
struct ScanDisc {
  Vec2 centre;
  double radius = 0.0;
};

// Where the ray from o along the unit vector u first meets the surface, as the distance
// along it (>= 0); infinite when it never does. A ray that starts inside a solid meets
// it at 0.
double rayDisc(Vec2 o, Vec2 u, Vec2 centre, double radius);
double raySegment(Vec2 o, Vec2 u, Vec2 a, Vec2 b);
// Through the grid's cells (Amanatides and Woo's traversal), up to `limit`: the first
// occupied cell's boundary, or infinity when none lies within it.
double rayGrid(Vec2 o, Vec2 u, const OccupancyGrid& g, double limit);

// Casts scans of one spec. reset() sizes the buffers; scan() allocates nothing after it.
// Cost model: each disc and polygon edge within max_range is tested only against the
// beams of the sector it subtends; the grid is walked per beam only up to the nearest hit
// so far.
class LaserScanner {
 public:
  void reset(const LaserSpec& spec);
  // The scan from `origin` with the robot's `heading` at one instant: discs, then the
  // static map's polygons and grid; then noise on every return, drawn in beam order
  // from `noise` (the same draws give the same scan, bit for bit).
  void scan(Vec2 origin, double heading, std::span<const ScanDisc> discs, const StaticMap* statics,
            SensingNoise& noise, LaserScan& out);
  const LaserSpec& spec() const { return spec_; }

 private:
  // Calls test(k) for every beam k whose direction lies within [a0, a1] (angles from the
  // heading, a1 - a0 < 2 pi).
  template <class F>
  void forBeamsIn(double a0, double a1, F&& test) const;

  LaserSpec spec_;
  std::vector<Vec2> base_;  // each beam's direction at heading 0
  std::vector<Vec2> dirs_;  // this scan's directions
  std::vector<double> truth_;
};

}  // namespace gaplan
