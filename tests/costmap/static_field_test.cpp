// The static field (issue 15): clearance, the navigation function's way round, the
// waypoint, and the local map's static layer.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/costmap/static_field.hpp"

namespace gaplan {
namespace {

// A wall x in [4, 6], y in [0, 8] in a 10 x 10 world: from (2, 2) to (8, 2) the way
// round goes over the wall's top corners grown by the radius.
StaticMap wall() {
  StaticMap m;
  m.polygons.push_back({{{4, 0}, {6, 0}, {6, 8}, {4, 8}}});
  return m;
}

TEST(StaticField, OpenWorldDistanceIsEuclideanWithinTheMetricsError) {
  StaticMap m;
  m.polygons.push_back({{{9, 9}, {9.5, 9}, {9.5, 9.5}}});  // something, far away
  StaticField f;
  f.build(m, {{0, 0}, {10, 10}}, 0.0, 0.05, 1.0);
  f.setGoal({1.025, 1.025});
  for (const Vec2 p : {Vec2{5.025, 1.025}, Vec2{5.025, 5.025}, Vec2{3.025, 8.025}}) {
    const double e = distance(p, {1.025, 1.025});
    EXPECT_GE(f.toGoal(p), e - 1e-4);          // never shorter than the straight line
    EXPECT_LE(f.toGoal(p), e * 1.027 + 0.05);  // the 16-neighbourhood's bound
  }
}

TEST(StaticField, TheWayRoundAWallIsItsGeodesic) {
  const StaticMap m = wall();
  const double r = 0.5;
  StaticField f;
  f.build(m, {{0, 0}, {10, 10}}, r, 0.05, 2.0);
  const Vec2 s{2.025, 2.025}, g{8.025, 2.025};
  f.setGoal(g);
  // The geodesic lies between the taut path over the wall's bare corners (a lower
  // bound: the centre must keep r from them) and a path that keeps r everywhere, via
  // (3.5, 8.5) and (6.5, 8.5) (an upper bound), both hand-worked.
  const Vec2 c1{4, 8}, c2{6, 8};
  const double lower = distance(s, c1) + 2.0 + distance(c2, g);
  const double upper = distance(s, {3.5, 8.5}) + 3.0 + distance({6.5, 8.5}, g);
  EXPECT_GT(f.toGoal(s), lower);
  EXPECT_LT(f.toGoal(s), upper * 1.027 + 0.1);
  EXPECT_GT(f.toGoal(s), 1.5 * distance(s, g));  // far longer than the straight line
  // Inside the wall (grown by the radius): unreachable.
  EXPECT_FALSE(std::isfinite(f.toGoal({5.0, 4.0})));
  EXPECT_FALSE(std::isfinite(f.toGoal({3.7, 4.0})));
  EXPECT_TRUE(std::isfinite(f.toGoal({3.3, 4.0})));
  // The waypoint from s: in sight, up the wall's side, not across it.
  const Vec2 w = f.waypoint(s, 3.0);
  EXPECT_LT(w.x, 4.0 - r + 0.05);
  EXPECT_GT(w.y, s.y + 1.0);
  EXPECT_GE(m.segmentDistance(s, w, 1.0), r);
}

TEST(StaticField, ClearanceIsExactAtCellCentresAndCappedAtTheLimit) {
  const StaticMap m = wall();
  StaticField f;
  f.build(m, {{0, 0}, {10, 10}}, 0.5, 0.05, 1.0);
  EXPECT_NEAR(f.clearance({3.025, 4.025}), 0.975, 1e-6);
  EXPECT_NEAR(f.clearance({0.025, 4.025}), 1.0, 1e-6);  // 3.975 away: the limit
  EXPECT_NEAR(f.clearance({5.025, 4.025}), 0.0, 1e-6);
}

TEST(StaticField, TheLocalMapsBorderPenaltyIsTheWayRound) {
  const StaticMap m = wall();
  StaticField f;
  PlanningProblem pr;
  pr.robot = {2.0, 2.0};
  pr.robot_radius = 0.5;
  pr.max_speed = 0.5;
  pr.time_step = 1.0;
  pr.sensor_range = 2.0;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.goal.position = {8.0, 2.0};
  pr.statics = &m;
  ASSERT_TRUE(updateStaticField(f, pr, {0.25, 2.0}));
  CostMapParams p;
  LocalMap map;
  map.build(pr, p, &f);
  // Every border cell's penalty is border_weight times the way round, in cells.
  for (int k = 0; k < map.borderCount(); ++k) {
    const Cell c = map.borderCell(k);
    const double g = f.toGoal(map.toWorld(c));
    if (!std::isfinite(g)) continue;
    EXPECT_NEAR(map.endCost(c), g / map.resolution(), 1e-3);
  }
  // The best destination lies up the wall's side (y > robot), not towards the wall.
  EXPECT_GT(map.toWorld(map.bestEnd()).y, pr.robot.y + 0.5);
  // The way down from the centre reaches the border through cells that are not lethal.
  std::vector<Cell> path;
  ASSERT_TRUE(map.descentPath(path));
  EXPECT_TRUE(map.isBorder(path.back()));
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_FALSE(map.staticLethal(path[i]));
    EXPECT_EQ(chebyshev(path[i - 1], path[i]), 1);
  }
  // A cell inside the wall is lethal.
  EXPECT_TRUE(map.staticLethal(map.toCell({4.5, 2.0})));
}

TEST(StaticField, TheMapsCostAtAPointReadsTheFieldThere) {
  // The wall's face x = 4, robot radius 0.5, the field at 0.25 units: along y = 2 the
  // clearance is 4 - x, and interpolating it between raster centres is exact (it is
  // linear there). The map's cells are 0.5 units, so the inflation band ends at 0.55
  // (0.1 cells), the soft one at 1.55 (2 cells), and contact is certain below
  // 0.5 - 0.7072 x 0.125 = 0.4116 (half the raster's diagonal).
  const StaticMap m = wall();
  StaticField f;
  PlanningProblem pr;
  pr.robot = {2.0, 2.0};
  pr.robot_radius = 0.5;
  pr.max_speed = 0.5;
  pr.time_step = 1.0;
  pr.sensor_range = 2.0;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.goal.position = {8.0, 2.0};
  pr.statics = &m;
  ASSERT_TRUE(updateStaticField(f, pr, {0.25, 2.0}));
  CostMapParams p;
  LocalMap map;
  map.build(pr, p, &f);
  ASSERT_EQ(map.resolution(), 0.5);
  ASSERT_EQ(f.resolution(), 0.25);
  const auto path = [&](Vec2 q) { return p.path_weight * distance(q, pr.goal.position) / 0.5; };
  for (const double x : {3.6, 3.55, 3.48, 3.2, 2.3}) ASSERT_TRUE(map.inside(map.toCell({x, 2.0})));
  EXPECT_NEAR(map.staticCostAt({3.6, 2.0}), path({3.6, 2.0}) + p.obstacle_cost, 1e-6);  // 0.40
  EXPECT_NEAR(map.staticCostAt({3.55, 2.0}), path({3.55, 2.0}) + p.tight_cost, 1e-6);   // 0.45
  EXPECT_NEAR(map.staticCostAt({3.48, 2.0}), path({3.48, 2.0}) + p.tight_cost, 1e-6);   // 0.52
  // 0.8: the soft band, (1 - 0.25 / 1)^2 of static_cost.
  EXPECT_NEAR(map.staticCostAt({3.2, 2.0}), path({3.2, 2.0}) + 0.5625 * p.static_cost, 1e-5);
  EXPECT_NEAR(map.staticCostAt({2.3, 2.0}), path({2.3, 2.0}), 1e-6);  // 1.7: free
  // Outside the world (its border grown by the radius) and off the map: walls.
  EXPECT_EQ(map.staticCostAt({0.3, 2.0}), p.obstacle_cost);
  EXPECT_EQ(map.staticCostAt({40.0, 2.0}), p.obstacle_cost);
  // Far from the wall, at a cell's centre, the point reads as its cell.
  const Cell c = map.toCell({1.0, 1.5});
  EXPECT_NEAR(map.staticCostAt(map.toWorld(c)), map.baseCost(c), 1e-4);
}

// A barrier across a 10 x 10 world at 1-unit cells, radius 0.3: row y = 4 blocked for
// x < 5 ([0, 5] x [4, 5]), row y = 5 blocked for x >= 5 ([5, 10] x [5, 6]). The only
// way over it would be the diagonal (5, 4) -> (4, 5) between the blocked cells (4, 4)
// and (5, 5), through the point (5, 5) where the two touch: no way at all.
TEST(StaticField, NoDiagonalBetweenTwoBlockedCells) {
  StaticMap m;
  m.polygons.push_back({{{0, 4}, {5, 4}, {5, 5}, {0, 5}}});
  m.polygons.push_back({{{5, 5}, {10, 5}, {10, 6}, {5, 6}}});
  StaticField f;
  f.build(m, {{0, 0}, {10, 10}}, 0.3, 1.0, 2.0);
  f.setGoal({4.5, 8.5});
  // Cell centres 0.5 from the geometry are free (0.5 >= 0.3) on both sides.
  EXPECT_TRUE(f.free({5.5, 4.5}));
  EXPECT_TRUE(f.free({4.5, 5.5}));
  EXPECT_FALSE(f.free({4.5, 4.5}));
  EXPECT_FALSE(f.free({5.5, 5.5}));
  // Above the barrier: 3 cells straight down from the goal.
  EXPECT_FLOAT_EQ(f.toGoal({4.5, 5.5}), 3.0f);
  // Below it: unreachable, the corner not cut.
  EXPECT_FALSE(std::isfinite(f.toGoal({5.5, 4.5})));
  EXPECT_FALSE(std::isfinite(f.toGoal({5.5, 1.5})));
}

// The local map's way down the navigation function does not step diagonally between
// two lethal cells either. A unicycle-free robot of radius 1 at (5, 5), 1-unit cells
// (a step is 1): lethal below clearance 1 - 0.7072. Thin walls 0.1 from (4, 5) (below
// it, along y = 4.9 for x <= 4) and from (5, 6) (right of it, along y = 6 for
// x >= 5.1): both cells lethal, (4, 6) and (5, 5) clear (1.1 and 1.005 away). The gap
// between the walls' ends is sqrt(1.1^2 + 1.1^2) = 1.56 < 2 r: the goal side (4, 6) has
// a way round, the robot's side none, and only the diagonal (5, 5) -> (4, 6) would
// cross.
TEST(LocalMap, TheWayDownTakesNoDiagonalBetweenTwoLethalCells) {
  StaticMap m;
  m.polygons.push_back({{{0, 4.85}, {4, 4.85}, {4, 4.9}, {0, 4.9}}});
  m.polygons.push_back({{{5.1, 6}, {10, 6}, {10, 6.05}, {5.1, 6.05}}});
  PlanningProblem pr;
  pr.robot = {5.0, 5.0};
  pr.robot_radius = 1.0;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.sensor_range = 3.0;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.goal.position = {2.0, 8.0};
  pr.statics = &m;
  StaticField f;
  ASSERT_TRUE(updateStaticField(f, pr, {0.05, 2.0}));
  ASSERT_TRUE(std::isfinite(f.toGoal({4.0, 6.0})));
  ASSERT_FALSE(std::isfinite(f.toGoal({5.0, 5.0})));
  LocalMap map;
  map.build(pr, CostMapParams{}, &f);
  ASSERT_EQ(map.resolution(), 1.0);
  const Cell c = map.centre();
  EXPECT_TRUE(map.staticLethal({c.x - 1, c.y}));
  EXPECT_TRUE(map.staticLethal({c.x, c.y + 1}));
  EXPECT_FALSE(map.staticLethal({c.x - 1, c.y + 1}));
  std::vector<Cell> path;
  EXPECT_FALSE(map.descentPath(path));
  EXPECT_EQ(path, (std::vector<Cell>{c}));  // no neighbour lower but across the corner
}

}  // namespace
}  // namespace gaplan
