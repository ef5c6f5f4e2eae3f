#pragma once
// 3-point (quadratic) Bezier curves rasterised to 8-connected grid paths: the
// paper's way to make the initial population and to mutate.

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "gaplan/geometry/numeric.hpp"
#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

// Point of the quadratic Bezier p0 -> ctrl -> p2 at parameter s in [0, 1].
inline Vec2 bezierPoint(Vec2 p0, Vec2 ctrl, Vec2 p2, double s) {
  const double a = (1.0 - s) * (1.0 - s), b = 2.0 * (1.0 - s) * s, c = s * s;
  return {a * p0.x + b * ctrl.x + c * p2.x, a * p0.y + b * ctrl.y + c * p2.y};
}

// The 8-connected straight run of cells after `from` up to and including `to`, in
// order: f(cell) for each while it returns true. Rounding the exact line at each of n
// evenly spaced steps (n the longer axis's cells) moves at most one cell per axis per
// step. Allocates nothing.
template <class F>
void forEachLineCell(Cell from, Cell to, F&& f) {
  const int dx = to.x - from.x, dy = to.y - from.y;
  const int n = std::max(std::abs(dx), std::abs(dy));
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const Cell c{from.x + static_cast<int>(roundHalfAway(dx * s)),
                 from.y + static_cast<int>(roundHalfAway(dy * s))};
    if (!f(c)) return;
  }
}

// Appends the 8-connected straight run of cells after `from` up to and including `to`.
void appendLine(Cell from, Cell to, std::vector<Cell>& out);

// Appends the cells of the Bezier from `p0` (assumed already the last cell of
// `out`, or pushed if `out` is empty) through `ctrl` to `p2`, 8-connected, with no
// repeated consecutive cell and no needless corner (a cell whose two neighbours
// along the path already touch is dropped). Never grows `out` past `max_size`;
// returns false (leaving `out` partly appended) when it would.
bool appendBezier(Cell p0, Vec2 ctrl, Cell p2, std::vector<Cell>& out, std::size_t max_size);

// True when consecutive cells are distinct 8-neighbours.
bool isEightConnected(const std::vector<Cell>& path);

}  // namespace gaplan
