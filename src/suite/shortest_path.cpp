#include "gaplan/suite/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>

namespace gaplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Grid {
  Vec2 origin;
  double cell = 0;
  int w = 0, h = 0;
  std::vector<std::uint8_t> free;

  Vec2 centre(int x, int y) const { return origin + Vec2{(x + 0.5) * cell, (y + 0.5) * cell}; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x;
  }
  bool isFree(int x, int y) const {
    return x >= 0 && y >= 0 && x < w && y < h && free[index(x, y)] != 0;
  }
};

// Inside the world shrunk by the radius, and clear of the static geometry.
bool pointClear(const World& world, Vec2 p, double r) {
  const Bounds& b = world.bounds;
  if (p.x < b.min.x + r || p.x > b.max.x - r || p.y < b.min.y + r || p.y > b.max.y - r)
    return false;
  if (!world.hasStatics()) return true;
  const double d = world.statics->distance(p, r + 1e-9);
  return d >= r && d > 0;  // touching is clear for a disc; a point on the geometry is not
}

// The whole segment: the shrunk world is convex, so its ends suffice there.
bool segmentClear(const World& world, Vec2 a, Vec2 b, double r) {
  if (!pointClear(world, a, r) || !pointClear(world, b, r)) return false;
  if (!world.hasStatics()) return true;
  const double d = world.statics->segmentDistance(a, b, r + 1e-9);
  return d >= r && d > 0;
}

// The grid of cell centres the robot's disc may stand on, at params.cell or coarser, so
// that it holds at most params.max_cells cells.
Grid freeGrid(const World& world, double radius, const ShortestPathParams& params) {
  Grid g;
  g.origin = world.bounds.min;
  const Vec2 size = world.bounds.size();
  g.cell = params.cell;
  const double cells = (size.x / g.cell) * (size.y / g.cell);
  if (cells > static_cast<double>(params.max_cells))
    g.cell *= std::sqrt(cells / static_cast<double>(params.max_cells));
  g.w = std::max(1, static_cast<int>(std::floor(size.x / g.cell)));
  g.h = std::max(1, static_cast<int>(std::floor(size.y / g.cell)));
  g.free.resize(static_cast<std::size_t>(g.w) * static_cast<std::size_t>(g.h));
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x)
      g.free[g.index(x, y)] = pointClear(world, g.centre(x, y), radius) ? 1 : 0;
  return g;
}

// start, the cells from the start's neighbour to `last` (by parent), goal.
std::vector<Vec2> cellPath(const Grid& g, const std::vector<std::int64_t>& parent, std::size_t last,
                           Vec2 start, Vec2 goal) {
  std::vector<Vec2> pts{goal};
  for (std::int64_t c = static_cast<std::int64_t>(last); c >= 0;
       c = parent[static_cast<std::size_t>(c)]) {
    const auto ci = static_cast<std::size_t>(c);
    pts.push_back(g.centre(static_cast<int>(ci % static_cast<std::size_t>(g.w)),
                           static_cast<int>(ci / static_cast<std::size_t>(g.w))));
  }
  pts.push_back(start);
  std::reverse(pts.begin(), pts.end());
  return pts;
}

// From each kept point on to the last of the points after it that it sees in a row.
std::vector<Vec2> pullTaut(const World& world, const std::vector<Vec2>& in, double radius) {
  std::vector<Vec2> kept{in.front()};
  std::size_t at = 0;
  while (at + 1 < in.size()) {
    std::size_t next = at + 1;
    while (next + 1 < in.size() && segmentClear(world, in[at], in[next + 1], radius)) ++next;
    kept.push_back(in[next]);
    at = next;
  }
  return kept;
}

}  // namespace

int stepsAlong(double length, double step, double tolerance) {
  if (!(length > tolerance)) return 0;
  return static_cast<int>(std::ceil((length - tolerance) / step - 1e-9));
}

ShortestPath shortestPath(const World& world, Vec2 start, Vec2 goal, double radius,
                          const ShortestPathParams& params) {
  ShortestPath out;
  if (!pointClear(world, start, radius) || !pointClear(world, goal, radius)) return out;
  if (segmentClear(world, start, goal, radius)) {
    out = {true, distance(start, goal), distance(start, goal), {start, goal}};
    return out;
  }
  const Grid g = freeGrid(world, radius, params);

  const std::size_t n = g.free.size();
  std::vector<double> dist(n, kInf);
  std::vector<std::int64_t> parent(n, -1);  // -1: reached from the start directly
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  // The cells around a point (its own and the 8 beside it) that it sees.
  const auto around = [&](Vec2 p, auto&& take) {
    const int cx = static_cast<int>(std::floor((p.x - g.origin.x) / g.cell));
    const int cy = static_cast<int>(std::floor((p.y - g.origin.y) / g.cell));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (!g.isFree(x, y)) continue;
        const Vec2 c = g.centre(x, y);
        if (segmentClear(world, p, c, radius)) take(g.index(x, y), distance(p, c));
      }
  };
  around(start, [&](std::size_t i, double d) {
    if (d < dist[i]) {
      dist[i] = d;
      open.push({d, i});
    }
  });
  std::vector<double> to_goal(n, kInf);
  around(goal, [&](std::size_t i, double d) { to_goal[i] = d; });

  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const double diag = std::sqrt(2.0) * g.cell;
  double best = kInf;
  std::size_t best_cell = n;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i] || d >= best) {
      if (d >= best) break;
      continue;
    }
    if (d + to_goal[i] < best) {
      best = d + to_goal[i];
      best_cell = i;
    }
    const int x = static_cast<int>(i % static_cast<std::size_t>(g.w)),
              y = static_cast<int>(i / static_cast<std::size_t>(g.w));
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!g.isFree(nx, ny)) continue;
      if (k >= 4 && (!g.isFree(x + kDx[k], y) || !g.isFree(x, y + kDy[k]))) continue;
      const double nd = d + (k >= 4 ? diag : g.cell);
      const std::size_t j = g.index(nx, ny);
      if (nd < dist[j]) {
        dist[j] = nd;
        parent[j] = static_cast<std::int64_t>(i);
        open.push({nd, j});
      }
    }
  }
  if (best_cell == n) return out;
  const std::vector<Vec2> pts = cellPath(g, parent, best_cell, start, goal);
  out.found = true;
  out.grid_length = best;
  // Pulled taut, twice (a staircase of grid steps bends only at corners).
  out.points = pullTaut(world, pullTaut(world, pts, radius), radius);
  for (std::size_t k = 1; k < out.points.size(); ++k)
    out.length += distance(out.points[k - 1], out.points[k]);
  return out;
}

}  // namespace gaplan
