// The static suites: the cellular automaton on hand-worked fields, the shortest
// path against closed forms, and the generated worlds' promises (a path exists,
// obstacles start in free space, the same seed gives the same world).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gaplan/io/map_io.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/suite/clutter.hpp"
#include "gaplan/suite/moving_discs.hpp"
#include "gaplan/suite/rooms.hpp"
#include "gaplan/suite/shortest_path.hpp"

namespace gaplan {
namespace {

TEST(ClutterField, SmoothingClearsLonelyCellsAndFillsCrowdedOnes) {
  // 5 x 3, row 0 first. The centre cell has no filled neighbour: cleared (< 2).
  std::vector<std::uint8_t> a = {1, 0, 0, 0, 1,  //
                                 1, 0, 1, 0, 1,  //
                                 1, 0, 0, 0, 1};
  clutterSmooth(a, 5, 3);
  EXPECT_EQ(a, (std::vector<std::uint8_t>{1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1}));
  // (2, 1) has 5 filled neighbours: filled. (3, 1) has (2, 0), (2, 2) and the wall
  // column's three: 5 too, counted before (2, 1) fills (all cells at once): filled.
  // (3, 0) has 3 ((2, 0), (4, 0), (4, 1); beyond the open end is empty): unchanged.
  std::vector<std::uint8_t> b = {1, 1, 1, 0, 1,  //
                                 1, 1, 0, 0, 1,  //
                                 1, 1, 1, 0, 1};
  clutterSmooth(b, 5, 3);
  EXPECT_EQ(b, (std::vector<std::uint8_t>{1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 1}));
}

TEST(ClutterField, FillZeroLeavesTheSideWallsOnly) {
  Rng rng(3);
  const auto f = clutterField(6, 4, 0.0, 3, rng);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x)
      EXPECT_EQ(f[y * 6 + x], (x == 0 || x == 5) ? 1 : 0) << x << "," << y;
}

World box(double w, double h) {
  World world;
  world.bounds = {{0, 0}, {w, h}};
  return world;
}

TEST(ShortestPath, OpenWorldIsTheStraightLine) {
  const World w = box(10, 10);
  const ShortestPath p = shortestPath(w, {1, 1}, {9, 5}, 0.2);
  ASSERT_TRUE(p.found);
  EXPECT_DOUBLE_EQ(p.length, std::hypot(8.0, 4.0));
}

TEST(ShortestPath, AroundAWallCorner) {
  // A wall [0, 8] x [4, 5]; a point robot from (2, 2) to (2, 8) goes round the
  // corners (8, 4) and (8, 5): sqrt(6^2 + 2^2) + 1 + sqrt(6^2 + 3^2) = 14.0328.
  World w = box(10, 10);
  auto m = std::make_shared<StaticMap>();
  m->polygons.push_back({{{0, 4}, {8, 4}, {8, 5}, {0, 5}}});
  w.statics = m;
  const double exact = std::sqrt(40.0) + 1.0 + std::sqrt(45.0);
  const ShortestPath p = shortestPath(w, {2, 2}, {2, 8}, 0.0);
  ASSERT_TRUE(p.found);
  EXPECT_GE(p.length, exact - 1e-9);          // a real path is never shorter
  EXPECT_LE(p.length, exact * 1.01);          // and the pulled one is close
  EXPECT_GE(p.grid_length, p.length - 1e-9);  // pulling only shortens
  for (std::size_t k = 1; k < p.points.size(); ++k)
    EXPECT_GE(m->segmentDistance(p.points[k - 1], p.points[k], 1.0), 0.0);
  // A disc of radius 0.3 keeps 0.3 from the corners: longer, but by less than the
  // quarter circles' worth (pi x 0.3) plus the cell.
  const ShortestPath q = shortestPath(w, {2, 2}, {2, 8}, 0.3);
  ASSERT_TRUE(q.found);
  EXPECT_GT(q.length, p.length);
  EXPECT_LT(q.length, exact + std::acos(-1.0) * 0.3 + 0.1);
  for (std::size_t k = 1; k < q.points.size(); ++k)
    EXPECT_GE(m->segmentDistance(q.points[k - 1], q.points[k], 1.0), 0.3);
}

TEST(ShortestPath, NoWayThroughAClosedWall) {
  World w = box(10, 10);
  auto m = std::make_shared<StaticMap>();
  m->polygons.push_back({{{0, 4}, {10, 4}, {10, 5}, {0, 5}}});
  w.statics = m;
  EXPECT_FALSE(shortestPath(w, {2, 2}, {2, 8}, 0.1).found);
  // A gap of 0.5 lets a disc of radius 0.2 through, not one of radius 0.3.
  m->polygons[0].vertices = {{0, 4}, {5, 4}, {5, 5}, {0, 5}};
  m->polygons.push_back({{{5.5, 4}, {10, 4}, {10, 5}, {5.5, 5}}});
  EXPECT_TRUE(shortestPath(w, {2, 2}, {2, 8}, 0.2).found);
  EXPECT_FALSE(shortestPath(w, {2, 2}, {2, 8}, 0.3).found);
}

TEST(ShortestPath, StepsAlong) {
  EXPECT_EQ(stepsAlong(10.0, 0.1, 0.05), 100);  // ceil(9.95 / 0.1)
  EXPECT_EQ(stepsAlong(10.0, 0.1, 0.0), 100);
  EXPECT_EQ(stepsAlong(10.01, 0.1, 0.0), 101);
  EXPECT_EQ(stepsAlong(0.04, 0.1, 0.05), 0);
}

TEST(ClutterSuite, WorldsHaveAPathAndRepeat) {
  for (int level = 0; level < 4; ++level)
    for (int run = 0; run < 6; ++run) {
      const Scenario s = clutterScenario(level, 7, run);
      EXPECT_EQ(validateScenario(s), "") << s.name;
      ASSERT_TRUE(s.world.hasStatics());
      const OccupancyGrid& g = s.world.statics->grid;
      EXPECT_EQ(g.width, 30);
      EXPECT_EQ(g.height, 74);
      // Only the field's rows hold clutter, and its side columns are walls.
      for (int y = 0; y < g.height; ++y) {
        const bool field = y >= ClutterLayout::kFieldRow &&
                           y < ClutterLayout::kFieldRow + ClutterLayout::kFieldRows;
        for (int x = 0; x < g.width && !field; ++x) EXPECT_FALSE(g.at(x, y));
        if (field) {
          EXPECT_TRUE(g.at(0, y) && g.at(29, y)) << s.name << " row " << y;
        }
      }
      const ShortestPath p = shortestPath(s.world, s.robot.start, s.robot.goal, s.robot.radius);
      EXPECT_TRUE(p.found) << s.name;
      EXPECT_GE(p.length, 10.0 - 1e-9);
      EXPECT_EQ(clutterScenario(level, 7, run).world.statics->grid.occupied, g.occupied);
    }
  EXPECT_NE(clutterScenario(2, 7, 0).world.statics->grid.occupied,
            clutterScenario(2, 7, 3).world.statics->grid.occupied);
  EXPECT_NE(clutterScenario(2, 7, 0).world.statics->grid.occupied,
            clutterScenario(2, 8, 0).world.statics->grid.occupied);
}

TEST(ClutterSuite, MoreFillMoreClutter) {
  // Averaged over 12 runs, the field's share of occupied cells grows with the row.
  double prev = 0;
  for (int level = 0; level < 4; ++level) {
    double sum = 0;
    for (int run = 0; run < 12; ++run) {
      const Scenario s = clutterScenario(level, 1, run);
      for (const auto c : s.world.statics->grid.occupied) sum += c;
    }
    EXPECT_GT(sum, prev) << level;
    prev = sum;
  }
}

void expectFreeStarts(const Scenario& s, double clearance) {
  for (const auto& o : s.obstacles) {
    EXPECT_GE(s.world.statics->distance(o.position, o.radius + 1), o.radius + clearance)
        << s.name << " " << o.id;
    EXPECT_GE(distance(o.position, s.robot.start), 1.5 + o.radius + s.robot.radius);
    EXPECT_GE(distance(o.position, s.robot.goal), 1.5 + o.radius + s.robot.radius);
    EXPECT_TRUE(s.world.bounds.contains(o.position));
  }
}

TEST(ClutterSuite, DynamicDiscsStartInFreeSpaceAndCross) {
  for (int run = 0; run < 8; ++run) {
    const Scenario s = clutterScenario(3, 1, run, kClutterDynamicDiscs);
    ASSERT_EQ(s.obstacles.size(), static_cast<std::size_t>(kClutterDynamicDiscs));
    expectFreeStarts(s, 0.05);
    for (const auto& o : s.obstacles) {
      // Within 30 degrees of the x axis: |vy| <= tan(30) |vx|.
      EXPECT_LE(std::abs(o.velocity.y),
                std::tan(std::acos(-1.0) / 6) * std::abs(o.velocity.x) + 1e-12);
      EXPECT_GE(norm(o.velocity), 0.3);
      EXPECT_LT(norm(o.velocity), 0.8);
    }
    // The static field is the clutter suite's.
    EXPECT_EQ(s.world.statics->grid.occupied,
              clutterScenario(3, 1, run).world.statics->grid.occupied);
  }
}

TEST(RoomsSuite, TheDrawnPlanHasItsDeadEndAndEveryRoomIsReachable) {
  const LoadedMap m = loadRosMap(std::string(GAPLAN_SOURCE_DIR) + "/data/maps/rooms.yaml");
  ASSERT_TRUE(m.grid) << m.error;
  auto map = std::make_shared<StaticMap>();
  map->grid = *m.grid;
  for (int run = 0; run < 6; ++run) {
    const Scenario s = roomsScenario(map, "rooms.yaml", 12, 1, run);
    EXPECT_EQ(validateScenario(s), "") << s.name;
    expectFreeStarts(s, 0.05);
    const ShortestPath p = shortestPath(s.world, s.robot.start, s.robot.goal, s.robot.radius);
    ASSERT_TRUE(p.found) << s.name;
    EXPECT_GT(p.length, distance(s.robot.start, s.robot.goal));
    // The U's back wall (x = 6 to 6.15, y = 4.5 to 7.5) faces the start: the line
    // east from the start runs into it.
    EXPECT_LT(map->segmentDistance(s.robot.start, s.robot.start + Vec2{6.0, 0.0}, 1.0),
              s.robot.radius);
  }
}

}  // namespace
}  // namespace gaplan
