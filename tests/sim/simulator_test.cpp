#include <gtest/gtest.h>

#include "gaplan/baselines/straight.hpp"
#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/io/result_io.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

Scenario empty() {
  Scenario s = table1Scenario(20, 1, 0);
  s.obstacles.clear();
  return s;
}

TEST(Simulator, NoObstaclesThePaperCrossingTakesExactly89Steps) {
  for (const char* name : {"ga", "ga-paper", "straight"}) {
    Scenario s = empty();
    MadePlanner m = makePlanner(name, {}, s);
    ASSERT_TRUE(m.planner) << m.error;
    const RunResult r = simulate(s, *m.planner);
    EXPECT_TRUE(r.reached) << name;
    EXPECT_EQ(r.steps, 89) << name;
    EXPECT_DOUBLE_EQ(r.path_length, 89.0) << name;
    EXPECT_EQ(r.collisions, 0);
    EXPECT_FALSE(std::isfinite(r.min_clearance));  // nothing ever in range
  }
}

TEST(Simulator, HeadOnObstacleIsAvoided) {
  Scenario s = empty();
  Obstacle o;
  o.id = 1;
  o.radius = 1.5;
  o.position = {40, 50};
  o.velocity = {-0.5, 0};
  s.obstacles.push_back(o);
  StraightPlanner straight;
  const RunResult hit = simulate(s, straight);
  EXPECT_EQ(hit.collisions, 1);  // one episode, several steps in contact
  EXPECT_GE(hit.collision_steps, 2);
  for (const char* name : {"ga", "ga-paper"}) {
    MadePlanner m = makePlanner(name, {}, s);
    const RunResult r = simulate(s, *m.planner);
    EXPECT_TRUE(r.reached) << name;
    EXPECT_EQ(r.collisions, 0) << name;
    EXPECT_GT(r.min_clearance, 0.0) << name;
    EXPECT_LE(r.steps, 100) << name;
  }
}

TEST(Simulator, ContactEpisodesAreCountedPerObstacleOverTheWholeStep) {
  // The straight robot (y = 50) passes three still discs: one it crosses (an
  // episode of several steps), one it only grazes between two step ends (a contact
  // that end-point checks would miss), and one it never touches.
  Scenario s = empty();
  auto still = [](std::int64_t id, Vec2 p, double r) {
    Obstacle o;
    o.id = id;
    o.radius = r;
    o.position = p;
    return o;
  };
  s.obstacles = {still(1, {30, 50}, 2.0), still(2, {60.0, 50.9}, 1.0), still(3, {80, 53}, 1.0)};
  // Disc 2 at x = 60: the robot's centre is at x = 59.5 and 60.5 at step ends, both
  // sqrt(0.25 + 0.81) = 1.03 away (no contact), but 0.9 away at x = 60 mid-step.
  StraightPlanner p;
  const RunResult r = simulate(s, p);
  EXPECT_EQ(r.collisions, 2);
  // Disc 1: |x - 30| < 2 for x in (28, 32): the steps ending at 28.5 ... 32.5 touch: 5 steps;
  // disc 2: one step.
  EXPECT_EQ(r.collision_steps, 6);
  EXPECT_NEAR(r.min_clearance, -2.0, 1e-12);
}

TEST(Simulator, ReenteringContactIsANewEpisode) {
  // A disc that oscillates across the robot's line while the robot waits: the
  // `straight` planner with no goal knowledge stays put.
  Scenario s = empty();
  s.robot.goal_knowledge = GoalKnowledge::kNone;
  s.robot.sensor_range = 1.0;  // the goal stays out of sight
  s.max_steps = 40;
  Obstacle o;
  o.id = 7;
  o.radius = 0.5;
  o.track = {{0, {5.5, 52}}, {10, {5.5, 50}}, {20, {5.5, 52}}, {30, {5.5, 50}}, {40, {5.5, 52}}};
  s.obstacles.push_back(o);
  StraightPlanner p;
  const RunResult r = simulate(s, p);
  EXPECT_EQ(r.collisions, 2);  // contact begins twice (near t = 7.5 and t = 27.5)
  EXPECT_EQ(r.final_position, s.robot.start);
}

