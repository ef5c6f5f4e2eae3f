// Static geometry in the simulator (issue 15): contacts with walls and the world's
// boundary, swept over the step, as episodes per structure; and planners that find
// the way round a dead end.
#include <gtest/gtest.h>

#include <memory>

#include "gaplan/baselines/straight.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan {
namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

Scenario corridor(std::vector<Polygon> polys) {
  Scenario s;
  s.name = "static";
  s.world.bounds = {{0, 0}, {20, 10}};
  s.time_step = 1.0;
  s.max_steps = 60;
  s.robot.start = {2, 5};
  s.robot.goal = {18, 5};
  s.robot.radius = 0.5;
  s.robot.sensor_range = 6.0;
  auto m = std::make_shared<StaticMap>();
  m->polygons = std::move(polys);
  s.world.statics = m;
  return s;
}

TEST(StaticContacts, DrivingThroughAWallIsOneEpisodeOfFourSteps) {
  // The wall x in [9, 11]: the disc (radius 0.5) first overlaps it in the step 8 -> 9
  // (its edge reaches 9.5), is inside through x = 11 and clear at 12 (gap 1).
  const Scenario s = corridor({box(9, 0, 11, 10)});
  StraightPlanner straight;
  const RunResult r = simulate(s, straight);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 16);
  EXPECT_EQ(r.collisions_static, 1);
  EXPECT_EQ(r.collisions_moving, 0);
  EXPECT_EQ(r.collisions, 1);
  EXPECT_EQ(r.collision_steps, 4);  // 8->9, 9->10, 10->11, 11->12
}

TEST(StaticContacts, AGrazeBetweenStepEndsCountsAndTwoWallsAreTwoEpisodes) {
  // Each wall's end pokes into the swept disc only between step ends: the centre
  // (y = 5) passes 0.4 from the walls' ends at y = 5.4 and 4.6 (< radius 0.5) for x in
  // (6.1, 6.9) and (13.1, 13.9); at the step ends (x = 6, 7, 13, 14) the gap is
  // sqrt(0.4^2 + 0.4^2) - 0.5 > 0.
  const Scenario s = corridor({box(6.4, 5.4, 6.6, 10), box(13.4, 0, 13.6, 4.6)});
  StraightPlanner straight;
  const RunResult r = simulate(s, straight);
  EXPECT_EQ(r.collisions_static, 2);
  EXPECT_EQ(r.collision_steps, 2);
}

TEST(StaticContacts, TheDiscStaysInTheWorldAndTouchingTheBoundaryIsAContact) {
  // Along the bottom wall: the centre at y = 0.5, the disc touches y = 0 every step.
  Scenario s = corridor({});
  s.robot.start = {2, 0.5};
  s.robot.goal = {18, 0.5};
  StraightPlanner straight;
  const RunResult r = simulate(s, straight);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.collisions_static, 1);  // one episode: it never leaves the wall
  EXPECT_EQ(r.collision_steps, 16);
  // A goal beyond the inner bounds is never reached: the centre stops 0.5 from the wall.
  s.robot.goal = {19.9, 0.5};
  s.robot.goal_tolerance = 0.1;
  s.max_steps = 30;
  const RunResult far = simulate(s, straight);
  EXPECT_FALSE(far.reached);
  EXPECT_DOUBLE_EQ(far.final_position.x, 19.5);
  EXPECT_DOUBLE_EQ(far.final_position.y, 0.5);
}

TEST(StaticContacts, ARadiusZeroRobotNeverTouchesTheBoundary) {
  Scenario s = corridor({});
  s.robot.radius = 0;
  s.robot.start = {2, 0};
  s.robot.goal = {18, 0};
  StraightPlanner straight;
  const RunResult r = simulate(s, straight);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.collisions, 0);
}

// A U-shaped dead end facing the start, open towards it: the straight line to the
// goal and the nearest border cell lead into it; the way round goes above or below.
Scenario deadEnd() {
  Scenario s = corridor({box(10, 2, 11, 8), box(6, 7.5, 11, 8), box(6, 2, 11, 2.5)});
  s.world.bounds = {{0, -4}, {20, 14}};
  s.max_steps = 200;
  return s;
}

TEST(StaticPlanning, PlannersFindTheWayRoundADeadEndWithoutContact) {
  const Scenario s = deadEnd();
  for (const char* name : {"ga", "astar", "dwa", "vo", "oracle"}) {
    MadePlanner m = makePlanner(name, {}, s);
    ASSERT_TRUE(m.planner) << m.error;
    const RunResult r = simulate(s, *m.planner);
    EXPECT_TRUE(r.reached) << name << " at " << r.final_position.x << ", " << r.final_position.y;
    EXPECT_EQ(r.collisions, 0) << name << ": " << r.collisions_static << " static, " << r.steps
                               << " steps";
    // The way round: above or below the U, about 23.7 units (hand-measured bound 30).
    EXPECT_LE(r.steps, 30) << name;
  }
}

}  // namespace
}  // namespace gaplan
