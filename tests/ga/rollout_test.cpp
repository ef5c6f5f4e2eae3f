// Driven plans: the plan of a robot that cannot step any way at once is chosen by
// rollouts of its model and limits from its present state, and the command sent is the
// rollout's first control. Each answer here is worked out by hand on an empty world.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/geometry/bezier.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {
namespace {

// An empty 100 x 100 world, robot at (50, 50), 1 unit/s, dt 1 s: S = 31, centre cell
// (15, 15) at (50, 50), goal (80, 50) east. The map has 10 time layers, the last
// without obstacles, so a rollout drives 9 cycles.
PlanningProblem open(RobotModel model, RobotLimits limits) {
  PlanningProblem pr;
  pr.robot = {50, 50};
  pr.bounds = {{0, 0}, {100, 100}};
  pr.goal.position = {80, 50};
  pr.model = model;
  pr.limits = limits;
  return pr;
}

// The path east to the border at (65, 50): its cells and its points a step apart.
std::vector<Cell> eastCells() {
  std::vector<Cell> p{{15, 15}};
  appendLine({15, 15}, {30, 15}, p);
  return p;
}
std::vector<Vec2> eastPoints() {
  std::vector<Vec2> p;
  for (int x = 50; x <= 65; ++x) p.push_back({double(x), 50});
  return p;
}

RobotLimits accel(double a) {
  RobotLimits l;
  l.max_accel = a;
  return l;
}

GaPlanner::Profile full() { return {}; }

TEST(Rollout, AHolonomicRobotFromRestSpeedsUpAtItsAccelerationLimit) {
  // From rest at 0.25 units/s^2: speeds 0.25, 0.5, 0.75, then 1 (the top speed), so
  // after cycle k the robot is at 50.25, 50.75, 51.5, 52.5, ... 57.5 (exact in binary).
  GaPlanner ga;
  ga.initialise(open(RobotModel::kHolonomic, accel(0.25)));
  ASSERT_TRUE(ga.driven());
  ASSERT_EQ(ga.rolloutSteps(), 9);
  std::vector<Vec2> trace;
  VelocityCommand first;
  const double cost = ga.rollout(eastPoints(), eastCells(), 0, full(), &trace, &first);
  const double want_x[] = {50.25, 50.75, 51.5, 52.5, 53.5, 54.5, 55.5, 56.5, 57.5};
  ASSERT_EQ(trace.size(), 9u);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    EXPECT_EQ(trace[k].x, want_x[k]) << k;
    EXPECT_EQ(trace[k].y, 50.0) << k;
  }
  EXPECT_EQ(first.velocity.x, 0.25);
  EXPECT_EQ(first.velocity.y, 0.0);
  // Nine cycles of time (1 each: the map is empty), then the path on from (58, 50) (a
  // tie with (57, 50) goes to the cell further on): half a cell to reach it, 7 cells to
  // the border and the border's 15 cells to the goal. The cells alone cost 15 + 15: the
  // drive is 1.5 cells behind them (0.75 + 0.5 + 0.25).
  EXPECT_DOUBLE_EQ(cost, 9 + 0.5 + 7 + 15);
  EXPECT_DOUBLE_EQ(cost, ga.localMap()->pathCost(eastCells()) + 1.5);
}

TEST(Rollout, AProfileWaitsDrivesAndStopsWhereItSays) {
  // Wait one cycle, then full speed, stopping 2 cycles after setting off: 50, 51, 52,
  // and 52 from then on.
  GaPlanner ga;
  ga.initialise(open(RobotModel::kHolonomic, accel(1e9)));
  std::vector<Vec2> trace;
  ga.rollout(eastPoints(), eastCells(), 1, {1.0, 2, 0.0, false}, &trace);
  const double want_x[] = {50, 51, 52, 52, 52, 52, 52, 52, 52};
  ASSERT_EQ(trace.size(), 9u);
  for (std::size_t k = 0; k < trace.size(); ++k) EXPECT_EQ(trace[k].x, want_x[k]) << k;
  // Half speed after 2 cycles: 51, 52, 52.5, 53, ... 55.5.
  trace.clear();
  ga.rollout(eastPoints(), eastCells(), 0, {1.0, 2, 0.5, false}, &trace);
  EXPECT_EQ(trace[1].x, 52.0);
  EXPECT_EQ(trace[2].x, 52.5);
  EXPECT_EQ(trace[8].x, 55.5);
}