TEST(Simulator, EachTrackIsItsOwnObstaclesEstimate) {
  // Two recorded tracks in view of the robot at (5.5, 50): id 7 going +x from (10, 52),
  // id 9 going +y from (12, 45), one unit a step. The planner sees each under its own id
  // and radius (file order), at its own detection: born at rest, then the two-point
  // start, exactly (1, 0) and (0, 1).
  struct Spy final : Planner {
    std::vector<ObservedObstacle> seen;
    std::string_view name() const override { return "spy"; }
    void reset(std::uint64_t) override {}
    bool plan(const PlanningProblem& pr, const Deadline&, Plan& out) override {
      out.clear();
      out.path.push_back(pr.robot);
      seen.insert(seen.end(), pr.obstacles.begin(), pr.obstacles.end());
      return true;
    }
  };
  Scenario s = empty();
  s.max_steps = 2;
  Obstacle a, b;
  a.id = 7;
  a.radius = 0.3;
  a.track = {{0, {10, 52}}, {1, {11, 52}}, {2, {12, 52}}};
  b.id = 9;
  b.radius = 0.6;
  b.track = {{0, {12, 45}}, {1, {12, 46}}, {2, {12, 47}}};
  s.obstacles = {a, b};
  Spy spy;
  simulate(s, spy);
  ASSERT_EQ(spy.seen.size(), 4u);
  const struct {
    std::int64_t id;
    double radius;
    Vec2 position, velocity;
  } want[] = {{7, 0.3, {10, 52}, {0, 0}},
              {9, 0.6, {12, 45}, {0, 0}},
              {7, 0.3, {11, 52}, {1, 0}},
              {9, 0.6, {12, 46}, {0, 1}}};
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(spy.seen[k].id, want[k].id);
    EXPECT_EQ(spy.seen[k].radius, want[k].radius);
    EXPECT_EQ(spy.seen[k].position, want[k].position);
    EXPECT_EQ(spy.seen[k].velocity, want[k].velocity);
  }
}

TEST(Simulator, TrackVelocityIsTheTrackersEstimateOfWhatWasSeen) {
  struct Spy final : Planner {
    std::vector<Vec2> seen;
    std::string_view name() const override { return "spy"; }
    void reset(std::uint64_t) override {}
    bool plan(const PlanningProblem& pr, const Deadline&, Plan& out) override {
      out.clear();
      out.path.push_back(pr.robot);
      for (const auto& o : pr.obstacles) seen.push_back(o.velocity);
      return true;
    }
  };
  Scenario s = empty();
  s.max_steps = 3;
  Obstacle o;
  o.id = 1;
  o.radius = 0.3;
  o.track = {{0, {10, 50}}, {1, {11, 50}}, {2, {13, 51}}, {3, {13, 51}}};
  s.obstacles.push_back(o);
  Spy spy;
  simulate(s, spy);
  ASSERT_EQ(spy.seen.size(), 3u);
  EXPECT_EQ(spy.seen[0], (Vec2{0, 0}));  // first sighting: born at rest
  // The second: the two-point start, exactly the difference of the two detections.
  EXPECT_EQ(spy.seen[1].x, 1.0);
  EXPECT_EQ(spy.seen[1].y, 0.0);
  // The third follows the turn to (2, 1) most of the way.
  EXPECT_GT(spy.seen[2].x, 1.5);
  EXPECT_GT(spy.seen[2].y, 0.5);
  EXPECT_LT(spy.seen[2].y, 1.0);
}

TEST(Simulator, TheRobotNeverLeavesTheWorldNorExceedsItsSpeed) {
  struct Runaway final : Planner {
    std::string_view name() const override { return "runaway"; }
    void reset(std::uint64_t) override {}
    bool plan(const PlanningProblem& pr, const Deadline&, Plan& out) override {
      out.clear();
      out.path = {pr.robot, pr.robot + Vec2{-50, 3}};
      return true;
    }
  };
  Scenario s = empty();
  s.max_steps = 20;
  Runaway p;
  RunOptions opt;
  opt.on_step = [&](const StepRecord& r) {
    EXPECT_LE(distance(r.robot, r.next), 1.0 + 1e-12);
    EXPECT_TRUE(s.world.bounds.contains(r.next));
  };
  const RunResult r = simulate(s, p, opt);
  EXPECT_EQ(r.final_position.x, 0.0);
}

TEST(Simulator, SameSeedSameTrace) {
  const Scenario s = table1Scenario(80, 3, 2);
  auto trace = [&](std::uint64_t seed) {
    Scenario t = s;
    t.planner.seed = seed;
    GaPlanner ga;
    std::string out;
    RunOptions opt;
    opt.on_step = [&](const StepRecord& r) { out += traceLine(r) + "\n"; };
    simulate(t, ga, opt);
    return out;
  };
  EXPECT_EQ(trace(5), trace(5));
  EXPECT_NE(trace(5), trace(6));
}

}  // namespace
}  // namespace gaplan
