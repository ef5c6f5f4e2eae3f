// The velocity command check looks past the command's cycle for a way on: a unicycle
// that waits where a disc faster than it will cross its place cannot get out of the
// way afterwards, so the check must move it now.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "gaplan/planning/safety.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {
namespace {

// A point unicycle at the origin facing +x, at rest (1 step a cycle, 1 rad, 0.5 and 1
// per cycle^2); a disc of radius 0.5 at (0, -2.5) coming up the y axis at 1.5 a cycle,
// faster than the robot can go.
struct Crossing {
  PlanningProblem pr;
  std::vector<ObservedObstacle> seen;
  Crossing() {
    pr.robot = {0.0, 0.0};
    pr.heading = 0.0;
    pr.max_speed = 1.0;
    pr.time_step = 1.0;
    pr.bounds = {{-20, -20}, {20, 20}};
    pr.model = RobotModel::kUnicycle;
    pr.limits = {1.0, 0.5, 1.0};
    seen.resize(1);
    seen[0].position = {0.0, -2.5};
    seen[0].velocity = {0.0, 1.5};
    seen[0].radius = 0.5;
    pr.obstacles = seen;
  }
};

// Brute force, independent of the check's pieces: the robot executes `first` for a
// cycle, then heads for `target` at the limits for three more, sampled 400 times a
// cycle; the smallest gap to the disc.
double gapThen(const PlanningProblem& pr, const VelocityCommand& first,
               const VelocityCommand& target) {
  RobotPose pose{pr.robot, pr.heading};
  VelocityCommand c = first, last;
  double best = std::numeric_limits<double>::infinity();
  for (int cycle = 0; cycle < 4; ++cycle) {
    if (cycle > 0) c = clampCommand(pr.model, pr.max_speed, pr.limits, last, target, pr.time_step);
    for (int i = 1; i <= 400; ++i) {
      const double s = i / 400.0, t = cycle + s;
      const Vec2 p = poseAfter(pr.model, pose, c, s).position;
      const ObservedObstacle& o = pr.obstacles[0];
      best = std::min(best, distance(o.position + o.velocity * t, p) - o.radius);
    }
    pose = poseAfter(pr.model, pose, c, pr.time_step);
    last = c;
  }
  return best;
}

// The best of a grid of targets (speeds 0 .. 1 by 0.25, turn rates -1 .. 1 by 0.25).
double bestWayOn(const PlanningProblem& pr, const VelocityCommand& first) {
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      VelocityCommand t;
      t.v = i / 4.0;
      t.w = j / 4.0;
      best = std::max(best, gapThen(pr, first, t));
    }
  return best;
}

TEST(CommandEscape, WaitingWhereAFasterDiscWillCrossIsRefused) {
  const Crossing x;
  const VelocityCommand wait;  // v = 0, w = 0
  // Hand-worked: over the waiting cycle the disc only comes to y = -1.0 (gap 0.5), and a
  // cycle later it is at y = 0.5, past the robot's place, before the robot at 0.5 a
  // cycle^2 gets away; no way on after waiting stays clear (brute force).
  ASSERT_LT(bestWayOn(x.pr, wait), 0.0);

  SafetyParams one_cycle;
  one_cycle.escape_cycles = 0;  // the cycle and the stop only: waiting looks safe
  const VelocityCommand kept = shieldCommand(x.pr, one_cycle, wait);
  EXPECT_EQ(kept.v, 0.0);
  EXPECT_EQ(kept.w, 0.0);

  const VelocityCommand c = shieldCommand(x.pr, SafetyParams{}, wait);
  EXPECT_GT(c.v, 0.0);  // it moves now
  // ... and from where that takes it a way on stays clear by more than the margin.
  EXPECT_GT(bestWayOn(x.pr, c), SafetyParams{}.margin);
}

