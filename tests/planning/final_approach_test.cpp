#include "gaplan/planning/final_approach.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "gaplan/planning/safety.hpp"

namespace gaplan {
namespace {

// A unit step (speed 1, 1 s cycles) from the origin in the default 100 x 100 bounds
// shifted so that the origin is well inside.
struct Fixture {
  std::vector<ObservedObstacle> obstacles;
  PlanningProblem pr;
  Fixture(Vec2 goal, double tolerance) {
    pr.robot = {0, 0};
    pr.bounds = {{-50, -50}, {50, 50}};
    pr.goal.position = goal;
    pr.goal.tolerance = tolerance;
  }
  void add(Vec2 p, Vec2 v, double r) {
    obstacles.push_back({static_cast<std::int64_t>(obstacles.size() + 1), p, v, r});
    pr.obstacles = obstacles;
  }
};

void expectPath(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_NEAR(got[k].x, want[k].x, 1e-12) << "point " << k;
    EXPECT_NEAR(got[k].y, want[k].y, 1e-12) << "point " << k;
  }
}

TEST(MoveIsSafe, ChecksTheObstaclesWhereTheyWillBe) {
  // A disc of radius 0.5 from (2, 0) at speed 1 towards the robot, which waits at the
  // origin: over the first cycle it comes to (1, 0), 0.5 clear; over the second to
  // the origin itself.
  Fixture f({10, 0}, 0.0);
  f.add({2, 0}, {-1, 0}, 0.5);
  EXPECT_TRUE(moveIsSafe(f.pr, {0, 0}, {0, 0}, 0.0, 0.05));
  EXPECT_TRUE(stepIsSafe(f.pr, {0, 0}, 0.05));
  EXPECT_FALSE(moveIsSafe(f.pr, {0, 0}, {0, 0}, 1.0, 0.05));
  // Stepping back to (-1, 0) over the second cycle keeps 0.5 (the disc ends at the origin).
  EXPECT_TRUE(moveIsSafe(f.pr, {0, 0}, {-1, 0}, 1.0, 0.05));
  EXPECT_FALSE(moveIsSafe(f.pr, {0, 0}, {-1, 0}, 1.0, 0.6));
}

TEST(FinalApproach, StopsAtTheArrivalDiscNotAtTheGoal) {
  // 2.3 to go and 0.5 of tolerance: two full steps straight at the goal end 0.3 from it.
  Fixture f({2.3, 0}, 0.5);
  std::vector<Vec2> path{{9, 9}};
  ASSERT_EQ(finalApproach(f.pr, ApproachParams{}, 4, path), 2);
  expectPath(path, {{0, 0}, {1, 0}, {2, 0}});
  // Without a tolerance the third step lands on the goal itself.
  f.pr.goal.tolerance = 0.0;
  ASSERT_EQ(finalApproach(f.pr, ApproachParams{}, 4, path), 3);
  expectPath(path, {{0, 0}, {1, 0}, {2, 0}, {2.3, 0}});
}

TEST(FinalApproach, FindsNothingWithinTooSmallABound) {
  Fixture f({2.3, 0}, 0.5);
  std::vector<Vec2> path{{9, 9}};
  EXPECT_EQ(finalApproach(f.pr, ApproachParams{}, 1, path), 0);
  expectPath(path, {{9, 9}});  // untouched
  ApproachParams one;
  one.max_steps = 1;
  EXPECT_EQ(finalApproach(f.pr, one, 4, path), 0);
  expectPath(path, {{9, 9}});
}

TEST(FinalApproach, ArrivesBesideAGoalAnObstacleCovers) {
  // A disc of radius 0.55 resting at (1.9, 0) covers the goal (1.4, 0), 0.5 from its
  // centre; the step to (1, 0) is 0.35 clear of it and 0.4 from the goal, within the
  // tolerance: one step. With no tolerance the goal is never free.
  Fixture f({1.4, 0}, 0.5);
  f.add({1.9, 0}, {0, 0}, 0.55);
  std::vector<Vec2> path;
  ASSERT_EQ(finalApproach(f.pr, ApproachParams{}, 4, path), 1);
  expectPath(path, {{0, 0}, {1, 0}});
  f.pr.goal.tolerance = 0.0;
  EXPECT_EQ(finalApproach(f.pr, ApproachParams{}, 4, path), 0);
}

TEST(FinalApproach, WaitsForAnObstacleToPass) {
  // The goal is a step away; a disc of radius 0.3 coming down x = 1 at speed 1 is at
  // (1, -0.1) after the first cycle, on the goal. With the four axis headings the only
  // two-step ways are the straight one (unsafe) and waiting first: the wait keeps 0.7
  // (the disc passes (1, 0) one away), and the move over the second cycle, with the
  // disc going from (1, -0.1) to (1, -1.1), is nearest at a quarter of the way:
  // relative position (0.55, -0.55), 0.778 apart, 0.478 clear.
  Fixture f({1, 0}, 0.0);
  f.add({1, 0.9}, {0, -1}, 0.3);
  ApproachParams p;
  p.headings = 4;
  std::vector<Vec2> path;
  ASSERT_EQ(finalApproach(f.pr, p, 4, path), 2);
  expectPath(path, {{0, 0}, {0, 0}, {1, 0}});
}

TEST(FinalApproach, StaysInsideTheWorld) {
  // A review's input: near the east edge of a 10 x 10 world, two discs about the goal;
  // a robot of radius 0 (the bounds are not in its move check). Every point of the
  // approach lies inside the world (it once went to x = 10.51, which the simulator
  // would have clamped).
  PlanningProblem pr;
  pr.robot = {9.8003, 3.1687};
  pr.bounds = {{0, 0}, {10, 10}};
  pr.goal.position = {9.3325, 4.5053};
  pr.goal.tolerance = 0.02;
  std::vector<ObservedObstacle> seen{{1, {9.5709, 3.8062}, {-0.1964, -0.0464}, 0.5027},
                                     {2, {8.9380, 4.9886}, {0.1076, 0.0988}, 0.5761}};
  pr.obstacles = seen;
  std::vector<Vec2> path{pr.robot};
  ApproachParams a;
  finalApproach(pr, a, a.max_steps, path);
  for (const Vec2 q : path) EXPECT_TRUE(pr.bounds.contains(q)) << q.x << ", " << q.y;
}

TEST(FinalApproach, GivesUpAtAPassedDeadline) {
  // A disc of radius 1.5 on the goal (3, 0), leaving it upwards at 0.25 a cycle: the
  // arrival disc's lowest point (3, -0.45) is first 1.55 clear (radius + margin) after
  // 4.4 cycles, so the limits 3 and 4 find no arrival (thousands of moves) and 5 does.
  // With a deadline already passed the search gives up at its first look at the clock
  // (after 64 moves) and leaves the path alone.
  Fixture f({3, 0}, 0.5);
  f.add({3, 0}, {0, 0.25}, 1.5);
  ApproachParams a;
  a.max_steps = 8;
  a.max_moves = 20000;
  std::vector<Vec2> path{f.pr.robot};
  ASSERT_EQ(finalApproach(f.pr, a, 8, path), 5);
  // The default budget of moves (1000) gives up before the limit 5 is reached.
  std::vector<Vec2> budget{f.pr.robot};
  EXPECT_EQ(finalApproach(f.pr, ApproachParams{.max_steps = 8}, 8, budget), 0);
  EXPECT_EQ(budget.size(), 1u);
  std::vector<Vec2> late{f.pr.robot};
  EXPECT_EQ(finalApproach(f.pr, a, 8, late,
                          Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1))),
            0);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0], f.pr.robot);
}

