#pragma once
// The exact Euclidean distance from every cell centre of a raster to the occupied cells
// of an occupancy grid, as StaticMap::distance measures it (cells as closed squares:
// 0 inside one, else the distance to its nearest edge or corner), in time linear in the
// cells of both: Felzenszwalb and Huttenlocher's transform ("Distance Transforms of
// Sampled Functions", 2012) with the squares' edges as its sites.
//
// The squared distance to square (i, j) splits into dx_i^2 + dy_j^2, each the gap to an
// interval. Per raster row, a column pass finds each grid column's nearest occupied
// square in y (dy_i; from each grid row the nearest occupied row above and below,
// found once). A row pass then takes the lower envelope of the parabolas
// (x - e)^2 + dy^2 centred on the grid's vertical edges e, each with the smaller dy of
// the two columns beside it: outside a column, the nearer of its two edges gives dx
// exactly; inside it dx is 0, which the column containing the centre adds. The winner
// is measured again as StaticMap does (hypot of the same gaps), so the value is the
// brute-force one: the envelope only chooses the square (near-ties within rounding are
// resolved by measuring the envelope's neighbours too).
//
// The raster need not line up with the grid (another resolution, another origin).
// Cost: O(grid cells) once, then O(grid width + raster width) a raster row; buffers are
// kept between calls (no allocation once they fit).

#include <cstdint>
#include <span>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {

// w x h cells of side res from min: cell (x, y)'s centre is
// min + ((x + 0.5) res, (y + 0.5) res), computed in that order.
struct RasterShape {
  Vec2 min;
  double res = 1.0;
  int w = 0, h = 0;
  double centreX(int x) const { return min.x + (x + 0.5) * res; }
  double centreY(int y) const { return min.y + (y + 0.5) * res; }
};

class GridDistance {
 public:
  // Reads `grid` (kept by reference until the next prepare) for rows over `raster`.
  void prepare(const OccupancyGrid& grid, const RasterShape& raster);
  // out[x] (raster.w values): the distance from cell (x, y)'s centre to the nearest
  // occupied square, or `cap` when that is farther than `cap` (or no square is
  // occupied). Needs prepare() first.
  void row(int y, double cap, std::span<double> out);

 private:
  // row()'s three passes, each once per row (the cells' loops are inside them): the gap
  // in y from row y's centres to each column's nearest occupied square, into col_gap_;
  // the lower envelope of the edges' parabolas over those gaps, into env_*, returning
  // its site count (`tol`: rounding in its boundaries); each centre's exact distance
  // from the sites around it, into out.
  void columnGaps(int y);
  int lowerEnvelope(double tol);
  void measureRow(int m, double tol, double cap, std::span<double> out);

  const OccupancyGrid* grid_ = nullptr;
  RasterShape raster_;
  // Per grid cell (row-major): the nearest occupied row at or above / at or below it in
  // its column; height / -1 when none.
  std::vector<std::int32_t> up_, down_;
  // The grid columns' and rows' intervals, as StaticMap::distance computes them.
  std::vector<double> col_lo_, col_hi_, row_lo_, row_hi_;
  // A row's column pass: per grid column the y gap to its nearest occupied square
  // (negative: the column has none).
  std::vector<double> col_gap_;
  // The envelope: per site (a vertical edge) its column, position and the boundary
  // where it starts to win.
  std::vector<std::int32_t> env_col_;
  std::vector<double> env_at_, env_from_;
};

}  // namespace gaplan
