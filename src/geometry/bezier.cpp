#include "gaplan/geometry/bezier.hpp"

#include <algorithm>
#include <cmath>

#include "gaplan/geometry/numeric.hpp"

namespace gaplan {
namespace {

// Halves away from zero, as std::lround (roundHalfAway is exact and inline).
int roundInt(double v) { return static_cast<int>(roundHalfAway(v)); }

Vec2 toVec(Cell c) { return {static_cast<double>(c.x), static_cast<double>(c.y)}; }

// Pushes c, first dropping the previous cell when it is a needless corner. `out` holds
// at least floor_index + 1 cells (pops stop there), so it is never empty. Inline in the
// sampling loop: a call per pushed cell was a third of the rasteriser's instructions.
inline bool pushCell(Cell c, std::vector<Cell>& out, std::size_t floor_index,
                     std::size_t max_size) {
  while (out.size() > floor_index + 1 && chebyshev(out[out.size() - 2], c) <= 1) out.pop_back();
  if (out.back() == c) return true;
  if (out.size() >= max_size) return false;
  out.push_back(c);
  return true;
}

// appendBezier's samples, each coordinate rounded by `round` (halves away from zero; a
// lambda, so that it inlines).
template <typename Round>
bool rasterise(Cell p0, Vec2 ctrl, Cell p2, std::vector<Cell>& out, std::size_t max_size,
               Round round) {
  const std::size_t floor_index = out.size() - 1;  // cells before this are fixed
  const Vec2 a = toVec(p0), c = toVec(p2);
  // B'(s) = 2 (1 - s) (ctrl - p0) + 2 s (p2 - ctrl), so along each axis the curve moves
  // at most 2 max(|ctrl - p0|, |p2 - ctrl|) over s in [0, 1]: with that many samples
  // consecutive samples are at most one cell apart on each axis, so their rounded cells
  // are 8-neighbours or equal (twice the control polygon's length sampled the GA's
  // curves two to three times as densely, for the same cells after corner dropping).
  const double reach = std::max({std::fabs(ctrl.x - a.x), std::fabs(ctrl.y - a.y),
                                 std::fabs(c.x - ctrl.x), std::fabs(c.y - ctrl.y)});
  const int samples = std::max(1, static_cast<int>(std::ceil(std::min(2.0 * reach, 1e9))));
  Cell last = p0;
  // Appends the next sample's cell (bridged when the sampling skipped one); false when
  // out would grow past max_size.
  auto visit = [&](Cell cell) {
    if (cell == last) return true;
    if (chebyshev(cell, last) > 1) {
      // Dense sampling rarely skips; when it does, bridge with a straight run.
      const int dx = cell.x - last.x, dy = cell.y - last.y;
      const int n = std::max(std::abs(dx), std::abs(dy));
      for (int k = 1; k < n; ++k) {
        const double s = static_cast<double>(k) / n;
        const Cell mid{last.x + roundInt(dx * s), last.y + roundInt(dy * s)};
        if (!pushCell(mid, out, floor_index, max_size)) return false;
      }
    }
    if (!pushCell(cell, out, floor_index, max_size)) return false;
    last = cell;
    return true;
  };
  for (int i = 1; i < samples; ++i) {
    const Vec2 q = bezierPoint(a, ctrl, c, double(i) / samples);
    if (!visit({round(q.x), round(q.y)})) return false;
  }
  return visit(p2);  // the last sample is the end itself
}

}  // namespace

void appendLine(Cell from, Cell to, std::vector<Cell>& out) {
  forEachLineCell(from, to, [&](Cell c) {
    out.push_back(c);
    return true;
  });
}

bool appendBezier(Cell p0, Vec2 ctrl, Cell p2, std::vector<Cell>& out, std::size_t max_size) {
  if (out.empty()) {
    if (max_size == 0) return false;
    out.push_back(p0);
  }
  // Each sample is a sum of the control points' coordinates times weights that are not
  // negative and sum to one, so when those coordinates lie in [0, 2^30] (a map's cells
  // and a clamped control point always do) every sample lies in [0, 2^31 - 1), where
  // roundNonNegative gives roundHalfAway's cell.
  constexpr double kMax = 1073741824.0;                        // 2^30
  auto fits = [](double v) { return v >= 0.0 && v <= kMax; };  // false for NaN too
  if (fits(p0.x) && fits(p0.y) && fits(p2.x) && fits(p2.y) && fits(ctrl.x) && fits(ctrl.y))
    return rasterise(p0, ctrl, p2, out, max_size, [](double v) { return roundNonNegative(v); });
  return rasterise(p0, ctrl, p2, out, max_size, [](double v) { return roundInt(v); });
}

bool isEightConnected(const std::vector<Cell>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (chebyshev(path[i - 1], path[i]) != 1) return false;
  }
  return true;
}

}  // namespace gaplan
