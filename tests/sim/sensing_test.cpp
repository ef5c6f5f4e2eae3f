#include <gtest/gtest.h>

#include <vector>

#include "gaplan/baselines/straight.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

// Every step's visible obstacles.
std::vector<std::vector<ObservedObstacle>> seen(const Scenario& s, RunResult* out = nullptr) {
  std::vector<std::vector<ObservedObstacle>> steps;
  RunOptions opt;
  opt.on_step = [&](const StepRecord& r) {
    steps.emplace_back(r.visible.begin(), r.visible.end());
  };
  MadePlanner m = makePlanner(s);
  EXPECT_TRUE(m.planner) << m.error;
  const RunResult r = simulate(s, *m.planner, opt);
  if (out) *out = r;
  return steps;
}

bool same(const ObservedObstacle& a, const ObservedObstacle& b) {
  return a.id == b.id && a.position == b.position && a.velocity == b.velocity &&
         a.radius == b.radius && a.covariance.pp == b.covariance.pp &&
         a.covariance.pv == b.covariance.pv && a.covariance.vv == b.covariance.vv;
}

Scenario crossing() {
  Scenario s = table1Scenario(200, 1, 3);
  s.planner.name = "ga";
  s.max_steps = 60;
  return s;
}

TEST(Sensing, ExactSensingSeesTheTruthNow) {
  const Scenario s = crossing();
  const auto steps = seen(s);
  ASSERT_FALSE(steps.empty());
  std::size_t n = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    for (const auto& o : steps[k]) {
      const Obstacle& truth =
          s.obstacles[static_cast<std::size_t>(o.id - 1)];  // table1 ids are 1..n
      const auto st = stateAt(truth, s.world, k * s.time_step);
      ASSERT_TRUE(st);
      EXPECT_EQ(o.position, st->p);
      EXPECT_EQ(o.velocity, st->v);
      EXPECT_EQ(o.covariance.pp, 0.0);
      EXPECT_EQ(o.covariance.vv, 0.0);
      ++n;
    }
  }
  EXPECT_GT(n, 100u);
}

TEST(Sensing, ANoiselessGivenSensorIsTheExactOne) {
  // "sensing" with nothing to do: the same problems and the same run as none.
  const Scenario exact = crossing();
  Scenario quiet = exact;
  quiet.sensing = SensingSpec{};
  quiet.sensing->seed = 99;
  RunResult a, b;
  const auto sa = seen(exact, &a), sb = seen(quiet, &b);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].size(), sb[k].size()) << k;
    for (std::size_t i = 0; i < sa[k].size(); ++i)
      EXPECT_TRUE(same(sa[k][i], sb[k][i])) << k << " " << i;
  }
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.path_length, b.path_length);
}

Scenario oneMover() {
  Scenario s = table1Scenario(0, 1, 0);
  s.world.walls = Walls::kOpen;
  s.planner.name = "straight";
  s.max_steps = 40;
  Obstacle o;
  o.id = 7;
  o.radius = 1.0;
  // Ahead of the robot (x = 5.5 + k at step k): within sensor range plus radius (16)
  // from step 15 to step 38.
  o.position = {40.0, 48.0};
  o.velocity = {-0.3, 0.2};
  s.obstacles.push_back(o);
  return s;
}

TEST(Sensing, LateGivenDetectionsArePredictedToNow) {
  Scenario s = oneMover();
  s.sensing = SensingSpec{};
  s.sensing->latency = 3;
  const auto steps = seen(s);
  ASSERT_GE(steps.size(), 36u);
  int visible = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (steps[k].empty()) continue;
    ASSERT_EQ(steps[k].size(), 1u) << k;
    ++visible;
    // Detected 3 steps back (when it was in range of where the robot was then).
    const Vec2 then = s.obstacles[0].position + s.obstacles[0].velocity * double(k - 3);
    EXPECT_LE(distance(then, Vec2{5.5 + double(k) - 3.0, 50.0}), 16.0) << k;
    const Vec2 truth = s.obstacles[0].position + s.obstacles[0].velocity * double(k);
    EXPECT_NEAR(steps[k][0].position.x, truth.x, 1e-12);
    EXPECT_NEAR(steps[k][0].position.y, truth.y, 1e-12);
    EXPECT_EQ(steps[k][0].velocity, s.obstacles[0].velocity);
  }
  EXPECT_GE(visible, 15);
}

TEST(Sensing, EstimatedVelocitiesConvergeAndLateOnesArePredicted) {
  Scenario s = oneMover();
  s.sensing = SensingSpec{};
  s.sensing->latency = 2;
  s.sensing->velocity = VelocitySource::kEstimated;
  const auto steps = seen(s);
  ASSERT_GE(steps.size(), 36u);
  const auto& o = steps[35];  // detected since about step 17
  ASSERT_EQ(o.size(), 1u);
  const Vec2 truth = s.obstacles[0].position + s.obstacles[0].velocity * 35.0;
  EXPECT_NEAR(o[0].velocity.x, -0.3, 1e-3);
  EXPECT_NEAR(o[0].velocity.y, 0.2, 1e-3);
  EXPECT_NEAR(o[0].position.x, truth.x, 1e-3);
  EXPECT_NEAR(o[0].position.y, truth.y, 1e-3);
  EXPECT_GT(o[0].covariance.pp, 0.0);
}

TEST(Sensing, NoisyRunsRepeatPerSeedAndContactsAreTheTruths) {
  Scenario s = crossing();
  s.planner.name = "straight";  // blind: its contacts do not depend on what it sees
  const RunResult exact = [&] {
    RunResult r;
    seen(s, &r);
    return r;
  }();
  s.sensing = SensingSpec{.position_noise = 0.5,
                          .dropout = 0.2,
                          .latency = 1,
                          .velocity = VelocitySource::kEstimated,
                          .seed = 5};
  RunResult a, b, c;
  const auto sa = seen(s, &a), sb = seen(s, &b);
  s.sensing->seed = 6;
  const auto sc = seen(s, &c);
  ASSERT_EQ(sa.size(), sb.size());
  bool differs = false;
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].size(), sb[k].size());
    for (std::size_t i = 0; i < sa[k].size(); ++i) EXPECT_TRUE(same(sa[k][i], sb[k][i]));
    differs = differs || sa[k].size() != sc[k].size() ||
              (!sa[k].empty() && !(sa[k][0].position == sc[k][0].position));
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.collisions, exact.collisions);
  EXPECT_EQ(c.collisions, exact.collisions);
  EXPECT_EQ(a.collision_steps, exact.collision_steps);
}

TEST(Sensing, PedestrianTracksAreEstimatedWithoutSensing) {
  Scenario s = oneMover();
  s.obstacles[0].track = {{0.0, {40.0, 48.0}}, {100.0, {10.0, 68.0}}};  // -0.3, 0.2 per s
  const auto steps = seen(s);
  ASSERT_GE(steps.size(), 36u);
  std::size_t first = 0;
  while (first < steps.size() && steps[first].empty()) ++first;
  ASSERT_LT(first, 20u);
  EXPECT_EQ(steps[first][0].velocity,
            (Vec2{}));  // born at rest, as the last-sighting difference was
  ASSERT_EQ(steps[35].size(), 1u);
  EXPECT_NEAR(steps[35][0].velocity.x, -0.3, 1e-6);
  EXPECT_NEAR(steps[35][0].velocity.y, 0.2, 1e-6);
  EXPECT_GT(steps[35][0].covariance.vv, 0.0);
}

}  // namespace
}  // namespace gaplan
