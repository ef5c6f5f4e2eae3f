#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/planning/pursuit.hpp"
#include "gaplan/registry/registry.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

// A table1-like scenario (a step is 1 s) with table1's unicycle limits (suite/bench.cpp).
Scenario table1Like(int obstacles, int run) {
  Scenario s = table1Scenario(obstacles, 7, run);
  s.max_steps = 160;
  s.robot.model = RobotModel::kUnicycle;
  s.robot.limits = {1.0, 0.5, 1.0};
  return s;
}

// A crowd-like one in metres (tests/data/robot/crowd_like.json): 0.4 s steps, 1.5 m/s,
// twelve people crossing at walking speed, four of them recorded tracks (velocities
// estimated); as a unicycle with the crowds' limits.
Scenario crowdLike(int run, RobotModel model = RobotModel::kUnicycle) {
  LoadedScenario l = loadScenario(std::string(GAPLAN_TEST_DATA) + "/robot/crowd_like.json");
  EXPECT_EQ(l.error, "");
  Scenario s = *l.scenario;
  s.planner.seed += static_cast<std::uint64_t>(run);
  s.robot.model = model;
  if (model == RobotModel::kUnicycle) s.robot.limits = {2.0, 1.0, 5.0};
  return s;
}

// Every step of the run keeps every limit, and the robot drives the arc of its command.
void expectWithinLimits(const Scenario& s, const std::string& planner) {
  MadePlanner m = makePlanner(planner, {}, s);
  ASSERT_TRUE(m.planner) << m.error;
  const RobotLimits& l = s.robot.limits;
  const double dt = s.time_step, tol = 1e-9;
  VelocityCommand was;
  int steps = 0;
  Bounds inner = s.world.bounds;
  inner.min = inner.min + Vec2{s.robot.radius, s.robot.radius};
  inner.max = inner.max - Vec2{s.robot.radius, s.robot.radius};
  RunOptions opt;
  opt.on_step = [&](const StepRecord& r) {
    const VelocityCommand& c = r.command;
    EXPECT_EQ(r.model, s.robot.model);
    EXPECT_LE(std::abs(c.v), s.robot.max_speed + tol) << planner << " step " << r.step;
    EXPECT_LE(std::abs(c.w), l.max_angular_speed + tol) << planner << " step " << r.step;
    EXPECT_LE(std::abs(c.v - was.v), l.max_accel * dt + tol) << planner << " step " << r.step;
    EXPECT_LE(std::abs(c.w - was.w), l.max_angular_accel * dt + tol)
        << planner << " step " << r.step;
    const RobotPose end = poseAfter(s.robot.model, {r.robot, r.heading}, c, dt);
    if (inner.contains(end.position)) {
      EXPECT_LE(distance(end.position, r.next), 1e-9) << planner << " step " << r.step;
    }
    if (r.step == 0) {
      EXPECT_EQ(was.v, 0.0);  // at rest at the start
    }
    was = c;
    ++steps;
  };
  const RunResult res = simulate(s, *m.planner, opt);
  EXPECT_EQ(steps, res.steps) << planner;
}

TEST(RobotLimits, EveryPlannerKeepsEveryLimitOnTable1LikeAndCrowdLikeUnicycles) {
  for (const std::string& name : plannerNames()) {
    SCOPED_TRACE(name);
    for (int run = 0; run < 2; ++run) {
      expectWithinLimits(table1Like(20, run), name);
      expectWithinLimits(crowdLike(run), name);
    }
  }
}

