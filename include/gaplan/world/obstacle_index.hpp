#pragma once
// A uniform grid over the world that finds the obstacles near a point without
// scanning them all. Obstacles move, so the grid is built for a time window
// [t0, t0 + window]: each obstacle is filed under every cell its disc can touch
// during the window. Rebuilding costs O(obstacles); with a window of many steps
// that cost is shared by the steps, so a run's cost follows what the robot sees,
// not how many obstacles exist.

#include <array>
#include <cstdint>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/obstacle.hpp"

namespace gaplan {

class ObstacleIndex {
 public:
  // cell_size: grid pitch in world units (> 0).
  void build(const std::vector<Obstacle>& obstacles, const World& world, double t0, double window,
             double cell_size);

  bool covers(double t) const { return built_ && t >= t0_ && t <= t0_ + window_; }
  double windowStart() const { return t0_; }

  // Appends to `out` every obstacle (by index) whose disc may come within `reach`
  // of `centre` at some time in the window, each once. A superset: callers test exactly.
  void query(Vec2 centre, double reach, std::vector<std::uint32_t>& out) const;

 private:
  int cellX(double x) const;
  int cellY(double y) const;

  bool built_ = false;
  double t0_ = 0.0, window_ = 0.0, cell_ = 1.0;
  Vec2 origin_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  // CSR offsets, nx_ * ny_ + 1
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> everywhere_;     // obstacles too large to file per cell
  mutable std::vector<std::uint32_t> stamp_;  // per obstacle: last query that returned it
  mutable std::uint32_t query_id_ = 0;
  std::vector<std::uint32_t> cursor_;       // scratch for building
  std::vector<std::array<int, 4>> ranges_;  // per obstacle: x0, x1, y0, y1 cells
};

}  // namespace gaplan
