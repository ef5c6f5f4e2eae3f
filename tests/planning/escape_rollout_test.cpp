// The command check's rollouts, one at a time (rolloutEscape), against answers worked
// by hand: a robot braking at the world's edge, a way on that must still stop short of
// it, and a robot that waits in a disc's path and can get out of it only by turning.
#include "gaplan/planning/escape_rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gaplan/planning/safety.hpp"

namespace gaplan {
namespace {

// A holonomic robot of radius 0.5 at (x, 5) in a world of 10 x 10, going +x at its top
// speed 1 with an acceleration limit of 0.5 a cycle^2 (cycles of 1 s): it brakes to 0.5
// in one cycle and to rest in the next.
PlanningProblem atTheWall(double x) {
  PlanningProblem pr;
  pr.robot = {x, 5.0};
  pr.robot_radius = 0.5;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.limits.max_accel = 0.5;
  pr.velocity.velocity = {1.0, 0.0};
  return pr;
}

VelocityCommand going(Vec2 v) {
  VelocityCommand c;
  c.velocity = v;
  return c;
}

constexpr double kNeed = 0.05;  // SafetyParams' margin at a step of 1

TEST(EscapeRollout, BrakingAtTheWallIsSafeWhileItStopsShortOfTheMargin) {
  // Held a cycle the command goes 1, braking 0.5 more: the robot stops 1.5 on, its edge
  // at x + 2. From x = 7.75 that is 9.75, 0.25 from the wall (> 0.05): safe, and 0.25 is
  // the rollout's smallest gap (the chords' ends only come nearer the wall).
  const EscapeRollout safe = rolloutEscape(atTheWall(7.75), going({1.0, 0.0}), Escape::kStop,
                                           {.cycles = 3, .sigmas = 0.0, .need = kNeed});
  EXPECT_FALSE(std::isfinite(safe.touch));
  EXPECT_DOUBLE_EQ(safe.clearance, 0.25);
  // From x = 8 the edge ends on the wall (gap 0): the chords of the braking cycle end at
  // 9.125, 9.25, 9.375, 9.5 (gaps 0.375, 0.25, 0.125, 0), so the touch is at t = 2.
  const EscapeRollout unsafe = rolloutEscape(atTheWall(8.0), going({1.0, 0.0}), Escape::kStop,
                                             {.cycles = 3, .sigmas = 0.0, .need = kNeed});
  EXPECT_DOUBLE_EQ(unsafe.touch, 2.0);
  EXPECT_DOUBLE_EQ(unsafe.clearance, 0.0);
}

TEST(EscapeRollout, AStaticPointIsAWallOfNoSize) {
  // The braking above with the wall replaced by a laser's static point at (5, 5): the
  // robot stops 1.5 on, its edge at x + 2. From x = 2.75 it stops 0.25 short of the
  // point; from x = 3 its edge ends on it, the braking cycle's last chord ending at t = 2.
  // Without the point both are clear by the world's far wall (x = 10).
  const std::vector<Vec2> point{{5.0, 5.0}};
  const RolloutParams three{.cycles = 3, .sigmas = 0.0, .need = kNeed};
  PlanningProblem pr = atTheWall(2.75);
  pr.static_points = point;
  const EscapeRollout safe = rolloutEscape(pr, going({1.0, 0.0}), Escape::kStop, three);
  EXPECT_FALSE(std::isfinite(safe.touch));
  EXPECT_DOUBLE_EQ(safe.clearance, 0.25);
  pr = atTheWall(3.0);
  pr.static_points = point;
  const EscapeRollout unsafe = rolloutEscape(pr, going({1.0, 0.0}), Escape::kStop, three);
  EXPECT_DOUBLE_EQ(unsafe.touch, 2.0);
  EXPECT_DOUBLE_EQ(unsafe.clearance, 0.0);
  pr.static_points = {};
  EXPECT_FALSE(std::isfinite(rolloutEscape(pr, going({1.0, 0.0}), Escape::kStop, three).touch));
  // The first-step filter: from (4, 5) a step to (4.4, 5) keeps 0.1 from the point
  // (> the margin's 0.05), one to (4.5, 5) none.
  pr.robot = {4.0, 5.0};
  pr.static_points = point;
  pr.velocity = {};
  EXPECT_TRUE(stepIsSafe(pr, {4.4, 5.0}, 0.05, 0.0));
  EXPECT_FALSE(stepIsSafe(pr, {4.5, 5.0}, 0.05, 0.0));
  pr.static_points = {};
  EXPECT_TRUE(stepIsSafe(pr, {4.5, 5.0}, 0.05, 0.0));
}

TEST(EscapeRollout, AWayOnPastTheHorizonStillBrakesShortOfTheWall) {
  // Straight on for one cycle past the command's (cycles = 1), then braking to rest
  // against the fixed geometry: 1 + 1 + 0.5 = 2.5 on. From x = 6.75 the edge stops at
  // 9.75 (gap 0.25); from x = 7 at 10, touching when the last braking chord ends (t = 3).
  const RolloutParams one{.cycles = 1, .sigmas = 0.0, .need = kNeed};
  const EscapeRollout safe =
      rolloutEscape(atTheWall(6.75), going({1.0, 0.0}), Escape::kStraight, one);
  EXPECT_FALSE(std::isfinite(safe.touch));
  EXPECT_DOUBLE_EQ(safe.clearance, 0.25);
  const EscapeRollout unsafe =
      rolloutEscape(atTheWall(7.0), going({1.0, 0.0}), Escape::kStraight, one);
  EXPECT_DOUBLE_EQ(unsafe.touch, 3.0);
  EXPECT_DOUBLE_EQ(unsafe.clearance, 0.0);
}

TEST(EscapeRollout, ARobotPushedIntoTheWallMayLeaveOrSlideButNotGoDeeper) {
  // At rest at x = 9.6 its edge is 0.1 into the wall (a disc pushed it there). Held to
  // the 0.05 of the margin every way would touch at its first chord (the robot reaches
  // at most 0.5 a cycle, 0.125 a chord) and all would tie; held to its gap of -0.1
  // instead, standing and sliding along the wall keep it, backing away widens it, and
  // only going on into the wall touches: its first chord ends at 9.725, 0.125 deeper.
  PlanningProblem pr = atTheWall(9.6);
  pr.velocity = {};
  const RolloutParams three{.cycles = 3, .sigmas = 0.0, .need = kNeed};
  EXPECT_FALSE(std::isfinite(rolloutEscape(pr, going({0.0, 0.0}), Escape::kStop, three).touch));
  EXPECT_FALSE(std::isfinite(rolloutEscape(pr, going({0.0, 0.5}), Escape::kStop, three).touch));
  EXPECT_FALSE(std::isfinite(rolloutEscape(pr, going({-0.5, 0.0}), Escape::kStop, three).touch));
  EXPECT_DOUBLE_EQ(rolloutEscape(pr, going({0.5, 0.0}), Escape::kStop, three).touch, 0.25);
  // So the command check lets it back away as asked.
  const VelocityCommand away = shieldCommand(pr, SafetyParams{}, going({-0.5, 0.0}));
  EXPECT_EQ(away.velocity, (Vec2{-0.5, 0.0}));
}

// A holonomic point robot at rest at the origin facing +x, no acceleration limit, a disc
// of radius 0.5 at (3, 0) coming down the x axis at 1 a cycle; the command is to wait.
struct Oncoming {
  PlanningProblem pr;
  std::vector<ObservedObstacle> seen;
  Oncoming() {
    pr.robot = {0.0, 0.0};
    pr.max_speed = 1.0;
    pr.time_step = 1.0;
    pr.bounds = {{-20, -20}, {20, 20}};
    pr.limits.max_accel = 10.0;  // any change within a cycle, but not a step any way
    seen.resize(1);
    seen[0].position = {3.0, 0.0};
    seen[0].velocity = {-1.0, 0.0};
    seen[0].radius = 0.5;
    pr.obstacles = seen;
  }
};

TEST(EscapeRollout, AWaitInADiscsPathIsSafeOnlyByTurning) {
  const Oncoming x;
  const VelocityCommand wait;
  const RolloutParams three{.cycles = 3, .sigmas = 0.0, .need = kNeed};
  // Standing: the disc's centre runs over the robot's place during [2, 3]: gap -0.5.
  const EscapeRollout stop = rolloutEscape(x.pr, wait, Escape::kStop, three);
  EXPECT_DOUBLE_EQ(stop.touch, 3.0);
  EXPECT_DOUBLE_EQ(stop.clearance, -0.5);
  // Straight on (+x) into it: at t = 1.75 the robot is at 0.75 and the disc at 1.25, a
  // gap of 0.5 - 0.5 = 0.
  const EscapeRollout straight = rolloutEscape(x.pr, wait, Escape::kStraight, three);
  EXPECT_DOUBLE_EQ(straight.touch, 1.75);
  EXPECT_DOUBLE_EQ(straight.clearance, 0.0);
  // To the left (+y) from t = 1: the disc relative to the robot goes (2, 0) -> (1, -1)
  // -> (0, -2) -> (-1, -3), nearest at t = 2 (|(1, -1)| = sqrt 2 on both sides of it):
  // clear by sqrt 2 - 0.5. To the right, the same mirrored.
  for (const Escape side : {Escape::kLeft, Escape::kRight}) {
    const EscapeRollout turn = rolloutEscape(x.pr, wait, side, three);
    EXPECT_FALSE(std::isfinite(turn.touch));
    EXPECT_NEAR(turn.clearance, std::sqrt(2.0) - 0.5, 1e-12);
  }
  // So the command check keeps the wait: it has a way on.
  const VelocityCommand kept = shieldCommand(x.pr, SafetyParams{}, wait);
  EXPECT_EQ(kept.velocity, (Vec2{0.0, 0.0}));
}

TEST(EscapeRollout, WithoutALookAheadOnlyTheCycleAndTheStopAreJudged) {
  // cycles = 0: the waiting cycle (the disc comes to x = 2, gap 1.5) and the stop, which
  // is immediate: nothing after it is looked at.
  const Oncoming x;
  const EscapeRollout stop = rolloutEscape(x.pr, VelocityCommand{}, Escape::kStop,
                                           {.cycles = 0, .sigmas = 0.0, .need = kNeed});
  EXPECT_FALSE(std::isfinite(stop.touch));
  EXPECT_DOUBLE_EQ(stop.clearance, 1.5);
}

}  // namespace
}  // namespace gaplan