TEST(Rollout, AUnicycleFacingAwayTurnsOnTheSpotFirst) {
  // Heading north, the path east: 90 degrees off, past the tracker's 45 degree rotate
  // angle, so the first control turns on the spot at the turn-rate limit (1 rad/s).
  RobotLimits l;
  l.max_angular_speed = 1.0;
  PlanningProblem pr = open(RobotModel::kUnicycle, l);
  pr.heading = std::numbers::pi / 2;
  GaPlanner ga;
  ga.initialise(pr);
  std::vector<Vec2> trace;
  VelocityCommand first;
  const double turned = ga.rollout(eastPoints(), eastCells(), 0, full(), &trace, &first);
  EXPECT_EQ(first.v, 0.0);
  EXPECT_NEAR(first.w, -1.0, 1e-12);
  EXPECT_EQ(trace[0].x, 50.0);
  EXPECT_EQ(trace[0].y, 50.0);
  // Facing east already, the same path costs at least the lost cycle less.
  pr.heading = 0.0;
  GaPlanner facing;
  facing.initialise(pr);
  EXPECT_LT(facing.rollout(eastPoints(), eastCells(), 0, full()), turned - 1.0);
  // Backing up (half speed) moves west along the heading's opposite.
  trace.clear();
  facing.rollout(eastPoints(), eastCells(), 0, {0.5, -1, 0.0, true}, &trace);
  EXPECT_EQ(trace[0].x, 49.5);
  EXPECT_EQ(trace[0].y, 50.0);
}

TEST(Rollout, ACrossingObstacleMakesFullSpeedLethalAndStoppingCheap) {
  // A disc (radius 0.5) crossing the path northwards at 2 units/s reaches (52, 50) at
  // t = 2, when the full-speed rollout gets there: that cycle's end is inside its disc
  // (obstacle_cost 1000, half of it for the end sample). Standing still it passes 2
  // units ahead: 9 cycles of time and the path's 30 cells as they are.
  PlanningProblem pr = open(RobotModel::kHolonomic, accel(1e9));
  const ObservedObstacle o{1, {52, 46}, {0, 2}, 0.5};
  pr.obstacles = {&o, 1};
  GaPlanner ga;
  ga.initialise(pr);
  EXPECT_GT(ga.rollout(eastPoints(), eastCells(), 0, full()), 500.0);
  EXPECT_DOUBLE_EQ(ga.rollout(eastPoints(), eastCells(), 0, {0.0, -1, 0.0, false}), 9 + 30);
}

TEST(Rollout, ADiscThatBouncesOffAWallIsMetWhereItComesBack) {
  // A disc (radius 0.5) at (53, 51) going north at 1 unit/s under a wall whose face is
  // y = 52.5: it touches at t = 1 and comes back south, through (53, 50) at t = 3, just
  // when the full-speed rollout east is there: that cycle's end is inside (half of
  // obstacle_cost), its middles at t = 2.5 and 3.5 are 0.71 off (outside). Straight on
  // it would be 3 units north by then, and the rollout would pay nothing for it.
  StaticMap wall;
  wall.polygons.push_back({{{40, 52.5}, {70, 52.5}, {70, 53.5}, {40, 53.5}}});
  PlanningProblem pr = open(RobotModel::kHolonomic, accel(1e9));
  pr.statics = &wall;
  GaPlanner bare;
  bare.initialise(pr);
  const double without = bare.rollout(eastPoints(), eastCells(), 0, full());
  const ObservedObstacle o{1, {53, 51}, {0, 1}, 0.5};
  pr.obstacles = {&o, 1};
  GaPlanner ga;
  ga.initialise(pr);
  EXPECT_NEAR(ga.rollout(eastPoints(), eastCells(), 0, full()) - without, 500.0, 1e-9);
  GaParams straight;
  straight.map.bounce_prediction = false;
  GaPlanner on(straight);
  on.initialise(pr);
  EXPECT_DOUBLE_EQ(on.rollout(eastPoints(), eastCells(), 0, full()), without);
}

