#include "gaplan/baselines/oracle.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "gaplan/baselines/straight.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

WorldTruth knowledgeOf(const Scenario& s) {
  return {s.obstacles, s.world, s.robot.goal, s.goalTolerance(), s.max_steps};
}

Obstacle disc(std::int64_t id, Vec2 p, Vec2 v, double r) {
  Obstacle o;
  o.id = id;
  o.position = p;
  o.velocity = v;
  o.radius = r;
  return o;
}

// The smallest gap between the robot's planned motion (linear between cycles) and
// every obstacle's true motion, sampled finely: an independent check of the search.
double bruteMinGap(const Scenario& s, const std::vector<Vec2>& path, int k0) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (int i = 0; i <= 200; ++i) {
      const double f = i / 200.0, t = (k0 + k + f) * s.time_step;
      const Vec2 r = path[k] + (path[k + 1] - path[k]) * f;
      for (const auto& o : s.obstacles)
        best = std::min(best, distance(r, stateAt(o, s.world, t)->p) - o.radius - s.robot.radius);
    }
  }
  return best;
}

// The oracle's run where a disc is in the straight line's way (the straight planner
// touches it: checked), and how many searches the oracle made.
RunResult oracleAround(const Scenario& s, std::size_t& searches) {
  StraightPlanner straight;
  EXPECT_GT(simulate(s, straight).collisions, 0) << "the disc is not in the way";
  OraclePlanner oracle(knowledgeOf(s));
  const RunResult r = simulate(s, oracle);
  searches = oracle.searches();
  return r;
}

TEST(Oracle, EmptyPaperSetupTakes89Steps) {
  Scenario s = table1Scenario(20, 1, 0);
  s.obstacles.clear();
  OraclePlanner oracle(knowledgeOf(s));
  const RunResult r = simulate(s, oracle);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 89);  // (94.5 - 5.5) / 1, within the 0.5 tolerance only at the end
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(oracle.searches(), 1u);  // planned once, then served
}

TEST(Oracle, HeadOnObstacleHasNoContact) {
  Scenario s = table1Scenario(20, 1, 0);
  s.obstacles = {disc(1, {50, 50}, {-0.5, 0}, 1.5)};
  std::size_t searches = 0;
  const RunResult r = oracleAround(s, searches);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.collision_steps, 0);
  EXPECT_GE(r.steps, 89);
  EXPECT_LE(r.steps, 91);  // a sidestep costs at most a couple of steps
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(Oracle, PlanClearsBouncingObstaclesByBruteForce) {
  // A small world where the discs bounce off the walls during the crossing.
  Scenario s;
  s.world.bounds = {{0, 0}, {20, 20}};
  s.time_step = 1.0;
  s.max_steps = 200;
  s.robot.start = {1, 10};
  s.robot.goal = {19, 10};
  s.robot.goal_tolerance = 0.5;
  s.obstacles = {disc(1, {10, 18.5}, {0.1, 0.9}, 1.2), disc(2, {6, 2}, {-0.2, -0.8}, 1.0),
                 disc(3, {15, 10}, {0.7, 0.3}, 1.5), disc(4, {3, 12}, {-0.6, 0.5}, 0.8)};
  OraclePlanner oracle(knowledgeOf(s));
  const RunResult r = simulate(s, oracle);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.collisions, 0);
  ASSERT_GE(oracle.plannedPath().size(), 2u);
  EXPECT_TRUE(oracle.planReachesGoal());
  EXPECT_EQ(oracle.planContacts(), 0);
  EXPECT_GT(bruteMinGap(s, oracle.plannedPath(), oracle.planStart()), -1e-9);
}

TEST(Oracle, AtLeastAsGoodAsStraightOnTheSuite) {
  for (const int n : {80, 200}) {
    const Scenario s = table1Scenario(n, 7, 2);
    OraclePlanner oracle(knowledgeOf(s));
    const RunResult r = simulate(s, oracle);
    EXPECT_TRUE(r.reached) << n;
    EXPECT_EQ(r.collisions, 0) << n;
    EXPECT_LE(r.steps, 100) << n;
    const RunResult again = simulate(s, oracle);  // reset: the same run, bit for bit
    EXPECT_EQ(again.steps, r.steps);
    EXPECT_EQ(again.path_length, r.path_length);
    EXPECT_EQ(again.final_position, r.final_position);
  }
}