TEST(RobotLimits, HolonomicAccelerationLimitIsKept) {
  Scenario s = table1Scenario(20, 7, 0);
  s.max_steps = 120;
  s.robot.limits.max_accel = 0.3;
  for (const std::string& name : {std::string("ga"), std::string("straight"), std::string("vo")}) {
    MadePlanner m = makePlanner(name, {}, s);
    Vec2 was;
    RunOptions opt;
    opt.on_step = [&](const StepRecord& r) {
      EXPECT_LE(norm(r.command.velocity), 1.0 + 1e-12) << name;
      EXPECT_LE(norm(r.command.velocity - was), 0.3 + 1e-12) << name << " step " << r.step;
      was = r.command.velocity;
    };
    const RunResult res = simulate(s, *m.planner, opt);
    EXPECT_TRUE(res.reached) << name;
  }
}

TEST(RobotModel, UnicycleStartsAtRestFacingTheGoalAndDrivesArcs) {
  // No obstacles: the straight planner's unicycle accelerates at 0.5 a step^2 to full
  // speed (0.5, then 1 from the second step on) along the line, never turning.
  Scenario s = table1Scenario(20, 1, 0);
  s.obstacles.clear();
  s.robot.model = RobotModel::kUnicycle;
  s.robot.limits = {1.0, 0.5, 1.0};
  MadePlanner m = makePlanner("straight", {}, s);
  std::vector<VelocityCommand> cmds;
  std::vector<double> headings;
  RunOptions opt;
  opt.on_step = [&](const StepRecord& r) {
    cmds.push_back(r.command);
    headings.push_back(r.heading);
  };
  const RunResult res = simulate(s, *m.planner, opt);
  ASSERT_GE(cmds.size(), 3u);
  EXPECT_EQ(headings[0], 0.0);  // (5.5, 50) towards (94.5, 50)
  EXPECT_DOUBLE_EQ(cmds[0].v, 0.5);
  EXPECT_DOUBLE_EQ(cmds[1].v, 1.0);
  EXPECT_EQ(cmds[1].w, 0.0);
  // 89 units: 0.5 in the first step, then 88.5 at 1 a step, the last within half a step.
  EXPECT_TRUE(res.reached);
  EXPECT_EQ(res.steps, 89);
  // A heading given in the file: facing away, it turns on the spot first (1 rad a step).
  s.robot.heading = std::numbers::pi;
  cmds.clear();
  headings.clear();
  simulate(s, *m.planner, opt);
  EXPECT_EQ(cmds[0].v, 0.0);
  EXPECT_DOUBLE_EQ(std::abs(cmds[0].w), 1.0);
}

TEST(RobotModel, HolonomicDefaultMovesAsBeforeCommands) {
  // Recorded before velocity commands (commit b7d7f2b, gaplan run --json): table1 200
  // obstacles, seed 3, run 1, the GA; and the crowd-like world of 0.4 s steps (a time
  // step whose velocity d / dt does not always give d back: simulator.cpp's move).
  // The GA's map inflation was 0.1 then (0 since the first-step way on), and it had no
  // restarts and no wait repair.
  const ParamSet then{Param("inflation", 0.1), Param("restarts", 0.0), Param("skip_waits", 0.0)};
  Scenario s = table1Scenario(200, 3, 1);
  MadePlanner m = makePlanner("ga", then, s);
  const RunResult r = simulate(s, *m.planner);
  EXPECT_EQ(r.steps, 93);
  EXPECT_EQ(r.path_length, 89.71747962780786);
  EXPECT_EQ(r.min_clearance, 0.2785321745453504);
  // Its obstacle is a track, whose velocity the Kalman tracker estimates since the
  // sensing commit: recorded there (a2e224e, before velocity commands, gaplan run --json).
  const Scenario c = crowdLike(0, RobotModel::kHolonomic);
  MadePlanner mc = makePlanner("ga", then, c);
  const RunResult rc = simulate(c, *mc.planner);
  EXPECT_EQ(rc.steps, 28);
  EXPECT_EQ(rc.path_length, 16.800000000000004);
  EXPECT_EQ(rc.min_clearance, 0.3029481356268947);
  EXPECT_EQ(rc.final_position, (Vec2{17.99765489895445, 9.99988229177642}));
}

}  // namespace
}  // namespace gaplan
