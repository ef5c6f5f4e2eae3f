#include "gaplan/baselines/vo.hpp"

#include <gtest/gtest.h>

#include "crossing_fixture.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gaplan/baselines/time_to_contact.hpp"
#include "gaplan/geometry/random.hpp"

namespace gaplan {
namespace {

using testing::crossing;

// The smallest gap between robot and obstacle over [0, horizon], sampled finely.
double bruteMinGap(Vec2 robot, Vec2 v, const ObservedObstacle& o, double horizon) {
  double best = std::numeric_limits<double>::infinity();
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double t = horizon * i / n;
    best = std::min(best, distance(robot + v * t, o.position + o.velocity * t) - o.radius);
  }
  return best;
}

TEST(TimeToContact, MatchesBruteForce) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 rel{rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const Vec2 vel{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const double reach = rng.uniform(0.5, 3.0);
    const double t = timeToContact(rel, vel, reach);
    // Brute force: the first sample inside the reach, over 50 s.
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 500000; ++i) {
      const double s = 50.0 * i / 500000;
      if (norm(rel - vel * s) < reach) {
        brute = s;
        break;
      }
    }
    if (std::isinf(brute)) {
      EXPECT_TRUE(t > 50.0) << trial;
    } else {
      EXPECT_NEAR(t, brute, 2e-4) << trial;
    }
  }
  EXPECT_EQ(timeToContact({1, 0}, {0, 0}, 2.0), 0.0);            // already overlapping
  EXPECT_TRUE(std::isinf(timeToContact({5, 0}, {-1, 0}, 1.0)));  // moving apart
  EXPECT_DOUBLE_EQ(timeToContact({5, 0}, {1, 0}, 1.0), 4.0);     // head-on: gap 4 at speed 1
}

TEST(Vo, PreferredVelocityWhenNothingIsNear) {
  VoPlanner vo;
  const PlanningProblem pr = crossing({10, 50}, {90, 50});
  Plan plan;
  ASSERT_TRUE(vo.plan(pr, plan));
  EXPECT_EQ(vo.preferred(), (Vec2{1, 0}));
  EXPECT_EQ(vo.chosen(), vo.preferred());
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_EQ(plan.path[0], pr.robot);
  EXPECT_EQ(plan.path[1], (Vec2{11, 50}));
}

TEST(Vo, StopsOnTheGoal) {
  VoPlanner vo;
  const PlanningProblem pr = crossing({89.7, 50}, {90, 50});
  Plan plan;
  ASSERT_TRUE(vo.plan(pr, plan));
  EXPECT_NEAR(vo.chosen().x, 0.3, 1e-12);
  ASSERT_EQ(plan.path.size(), 2u);
  EXPECT_NEAR(distance(plan.path[1], pr.goal.position), 0.0, 1e-12);
}

TEST(Vo, ChosenVelocityIsAdmissibleByBruteForce) {
  Rng rng(99);
  VoParams params;
  int dodged = 0;
  for (int trial = 0; trial < 30; ++trial) {
    PlanningProblem pr = crossing({50, 50}, {90, 50});
    std::vector<ObservedObstacle> obs;
    // One obstacle on a collision course (head-on with some offset), and others around.
    obs.push_back({0,
                   {50 + rng.uniform(4, 10), 50 + rng.uniform(-1, 1)},
                   {-rng.uniform(0.2, 0.6), 0},
                   rng.uniform(0.8, 1.5)});
    for (int i = 1; i < 4; ++i) {
      obs.push_back({i,
                     {50 + rng.uniform(-12, 12), 50 + rng.uniform(-12, 12)},
                     {rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)},
                     rng.uniform(0.8, 1.5)});
    }
    bool overlap = false;
    for (const auto& o : obs)
      overlap |= distance(o.position, pr.robot) < o.radius + params.margin + 0.5;
    if (overlap) continue;
    pr.obstacles = obs;
    VoPlanner vo(params);
    Plan plan;
    ASSERT_TRUE(vo.plan(pr, plan));
    EXPECT_LE(norm(vo.chosen()), pr.max_speed + 1e-12);
    const double t = vo.timeToFirstContact(pr, vo.chosen());
    if (t > params.time_horizon) {
      // Admissible: brute force agrees that nothing comes within the grown radius.
      for (const auto& o : obs)
        EXPECT_GE(bruteMinGap(pr.robot, vo.chosen(), o, params.time_horizon), params.margin - 1e-3)
            << "trial " << trial;
    }
    // Whenever the preferred velocity was admissible it was kept, else it was not kept.
    const bool pref_ok = vo.timeToFirstContact(pr, vo.preferred()) > params.time_horizon;
    EXPECT_EQ(pref_ok, vo.chosen() == vo.preferred()) << "trial " << trial;
    dodged += pref_ok ? 0 : 1;
  }
  EXPECT_GT(dodged, 0);  // the test did exercise avoidance
}