TEST(Oracle, UnavoidableContactFallsBackToFewestContacts) {
  // A disc much faster than the robot sweeps the whole corridor: contact is certain.
  Scenario s;
  s.world.bounds = {{0, 0}, {30, 6}};
  s.time_step = 1.0;
  s.max_steps = 80;
  s.robot.start = {2, 3};
  s.robot.goal = {28, 3};
  s.robot.goal_tolerance = 0.5;
  s.obstacles = {disc(1, {20, 3}, {-3.0, 0.0}, 3.2)};
  OracleParams p;
  p.max_nodes = 200000;
  OraclePlanner oracle(knowledgeOf(s), p);
  const RunResult r = simulate(s, oracle);
  StraightPlanner straight;
  const RunResult rs = simulate(s, straight);
  EXPECT_GT(rs.collisions, 0);
  EXPECT_GT(r.collisions, 0);
  EXPECT_LE(r.collisions, rs.collisions);
  EXPECT_TRUE(r.reached);
}

TEST(Oracle, ReplansWhenOffItsPlan) {
  Scenario s = table1Scenario(20, 1, 0);
  s.obstacles.clear();
  OraclePlanner oracle(knowledgeOf(s));
  oracle.reset(1);
  PlanningProblem pr;
  pr.robot = s.robot.start;
  pr.bounds = s.world.bounds;
  pr.goal.position = s.robot.goal;
  Plan plan;
  ASSERT_TRUE(oracle.plan(pr, plan));
  EXPECT_EQ(oracle.searches(), 1u);
  pr.time = 1.0;
  pr.robot = plan.path[1];
  ASSERT_TRUE(oracle.plan(pr, plan));
  EXPECT_EQ(oracle.searches(), 1u);  // on the plan: served
  EXPECT_EQ(plan.path.size(), 89u);  // 88 moves left, plus the robot
  pr.time = 2.0;
  pr.robot = {7.5, 52.0};  // pushed off it
  ASSERT_TRUE(oracle.plan(pr, plan));
  EXPECT_EQ(oracle.searches(), 2u);
  EXPECT_EQ(plan.path.front(), pr.robot);
  oracle.reset(1);
  EXPECT_EQ(oracle.searches(), 0u);
  EXPECT_TRUE(oracle.plannedPath().empty());
}

TEST(Oracle, ParamsNameTheBadField) {
  OracleParams p;
  EXPECT_EQ(applyOracleParams({{"directions", 32.0}, {"resolution", 0.5}}, p), "");
  EXPECT_EQ(p.directions, 32);
  EXPECT_NE(applyOracleParams({{"max_nodes", 10.0}}, p).find("max_nodes"), std::string::npos);
  EXPECT_NE(applyOracleParams({{"what", 1.0}}, p).find("what"), std::string::npos);
}

// A unicycle at 1 unit/s with 1 unit/s^2 and 0.5 s cycles, facing +x: an empty world,
// or one disc coming head on down its line.
Scenario unicycleLine() {
  Scenario s;
  s.world.bounds = {{0, 0}, {20, 10}};
  s.time_step = 0.5;
  s.max_steps = 100;
  s.robot.start = {2, 5};
  s.robot.heading = 0.0;
  s.robot.radius = 0.2;
  s.robot.model = RobotModel::kUnicycle;
  s.robot.limits.max_accel = 1.0;
  s.robot.limits.max_angular_speed = 1.0;
  s.robot.limits.max_angular_accel = 2.0;
  return s;
}

TEST(Oracle, AUnicycleFromRestTakesTheFewestStepsItsAccelerationAllows) {
  // Each cycle the speed changes by at most 0.5, a cycle's move is 0.5 x the speed: six
  // cycles reach at most 0.25 + 5 x 0.5 = 2.75, and 0.25 + 5 x 0.5 + 0.25 (slowing for
  // the last) is 3: seven cycles to the goal 3 ahead (within 0.05). Holonomic, as fast
  // as it likes, six do.
  Scenario s = unicycleLine();
  s.robot.goal = {5, 5};
  s.robot.goal_tolerance = 0.05;
  OraclePlanner oracle(knowledgeOf(s));
  const RunResult r = simulate(s, oracle);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 7);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(oracle.searches(), 1u);  // the simulator drove its commands where it planned
  s.robot.model = RobotModel::kHolonomic;
  s.robot.limits = {};
  OraclePlanner free(knowledgeOf(s));
  EXPECT_EQ(simulate(s, free).steps, 6);
}

TEST(Oracle, AUnicycleTurnsOutOfTheWayOfADiscComingHeadOn) {
  Scenario s = unicycleLine();
  s.robot.goal = {18, 5};
  s.obstacles = {disc(1, {12, 5}, {-0.5, 0}, 0.5)};
  std::size_t searches = 0;
  const RunResult r = oracleAround(s, searches);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.collisions, 0);  // the simulator's own count, over the swept arcs
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_EQ(searches, 1u);
  EXPECT_LE(r.steps, 40);  // 16 ahead at 0.5 a cycle: 33 without the disc
}

}  // namespace
}  // namespace gaplan
