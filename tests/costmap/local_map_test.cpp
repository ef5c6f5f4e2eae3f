#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {
namespace {

// The paper setup: robot at (5.5, 50), goal (94.5, 50), one-unit steps, range 15.
PlanningProblem paperProblem(std::span<const ObservedObstacle> obs = {}) {
  PlanningProblem pr;
  pr.robot = {5.5, 50};
  pr.goal.position = {94.5, 50};
  pr.bounds = {{0, 0}, {100, 100}};
  pr.obstacles = obs;
  return pr;
}

CostMapParams paperMap() {
  CostMapParams p;
  p.fitness = Fitness::kPaper;
  p.gauss_height = 5.0;
  p.gauss_sigma = 1.0;
  p.gauss_lookahead = 2.0;
  p.inflation = 0.2;
  return p;
}

// The same map with space-time layers (10), no Gaussian and no growth of the discs.
CostMapParams spaceTimeMap() {
  CostMapParams p = paperMap();
  p.fitness = Fitness::kSpaceTime;
  p.gauss_height = 0.0;
  p.prediction_growth = 0.0;
  p.layers = 10;
  return p;
}

TEST(DiscGrowth, AVelocityNotKnownGrowsToItsReachableDisc) {
  // A track whose velocity sigma (2 units/s) is over twice its estimate may walk anywhere
  // it can reach: within reach_time (0.35 s), 2 x ahead units, in cells of 0.1. Past it
  // the growth stays at 2 x 0.35. With the speed at or above half the sigma, or
  // reach_time 0, it is the sigmas' growth under the cap (2 sigmas of 0.2 units at 0.1 s
  // is 4 cells, capped at 1).
  CostMapParams p;
  p.uncertainty_sigmas = 2.0;
  p.uncertainty_cap = 1.0;
  p.reach_time = 0.35;
  AxisCovariance c;
  c.vv = 4.0;
  EXPECT_DOUBLE_EQ(discGrowth(p, c, 0.0, 0.1, 0.0, 0.1), 2.0);
  EXPECT_NEAR(discGrowth(p, c, 0.9, 0.5, 0.0, 0.1), 7.0, 1e-12);
  EXPECT_DOUBLE_EQ(discGrowth(p, c, 1.0, 0.1, 0.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(discGrowth(p, c, 2.5, 0.1, 0.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(discGrowth(p, c, 0.0, 0.1, 3.0, 0.1), 3.0);  // the fixed rate, when more
  p.reach_time = 0.0;
  EXPECT_DOUBLE_EQ(discGrowth(p, c, 0.0, 0.1, 0.0, 0.1), 1.0);
}

TEST(LocalMap, SizeCoversTheSensorRangeAndCentreIsTheRobot) {
  LocalMap m;
  m.build(paperProblem(), paperMap());
  EXPECT_EQ(m.size(), 31);  // 2 * ceil(15 / 1) + 1
  EXPECT_EQ(m.centre(), (Cell{15, 15}));
  EXPECT_EQ(m.toWorld(m.centre()), (Vec2{5.5, 50}));
  EXPECT_EQ(m.layers(), 1);
}

// Issue 14: resolution 1e-9 made sensor_range / resolution overflow int (a negative
// size, then a negative-size copy). The map is capped at 1001 cells instead, and
// every layer window stays inside it.
TEST(LocalMap, ATinyResolutionIsCappedNotOverflowed) {
  LocalMap m;
  CostMapParams p;
  p.resolution = 1e-9;
  const ObservedObstacle o{1, {5.6, 50}, {0.5, 0}, 1.0};
  m.build(paperProblem({&o, 1}), p);
  EXPECT_EQ(m.size(), 1001);
  for (int l = 0; l < m.layers(); ++l) EXPECT_LE(m.layerWindow(l), 500);
  EXPECT_GE(m.cost(0, m.centre()), p.obstacle_cost);  // the robot's cell lies in the disc
  // The goal is 1e11 cells away: its cell must not wrap into the map.
  EXPECT_FALSE(m.goalCell().has_value());
}

TEST(LocalMap, BorderPenaltyIsTheEndCellsDistanceToTheGoal) {
  LocalMap m;
  m.build(paperProblem(), paperMap());
  // Cell (30, 15) is at (20.5, 50): 74 from the goal.
  EXPECT_FLOAT_EQ(m.endCost({30, 15}), 74.0f);
  // Cell (30, 0) is at (20.5, 35): hypot(74, 15).
  EXPECT_FLOAT_EQ(m.endCost({30, 0}), static_cast<float>(std::hypot(74.0, 15.0)));
  EXPECT_EQ(m.bestEnd(), (Cell{30, 15}));
  EXPECT_FALSE(m.goalCell());
}

TEST(LocalMap, CellsOutsideTheWorldCostAsWalls) {
  LocalMap m;
  m.build(paperProblem(), paperMap());
  // x index 9 is at world x = -0.5 (outside); index 10 at 0.5 (inside).
  EXPECT_FLOAT_EQ(m.cost(0, {9, 15}), 1000.0f);
  EXPECT_FLOAT_EQ(m.cost(0, {10, 15}), 0.0f);
}

TEST(LocalMap, ObstacleTermsHandWorked) {
  // A still disc of radius 1.26 three cells ahead: grown radius 1.26 + 0.2 = 1.46.
  const ObservedObstacle o{1, {8.5, 50}, {0, 0}, 1.26};
  LocalMap m;
  m.build(paperProblem({&o, 1}), paperMap());
  const Cell c{18, 15};
  EXPECT_FLOAT_EQ(m.cost(0, c), 1005.0f);         // inside: Obstacles + the Gaussian's peak
  EXPECT_FLOAT_EQ(m.cost(0, {19, 16}), 1005.0f);  // sqrt 2 = 1.414 < 1.46
  // Two cells away: 0.54 beyond the edge, behind (a still disc points along +x):
  // 5 exp(-0.54^2 / 2) = 4.3212...
  EXPECT_NEAR(m.cost(0, {16, 15}), 5.0 * std::exp(-0.54 * 0.54 / 2.0), 1e-5);
  EXPECT_FLOAT_EQ(m.cost(0, {4, 15}), 1000.0f);  // a wall, untouched by the far disc
  EXPECT_FLOAT_EQ(m.cost(0, {15, 0}), 0.0f);     // beyond 3 sigma
}

TEST(LocalMap, GaussianIsStretchedAlongTheVelocity) {
  // Moving +x at 0.5 cells per step: sigma ahead = 1 + 2 x 0.5 = 2, behind 1.
  const ObservedObstacle o{1, {5.5 + 6, 50}, {0.5, 0}, 1.0};
  LocalMap m;
  m.build(paperProblem({&o, 1}), paperMap());
  const double rho = 3.0 - 1.2;  // three cells from the centre, minus the grown radius
  EXPECT_NEAR(m.cost(0, {24, 15}), 5.0 * std::exp(-rho * rho / (2 * 4.0)), 1e-5);  // ahead
  EXPECT_NEAR(m.cost(0, {18, 15}), 5.0 * std::exp(-rho * rho / 2.0), 1e-5);        // behind
  EXPECT_NEAR(m.cost(0, {21, 18}), 5.0 * std::exp(-rho * rho / 2.0), 1e-5);        // beside
}

TEST(LocalMap, SpaceTimeLayersMoveThePredictedDisc) {
  // Ten cells ahead, coming at one cell per step.
  const ObservedObstacle o{1, {15.5, 50}, {-1.0, 0}, 0.5};
  CostMapParams p = spaceTimeMap();
  LocalMap m;
  m.build(paperProblem({&o, 1}), p);
  EXPECT_EQ(m.layers(), 10);
  EXPECT_FLOAT_EQ(m.cost(0, {25, 15}), 1000.0f);  // now at offset 10
  EXPECT_FLOAT_EQ(m.cost(4, {21, 15}), 1000.0f);  // at step 4 at offset 6
  EXPECT_FLOAT_EQ(m.cost(4, {20, 15}), 0.0f);     // 1 > 0.5 + 0.2 from it
  // Layer l is filled only where a path can be by then: l + 2 cells around the centre;
  // the first and the last layer whole.
  EXPECT_EQ(m.layerWindow(4), 6);
  EXPECT_EQ(m.layerWindow(0), 15);
  EXPECT_EQ(m.layerWindow(9), 15);
  // Past the horizon (the last layer) only walls count, unless beyond_horizon.
  EXPECT_FLOAT_EQ(m.cost(9, {16, 15}), 0.0f);    // the disc is at offset 1 at step 9
  EXPECT_FLOAT_EQ(m.cost(9, {4, 15}), 1000.0f);  // a wall, 11 cells out
  p.beyond_horizon = true;
  m.build(paperProblem({&o, 1}), p);
  EXPECT_FLOAT_EQ(m.cost(9, {16, 15}), 1000.0f);
  EXPECT_FLOAT_EQ(m.cost(9, {4, 15}), 1000.0f);
  EXPECT_EQ(m.layerAt(0.4), 0);
  EXPECT_EQ(m.layerAt(2.6), 3);
  EXPECT_EQ(m.layerAt(40.0), 9);
}

TEST(LocalMap, APredictedDiscBouncesOffTheStaticGeometry) {
  // A disc of radius 0.5 two cells ahead, going +x at a cell a step towards a wall
  // whose face is x = 10: its disc touches at x = 9.5 at t = 2 and comes back, at 7.5
  // again at t = 4 (straight on it would be inside the wall, at 11.5).
  const ObservedObstacle o{1, {7.5, 50}, {1.0, 0}, 0.5};
  StaticMap wall;
  wall.polygons.push_back({{{10, 40}, {11, 40}, {11, 60}, {10, 60}}});
  PlanningProblem pr = paperProblem({&o, 1});
  pr.statics = &wall;
  CostMapParams p = spaceTimeMap();
  p.inflation = 0.0;
  LocalMap m;
  m.build(pr, p);  // no field: the wall itself costs nothing here, only the disc
  Vec2 v;
  const Vec2 at = m.predictedAt(0, o.position, o.velocity, 4.0, &v);
  EXPECT_NEAR(at.x, 7.5, 1e-6);
  EXPECT_NEAR(at.y, 50.0, 1e-12);
  EXPECT_NEAR(v.x, -1.0, 1e-6);
  EXPECT_NEAR(m.predictedAt(0, o.position, o.velocity, 1.0).x, 8.5, 1e-12);  // before it
  // The map's layer 4 has the disc back at offset 2 (cell 17), not at offset 6.
  EXPECT_FLOAT_EQ(m.cost(4, {17, 15}), 1000.0f);
  EXPECT_FLOAT_EQ(m.cost(4, {21, 15}), 0.0f);
  // Asked not to, the map predicts it straight on.
  p.bounce_prediction = false;
  m.build(pr, p);
  EXPECT_NEAR(m.predictedAt(0, o.position, o.velocity, 4.0).x, 11.5, 1e-12);
  EXPECT_FLOAT_EQ(m.cost(4, {21, 15}), 1000.0f);
  EXPECT_FLOAT_EQ(m.cost(4, {17, 15}), 0.0f);
}

TEST(LocalMap, DestinationsAreTheBorderClippedToTheWorldWithoutTheGoalsPosition) {
  LocalMap m;
  m.build(paperProblem(), paperMap());
  // Goal known: the paper's border, the map's own.
  EXPECT_EQ(m.clipLow(), (Cell{0, 0}));
  EXPECT_TRUE(m.isBorder({0, 15}));
  EXPECT_EQ(m.borderCount(), 4 * 30);
  PlanningProblem pr = paperProblem();
  pr.goal.knowledge = GoalKnowledge::kBearing;
  pr.goal.bearing = {1, 0};
  m.build(pr, paperMap());
  // x index 10 is the first cell inside the world (world x 0.5): the border starts there.
  EXPECT_EQ(m.clipLow(), (Cell{10, 0}));
  EXPECT_EQ(m.clipHigh(), (Cell{30, 30}));
  EXPECT_TRUE(m.isBorder({10, 15}));
  EXPECT_FALSE(m.isBorder({0, 15}));  // the map's own border, outside the world
  EXPECT_TRUE(m.isBorder({20, 0}));
  EXPECT_FALSE(m.isBorder({20, 15}));
  ASSERT_EQ(m.borderCount(), 2 * (20 + 30));
  std::set<std::pair<int, int>> seen;
  for (int k = 0; k < m.borderCount(); ++k) {
    const Cell c = m.borderCell(k);
    EXPECT_TRUE(m.isBorder(c)) << k;
    EXPECT_TRUE(seen.insert({c.x, c.y}).second) << "twice: " << k;
  }
}

TEST(LocalMap, BearingOnlyDestinationsNearACornerAreInsideTheWorld) {
  // The map's border past the corner is all wall: the destinations must be the
  // border of the part inside the world, or the robot wanders along the walls.
  PlanningProblem pr;
  pr.robot = {97.5, 97.0};
  pr.bounds = {{0, 0}, {100, 100}};
  pr.sensor_range = 3.0;
  pr.goal.knowledge = GoalKnowledge::kBearing;
  pr.goal.bearing = Vec2{2.5, 3.0} / std::hypot(2.5, 3.0);
  LocalMap m;
  m.build(pr, paperMap());
  EXPECT_EQ(m.clipHigh(), (Cell{5, 6}));  // world x <= 100 is cell 5 (x = 99.5), y cell 6 (y = 100)
  EXPECT_TRUE(m.isBorder(m.bestEnd()));
  EXPECT_LT(m.cost(0, m.bestEnd()), 1000.0f);  // not a wall
}

// build() fills walls, Path(p) and end costs row by row (rows copied, end costs only
// where stored): every cell must equal the formula written per cell, bit for bit, for
// each goal model, near corners (walls on two sides) and with the goal on the map.
TEST(LocalMap, WallsPathAndEndCostsEqualThePerCellFormula) {
  for (int trial = 0; trial < 24; ++trial) {
    PlanningProblem pr;
    const Vec2 robots[] = {{2.3, 97.1}, {50.0, 50.0}, {99.2, 0.6}};
    pr.robot = robots[trial % 3];
    pr.robot_radius = 0.35;
    pr.bounds = {{0, 0}, {100, 100}};
    pr.sensor_range = 6.0 + trial % 2;
    pr.goal.position = trial % 6 < 3 ? Vec2{94.5, 50} : pr.robot + Vec2{1.7, -2.2};
    pr.goal.bearing = Vec2{0.6, -0.8};
    const GoalKnowledge kinds[] = {GoalKnowledge::kPosition, GoalKnowledge::kPosition,
                                   GoalKnowledge::kBearing, GoalKnowledge::kNone};
    pr.goal.knowledge = kinds[(trial / 6) % 4];
    CostMapParams p;
    p.resolution = 0.5;
    p.path_weight = (trial / 6) % 4 == 1 ? 0.3 : 0.0;
    p.border_weight = 1.7;
    LocalMap m;
    m.build(pr, p);
    const Vec2 origin = m.toWorld({0, 0});
    const int s = m.size(), half = s / 2;
    const bool knows = pr.goal.knowledge == GoalKnowledge::kPosition;
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) {
        const Vec2 w = m.toWorld({x, y});
        ASSERT_EQ(w.x, origin.x + x * 0.5);
        ASSERT_EQ(w.y, origin.y + y * 0.5);
        const double r = pr.robot_radius;
        const bool out = w.x < 0 + r || w.x > 100 - r || w.y < 0 + r || w.y > 100 - r;
        float c = out ? static_cast<float>(p.obstacle_cost) : 0.0f;
        if (knows && p.path_weight > 0)
          c += static_cast<float>(p.path_weight * distance(w, pr.goal.position) / 0.5);
        EXPECT_EQ(m.cost(m.layers() - 1, {x, y}), c) << trial << " " << x << " " << y;
        float e = 0.0f;
        if (knows) {
          e = static_cast<float>(p.border_weight * distance(w, pr.goal.position) / 0.5);
          if (m.goalCell() && *m.goalCell() == Cell{x, y}) e = 0.0f;
        } else if (pr.goal.knowledge == GoalKnowledge::kBearing) {
          const double ahead = 2.0 * half;
          const Vec2 d{double(x - half), double(y - half)};
          e = static_cast<float>(p.border_weight *
                                 (half - ahead + distance(d, pr.goal.bearing * ahead)));
        }
        EXPECT_EQ(m.endCost({x, y}), e) << trial << " " << x << " " << y;
      }
  }
}

TEST(LocalMap, LayerAtRoundsTheArcInStepsHalvesAway) {
  PlanningProblem pr = paperProblem();
  CostMapParams p;
  p.resolution = 0.75;  // 0.75 steps a cell: many arcs land on a half step
  LocalMap m;
  m.build(pr, p);
  const double spc = m.resolution() / pr.step();
  std::vector<double> arcs{-1.0, -0.5, -0.0, 0.0, 1e12, INFINITY, -INFINITY, NAN};
  for (int k = 0; k < 400; ++k) {
    const double a = k / 3.0;
    arcs.insert(arcs.end(),
                {a, (k + 0.5) / spc, std::nextafter((k + 0.5) / spc, 0.0), k * 1.4142135623730951});
  }
  for (const double a : arcs) {
    const int want = clampToInt(roundHalfAway(a * spc), 0, m.layers() - 1);
    EXPECT_EQ(m.layerAt(a), want) << a;
  }
}

TEST(LocalMap, PathCostHandWorked) {
  LocalMap m;
  m.build(paperProblem(), paperMap());
  // Three straight cells and one diagonal on an empty map: 3 + sqrt 2 of travel, then
  // the end cell (19, 16) at (9.5, 51): hypot(85, 1) from the goal.
  const std::vector<Cell> path{{15, 15}, {16, 15}, {17, 15}, {18, 15}, {19, 16}};
  EXPECT_NEAR(m.pathCost(path), 3.0 + std::sqrt(2.0) + std::hypot(85.0, 1.0), 1e-4);
  // Waiting two steps first costs two more steps.
  EXPECT_NEAR(m.pathCost(path, 2), 5.0 + std::sqrt(2.0) + std::hypot(85.0, 1.0), 1e-4);
}

TEST(LocalMap, APathThatReachesTheGoalStopsThere) {
  PlanningProblem pr = paperProblem();
  pr.robot = {90.5, 50};
  LocalMap m;
  m.build(pr, paperMap());
  ASSERT_TRUE(m.goalCell());
  EXPECT_EQ(*m.goalCell(), (Cell{19, 15}));
  EXPECT_FLOAT_EQ(m.endCost(*m.goalCell()), 0.0f);
  std::vector<Cell> path{{15, 15}};
  for (int x = 16; x <= 30; ++x) path.push_back({x, 15});
  EXPECT_NEAR(m.pathCost(path), 4.0, 1e-9);  // the cells after the goal do not count
  EXPECT_EQ(m.effectiveLength(path), 5u);
}

}  // namespace
}  // namespace gaplan

namespace gaplan {
namespace {

TEST(LocalMap, StaticPointsAreLethalWithinTheRobotsRadius) {
  // One-unit cells centred on the robot at (5.5, 50); robot radius 1.2, inflation 0.1
  // cells: cells whose centre lies within 1.3 of a point are lethal, in every layer.
  const std::vector<Vec2> points{{10.5, 50.0}};
  PlanningProblem pr = paperProblem();
  pr.robot_radius = 1.2;
  pr.static_points = points;
  CostMapParams p;  // space-time: several layers
  LocalMap m;
  m.build(pr, p);
  const Cell c = m.toCell(points[0]);
  ASSERT_EQ(c, (Cell{20, 15}));
  EXPECT_TRUE(m.staticLethal(c));
  EXPECT_TRUE(m.staticLethal({21, 15}));   // 1.0 away
  EXPECT_TRUE(m.staticLethal({20, 16}));   // 1.0 away
  EXPECT_FALSE(m.staticLethal({21, 16}));  // 1.41 away
  EXPECT_FALSE(m.staticLethal({22, 15}));  // 2.0 away
  ASSERT_GT(m.layers(), 1);
  for (const int l : {0, m.layers() - 1})
    EXPECT_GE(m.cost(l, c), static_cast<float>(p.obstacle_cost)) << l;
  // A point reads the cell it falls in: lethal within a static point's cells, as the
  // cell elsewhere (no field: no static geometry to measure exactly).
  EXPECT_EQ(m.staticCostAt({10.7, 50.2}), p.obstacle_cost);
  const Cell free{23, 15};
  EXPECT_NEAR(m.staticCostAt(m.toWorld(free)), m.baseCost(free), 1e-4);
  // Without the points nothing is lethal there.
  pr.static_points = {};
  m.build(pr, p);
  EXPECT_FALSE(m.staticLethal(c));
}

}  // namespace
}  // namespace gaplan