TEST(ShortenWaits, AWaitWithNothingInTheWayIsSkipped) {
  // The plan waits a step, then goes east a step a cycle: (2, 0), two moves after the
  // wait, is reached at step 3; straight there it takes 2, and the plan goes on from it.
  Fixture f({50, 0}, 0.5);
  std::vector<Vec2> path{{0, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  std::vector<Vec2> scratch;
  EXPECT_TRUE(shortenWaits(f.pr, ApproachParams{}, 2, path, scratch));
  expectPath(path, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
}

TEST(ShortenWaits, APlanThatGoesOnSoonerIntoADiscIsKept) {
  // A disc of radius 0.5 coming down x = 3 at 2 a cycle, at (3, 0) at t = 2.5. Straight
  // to (2, 0) by t = 2 is clear (then the disc is at (3, 1), 0.91 off), but the plan's
  // next move (2, 0) -> (3, 0) would then run over [2, 3] and come within 0.45 of its
  // centre at t = 2.6; at its own time, [3, 4], the disc is below (0.91 off at the
  // start), and a cycle earlier, [1, 2], above (0.5 off at the end): only the time the
  // repair gives it is unsafe.
  Fixture f({50, 0}, 0.5);
  f.add({3, 5}, {0, -2}, 0.5);
  std::vector<Vec2> path{{0, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  const std::vector<Vec2> plan = path;
  ASSERT_TRUE(moveIsSafe(f.pr, {2, 0}, {3, 0}, 3.0, 0.05));
  ASSERT_TRUE(moveIsSafe(f.pr, {2, 0}, {3, 0}, 1.0, 0.05));
  ASSERT_FALSE(moveIsSafe(f.pr, {2, 0}, {3, 0}, 2.0, 0.05));
  ASSERT_TRUE(moveIsSafe(f.pr, {1, 0}, {2, 0}, 1.0, 0.05));  // the repair's own moves are clear
  std::vector<Vec2> scratch;
  EXPECT_FALSE(shortenWaits(f.pr, ApproachParams{}, 2, path, scratch));
  expectPath(path, plan);
}

TEST(ShortenWaits, APlanWithoutAWaitIsLeftAlone) {
  Fixture f({50, 0}, 0.5);
  std::vector<Vec2> path{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  const std::vector<Vec2> plan = path;
  std::vector<Vec2> scratch;
  EXPECT_FALSE(shortenWaits(f.pr, ApproachParams{}, 2, path, scratch));
  expectPath(path, plan);
  // Nor a plan too short to reach the point after its waits.
  std::vector<Vec2> short_plan{{0, 0}, {0, 0}, {1, 0}};
  EXPECT_FALSE(shortenWaits(f.pr, ApproachParams{}, 2, short_plan, scratch));
  EXPECT_EQ(short_plan.size(), 3u);
}

}  // namespace
}  // namespace gaplan