TEST(Rollout, OnlyTheSampleWithinTheClearanceBandPaysForIt) {
  // A disc (radius 0.5) at rest at (55, 51.55), clearance_cost 400 over 1 unit. At full
  // speed the rollout's samples are at x = 50 + k (k in half-cycles), y = 50; the GA's
  // disc has no inflation and grows by 0.02 a cycle. The end of cycle 5, (55, 50), is
  // 1.55 - 0.5 - 0.1 = 0.95 from it: (1 - 0.95)^2 x 400, half of it for an end sample,
  // is 0.5. Its neighbours (54.5, 50) and (55.5, 50) are 1.039 and 1.019 away (outside).
  PlanningProblem pr = open(RobotModel::kHolonomic, accel(1e9));
  GaParams p;
  p.clearance_cost = 400.0;
  GaPlanner bare(p);
  bare.initialise(pr);
  const double without = bare.rollout(eastPoints(), eastCells(), 0, full());
  const ObservedObstacle o{1, {55, 51.55}, {0, 0}, 0.5};
  pr.obstacles = {&o, 1};
  GaPlanner ga(p);
  ga.initialise(pr);
  EXPECT_NEAR(ga.rollout(eastPoints(), eastCells(), 0, full()) - without, 0.5, 1e-9);
}

TEST(Rollout, AnEscapeArcLeavesAPathThatEveryProfileOfItMeetsADiscOn) {
  // A unicycle at rest at (50, 50) facing east, every path of the population the line
  // east, and a disc (radius 0.5) coming down that line at 2 units/s from (58, 50).
  // Along the line it meets the robot whatever the speed: within 2.7 s at full speed,
  // 4 s standing, 5.3 s backing up at half speed, all within the 9 cycles rolled out.
  // An arc turning 90 degrees over the rollout is about a unit off the line when the
  // disc passes (3 s): it wins, and the command turns.
  PlanningProblem pr = open(RobotModel::kUnicycle, RobotLimits{});
  const ObservedObstacle o{1, {58, 50}, {-2, 0}, 0.5};
  pr.obstacles = {&o, 1};
  for (const int arcs : {0, 8}) {
    GaParams p;
    p.drive_arcs = arcs;
    GaPlanner ga(p);
    ga.initialise(pr);
    for (int i = 0; i < p.population; ++i) ga.setPath(i, eastCells());
    Plan plan;
    ga.chooseDriven(pr, plan);
    ASSERT_TRUE(plan.command.has_value());
    ASSERT_GE(plan.path.size(), 2u);
    if (arcs == 0) {
      EXPECT_EQ(plan.command->w, 0.0);
      EXPECT_EQ(plan.path[1].y, 50.0);
    } else {
      EXPECT_NE(plan.command->w, 0.0);
      EXPECT_GT(std::abs(plan.path[1].y - 50.0), 1e-3);
    }
  }
}

TEST(Rollout, TheWayFromItsEndToThePathPaysForTheWallBetween) {
  // A robot of radius 1 drives north 9 cycles to (50, 59); the path goes east to
  // (58, 50), then north to the border at (58, 65). Its cell nearest the rollout's end
  // is (58, 59), 8 away, and the straight run there crosses the cells at x = 51..57,
  // y = 59. A wall x 53.5-54.5, y 55-62 stands across it: the cell at x = 54 is inside
  // it (lethal, obstacle_cost 1000), those at 53 and 55 are 0.5 off it, within the
  // robot's radius but not for sure in contact (tight, 30 each); 52 and 56 are 1.5 off,
  // free (no inflation, no soft cost). The same wall out of the way (y 80-87) changes
  // nothing else the rollout reads: the difference is 1000 + 2 x 30.
  std::vector<Vec2> north;
  for (int y = 50; y <= 62; ++y) north.push_back({50.0, double(y)});
  std::vector<Cell> cells{{15, 15}};
  appendLine({15, 15}, {23, 15}, cells);
  appendLine({23, 15}, {23, 30}, cells);
  GaParams p;
  p.map.inflation = 0.0;
  p.map.static_cost = 0.0;
  const auto cost = [&](double y0) {
    StaticMap wall;
    wall.polygons.push_back({{{53.5, y0}, {54.5, y0}, {54.5, y0 + 7}, {53.5, y0 + 7}}});
    PlanningProblem pr = open(RobotModel::kHolonomic, accel(1e9));
    pr.robot_radius = 1.0;
    pr.statics = &wall;
    GaPlanner ga(p);
    ga.initialise(pr);
    std::vector<Vec2> trace;
    const double c = ga.rollout(north, cells, 0, full(), &trace);
    EXPECT_EQ(trace.size(), 9u);
    if (!trace.empty()) {
      EXPECT_EQ(trace.back(), (Vec2{50, 59}));
    }
    return c;
  };
  EXPECT_NEAR(cost(55.0) - cost(80.0), 1060.0, 1e-6);
}

