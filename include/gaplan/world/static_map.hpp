#pragma once
// Static geometry: walls, shelves and clutter the robot knows beforehand (as a
// robot knows its map). An occupancy grid (as ROS map_server serves it) and solid
// polygons; the simulator counts contacts with it exactly, planners read it through
// a distance field or the navigation function.

#include <cstdint>
#include <vector>

#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

// An axis-aligned occupancy grid in world coordinates. Cell (x, y) is the square
// [origin.x + x r, origin.x + (x + 1) r] x [origin.y + y r, origin.y + (y + 1) r],
// r the resolution. Row 0 is the bottom row (y grows with the row index; an image
// loader flips map_server's top-down rows).
struct OccupancyGrid {
  Vec2 origin;              // world position of cell (0, 0)'s lower-left corner
  double resolution = 0.0;  // side of a cell, world units, > 0 when not empty
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t>
      occupied;  // width x height, row-major; 1: occupied (or unknown), 0: free

  bool empty() const { return width <= 0 || height <= 0; }
  bool at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height &&
           occupied[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)] != 0;
  }
  Vec2 cellMin(int x, int y) const { return origin + Vec2{x * resolution, y * resolution}; }
  // Calls f(y, x0, x1) for every run of occupied cells x0 .. x1 - 1 of row y, rows
  // upwards, runs left to right (pictures draw a run as one rectangle).
  template <class F>
  void forEachRun(F&& f) const {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width;) {
        if (!at(x, y)) {
          ++x;
          continue;
        }
        int x1 = x;
        while (x1 < width && at(x1, y)) ++x1;
        f(y, x, x1);
        x = x1;
      }
  }
};

// A solid simple polygon (>= 3 vertices, either orientation, not closed explicitly).
struct Polygon {
  std::vector<Vec2> vertices;
};

struct StaticMap {
  OccupancyGrid grid;
  std::vector<Polygon> polygons;

  bool empty() const { return grid.empty() && polygons.empty(); }

  // Smallest distance from p to the static geometry (occupied cells as closed
  // squares, polygons as solids): 0 when p is inside. Geometry farther than `limit`
  // is not looked at: the result is then `limit` (so a query costs what the
  // neighbourhood holds, not the map's size).
  double distance(Vec2 p, double limit) const;
  // The same for every point of the segment a-b (a moving disc's swept centre).
  double segmentDistance(Vec2 a, Vec2 b, double limit) const;
  // The same for one structure: the grid, or polygon i.
  double gridSegmentDistance(Vec2 a, Vec2 b, double limit) const;
  double polygonSegmentDistance(std::size_t i, Vec2 a, Vec2 b, double limit) const;
};

}  // namespace gaplan
