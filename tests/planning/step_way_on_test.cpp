// The first-step filter looks one cycle past the step for a way on: a step can be clear
// over its own cycle and still end where a disc faster than the robot arrives next cycle,
// and then no step is safe. Checked against brute force over second moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "gaplan/planning/safety.hpp"

namespace gaplan {
namespace {

// A point holonomic robot at the origin, one step a cycle; a disc of radius 1 at (5, 0)
// coming along the x axis at 2 a cycle, faster than the robot.
struct Oncoming {
  PlanningProblem pr;
  std::vector<ObservedObstacle> seen;
  Oncoming() {
    pr.robot = {0.0, 0.0};
    pr.max_speed = 1.0;
    pr.time_step = 1.0;
    pr.bounds = {{-20, -20}, {20, 20}};
    seen.resize(1);
    seen[0].position = {5.0, 0.0};
    seen[0].velocity = {-2.0, 0.0};
    seen[0].radius = 1.0;
    pr.obstacles = seen;
  }
  // Instead: a closed ring of 16 discs (radius 1, centres 4.5 away) closing in at twice
  // the robot's speed; the caller sets pr.obstacles once it has added what it wants.
  void closingRing() {
    seen.clear();
    for (int h = 0; h < 16; ++h) {
      const double a = 2.0 * std::numbers::pi * h / 16;
      ObservedObstacle o;
      o.position = Vec2{std::cos(a), std::sin(a)} * 4.5;
      o.velocity = Vec2{std::cos(a), std::sin(a)} * -2.0;
      o.radius = 1.0;
      seen.push_back(o);
    }
  }
};

// Brute force: is any second move from `at` during [1, 2] (standing, or 72 headings at
// a quarter, half, three quarters and a full step) safe?
bool anySecondMoveSafe(const PlanningProblem& pr, Vec2 at, double margin) {
  if (moveIsSafe(pr, at, at, 1.0, margin)) return true;
  for (int h = 0; h < 72; ++h)
    for (int f = 1; f <= 4; ++f) {
      const double a = 2.0 * std::numbers::pi * h / 72;
      if (moveIsSafe(pr, at, at + Vec2{std::cos(a), std::sin(a)} * (f / 4.0), 1.0, margin))
        return true;
    }
  return false;
}

TEST(StepWayOn, AStepIntoWhereAFasterDiscArrivesIsReplaced) {
  const Oncoming x;
  SafetyParams p;
  p.escape_cycles = 1;
  const Vec2 east{1.0, 0.0};
  // Hand-worked: over the step the disc comes from 5 to 3 and the robot from 0 to 1, the
  // gap falls from 4 to 1; a cycle later the disc's centre is at (1, 0), the step's end,
  // and every point a step from there is within its radius.
  ASSERT_TRUE(stepIsSafe(x.pr, east, p.margin));
  ASSERT_FALSE(anySecondMoveSafe(x.pr, east, p.margin));
  std::vector<Vec2> path{x.pr.robot, east, {2.0, 0.0}};
  EXPECT_TRUE(shieldFirstStep(x.pr, p, path));
  ASSERT_EQ(path.size(), 2u);
  EXPECT_TRUE(stepIsSafe(x.pr, path[1], p.margin));
  EXPECT_TRUE(anySecondMoveSafe(x.pr, path[1], p.margin));
}

TEST(StepWayOn, WithoutTheLookAheadTheClearStepIsKept) {
  const Oncoming x;
  SafetyParams p;
  p.escape_cycles = 0;
  std::vector<Vec2> path{x.pr.robot, {1.0, 0.0}, {2.0, 0.0}};
  EXPECT_FALSE(shieldFirstStep(x.pr, p, path));
  EXPECT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1], (Vec2{1.0, 0.0}));
}

TEST(StepWayOn, AStepWithAWayOnIsKept) {
  Oncoming x;
  // The disc goes away instead: standing at the step's end stays clear.
  x.seen[0].velocity = {2.0, 0.0};
  x.pr.obstacles = x.seen;
  std::vector<Vec2> path{x.pr.robot, {1.0, 0.0}};
  EXPECT_FALSE(shieldFirstStep(x.pr, SafetyParams{}, path));
  EXPECT_EQ(path[1], (Vec2{1.0, 0.0}));
}

// In the closing ring (Oncoming::closingRing) with a look-ahead of one cycle, a planned
// step that is clear over its cycle but has no way on: no step has one, so the filter
// keeps it (it is the nearest clear step to itself).
void expectKeptInTheClosingRing(Vec2 planned) {
  Oncoming x;
  x.closingRing();
  x.pr.obstacles = x.seen;
  SafetyParams p;
  p.escape_cycles = 1;
  ASSERT_TRUE(stepIsSafe(x.pr, planned, p.margin));
  ASSERT_FALSE(anySecondMoveSafe(x.pr, planned, p.margin));
  std::vector<Vec2> path{x.pr.robot, planned};
  EXPECT_FALSE(shieldFirstStep(x.pr, p, path));
  EXPECT_EQ(path[1], planned);
}