TEST(Rollout, ThePlansFirstPointIsWhereItsCommandTakesTheRobot) {
  RobotLimits l;
  l.max_angular_speed = 1.0;
  l.max_accel = 0.5;
  PlanningProblem pr = open(RobotModel::kUnicycle, l);
  pr.heading = 1.0;
  GaParams p;
  p.safety_filter = false;  // the command as chosen
  GaPlanner ga(p, 7);
  Plan out;
  ASSERT_TRUE(ga.plan(pr, out));
  ASSERT_TRUE(out.command.has_value());
  ASSERT_GT(out.path.size(), 2u);
  const RobotPose next =
      poseAfter(RobotModel::kUnicycle, {pr.robot, pr.heading}, *out.command, 1.0);
  EXPECT_NEAR(distance(next.position, out.path[1]), 0.0, 1e-12);
  // Every point at most a step from the last (Plan's contract).
  for (std::size_t k = 1; k < out.path.size(); ++k)
    EXPECT_LE(distance(out.path[k - 1], out.path[k]), pr.step() + 1e-9) << k;
}

TEST(Rollout, HeldInPlaceAmongStaticThingsTheTrackerPlans) {
  // drive_patience 2: the third cycle at rest with nothing moving in reach is the
  // tracker's (driven() false), and the drive is back once the robot moves. A disc in
  // reach keeps the drive however long the robot waits for it.
  GaParams p;
  p.drive_patience = 2;
  GaPlanner ga(p);
  const PlanningProblem rest = open(RobotModel::kUnicycle, {});
  for (int cycle = 1; cycle <= 4; ++cycle) {
    ga.initialise(rest);
    EXPECT_EQ(ga.driven(), cycle <= 2) << cycle;
  }
  PlanningProblem moving = rest;
  moving.velocity.v = 0.5;
  ga.initialise(moving);
  EXPECT_TRUE(ga.driven());
  ga.initialise(rest);
  EXPECT_TRUE(ga.driven());
  // Turning on the spot is not moving.
  PlanningProblem turning = rest;
  turning.velocity.w = 1.0;
  ga.initialise(turning);
  ga.initialise(turning);
  EXPECT_FALSE(ga.driven());

  PlanningProblem waiting = rest;
  const ObservedObstacle o{1, {53, 50}, {0, 0.5}, 0.5};
  waiting.obstacles = {&o, 1};
  GaPlanner patient(p);
  for (int cycle = 1; cycle <= 4; ++cycle) {
    patient.initialise(waiting);
    EXPECT_TRUE(patient.driven()) << cycle;
  }
  p.drive_patience = 0;  // never
  GaPlanner never(p);
  for (int cycle = 1; cycle <= 4; ++cycle) never.initialise(rest);
  EXPECT_TRUE(never.driven());
}

TEST(Rollout, OffForARobotThatStepsAnyWayAtOnceAndWhenAskedSo) {
  GaPlanner ga;
  ga.initialise(open(RobotModel::kHolonomic, {}));
  EXPECT_FALSE(ga.driven());
  GaParams p;
  p.drive = false;
  GaPlanner cells(p);
  cells.initialise(open(RobotModel::kUnicycle, {}));
  EXPECT_FALSE(cells.driven());
}

}  // namespace
}  // namespace gaplan
