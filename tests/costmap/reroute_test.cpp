// The static field's reroute around discs that shut a way (StaticField::follow) and
// the safety filter's escape from a wall the robot already touches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "gaplan/costmap/static_field.hpp"
#include "gaplan/geometry/random.hpp"
#include "gaplan/planning/safety.hpp"
#include "gaplan/world/robot.hpp"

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

// Brute force: Bellman-Ford to its fixed point over `open` (the goal the source, open
// or not), with the field's 16 moves and its float lengths (StaticField::build).
std::vector<float> bellmanFord(const StaticField& f, const std::vector<std::uint8_t>& open,
                               Vec2 goal) {
  const int w = f.width(), h = f.height();
  const float r = static_cast<float>(f.resolution());
  const float d1 = r, d2 = r * 1.41421356f, d5 = r * 2.23606798f;
  struct Move {
    int dx, dy;
    float len;
  };
  const Move moves[16] = {{1, 0, d1}, {-1, 0, d1},  {0, 1, d1},  {0, -1, d1},
                          {1, 1, d2}, {-1, -1, d2}, {1, -1, d2}, {-1, 1, d2},
                          {2, 1, d5}, {-2, -1, d5}, {2, -1, d5}, {-2, 1, d5},
                          {1, 2, d5}, {-1, -2, d5}, {-1, 2, d5}, {1, -2, d5}};
  const auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  const auto isOpen = [&](int x, int y) { return open[at(x, y)] != 0; };
  std::vector<float> d(open.size(), std::numeric_limits<float>::infinity());
  const int gx = static_cast<int>(goal.x / f.resolution()),
            gy = static_cast<int>(goal.y / f.resolution());
  d[at(gx, gy)] = 0.0f;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!std::isfinite(d[at(x, y)]) || (!isOpen(x, y) && (x != gx || y != gy))) continue;
        for (const Move& m : moves) {
          const int nx = x + m.dx, ny = y + m.dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h || !isOpen(nx, ny)) continue;
          const int sx = m.dx > 0 ? 1 : -1, sy = m.dy > 0 ? 1 : -1;
          if (std::abs(m.dx) == 1 && std::abs(m.dy) == 1 &&
              (!isOpen(x + sx, y) || !isOpen(x, y + sy)))
            continue;
          if (std::abs(m.dx) == 2 && (!isOpen(x + sx, y) || !isOpen(x + sx, y + sy))) continue;
          if (std::abs(m.dy) == 2 && (!isOpen(x, y + sy) || !isOpen(x + sx, y + sy))) continue;
          const float nd = d[at(x, y)] + m.len;
          if (nd < d[at(nx, ny)]) {
            d[at(nx, ny)] = nd;
            changed = true;
          }
        }
      }
  }
  return d;
}

TEST(Reroute, TheWayRoundIsTheFullSearchsAndOnlyItsCellsChange) {
  // Random floors of walls (cells of 0.1 m, the field at 0.05 m), random discs around a
  // robot that never moves, patience 1: every cycle after the first stalls and reroutes
  // from the static way around what it sees then. The rerouted distances equal a
  // brute-force search over the free cells less the shut ones, bit for bit; the static
  // ones stay as they were; with no reroute the distances are the static ones.
  Rng rng(31);
  int rerouted = 0;
  for (int trial = 0; trial < 12; ++trial) {
    StaticMap m;
    m.grid.resolution = 0.1;
    m.grid.width = 50;
    m.grid.height = 30;
    m.grid.occupied.assign(50 * 30, 0);
    for (int wall = 0; wall < 8; ++wall) {  // walls 1 to 2.5 m long, anywhere
      const bool vertical = rng.uniform() < 0.5;
      const int len = 10 + rng.belowInt(16);
      const int x0 = rng.belowInt(vertical ? 50 : 50 - len),
                y0 = rng.belowInt(vertical ? 30 - std::min(len, 29) : 30);
      for (int k = 0; k < len; ++k) {
        const int x = vertical ? x0 : x0 + k, y = vertical ? std::min(29, y0 + k) : y0;
        m.grid.occupied[static_cast<std::size_t>(y) * 50 + x] = 1;
      }
    }
    const Bounds world{{0, 0}, {5.0, 3.0}};
    StaticField f;
    f.build(m, world, 0.15, 0.05, 0.6);
    Vec2 goal;
    for (int k = 0; k < 100 && !f.freeCells()[static_cast<std::size_t>(goal.y / 0.05) * 100 +
                                              static_cast<std::size_t>(goal.x / 0.05)];
         ++k)
      goal = {0.025 + 0.05 * rng.belowInt(100), 0.025 + 0.05 * rng.belowInt(60)};
    f.setGoal(goal);
    const std::vector<std::uint8_t> free(f.freeCells().begin(), f.freeCells().end());
    const std::vector<float> statics(f.toGoalStaticCells().begin(), f.toGoalStaticCells().end());
    ASSERT_EQ(statics, bellmanFord(f, free, goal));
    // A robot the goal is reachable from (a goal inside a wall: the next floor).
    Vec2 robot;
    for (int k = 0; k < 100 && !(std::isfinite(f.toGoal(robot)) && distance(robot, goal) > 1.5);
         ++k)
      robot = {rng.uniform(0.2, 4.8), rng.uniform(0.2, 2.8)};
    if (!std::isfinite(f.toGoal(robot))) continue;
    f.follow(robot, {}, 1, 0.1);  // starts the watch
    bool was_rerouted = false;
    for (int cycle = 0; cycle < 6; ++cycle) {
      std::vector<ObservedObstacle> seen;
      // About the static way ahead (what shuts it; one behind the robot would end the
      // reroute at the next cycle).
      const Vec2 ahead = f.waypoint(robot, 1.2);
      for (int k = 0; k < 3; ++k)
        seen.push_back({k,
                        ahead + Vec2{rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)},
                        {0, 0},
                        rng.uniform(0.1, 0.3)});
      f.follow(robot, seen, 1, 0.1);
      const std::vector<float> now(f.toGoalCells().begin(), f.toGoalCells().end());
      std::vector<std::uint8_t> open = free;
      for (const std::uint32_t i : f.shutCells()) open[i] = 0;
      const std::vector<float> full = bellmanFord(f, open, goal);
      const bool stalled = !was_rerouted;  // else this cycle may have ended the reroute
      was_rerouted = f.rerouted();
      if (!f.rerouted()) {
        EXPECT_EQ(now, statics) << "trial " << trial << ", cycle " << cycle;
        // A stall that shut part of the way and did not reroute: there is none round.
        const bool shut_way =
            std::any_of(f.shutCells().begin(), f.shutCells().end(),
                        [&](std::uint32_t i) { return std::isfinite(statics[i]); });
        const std::size_t cell = static_cast<std::size_t>(robot.y / 0.05) * f.width() +
                                 static_cast<std::size_t>(robot.x / 0.05);
        if (stalled && shut_way) {
          EXPECT_FALSE(std::isfinite(full[cell])) << "trial " << trial << ", cycle " << cycle;
        }
        continue;
      }
      ++rerouted;
      EXPECT_EQ(now, full) << "trial " << trial << ", cycle " << cycle;
      EXPECT_TRUE(std::equal(statics.begin(), statics.end(), f.toGoalStaticCells().begin()));
    }
    // Past where the discs were (and none seen): the static way, every cell.
    if (f.rerouted()) {
      f.follow(goal, {}, 1, 0.1);
      EXPECT_FALSE(f.rerouted());
      EXPECT_TRUE(std::equal(statics.begin(), statics.end(), f.toGoalCells().begin()));
    }
  }
  EXPECT_GT(rerouted, 20) << "the comparison ran too seldom";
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

