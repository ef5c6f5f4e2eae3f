// The grid's exact distance transform (costmap/grid_distance.hpp) against brute force:
// StaticMap::distance at every raster centre, compared for equality, on small random
// grids whose raster lines up with them or not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gaplan/costmap/grid_distance.hpp"
#include "gaplan/costmap/static_field.hpp"
#include "gaplan/geometry/random.hpp"

namespace gaplan {
namespace {

StaticMap randomGrid(Rng& rng, int w, int h, double fill, Vec2 origin, double res) {
  StaticMap m;
  m.grid.origin = origin;
  m.grid.resolution = res;
  m.grid.width = w;
  m.grid.height = h;
  m.grid.occupied.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (auto& c : m.grid.occupied) c = rng.uniform() < fill ? 1 : 0;
  return m;
}

// Every raster row's distances equal StaticMap::distance at the centres, bit for bit.
void expectBruteForce(const StaticMap& m, const RasterShape& r, double cap) {
  GridDistance t;
  t.prepare(m.grid, r);
  std::vector<double> row(static_cast<std::size_t>(r.w));
  for (int y = 0; y < r.h; ++y) {
    t.row(y, cap, row);
    for (int x = 0; x < r.w; ++x) {
      const Vec2 c{r.centreX(x), r.centreY(y)};
      ASSERT_EQ(row[static_cast<std::size_t>(x)], m.grid.empty() ? cap : m.distance(c, cap))
          << "cell " << x << ", " << y;
    }
  }
}

TEST(GridDistance, EqualsBruteForceWhereTheRasterIsTheGrid) {
  Rng rng(24);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + rng.belowInt(30), h = 1 + rng.belowInt(30);
    const double fill = rng.uniform(0.0, 0.5);
    const StaticMap m = randomGrid(rng, w, h, fill, {0.0, 0.0}, 0.05);
    expectBruteForce(m, {{0.0, 0.0}, 0.05, w, h}, std::numeric_limits<double>::infinity());
    expectBruteForce(m, {{0.0, 0.0}, 0.05, w, h}, 0.2);  // capped, as the field asks
  }
}

TEST(GridDistance, EqualsBruteForceOnAnyRaster) {
  Rng rng(2024);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 1 + rng.belowInt(25), h = 1 + rng.belowInt(25);
    const double res = rng.uniform(0.03, 0.3);
    const Vec2 origin{rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
    const StaticMap m = randomGrid(rng, w, h, rng.uniform(0.0, 0.4), origin, res);
    // A raster finer or coarser, shifted, larger or smaller than the grid.
    const RasterShape r{{rng.uniform(-3.0, 1.0), rng.uniform(-3.0, 1.0)},
                        res * rng.uniform(0.3, 2.5),
                        1 + rng.belowInt(40),
                        1 + rng.belowInt(40)};
    expectBruteForce(m, r, std::numeric_limits<double>::infinity());
    expectBruteForce(m, r, rng.uniform(0.0, 1.0));
  }
}

TEST(GridDistance, ARasterOnTheGridsEdgesIsExact) {
  // Centres exactly on cell edges and corners (a raster of half the grid's cells, offset
  // by a quarter): distance 0 beside an occupied square, as StaticMap says.
  Rng rng(7);
  const StaticMap m = randomGrid(rng, 16, 12, 0.3, {0.0, 0.0}, 0.25);
  expectBruteForce(m, {{-0.0625, -0.0625}, 0.125, 36, 28}, std::numeric_limits<double>::infinity());
  expectBruteForce(m, {{-0.125, -0.125}, 0.25, 20, 16}, 0.6);
}

TEST(GridDistance, NothingOccupiedGivesTheCap) {
  StaticMap m;
  m.grid.resolution = 0.1;
  m.grid.width = 5;
  m.grid.height = 4;
  m.grid.occupied.assign(20, 0);
  expectBruteForce(m, {{0.0, 0.0}, 0.1, 5, 4}, 0.3);
  m.grid.occupied[7] = 1;  // one square, (2, 1)
  expectBruteForce(m, {{-1.0, -1.0}, 0.1, 30, 30}, std::numeric_limits<double>::infinity());
  expectBruteForce(m, {{-1.0, -1.0}, 0.1, 30, 30}, 0.3);
  // Hand-worked: the centre (0.05, 0.05) to the square [0.2, 0.3] x [0.1, 0.2] is
  // hypot(0.15, 0.05).
  GridDistance t;
  t.prepare(m.grid, {{0.0, 0.0}, 0.1, 5, 4});
  std::vector<double> row(5);
  t.row(0, 1.0, row);
  EXPECT_NEAR(row[0], std::hypot(0.15, 0.05), 1e-15);
  EXPECT_EQ(row[2], 0.05);  // right below it
}

TEST(GridDistance, TheFieldsClearanceIsStaticMapsDistanceWithPolygons) {
  // A grid and polygons (a wall and a triangle, one overlapping the grid) in a world
  // larger than the grid: the field's clearance at each centre is StaticMap::distance
  // capped at the limit, as a float, exactly.
  Rng rng(11);
  StaticMap m = randomGrid(rng, 40, 30, 0.08, {1.0, 0.5}, 0.1);
  m.polygons.push_back({{{4.0, 0.0}, {4.3, 0.0}, {4.3, 3.0}, {4.0, 3.0}}});
  m.polygons.push_back({{{0.2, 3.2}, {1.5, 3.4}, {0.6, 4.4}}});
  m.polygons.push_back({{{0.0, 0.0}, {1.0, 1.0}}});  // under 3 vertices: nothing
  const Bounds world{{0.0, 0.0}, {6.0, 4.5}};
  for (const double limit : {0.35, 5.0}) {
    StaticField f;
    f.build(m, world, 0.2, 0.05, limit);
    const auto clear = f.clearances();
    ASSERT_EQ(clear.size(), static_cast<std::size_t>(f.width()) * f.height());
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x) {
        const Vec2 c = world.min + Vec2{(x + 0.5) * 0.05, (y + 0.5) * 0.05};
        ASSERT_EQ(clear[static_cast<std::size_t>(y) * f.width() + x],
                  static_cast<float>(m.distance(c, limit)))
            << "cell " << x << ", " << y << ", limit " << limit;
      }
  }
}

}  // namespace
}  // namespace gaplan
