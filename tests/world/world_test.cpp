#include <gtest/gtest.h>

#include "gaplan/geometry/random.hpp"
#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/contact.hpp"
#include "gaplan/world/obstacle_index.hpp"

namespace gaplan {
namespace {

// Brute-force reflection: step in tiny increments, flipping velocity at walls.
Vec2 bruteBounce(Vec2 p, Vec2 v, double t, const Bounds& b) {
  const int n = 200000;
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    p += v * h;
    if (p.x < b.min.x) {
      p.x = 2 * b.min.x - p.x;
      v.x = -v.x;
    }
    if (p.x > b.max.x) {
      p.x = 2 * b.max.x - p.x;
      v.x = -v.x;
    }
    if (p.y < b.min.y) {
      p.y = 2 * b.min.y - p.y;
      v.y = -v.y;
    }
    if (p.y > b.max.y) {
      p.y = 2 * b.max.y - p.y;
      v.y = -v.y;
    }
  }
  return p;
}

TEST(Bounce, HandWorkedReflection) {
  World w{{{0, 0}, {10, 10}}, Walls::kBounce};
  Obstacle o;
  o.position = {8, 5};
  o.velocity = {1, 0};
  // After 3 s it has gone 2 to the wall and 1 back: x = 9, moving left.
  const auto s = stateAt(o, w, 3.0);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->p.x, 9.0);
  EXPECT_DOUBLE_EQ(s->p.y, 5.0);
  EXPECT_DOUBLE_EQ(s->v.x, -1.0);
  std::vector<double> br;
  appendBreakpoints(o, w, 0.0, 3.0, br);
  ASSERT_EQ(br.size(), 1u);
  EXPECT_DOUBLE_EQ(br[0], 2.0);
}

TEST(Bounce, MatchesBruteForceAndNegativeCoordinates) {
  World w{{{-20, -5}, {13, 40}}, Walls::kBounce};
  Rng rng(5);
  for (int i = 0; i < 20; ++i) {
    Obstacle o;
    o.position = {rng.uniform(-20, 13), rng.uniform(-5, 40)};
    o.velocity = {rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const double t = rng.uniform(0, 100);
    const Vec2 want = bruteBounce(o.position, o.velocity, t, w.bounds);
    const auto got = stateAt(o, w, t);
    EXPECT_NEAR(got->p.x, want.x, 1e-2);
    EXPECT_NEAR(got->p.y, want.y, 1e-2);
  }
}

TEST(Open, FliesOn) {
  World w{{{0, 0}, {10, 10}}, Walls::kOpen};
  Obstacle o;
  o.position = {8, 5};
  o.velocity = {1, 0};
  EXPECT_DOUBLE_EQ(stateAt(o, w, 3.0)->p.x, 11.0);
}

TEST(Track, InterpolatesAndExistsOnlyInItsSpan) {
  World w;
  Obstacle o;
  o.track = {{1.0, {0, 0}}, {3.0, {4, 2}}, {4.0, {4, 3}}};
  EXPECT_FALSE(stateAt(o, w, 0.5));
  EXPECT_FALSE(stateAt(o, w, 4.5));
  const auto s = stateAt(o, w, 2.0);
  EXPECT_DOUBLE_EQ(s->p.x, 2.0);
  EXPECT_DOUBLE_EQ(s->p.y, 1.0);
  EXPECT_DOUBLE_EQ(s->v.x, 2.0);
  EXPECT_DOUBLE_EQ(stateAt(o, w, 4.0)->p.y, 3.0);
  EXPECT_DOUBLE_EQ(maxSpeed(o), std::sqrt(5.0));
}

TEST(Index, QueryIsSupersetOfBruteForce) {
  World w{{{0, 0}, {100, 100}}, Walls::kBounce};
  Rng rng(9);
  std::vector<Obstacle> obs(2000);
  for (auto& o : obs) {
    o.radius = rng.uniform(0.1, 2);
    o.position = {rng.uniform(0, 100), rng.uniform(0, 100)};
    o.velocity = {rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)};
  }
  ObstacleIndex index;
  index.build(obs, w, 10.0, 8.0, 7.5);
  std::vector<std::uint32_t> got;
  for (int q = 0; q < 50; ++q) {
    const Vec2 c{rng.uniform(0, 100), rng.uniform(0, 100)};
    const double t = rng.uniform(10, 18), reach = rng.uniform(1, 15);
    got.clear();
    index.query(c, reach, got);
    std::vector<std::uint8_t> in(obs.size(), 0);
    for (auto i : got) {
      EXPECT_EQ(in[i], 0) << "returned twice";
      in[i] = 1;
    }
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const double d = distance(stateAt(obs[i], w, t)->p, c) - obs[i].radius;
      if (d <= reach) {
        EXPECT_TRUE(in[i]) << "missed obstacle " << i;
      }
    }
  }
}

