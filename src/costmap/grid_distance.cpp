#include "gaplan/costmap/grid_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gaplan/geometry/numeric.hpp"

namespace gaplan {

void GridDistance::prepare(const OccupancyGrid& grid, const RasterShape& raster) {
  grid_ = &grid;
  raster_ = raster;
  const int w = std::max(grid.width, 0), h = std::max(grid.height, 0);
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  up_.resize(n);
  down_.resize(n);
  col_gap_.resize(static_cast<std::size_t>(w));
  env_col_.resize(static_cast<std::size_t>(w) + 1);
  env_at_.resize(static_cast<std::size_t>(w) + 1);
  env_from_.resize(static_cast<std::size_t>(w) + 1);
  // The squares' sides as StaticMap computes them: cellMin = origin + (i r, j r), the
  // opposite corner cellMin + (r, r).
  col_lo_.resize(static_cast<std::size_t>(w));
  col_hi_.resize(static_cast<std::size_t>(w));
  row_lo_.resize(static_cast<std::size_t>(h));
  row_hi_.resize(static_cast<std::size_t>(h));
  for (int i = 0; i < w; ++i) {
    col_lo_[static_cast<std::size_t>(i)] = grid.origin.x + i * grid.resolution;
    col_hi_[static_cast<std::size_t>(i)] = col_lo_[static_cast<std::size_t>(i)] + grid.resolution;
  }
  for (int j = 0; j < h; ++j) {
    row_lo_[static_cast<std::size_t>(j)] = grid.origin.y + j * grid.resolution;
    row_hi_[static_cast<std::size_t>(j)] = row_lo_[static_cast<std::size_t>(j)] + grid.resolution;
  }
  const auto at = [w](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      down_[at(x, y)] = grid.at(x, y) ? y : (y > 0 ? down_[at(x, y - 1)] : -1);
  for (int y = h - 1; y >= 0; --y)
    for (int x = 0; x < w; ++x)
      up_[at(x, y)] = grid.at(x, y) ? y : (y + 1 < h ? up_[at(x, y + 1)] : h);
}

namespace {

// The gap of coordinate p to the interval [lo, hi] (0 inside), as StaticMap::distance's
// box test takes it.
inline double gap(double p, double lo, double hi) { return std::max({lo - p, 0.0, p - hi}); }

}  // namespace

void GridDistance::row(int y, double cap, std::span<double> out) {
  const OccupancyGrid& g = *grid_;
  const int w = g.width;
  const int n_out = std::min(raster_.w, static_cast<int>(out.size()));
  if (g.empty()) {
    std::fill(out.begin(), out.begin() + n_out, cap);
    return;
  }
  const double r = g.resolution;
  columnGaps(y);
  // Rounding in the boundaries, far above their error (about 1e-16 of the squared
  // distances over the edges' spacing) and far below a raster cell.
  const double tol = 1e-9 * (std::fabs(g.origin.x) + w * r + r);
  const int m = lowerEnvelope(tol);
  if (m == 0) {  // nothing occupied
    std::fill(out.begin(), out.begin() + n_out, cap);
    return;
  }
  measureRow(m, tol, cap, out);
}

void GridDistance::columnGaps(int y) {
  const OccupancyGrid& g = *grid_;
  const int w = g.width, h = g.height;
  const double r = g.resolution;
  // Column pass: the nearest occupied row of each column from the centre's y. The
  // nearest at or below and at or above the row holding it, and those of the rows
  // beside it, in case rounding put the centre in the wrong one of two.
  const double py = raster_.centreY(y);
  const int jc = std::clamp(cellIndex((py - g.origin.y) / r), 0, h - 1);
  const std::size_t base = static_cast<std::size_t>(jc) * static_cast<std::size_t>(w);
  const std::size_t below = jc > 0 ? base - static_cast<std::size_t>(w) : base;
  const std::size_t above = jc + 1 < h ? base + static_cast<std::size_t>(w) : base;
  for (int i = 0; i < w; ++i) {
    const std::int32_t cand[4] = {down_[below + i], down_[base + i], up_[base + i], up_[above + i]};
    double best = std::numeric_limits<double>::infinity();
    bool found = false;
    for (const std::int32_t j : cand) {
      if (j < 0 || j >= h) continue;
      const double gy =
          gap(py, row_lo_[static_cast<std::size_t>(j)], row_hi_[static_cast<std::size_t>(j)]);
      if (gy < best) {
        best = gy;
        found = true;
      }
    }
    col_gap_[static_cast<std::size_t>(i)] = found ? best : -1.0;
  }
}

int GridDistance::lowerEnvelope(double tol) {
  const OccupancyGrid& g = *grid_;
  const int w = g.width;
  const double r = g.resolution;
  // The lower envelope of the parabolas (x - e)^2 + gap^2, one per vertical edge e (the
  // left edge of column e, the right one of column e - 1), with the smaller gap beside it.
  int m = 0;  // sites on the envelope
  for (int e = 0; e <= w; ++e) {
    const double gl = e > 0 ? col_gap_[static_cast<std::size_t>(e - 1)] : -1.0;
    const double gr = e < w ? col_gap_[static_cast<std::size_t>(e)] : -1.0;
    if (gl < 0 && gr < 0) continue;
    const bool right = gr >= 0 && (gl < 0 || gr <= gl);
    const int col = right ? e : e - 1;
    const double g_e = right ? gr : gl, f = g_e * g_e;
    const double at = g.origin.x + e * r;
    double from = -std::numeric_limits<double>::infinity();
    while (m > 0) {
      const std::size_t top = static_cast<std::size_t>(m - 1);
      const double pg = col_gap_[static_cast<std::size_t>(env_col_[top])], pf = pg * pg;
      const double pa = env_at_[top];
      if (!(at > pa)) {  // the same centre (a huge origin): the lower one wins everywhere
        if (f < pf) {
          --m;
          continue;
        }
        from = std::numeric_limits<double>::infinity();
        break;
      }
      // Where the new parabola starts to lie below the top one. The top is dropped
      // only when it wins nowhere by more than rounding: a parabola that ties at a
      // single point (three squares at one distance) stays, so its square is measured.
      const double s = 0.5 * (pa + at) + (f - pf) / (2.0 * (at - pa));
      if (s < env_from_[top] - tol) {
        --m;
        continue;
      }
      from = s;
      break;
    }
    if (from == std::numeric_limits<double>::infinity()) continue;  // never lower
    env_col_[static_cast<std::size_t>(m)] = col;
    env_at_[static_cast<std::size_t>(m)] = at;
    env_from_[static_cast<std::size_t>(m)] = from;
    ++m;
  }
  return m;
}

void GridDistance::measureRow(int m, double tol, double cap, std::span<double> out) {
  const OccupancyGrid& g = *grid_;
  const int w = g.width;
  const double r = g.resolution;
  const int n_out = std::min(raster_.w, static_cast<int>(out.size()));
  // Row pass: the centres left to right. Measured exactly: the envelope's site, every
  // site whose interval ends within rounding of the centre (ties), and the column
  // holding the centre (and those beside it): there dx is 0, not the edge parabola's
  // value. The squared gaps choose; near-ties are settled by the distance StaticMap
  // computes (hypot of the gaps), so equal distances give its value, not a neighbour's.
  const bool capped = std::isfinite(cap);
  const double cap2 = capped ? cap * cap * (1.0 + 1e-9) : 0.0;
  int k = 0;
  for (int x = 0; x < n_out; ++x) {
    const double px = raster_.centreX(x);
    while (k + 1 < m && env_from_[static_cast<std::size_t>(k + 1)] <= px) ++k;
    int lo = std::max(0, k - 1), hi = std::min(m - 1, k + 1);
    while (lo > 0 && env_from_[static_cast<std::size_t>(lo)] >= px - tol) --lo;
    while (hi + 1 < m && env_from_[static_cast<std::size_t>(hi + 1)] <= px + tol) ++hi;
    const int ic = cellIndex((px - g.origin.x) / r);
    // Twice over the same few columns: the least squared distance, then the exact
    // distance of those within rounding of it.
    const auto measure = [&](int col, auto&& f) {
      if (col < 0 || col >= w) return;
      const double gy = col_gap_[static_cast<std::size_t>(col)];
      if (gy < 0) return;
      const double gx =
          gap(px, col_lo_[static_cast<std::size_t>(col)], col_hi_[static_cast<std::size_t>(col)]);
      f(gx, gy, gx * gx + gy * gy);
    };
    const auto each = [&](auto&& f) {
      for (int kk = lo; kk <= hi; ++kk) measure(env_col_[static_cast<std::size_t>(kk)], f);
      for (int col = ic - 1; col <= ic + 1; ++col) measure(col, f);
    };
    double best2 = std::numeric_limits<double>::infinity();
    each([&](double, double, double d2) { best2 = std::min(best2, d2); });
    if (capped && best2 > cap2) {
      out[static_cast<std::size_t>(x)] = cap;
      continue;
    }
    double d = std::numeric_limits<double>::infinity();
    each([&](double gx, double gy, double d2) {
      if (d2 <= best2 * (1.0 + 1e-12)) d = std::min(d, std::hypot(gx, gy));
    });
    out[static_cast<std::size_t>(x)] = d <= cap ? d : cap;
  }
}

}  // namespace gaplan
