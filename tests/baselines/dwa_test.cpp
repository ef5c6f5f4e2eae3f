#include "gaplan/baselines/dwa.hpp"

#include <gtest/gtest.h>

#include "crossing_fixture.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "gaplan/geometry/random.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

using testing::crossing;

TEST(Dwa, NeverExceedsMaxSpeed) {
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    PlanningProblem pr = crossing({rng.uniform(5, 95), rng.uniform(5, 95)},
                                  {rng.uniform(0, 100), rng.uniform(0, 100)});
    pr.max_speed = rng.uniform(0.5, 2.0);
    pr.time_step = rng.uniform(0.2, 1.5);
    std::vector<ObservedObstacle> obs;
    for (int i = 0; i < 10; ++i)
      obs.push_back({i,
                     pr.robot + Vec2{rng.uniform(-15, 15), rng.uniform(-15, 15)},
                     {rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)},
                     rng.uniform(0.5, 2.0)});
    pr.obstacles = obs;
    DwaPlanner dwa;
    Plan plan;
    ASSERT_TRUE(dwa.plan(pr, plan));
    EXPECT_LE(norm(dwa.chosen()), pr.max_speed * (1 + 1e-12));
    ASSERT_GE(plan.path.size(), 2u);
    EXPECT_EQ(plan.path[0], pr.robot);
    for (std::size_t k = 1; k < plan.path.size(); ++k)
      EXPECT_LE(distance(plan.path[k - 1], plan.path[k]), pr.step() * (1 + 1e-12)) << trial;
  }
}

TEST(Dwa, GoesStraightAtFullSpeedWhenNothingIsNear) {
  DwaPlanner dwa;
  const PlanningProblem pr = crossing({10, 50}, {90, 50});
  Plan plan;
  ASSERT_TRUE(dwa.plan(pr, plan));
  EXPECT_NEAR(dwa.chosen().x, 1.0, 1e-12);
  EXPECT_NEAR(dwa.chosen().y, 0.0, 1e-12);
  // The rollout: one point per second over the 2 s horizon.
  ASSERT_EQ(plan.path.size(), 3u);
  EXPECT_NEAR(plan.path[2].x, 12.0, 1e-12);
}

TEST(Dwa, ChosenRolloutClearsAHeadOnObstacle) {
  DwaPlanner dwa;
  PlanningProblem pr = crossing({50, 50}, {90, 50});
  const std::vector<ObservedObstacle> obs{{1, {54, 50}, {-0.5, 0}, 1.0}};
  pr.obstacles = obs;
  Plan plan;
  ASSERT_TRUE(dwa.plan(pr, plan));
  // Brute force over the horizon: the gap stays above the margin.
  const Vec2 v = dwa.chosen();
  const double horizon = dwa.params().horizon;
  for (int i = 0; i <= 4000; ++i) {
    const double t = horizon * i / 4000;
    EXPECT_GE(distance(pr.robot + v * t, obs[0].position + obs[0].velocity * t) - obs[0].radius,
              dwa.params().margin - 1e-9);
  }
  EXPECT_GT(norm(v), 0.0);
}

TEST(Dwa, ClearanceIsScoredOverTheRolloutNotAtItsStart) {
  // A still disc of radius 0.5 at (53, 52), up and ahead of a robot at (50, 50) heading
  // for (90, 50); reach 0.5 + margin 0.1. Straight on at 1 passes it (no contact within
  // the 2 s horizon) but comes to (52, 50), sqrt 5 - 0.6 = 1.64 from touching, where it
  // starts 3.6 - 0.6 = 3.0 away (the cap). Scored over the rollout, a turn down, away
  // from it, keeps more room; scored at the start every candidate has the same
  // clearance and straight on wins on heading and speed.
  DwaPlanner dwa;
  PlanningProblem pr = crossing({50, 50}, {90, 50});
  const std::vector<ObservedObstacle> obs{{1, {53, 52}, {0, 0}, 0.5}};
  pr.obstacles = obs;
  Plan plan;
  ASSERT_TRUE(dwa.plan(pr, plan));
  const Vec2 v = dwa.chosen();
  EXPECT_LT(v.y, 0.0);
  auto rolloutGap = [&](Vec2 u) {
    double gap = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 4000; ++i)
      gap = std::min(gap, distance(pr.robot + u * (2.0 * i / 4000), obs[0].position) - 0.6);
    return gap;
  };
  EXPECT_NEAR(rolloutGap({1, 0}), std::sqrt(5.0) - 0.6, 1e-12);
  EXPECT_GT(rolloutGap(v), rolloutGap({1, 0}));
}

TEST(Dwa, AccelerationLimitKeepsTheWindow) {
  DwaParams p;
  p.max_accel = 0.25;
  DwaPlanner dwa(p);
  dwa.reset(1);
  PlanningProblem pr = crossing({10, 50}, {90, 50});
  Plan plan;
  Vec2 last;
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(dwa.plan(pr, plan));
    EXPECT_LE(norm(dwa.chosen() - last), 0.25 + 1e-9) << k;
    last = dwa.chosen();
    pr.robot = plan.path[1];
  }
  EXPECT_GT(last.x, 0.5);  // it did speed up towards the goal
}

TEST(Dwa, EmptySuiteRunTakesTheStraightLine) {
  Scenario s = table1Scenario(20, 1, 0);
  s.obstacles.clear();
  DwaPlanner dwa;
  const RunResult r = simulate(s, dwa);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 89);  // 89 units at one unit per step
  EXPECT_EQ(r.collisions, 0);
}

TEST(Dwa, ParamsNameTheBadField) {
  DwaParams p;
  EXPECT_EQ(applyDwaParams({{"horizon", 2.0}, {"max_accel", 0.5}}, p), "");
  EXPECT_DOUBLE_EQ(p.horizon, 2.0);
  EXPECT_NE(applyDwaParams({{"clearance_cap", 0.0}}, p).find("clearance_cap"), std::string::npos);
  EXPECT_NE(applyDwaParams({{"nope", 1.0}}, p).find("nope"), std::string::npos);
}

}  // namespace
}  // namespace gaplan
