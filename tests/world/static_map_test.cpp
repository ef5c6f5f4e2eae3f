#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "gaplan/geometry/random.hpp"
#include "gaplan/world/obstacle.hpp"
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
  EXPECT_DOUBLE_EQ(m.distance({2.0, 2.0}, 10), 0.0);   // a corner touches
  EXPECT_DOUBLE_EQ(m.distance({0.0, 0.0}, 1.0), 1.0);  // beyond the limit: the limit
}

TEST(StaticMap, SegmentDistanceCrossingAndPassing) {
  const StaticMap m = oneCell();
  EXPECT_DOUBLE_EQ(m.segmentDistance({0, 1.5}, {3, 1.5}, 10), 0.0);  // through the square
  EXPECT_DOUBLE_EQ(m.segmentDistance({0, 2.5}, {3, 2.5}, 10), 0.5);  // above it
  EXPECT_DOUBLE_EQ(m.segmentDistance({0, 3}, {3, 0}, 10), 0.0);      // x + y = 3 passes (1.5, 1.5)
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
    for (int i = 0; i <= n; ++i)
      sampled = std::min(sampled, m.distance(a + (b - a) * (double(i) / n), 20));
    const double exact = m.segmentDistance(a, b, 20);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(exact, sampled, 4e-3 * distance(a, b) + 1e-12);
  }
}

// The distance from a segment to a square, worked out another way than the map's: 0
// when an end is inside or the segment crosses an edge, else the least of the ends'
// distances to the edges and the corners' to the segment.
double pointToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double s = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * s);
}

bool crosses(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const auto side = [](Vec2 o, Vec2 u, Vec2 v) { return cross(u - o, v - o); };
  const double d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
  return d1 * d2 <= 0 && d3 * d4 <= 0 && !(d1 == 0 && d2 == 0 && d3 == 0 && d4 == 0);
}

double segmentToSquare(Vec2 a, Vec2 b, Vec2 lo, double side) {
  const Vec2 hi = lo + Vec2{side, side};
  const auto inside = [&](Vec2 p) {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
  };
  if (inside(a) || inside(b)) return 0.0;
  const Vec2 k[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  double d = 1e300;
  for (int e = 0; e < 4; ++e) {
    const Vec2 u = k[e], v = k[(e + 1) % 4];
    if (crosses(a, b, u, v)) return 0.0;
    d = std::min({d, pointToSegment(a, u, v), pointToSegment(b, u, v), pointToSegment(u, a, b)});
  }
  return d;
}

// The search that skips cells beyond the best so far (nearest rows first) against every
// occupied cell measured on its own, with any limit, on and off the grid.
TEST(StaticMap, SegmentDistanceIsTheLeastOverEveryCell) {
  StaticMap m;
  m.grid.origin = {-1.0, 2.0};
  m.grid.resolution = 0.25;
  m.grid.width = 24;
  m.grid.height = 20;
  Rng rng(11);
  m.grid.occupied.resize(24 * 20);
  for (auto& c : m.grid.occupied) c = rng.uniform(0, 1) < 0.15 ? 1 : 0;
  for (int k = 0; k < 1000; ++k) {
    const Vec2 a{rng.uniform(-3, 7), rng.uniform(0, 9)};
    const Vec2 b = k % 5 == 0 ? a : Vec2{rng.uniform(-3, 7), rng.uniform(0, 9)};
    const double limit = rng.uniform(0.05, 4.0);
    double each = limit;
    for (int y = 0; y < m.grid.height; ++y)
      for (int x = 0; x < m.grid.width; ++x)
        if (m.grid.at(x, y))
          each = std::min(each, segmentToSquare(a, b, m.grid.cellMin(x, y), m.grid.resolution));
    EXPECT_NEAR(m.segmentDistance(a, b, limit), each, 1e-12) << "segment " << k;
  }
}

}  // namespace
}  // namespace gaplan