TEST(CommandEscape, PastTheDeadlineOnlyTheCycleAndTheStopAreChecked) {
  // The crossing that makes the check move the robot (above); with the caller's
  // deadline already passed a command is judged as with escape_cycles 0, over its cycle
  // and the stop, and waiting looks safe then.
  const Crossing x;
  const VelocityCommand wait;
  const Deadline gone = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  const VelocityCommand c = shieldCommand(x.pr, SafetyParams{}, wait, gone);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.w, 0.0);
  // A deadline still ahead changes nothing.
  const Deadline ahead = Deadline::after(std::chrono::hours(1));
  EXPECT_GT(shieldCommand(x.pr, SafetyParams{}, wait, ahead).v, 0.0);
}

TEST(CommandEscape, ASafeWaitIsKept) {
  // The same disc crossing 3 to the side (x = 3): waiting, and anything after it, is clear.
  Crossing x;
  x.seen[0].position = {3.0, -2.5};
  x.pr.obstacles = x.seen;
  const VelocityCommand wait;
  const VelocityCommand c = shieldCommand(x.pr, SafetyParams{}, wait);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.w, 0.0);
}

TEST(CommandEscape, ARobotWithinTheMarginOfADiscGetsAway) {
  // A review's input: a holonomic robot (speed 1, acceleration 1) at rest at the origin,
  // 0.02 from a disc of radius 0.5 at (0.52, 0) that follows it at 0.5 a cycle. Every
  // move starts at that gap, so judged from its start all tie and the first candidate
  // won: straight back at 0.5, which the disc follows, 0.02 behind. Judged by the
  // move's second half (as static geometry is) the robot ends the cycle clear of the
  // margin (0.05) of where the disc will be.
  PlanningProblem pr;
  pr.robot = {0.0, 0.0};
  pr.bounds = {{-20, -20}, {20, 20}};
  pr.limits.max_accel = 1.0;
  std::vector<ObservedObstacle> seen(1);
  seen[0].position = {0.52, 0.0};
  seen[0].velocity = {-0.5, 0.0};
  seen[0].radius = 0.5;
  pr.obstacles = seen;
  const VelocityCommand c = shieldCommand(pr, SafetyParams{}, VelocityCommand{});
  const Vec2 robot_end = c.velocity * pr.time_step,
             disc_end = seen[0].position + seen[0].velocity * pr.time_step;
  EXPECT_GT(distance(robot_end, disc_end) - 0.5, SafetyParams{}.margin);
}

TEST(SafetyFilter, ATrackJustBornGrowsUpToTheCapWithinTheStep) {
  // A review's input: a robot of radius 0 steps from the origin to (-1, 0) away from a
  // disc of radius 0.5 at (1.45, 0) at rest whose velocity is unknown (vv = 100: sigma
  // 10 t). At 2 sigmas it grows by min(1, 20 t): at t = 0.05 the gap is
  // 1.45 + 0.05 - 0.5 - 1 = 0, under the margin, so the step is unsafe (a chord of the
  // growth from 0 to the cap over the whole step said 0.45 there).
  PlanningProblem pr;
  pr.robot = {0.0, 0.0};
  pr.bounds = {{-20, -20}, {20, 20}};
  std::vector<ObservedObstacle> seen(1);
  seen[0].position = {1.45, 0.0};
  seen[0].radius = 0.5;
  seen[0].covariance.vv = 100.0;
  pr.obstacles = seen;
  EXPECT_FALSE(stepIsSafe(pr, {-1.0, 0.0}, 0.05, 2.0));
  // Without the uncertainty it is safe (0.95 at the start, farther later).
  EXPECT_TRUE(stepIsSafe(pr, {-1.0, 0.0}, 0.05, 0.0));
}