// The attack of issue 14: 1,025 discs as large as a 1e9 world. Filed per cell, they
// needed 1,025 x 2048^2 items and wrapped the 32-bit offsets (a heap overflow); kept
// in the everywhere list they cost one entry each. Small discs beside them are still
// filed per cell, and every query is a superset of brute force, each obstacle once.
TEST(Index, WorldSizedDiscsDoNotFloodTheGrid) {
  World w{{{0, 0}, {1e9, 1e9}}, Walls::kBounce};
  Rng rng(4);
  std::vector<Obstacle> obs(1025 + 200);
  for (std::size_t i = 0; i < obs.size(); ++i) {
    obs[i].radius = i < 1025 ? 1e9 : 1e6;
    obs[i].position = {rng.uniform(0, 1e9), rng.uniform(0, 1e9)};
  }
  ObstacleIndex index;
  index.build(obs, w, 0.0, 10.0, 1.0);
  std::vector<std::uint32_t> got;
  for (int q = 0; q < 20; ++q) {
    const Vec2 c{rng.uniform(0, 1e9), rng.uniform(0, 1e9)};
    got.clear();
    index.query(c, 15.0, got);
    std::vector<std::uint8_t> in(obs.size(), 0);
    for (auto i : got) {
      EXPECT_EQ(in[i], 0) << "returned twice";
      in[i] = 1;
    }
    std::size_t small = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (distance(obs[i].position, c) - obs[i].radius <= 15.0) {
        EXPECT_TRUE(in[i]) << "missed obstacle " << i;
      }
      small += i >= 1025 && in[i];
    }
    // The grid still prunes: the small discs returned lie in the query's few cells.
    EXPECT_LT(small, 200u);
  }
}

TEST(Index, EmptyWorld) {
  ObstacleIndex index;
  index.build({}, World{}, 0, 10, 5);
  std::vector<std::uint32_t> got;
  index.query({50, 50}, 20, got);
  EXPECT_TRUE(got.empty());
}

}  // namespace
}  // namespace gaplan

namespace gaplan {
namespace {

// stepContact against brute force: a disc bouncing off a wall while the robot
// crosses its path; sampled densely, the overlap and the smallest gap agree.
TEST(StepContact, MatchesDenseSamplingThroughABounce) {
  World w{{{0, 0}, {10, 10}}, Walls::kBounce};
  Obstacle o;
  o.radius = 0.5;
  o.position = {9.0, 5.0};
  o.velocity = {2.0, 0.0};  // reflects off x = 10 at t = 0.5
  std::vector<double> breaks;
  for (double ry : {5.0, 5.9, 6.2}) {
    const Vec2 from{7.0, ry}, to{9.5, ry};
    const StepContact c = stepContact(o, w, from, to, 0.0, 1.0, 0.5 + 0.3, false, breaks);
    double gap = 1e9;
    bool any = false;
    for (int i = 0; i <= 100000; ++i) {
      const double s = i / 100000.0;
      const double d = distance(stateAt(o, w, s)->p, from + (to - from) * s) - 0.8;
      gap = std::min(gap, d);
      any = any || d < 0;
    }
    EXPECT_TRUE(c.exists);
    EXPECT_EQ(c.any, any) << ry;
    EXPECT_NEAR(c.min_gap, gap, 1e-4) << ry;  // sampling at 1e-5 s, relative speed < 5
    EXPECT_EQ(c.episodes, any ? 1 : 0);
  }
}

// A contact at the step's first instant continues the last step's episode.
TEST(StepContact, AnEpisodeCarriesOverTheStepBoundary) {
  World w{{{0, 0}, {10, 10}}, Walls::kBounce};
  Obstacle o;
  o.radius = 1.0;
  o.position = {5.0, 5.0};
  std::vector<double> breaks;
  const StepContact first = stepContact(o, w, {5.5, 5}, {5.6, 5}, 0.0, 1.0, 1.0, false, breaks);
  EXPECT_EQ(first.episodes, 1);
  EXPECT_TRUE(first.at_end);
  const StepContact second = stepContact(o, w, {5.6, 5}, {5.7, 5}, 1.0, 1.0, 1.0, true, breaks);
  EXPECT_EQ(second.episodes, 0);
  EXPECT_TRUE(second.any);
}

}  // namespace
}  // namespace gaplan
