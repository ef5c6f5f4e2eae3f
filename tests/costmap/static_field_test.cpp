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

}  // namespace
}  // namespace gaplan