TEST(CommandEscape, ARobotThatCannotSlowDownTurnsAway) {
  // A unicycle at speed 1 whose acceleration limit (1e-200) lets it neither brake nor
  // speed up, a disc of radius 1.5 at (3.2, 0) dead ahead: the check's braking overflowed
  // to NaN, NaN read as clear, and it drove straight on. Now it turns.
  PlanningProblem pr;
  pr.robot = {0.0, 0.0};
  pr.bounds = {{-20, -20}, {20, 20}};
  pr.model = RobotModel::kUnicycle;
  pr.limits = {1.0, 1e-200, 1.0};
  pr.velocity.v = 1.0;
  std::vector<ObservedObstacle> seen(1);
  seen[0].position = {3.2, 0.0};
  seen[0].radius = 1.5;
  pr.obstacles = seen;
  VelocityCommand straight;
  straight.v = 1.0;
  EXPECT_NE(shieldCommand(pr, SafetyParams{}, straight).w, 0.0);
}

TEST(CommandEscape, AWayOnMustStopShortOfTheWall) {
  // A unicycle of radius 0.1 at 1 unit/s heading for the world's edge, 0.5 from touching
  // it, in cycles of 0.1 s (accel 1, turn rate at most 0.5). Held a cycle, 1.0 then a
  // brake covers 0.1 + 0.45 = 0.55: it cannot stop in time. A turn at full speed keeps
  // clear for the three cycles looked at (0.4 of the 0.5), and the check took that as
  // a way on; it could not stop after it either. Braking now (0.45) is the one safe
  // command: the check must pick a slower one, and from it braking stays clear.
  PlanningProblem pr;
  pr.robot = {9.4, 5.0};
  pr.robot_radius = 0.1;
  pr.heading = 0.0;
  pr.max_speed = 1.0;
  pr.time_step = 0.1;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.model = RobotModel::kUnicycle;
  pr.limits = {0.5, 1.0, 10.0};
  pr.velocity.v = 1.0;
  VelocityCommand full;
  full.v = 1.0;
  const VelocityCommand c = shieldCommand(pr, SafetyParams{}, full);
  EXPECT_LT(c.v, 1.0);
  // Brute force: the command, then braking at the limits to rest, 100 samples a cycle.
  RobotPose pose{pr.robot, pr.heading};
  VelocityCommand now = c;
  double gap = std::numeric_limits<double>::infinity();
  for (int cycle = 0; cycle < 100 && (now.v != 0.0 || now.w != 0.0); ++cycle) {
    for (int i = 1; i <= 100; ++i) {
      const Vec2 p = poseAfter(pr.model, pose, now, pr.time_step * i / 100.0).position;
      gap = std::min(gap, pr.bounds.inset(p) - pr.robot_radius);
    }
    pose = poseAfter(pr.model, pose, now, pr.time_step);
    now = clampCommand(pr.model, pr.max_speed, pr.limits, now, VelocityCommand{}, pr.time_step);
  }
  EXPECT_GT(gap, 0.0);
}

TEST(CommandEscape, ARobotChasedByASlowerDiscKeepsGoingOn) {
  // A holonomic point robot at the origin going +x at full speed (1, accel 1: it stops
  // in one cycle), a disc of radius 0.5 at (-2, 0) following at 0.9. Held a cycle and
  // then braked, the robot stands at (1, 0), which the disc reaches by t = 2.72 < 4 (the
  // command's cycle and 3 more): braking is no way out. Going on at 1 keeps the gap at
  // 1.5 + 0.1 t: the command is safe as it is. Judged by braking alone it would be
  // replaced by a swerve off the disc's line (to (0.29, 0.71) then standing).
  PlanningProblem pr;
  pr.robot = {0.0, 0.0};
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.bounds = {{-20, -20}, {20, 20}};
  pr.limits.max_accel = 1.0;
  pr.velocity.velocity = {1.0, 0.0};
  std::vector<ObservedObstacle> seen(1);
  seen[0].position = {-2.0, 0.0};
  seen[0].velocity = {0.9, 0.0};
  seen[0].radius = 0.5;
  pr.obstacles = seen;
  VelocityCommand on;
  on.velocity = {1.0, 0.0};
  ASSERT_EQ(SafetyParams{}.escape_cycles, 3);
  EXPECT_EQ(shieldCommand(pr, SafetyParams{}, on).velocity, (Vec2{1.0, 0.0}));
}

}  // namespace
}  // namespace gaplan