TEST(StepWayOn, NoStepWithAWayOnKeepsTheClearPlannedStep) {
  // A closed ring of 16 discs (radius 1, centres 4.5 away, 0.59 apart when the ring has
  // shrunk to 1.5) closing in at twice the robot's speed: over the first cycle its inner
  // edge stays 0.5 past a step, and in the second it closes on every place the robot
  // can be, waiting too. The planned step is clear now and is kept rather than a worse one.
  Oncoming x;
  x.closingRing();
  x.pr.obstacles = x.seen;
  ASSERT_FALSE(anySecondMoveSafe(x.pr, x.pr.robot, SafetyParams{}.margin));
  expectKeptInTheClosingRing({1.0, 0.0});
}

TEST(StepWayOn, PastTheDeadlineTheLookAheadIsLeftOut) {
  const Oncoming x;
  SafetyParams p;
  p.escape_cycles = 1;
  const Deadline gone = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  // The step the look-ahead replaces (above) is clear over its cycle: past the deadline
  // its way on is not looked for, and it is kept.
  std::vector<Vec2> path{x.pr.robot, {1.0, 0.0}};
  EXPECT_FALSE(shieldFirstStep(x.pr, p, path, gone));
  EXPECT_EQ(path[1], (Vec2{1.0, 0.0}));
}

TEST(StepWayOn, PastTheDeadlineAStepIntoADiscIsStillReplaced) {
  // A review's input: the disc from (2.5, 0) at 2 a cycle is at (0.5, 0) after one: both
  // the planned step east and waiting end inside it. Past the deadline the filter still
  // checks every candidate step over its cycle and takes a clear one.
  Oncoming x;
  x.seen[0].position = {2.5, 0.0};
  x.pr.obstacles = x.seen;
  const SafetyParams p;
  ASSERT_FALSE(stepIsSafe(x.pr, {1.0, 0.0}, p.margin));
  ASSERT_FALSE(stepIsSafe(x.pr, x.pr.robot, p.margin));
  const Deadline gone = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  std::vector<Vec2> path{x.pr.robot, {1.0, 0.0}};
  EXPECT_TRUE(shieldFirstStep(x.pr, p, path, gone));
  EXPECT_TRUE(stepIsSafe(x.pr, path[1], p.margin));
}

TEST(StepWayOn, NoWayOnAnywhereKeepsAPlannedStepOffTheCandidates) {
  // The closing ring again, with a planned step that is none of the filter's candidates
  // (they lie at a full or half step along 24 headings).
  expectKeptInTheClosingRing({0.8, 0.35});
}

TEST(StepWayOn, NoWayOnAndAnUnsafePlanTakesTheNearestClearStep) {
  // The ring, and a small disc standing on the planned step (1, 0): no step has a way
  // on, so the middle tier decides: the clear candidate nearest the plan, not the one
  // with the most room. Brute force over the same candidates (waiting, and full and half
  // steps along 24 headings).
  Oncoming x;
  x.closingRing();
  ObservedObstacle post;
  post.position = {1.0, 0.0};
  post.radius = 0.3;
  x.seen.push_back(post);
  x.pr.obstacles = x.seen;
  const Vec2 planned{1.0, 0.0};
  SafetyParams p;
  p.escape_cycles = 1;
  ASSERT_FALSE(stepIsSafe(x.pr, planned, p.margin));
  std::vector<Vec2> candidates{x.pr.robot};
  for (const double frac : {1.0, 0.5})
    for (int h = 0; h < 24; ++h) {
      const double a = 2.0 * std::numbers::pi * h / 24;
      candidates.push_back(Vec2{std::cos(a), std::sin(a)} * frac);
    }
  double nearest = 1e9, most_room = -1e9;
  Vec2 roomiest;
  for (const Vec2 q : candidates) {
    ASSERT_FALSE(stepIsSafe(x.pr, q, p.margin) && anySecondMoveSafe(x.pr, q, p.margin));
    if (stepIsSafe(x.pr, q, p.margin)) nearest = std::min(nearest, distance(q, planned));
    double room = 1e9;
    for (double m = 0.05; m < 20; m += 0.05)
      if (!stepIsSafe(x.pr, q, m)) {
        room = m;
        break;
      }
    if (room > most_room) {
      most_room = room;
      roomiest = q;
    }
  }
  std::vector<Vec2> path{x.pr.robot, planned};
  EXPECT_TRUE(shieldFirstStep(x.pr, p, path));
  EXPECT_TRUE(stepIsSafe(x.pr, path[1], p.margin));
  EXPECT_NEAR(distance(path[1], planned), nearest, 1e-12);
  EXPECT_GT(distance(roomiest, planned), nearest);  // the tiers differ here
}

TEST(StepWayOn, AUnicycleIsLeftToItsCommandCheck) {
  Oncoming x;
  x.pr.model = RobotModel::kUnicycle;
  x.pr.limits = {1.0, 0.5, 1.0};
  SafetyParams p;
  p.escape_cycles = 1;
  std::vector<Vec2> path{x.pr.robot, {1.0, 0.0}};
  EXPECT_FALSE(shieldFirstStep(x.pr, p, path));
  EXPECT_EQ(path[1], (Vec2{1.0, 0.0}));
}

}  // namespace
}  // namespace gaplan
