#include <gtest/gtest.h>

#include <cmath>

#include "gaplan/geometry/random.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {
namespace {

StaticMap oneCell() {
  StaticMap m;
  m.grid.origin = {0, 0};
  m.grid.resolution = 1.0;
  m.grid.width = 3;
  m.grid.height = 3;
  m.grid.occupied.assign(9, 0);
  m.grid.occupied[1 * 3 + 1] = 1;  // the square [1, 2] x [1, 2]
  return m;
}

TEST(StaticMap, PointDistanceToAnOccupiedSquare) {
  const StaticMap m = oneCell();
  EXPECT_DOUBLE_EQ(m.distance({1.5, 1.5}, 10), 0.0);
  EXPECT_DOUBLE_EQ(m.distance({0.5, 1.5}, 10), 0.5);
  EXPECT_DOUBLE_EQ(m.distance({0.0, 0.0}, 10), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(m.distance({2.0, 2.0}, 10), 0.0);  // a corner touches
  EXPECT_DOUBLE_EQ(m.distance({0.0, 0.0}, 1.0), 1.0);  // beyond the limit: the limit
}

TEST(StaticMap, SegmentDistanceCrossingAndPassing) {
  const StaticMap m = oneCell();
  EXPECT_DOUBLE_EQ(m.segmentDistance({0, 1.5}, {3, 1.5}, 10), 0.0);      // through the square
  EXPECT_DOUBLE_EQ(m.segmentDistance({0, 2.5}, {3, 2.5}, 10), 0.5);      // above it
  EXPECT_DOUBLE_EQ(m.segmentDistance({0, 3}, {3, 0}, 10), 0.0);  // x + y = 3 passes (1.5, 1.5)
  // x + y = 6 between (2.5, 3.5) and (3.5, 2.5): nearest the corner (2, 2), at the foot (3, 3).
  EXPECT_NEAR(m.segmentDistance({2.5, 3.5}, {3.5, 2.5}, 10), std::sqrt(2.0), 1e-12);
}

TEST(StaticMap, PolygonInsideAndNear) {
  StaticMap m;
  m.polygons.push_back({{{0, 0}, {4, 0}, {0, 4}}});
  EXPECT_DOUBLE_EQ(m.distance({1, 1}, 10), 0.0);
  EXPECT_DOUBLE_EQ(m.distance({-1, 1}, 10), 1.0);
  EXPECT_NEAR(m.distance({3, 3}, 10), std::sqrt(2.0), 1e-12);  // to the hypotenuse x + y = 4
  EXPECT_DOUBLE_EQ(m.segmentDistance({-1, 1}, {5, 1}, 10), 0.0);
  EXPECT_DOUBLE_EQ(m.segmentDistance({-1, -1}, {5, -1}, 10), 1.0);
}

// Against sampling: the segment's distance is the smallest over many of its points.
TEST(StaticMap, SegmentDistanceEqualsDenseSampling) {
  StaticMap m = oneCell();
  m.polygons.push_back({{{4, 4}, {6, 4}, {6, 6}, {5, 5.5}, {4, 6}}});
  Rng rng(7);
  for (int k = 0; k < 300; ++k) {
    const Vec2 a{rng.uniform(-1, 7), rng.uniform(-1, 7)}, b{rng.uniform(-1, 7), rng.uniform(-1, 7)};
    double sampled = 1e9;
    const int n = 4000;
    for (int i = 0; i <= n; ++i) sampled = std::min(sampled, m.distance(a + (b - a) * (double(i) / n), 20));
    const double exact = m.segmentDistance(a, b, 20);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(exact, sampled, 4e-3 * distance(a, b) + 1e-12);
  }
}

}  // namespace
}  // namespace gaplan