TEST(SafetyFilter, ARobotWithinTheMarginOfTheBoundaryMayLeaveIt) {
  // No contact yet: 0.02 from the world's edge, under the margin (0.05 of a step). Every
  // move's swept gap starts at 0.02, so before the rule each was as bad as staying.
  PlanningProblem pr;
  pr.robot = {5.0, 0.52};
  pr.robot_radius = 0.5;
  pr.bounds = {{0, 0}, {10, 10}};
  std::vector<Vec2> path{pr.robot, {6.0, 0.52}};  // along the edge
  ASSERT_TRUE(shieldFirstStep(pr, SafetyParams{}, path));
  EXPECT_GT(path[1].y, 0.52 + 0.05);  // away from it by more than the margin
  EXPECT_LE(distance(pr.robot, path[1]), pr.step() + 1e-12);
}

TEST(SafetyFilter, AUnicycleWithinTheMarginOfAWallTurnsAwayFromIt) {
  // A wall y >= 5.52 beside a unicycle of radius 0.5 at (5, 5) facing +x, at rest:
  // 0.02 from it. The command that keeps the gap (straight on) is refused; the one
  // chosen ends farther from the wall than the robot starts (before the rule every
  // command tied and the first candidate, the slowest with the hardest turn, was taken).
  StaticMap m;
  m.polygons.push_back({{{0, 5.52}, {10, 5.52}, {10, 10}, {0, 10}}});
  PlanningProblem pr;
  pr.robot = {5.0, 5.0};
  pr.robot_radius = 0.5;
  pr.bounds = {{0, 0}, {10, 10}};
  pr.statics = &m;
  pr.model = RobotModel::kUnicycle;
  pr.limits = {1.0, 0.5, 1.0};
  VelocityCommand straight;
  straight.v = 1.0;
  const VelocityCommand c = shieldCommand(pr, SafetyParams{}, straight);
  const RobotPose end = poseAfter(pr.model, {pr.robot, pr.heading}, c, pr.time_step);
  EXPECT_GT(m.distance(end.position, 2.0), 0.52);
  EXPECT_GT(std::abs(c.v), 0.0);  // it moves
}

TEST(SafetyFilter, TheCommandCheckCountsTheObstaclesUncertaintyWhenAsked) {
  // A disc ahead whose predicted position is uncertain: at 2 sigmas it reaches the
  // holonomic robot's one-step move, at 0 it does not (hand-worked: the disc at
  // x = 2.2, radius 0.5, sigma 0.3; the move ends at x = 1 with radius 0.5: gap 0.2).
  PlanningProblem pr;
  pr.robot = {0.0, 5.0};
  pr.robot_radius = 0.5;
  pr.bounds = {{-10, 0}, {10, 10}};
  std::vector<ObservedObstacle> seen(1);
  seen[0].position = {2.2, 5.0};
  seen[0].radius = 0.5;
  seen[0].covariance.pp = 0.09;
  pr.obstacles = seen;
  VelocityCommand go;
  go.velocity = {1.0, 0.0};
  SafetyParams bare;
  bare.command_sigmas = 0.0;  // the command check takes the bare radius
  EXPECT_EQ(shieldCommand(pr, bare, go).velocity, (Vec2{1.0, 0.0}));  // 0.2 > 0.05: kept
  SafetyParams wide;
  wide.command_sigmas = 2.0;
  const VelocityCommand c = shieldCommand(pr, wide, go);  // 0.2 - 0.6 < 0.05
  EXPECT_NE(c.velocity, (Vec2{1.0, 0.0}));
  EXPECT_LE(c.velocity.x, 1.0 - 1e-9);
}

}  // namespace
}  // namespace gaplan
