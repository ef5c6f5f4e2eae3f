#pragma once
// The shortest collision-free path of the robot's disc among the static geometry:
// the reference the static suites' steps are measured against (moving obstacles
// are left out: it is what an unhindered robot could do).

#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

struct ShortestPathParams {
  // Side of the search grid's cells, world units, > 0. The grid spans the world; a
  // cell is free when the disc at its centre is clear of the static geometry and
  // inside the world. Finer finds narrower gaps and costs (world area / cell^2)
  // distance queries: 0.05 on a 4.5 x 11 m world is 20,000 cells, about 5 ms.
  double cell = 0.05;
  // At most this many grid cells (the cell is coarsened to fit): bounds memory (24
  // bytes a cell) and time on a large world.
  long long max_cells = 4'000'000;
};

struct ShortestPath {
  bool found = false;
  double length = 0.0;       // world units; the pulled path's
  double grid_length = 0.0;  // of the 8-connected grid path before pulling
  std::vector<Vec2> points;  // start, corners, goal
};

// 8-connected Dijkstra over the grid (steps of one cell cost `cell`, diagonal ones
// sqrt(2) x cell, and a diagonal step needs both cells beside it free, so no corner
// is cut), from the free cells next to `start` that it sees to those next to `goal`.
// The grid path overestimates oblique stretches (by up to 8 %), so it is then pulled
// taut: each point is joined to the farthest later one it sees, a sight line being
// exact (StaticMap::segmentDistance >= radius, inside the world). The result is a real
// collision-free path, an upper bound on the true shortest one, in practice within
// about 1 % of it. Deterministic; allocates O(cells).
ShortestPath shortestPath(const World& world, Vec2 start, Vec2 goal, double radius,
                          const ShortestPathParams& params = {});

// The fewest steps a robot moving at most `step` per cycle needs along `length` to
// come within `tolerance` of the goal: ceil((length - tolerance) / step), at least 0.
int stepsAlong(double length, double step, double tolerance);

}  // namespace gaplan
