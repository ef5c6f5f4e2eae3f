#include "gaplan/world/static_map.hpp"

#include <algorithm>
#include <cmath>

#include "gaplan/geometry/numeric.hpp"

namespace gaplan {
namespace {

double pointSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = norm2(ab);
  const double s = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * s);
}

double pointBox(Vec2 p, Vec2 lo, Vec2 hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return std::hypot(dx, dy);
}

// Whether the segment a-b meets the closed box (Liang-Barsky clipping).
bool segmentMeetsBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

double segmentBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  if (segmentMeetsBox(a, b, lo, hi)) return 0.0;
  // Two disjoint convex sets are closest at a vertex of one of them.
  double d = std::min(pointBox(a, lo, hi), pointBox(b, lo, hi));
  const Vec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (const Vec2 c : corners) d = std::min(d, pointSegment(c, a, b));
  return d;
}

bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  // Touching counts: an endpoint on the other segment.
  return (d1 == 0 && pointSegment(c, a, b) == 0) || (d2 == 0 && pointSegment(d, a, b) == 0) ||
         (d3 == 0 && pointSegment(a, c, d) == 0) || (d4 == 0 && pointSegment(b, c, d) == 0);
}

bool insidePolygon(Vec2 p, const std::vector<Vec2>& v) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x)
      in = !in;
  }
  return in;
}

struct Box {
  Vec2 lo, hi;
};

Box boxOf(const std::vector<Vec2>& v) {
  Box b{v.front(), v.front()};
  for (const Vec2 p : v) {
    b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y)};
    b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y)};
  }
  return b;
}

// The grid cells whose squares may lie within `limit` of the box [lo, hi].
struct CellRange {
  int x0, y0, x1, y1;
};
CellRange cellRange(const OccupancyGrid& g, Vec2 lo, Vec2 hi, double limit) {
  const double r = g.resolution;
  CellRange c;
  c.x0 = std::max(0, cellIndex((lo.x - limit - g.origin.x) / r));
  c.y0 = std::max(0, cellIndex((lo.y - limit - g.origin.y) / r));
  c.x1 = std::min(g.width - 1, cellIndex((hi.x + limit - g.origin.x) / r));
  c.y1 = std::min(g.height - 1, cellIndex((hi.y + limit - g.origin.y) / r));
  return c;
}

}  // namespace

double StaticMap::distance(Vec2 p, double limit) const { return segmentDistance(p, p, limit); }

double StaticMap::segmentDistance(Vec2 a, Vec2 b, double limit) const {
  double best = gridSegmentDistance(a, b, limit);
  for (std::size_t i = 0; i < polygons.size() && best > 0; ++i)
    best = polygonSegmentDistance(i, a, b, best);
  return best;
}

double StaticMap::gridSegmentDistance(Vec2 a, Vec2 b, double limit) const {
  double best = limit;
  if (grid.empty()) return std::max(best, 0.0);
  const Vec2 lo{std::min(a.x, b.x), std::min(a.y, b.y)};
  const Vec2 hi{std::max(a.x, b.x), std::max(a.y, b.y)};
  const CellRange c = cellRange(grid, lo, hi, limit);
  if (c.x0 > c.x1 || c.y0 > c.y1) return std::max(best, 0.0);
  const double r = grid.resolution;
  // The segment lies in its box [lo, hi], so a cell is no nearer to it than to that box.
  // A cell further from the box than the best so far cannot lower it and is not measured
  // (the measure takes six square roots). The rows nearest the box come first, so the
  // best falls soon and the rest of the rows and columns drop out. The slack is far above
  // the rounding of either distance, so the answer is the one of measuring every cell.
  constexpr double kSlack = 1e-9;
  const auto gapOf = [r](double lo1, double hi1, double cell) {
    return std::max({cell - hi1, 0.0, lo1 - (cell + r)});
  };
  // Scans row y; false when the whole row is beyond the best (so is every row past it).
  const auto row = [&](int y) {
    const double gy = gapOf(lo.y, hi.y, grid.cellMin(0, y).y);
    if (gy > best + kSlack) return false;
    const double reach = best + kSlack;
    const int x0 = std::max(c.x0, cellIndex((lo.x - reach - grid.origin.x) / r) - 1);
    const int x1 = std::min(c.x1, cellIndex((hi.x + reach - grid.origin.x) / r) + 1);
    for (int x = x0; x <= x1 && best > 0; ++x) {
      if (!grid.at(x, y)) continue;
      const Vec2 cmin = grid.cellMin(x, y);
      const double gx = gapOf(lo.x, hi.x, cmin.x);
      const double near = best + kSlack;
      if (gx > near || gx * gx + gy * gy > near * near) continue;
      best = std::min(best, segmentBox(a, b, cmin, cmin + Vec2{r, r}));
    }
    return true;
  };
  const int ya = std::clamp(cellIndex((lo.y - grid.origin.y) / r), c.y0, c.y1);
  const int yb = std::clamp(cellIndex((hi.y - grid.origin.y) / r), c.y0, c.y1);
  for (int y = ya; y <= yb && best > 0; ++y) row(y);
  // A side ends at the grid's edge or at a row beyond the best (rows past it are further).
  bool down = true, up = true;
  for (int d = 1; best > 0 && (down || up); ++d) {
    if (down) down = ya - d >= c.y0 && row(ya - d);
    if (up) up = yb + d <= c.y1 && row(yb + d);
  }
  return std::max(best, 0.0);
}

double StaticMap::polygonSegmentDistance(std::size_t i, Vec2 a, Vec2 b, double limit) const {
  double best = std::max(limit, 0.0);
  const auto& v = polygons[i].vertices;
  if (v.size() < 3) return best;
  const Vec2 lo{std::min(a.x, b.x), std::min(a.y, b.y)};
  const Vec2 hi{std::max(a.x, b.x), std::max(a.y, b.y)};
  const Box bb = boxOf(v);
  if (bb.lo.x > hi.x + best || bb.hi.x < lo.x - best || bb.lo.y > hi.y + best ||
      bb.hi.y < lo.y - best)
    return best;
  if (insidePolygon(a, v) || insidePolygon(b, v)) return 0.0;
  for (std::size_t k = 0, j = v.size() - 1; k < v.size(); j = k++) {
    if (segmentsCross(a, b, v[j], v[k])) return 0.0;
    best = std::min(
        {best, pointSegment(a, v[j], v[k]), pointSegment(b, v[j], v[k]), pointSegment(v[k], a, b)});
  }
  return best;
}

}  // namespace gaplan