TEST(Vo, KeepsTheAdmissibleCandidateClosestToThePreferred) {
  // Brute force over the same candidate set: preferred, zero, speeds x headings.
  VoParams params;
  params.speeds = 4;
  params.headings = 16;
  PlanningProblem pr = crossing({50, 50}, {90, 50});
  const std::vector<ObservedObstacle> obs{{1, {55, 50.3}, {-0.5, 0}, 1.2},
                                          {2, {53, 46}, {0, 0.4}, 1.0}};
  pr.obstacles = obs;
  VoPlanner vo(params);
  Plan plan;
  ASSERT_TRUE(vo.plan(pr, plan));
  double best = std::numeric_limits<double>::infinity();
  auto check = [&](Vec2 v) {
    if (vo.timeToFirstContact(pr, v) > params.time_horizon)
      best = std::min(best, norm(v - vo.preferred()));
  };
  check(vo.preferred());
  check({});
  for (int i = 1; i <= params.speeds; ++i)
    for (int j = 0; j < params.headings; ++j) {
      const double a = 2.0 * std::numbers::pi * j / params.headings;
      check(Vec2{std::cos(a), std::sin(a)} * (1.0 * i / params.speeds));
    }
  ASSERT_TRUE(std::isfinite(best));
  EXPECT_NEAR(norm(vo.chosen() - vo.preferred()), best, 1e-12);
  EXPECT_NE(vo.chosen(), vo.preferred());
}

TEST(Vo, WithNothingAdmissibleItMaximisesTimeToContact) {
  VoParams params;
  params.speeds = 3;
  params.headings = 12;
  PlanningProblem pr = crossing({50, 50}, {90, 50});
  // A ring of obstacles closing in from every side: every velocity touches one soon.
  std::vector<ObservedObstacle> obs;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 8;
    const Vec2 u{std::cos(a), std::sin(a)};
    obs.push_back({i, pr.robot + u * 4.0, u * -0.5, 1.8});
  }
  pr.obstacles = obs;
  VoPlanner vo(params);
  Plan plan;
  ASSERT_TRUE(vo.plan(pr, plan));
  const double chosen_t = vo.timeToFirstContact(pr, vo.chosen());
  EXPECT_LE(chosen_t, params.time_horizon);
  EXPECT_GE(chosen_t, vo.timeToFirstContact(pr, {}));
  for (int i = 1; i <= params.speeds; ++i)
    for (int j = 0; j < params.headings; ++j) {
      const double a = 2.0 * std::numbers::pi * j / params.headings;
      EXPECT_GE(chosen_t,
                vo.timeToFirstContact(pr, Vec2{std::cos(a), std::sin(a)} * (1.0 * i / 3)));
    }
}

TEST(Vo, ParamsNameTheBadField) {
  VoParams p;
  EXPECT_EQ(applyVoParams({{"time_horizon", 5.0}, {"headings", 36.0}}, p), "");
  EXPECT_DOUBLE_EQ(p.time_horizon, 5.0);
  EXPECT_EQ(p.headings, 36);
  EXPECT_NE(applyVoParams({{"speeds", 0.0}}, p).find("speeds"), std::string::npos);
  EXPECT_NE(applyVoParams({{"bogus", 1.0}}, p).find("bogus"), std::string::npos);
}

}  // namespace
}  // namespace gaplan