namespace gaplan {
namespace {

// A disc bouncing between two static walls: the closed form of a ball between walls
// at x = 2 + r and x = 8 - r (the world's own walls far away) is the reference.
TEST(StaticBounce, ADiscBouncesBetweenTwoWallsAsBetweenTheWorldsWalls) {
  World w;
  w.bounds = {{0, 0}, {10, 10}};
  auto m = std::make_shared<StaticMap>();
  m->polygons.push_back({{{1, 0}, {2, 0}, {2, 10}, {1, 10}}});
  m->polygons.push_back({{{8, 0}, {9, 0}, {9, 10}, {8, 10}}});
  w.statics = m;
  Obstacle o;
  o.radius = 0.5;
  o.position = {5, 5};
  o.velocity = {1.3, 0};
  std::vector<Obstacle> obs{o};
  bounceOffStatics(obs, w, 40.0);
  ASSERT_GE(obs[0].bounced.size(), 8u);
  World between;
  between.bounds = {{2.5, 0}, {7.5, 10}};
  for (double t = 0; t <= 40.0; t += 0.37) {
    const auto a = stateAt(obs[0], w, t), b = stateAt(o, between, t);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->p.x, b->p.x, 1e-6) << t;
    EXPECT_NEAR(a->p.y, 5.0, 1e-12);
    EXPECT_NEAR(a->v.x, b->v.x, 1e-9) << t;
  }
  // The bounces are breakpoints of the motion, in order.
  std::vector<double> br;
  appendBreakpoints(obs[0], w, 0.0, 10.0, br);
  ASSERT_FALSE(br.empty());
  EXPECT_NEAR(br.front(), 2.5 / 1.3, 1e-6);  // 7.5 - 5 = 2.5 at 1.3 per s
  EXPECT_TRUE(std::is_sorted(br.begin(), br.end()));
}

// A diagonal motion onto a horizontal wall reflects only the normal component.
TEST(StaticBounce, AnObliqueHitReflectsTheNormalComponent) {
  World w;
  w.bounds = {{-100, -100}, {100, 100}};
  auto m = std::make_shared<StaticMap>();
  m->grid.origin = {-50, 3};  // a grid wall y in [3, 4]
  m->grid.resolution = 1.0;
  m->grid.width = 100;
  m->grid.height = 1;
  m->grid.occupied.assign(100, 1);
  w.statics = m;
  Obstacle o;
  o.radius = 1.0;
  o.position = {0, 0};
  o.velocity = {1, 1};
  std::vector<Obstacle> obs{o};
  bounceOffStatics(obs, w, 6.0);
  // It touches at y = 2 (t = 2), then goes (1, -1): at t = 5, (5, -1).
  const auto s = stateAt(obs[0], w, 5.0);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->p.x, 5.0, 1e-6);
  EXPECT_NEAR(s->p.y, -1.0, 1e-6);
  EXPECT_NEAR(s->v.x, 1.0, 1e-6);
  EXPECT_NEAR(s->v.y, -1.0, 1e-6);
  // After the computed span it goes on straight.
  const auto late = stateAt(obs[0], w, 9.0);
  EXPECT_NEAR(late->p.y, -5.0, 1e-6);
}

TEST(StaticBounce, WithoutStaticsOrStartingInAWallTheClosedFormStays) {
  World w;
  std::vector<Obstacle> obs(1);
  obs[0].radius = 1;
  obs[0].velocity = {1, 0};
  bounceOffStatics(obs, w, 10);
  EXPECT_TRUE(obs[0].bounced.empty());
  auto m = std::make_shared<StaticMap>();
  m->polygons.push_back({{{-1, -1}, {1, -1}, {1, 1}}});
  w.statics = m;
  bounceOffStatics(obs, w, 10);  // at (0, 0): inside the triangle
  EXPECT_TRUE(obs[0].bounced.empty());
}

}  // namespace
}  // namespace gaplan
