// The static field's reroute around discs that shut a way (StaticField::follow) and
// the safety filter's escape from a wall the robot already touches.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gaplan/costmap/static_field.hpp"
#include "gaplan/planning/safety.hpp"

namespace gaplan {
namespace {

// A 10 x 4 world cut at x in [4.8, 5.2] by a wall with two gaps: y in [0, 1] (the
// short way from (2, 0.5) to (8, 0.5)) and y in [3, 4] (the long way).
StaticMap twoGaps() {
  StaticMap m;
  m.polygons.push_back({{{4.8, 1.0}, {5.2, 1.0}, {5.2, 3.0}, {4.8, 3.0}}});
  return m;
}

constexpr double kRadius = 0.2;
const Bounds kWorld{{0, 0}, {10, 4}};
const Vec2 kStart{2.025, 0.525}, kGoal{8.025, 0.525};

StaticField fieldOf(const StaticMap& m) {
  StaticField f;
  f.build(m, kWorld, kRadius, 0.05, 2.0);
  f.setGoal(kGoal);
  return f;
}

TEST(Reroute, AfterPatienceCyclesWithoutProgressTheWayGoesRoundTheDisc) {
  const StaticMap m = twoGaps();
  StaticField f = fieldOf(m);
  const double straight = distance(kStart, kGoal);
  // Through the bottom gap the way is nearly straight (the 16-neighbourhood's error).
  EXPECT_GE(f.toGoal(kStart), straight - 1e-4);
  EXPECT_LE(f.toGoal(kStart), straight * 1.027 + 0.05);
  // A disc sits in the bottom gap; the robot stands still.
  const std::vector<ObservedObstacle> seen{{7, {5.0, 0.5}, {0, 0}, 0.3}};
  const int patience = 5;
  for (int k = 0; k < patience; ++k) {  // the first call starts the watch, then 4 stalls
    f.follow(kStart, seen, patience, 0.1);
    EXPECT_FALSE(f.rerouted()) << k;
  }
  f.follow(kStart, seen, patience, 0.1);  // the 5th stalled cycle
  ASSERT_TRUE(f.rerouted());
  // Now the way goes through the top gap: at least the taut path over the wall's top
  // corners (grown by nothing: a lower bound), at most one keeping the radius from
  // them, via (4.6, 3.2) and (5.4, 3.2) (hand-worked).
  const double lower = distance(kStart, {4.8, 3.0}) + 0.4 + distance({5.2, 3.0}, kGoal);
  const double upper = distance(kStart, {4.6, 3.2}) + 0.8 + distance({5.4, 3.2}, kGoal);
  EXPECT_GT(f.toGoal(kStart), lower);
  EXPECT_LT(f.toGoal(kStart), upper * 1.027 + 0.1);
  EXPECT_NEAR(f.toGoalStatic(kStart), straight, 0.027 * straight + 0.05);  // remembered
  // Past where the disc was (closer to the goal by the static way than any cell it
  // shut): the static way again.
  f.follow({7.0, 2.0}, {}, patience, 0.1);
  EXPECT_FALSE(f.rerouted());
  EXPECT_NEAR(f.toGoal(kStart), f.toGoalStatic(kStart), 0.0);
}

TEST(Reroute, ProgressResetsTheWatch) {
  StaticField f = fieldOf(twoGaps());
  const std::vector<ObservedObstacle> seen{{7, {5.0, 0.5}, {0, 0}, 0.3}};
  // A step of 0.1 closer every second cycle: never `patience` cycles without progress.
  Vec2 p = kStart;
  for (int k = 0; k < 40; ++k) {
    if (k % 2 == 0) p.x += 0.1;
    f.follow(p, seen, 3, 0.1);
    EXPECT_FALSE(f.rerouted()) << k;
  }
}

TEST(Reroute, NoWayRoundKeepsTheStaticWay) {
  StaticMap m = twoGaps();
  m.polygons.push_back({{{4.8, 3.0}, {5.2, 3.0}, {5.2, 4.0}, {4.8, 4.0}}});  // top gap shut
  StaticField f = fieldOf(m);
  const double way = f.toGoal(kStart);
  const std::vector<ObservedObstacle> seen{{7, {5.0, 0.5}, {0, 0}, 0.3}};
  for (int k = 0; k < 20; ++k) f.follow(kStart, seen, 3, 0.1);
  EXPECT_FALSE(f.rerouted());
  EXPECT_EQ(f.toGoal(kStart), way);
}

TEST(Reroute, ZeroPatienceNeverReroutes) {
  StaticField f = fieldOf(twoGaps());
  const std::vector<ObservedObstacle> seen{{7, {5.0, 0.5}, {0, 0}, 0.3}};
  for (int k = 0; k < 50; ++k) f.follow(kStart, seen, 0, 0.1);
  EXPECT_FALSE(f.rerouted());
}

TEST(SafetyFilter, ARobotTouchingAWallMayLeaveIt) {
  // A wall x >= 5; the robot (radius 0.5) at x = 4.6 touches it (gap 0.4 < 0.5). The
  // plan steps straight along the wall; every move starts in contact, so before the
  // escape rule each was as bad as staying and the filter kept the robot there.
  StaticMap m;
  m.polygons.push_back({{{5, 0}, {10, 0}, {10, 10}, {5, 10}}});
  PlanningProblem pr;
  pr.robot = {4.6, 5.0};
  pr.robot_radius = 0.5;
  pr.max_speed = 0.3;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.statics = &m;
  std::vector<Vec2> path{pr.robot, {4.6, 5.3}};
  ASSERT_TRUE(shieldFirstStep(pr, SafetyParams{}, path));
  ASSERT_EQ(path.size(), 2u);
  // The step it takes ends farther from the wall than the robot is, within one step.
  EXPECT_GT(5.0 - path[1].x, 0.4 + 1e-9);
  EXPECT_LE(distance(pr.robot, path[1]), pr.step() + 1e-12);
  // A step that ends clear of the wall (by more than the margin) is kept as planned.
  std::vector<Vec2> away{pr.robot, {4.3, 5.0}};
  EXPECT_FALSE(shieldFirstStep(pr, SafetyParams{}, away));
  EXPECT_EQ(away[1], (Vec2{4.3, 5.0}));
  // A step deeper into the wall is refused.
  EXPECT_FALSE(stepIsSafe(pr, {4.8, 5.0}, 0.05));
}

}  // namespace
}  // namespace gaplan
