// Properties over many random small scenarios (fixed seeds, so a failure replays):
// the robot's speed and the world's walls hold, planned paths are continuous and
// start at the robot, the GA's best cost never rises within a cycle, and contact
// counting agrees with a brute-force fine-step check.

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <string>
#include <vector>

#include "gaplan/geometry/bezier.hpp"
#include "gaplan/geometry/random.hpp"
#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan {
namespace {

constexpr int kScenarios = 40;

// A small random world: 20-60 units a side, 0-14 discs, some of them tracks.
Scenario randomScenario(std::uint64_t seed) {
  Rng rng(Rng::mix(seed, 0x5eed));
  Scenario s;
  const double w = rng.uniform(20, 60), h = rng.uniform(20, 60);
  const Vec2 lo{rng.uniform(-50, 50), rng.uniform(-50, 50)};
  s.world.bounds = {lo, lo + Vec2{w, h}};
  s.world.walls = rng.uniform() < 0.7 ? Walls::kBounce : Walls::kOpen;
  s.time_step = rng.uniform(0.5, 1.5);
  s.max_steps = 40;
  s.robot.max_speed = rng.uniform(0.5, 2.0);
  s.robot.radius = rng.uniform() < 0.5 ? 0.0 : rng.uniform(0.1, 1.0);
  s.robot.sensor_range = rng.uniform(4.0, 12.0);
  auto inside = [&] { return lo + Vec2{rng.uniform(0, w), rng.uniform(0, h)}; };
  s.robot.start = inside();
  s.robot.goal = inside();
  const int n = rng.belowInt(15);
  for (int i = 0; i < n; ++i) {
    Obstacle o;
    o.id = i + 1;
    o.radius = rng.uniform(0.3, 3.0);
    if (rng.uniform() < 0.75) {
      o.position = inside();
      o.velocity = {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
    } else {
      double t = rng.uniform(-5, 10);
      Vec2 p = inside();
      for (int k = 0, m = 1 + rng.belowInt(6); k < m; ++k) {
        o.track.push_back({t, p});
        t += rng.uniform(0.3, 8.0);
        p += Vec2{rng.uniform(-4, 4), rng.uniform(-4, 4)};
      }
    }
    s.obstacles.push_back(o);
  }
  s.planner.seed = seed;
  return s;
}

ParamSet smallGa() { return {{"population", 12.0}, {"generations", 6.0}}; }

struct Step {
  Vec2 robot, next;
  bool contact;
};

RunResult runRecorded(const Scenario& s, const std::string& planner, const ParamSet& params,
                      std::vector<Step>& steps,
                      const std::function<void(const StepRecord&)>& also = {}) {
  MadePlanner made = makePlanner(planner, params, s);
  EXPECT_TRUE(made.planner) << made.error;
  RunOptions opts;
  opts.on_step = [&](const StepRecord& r) {
    steps.push_back({r.robot, r.next, r.contact});
    if (also) also(r);
  };
  return simulate(s, *made.planner, opts);
}

TEST(Properties, RobotNeverTooFastNeverOutsideAndPathsStartAtRobot) {
  for (const std::string planner : {"ga", "ga-paper", "straight"}) {
    for (int k = 0; k < kScenarios; ++k) {
      const Scenario s = randomScenario(k);
      const double step = s.step();
      std::vector<Step> steps;
      runRecorded(s, planner, planner == "straight" ? ParamSet{} : smallGa(), steps,
                  [&](const StepRecord& r) {
                    SCOPED_TRACE(planner + " scenario " + std::to_string(k) + " step " +
                                 std::to_string(r.step));
                    EXPECT_LE(distance(r.robot, r.next), step * (1 + 1e-12));
                    EXPECT_TRUE(s.world.bounds.contains(r.next));
                    ASSERT_NE(r.plan, nullptr);
                    ASSERT_FALSE(r.plan->path.empty());
                    EXPECT_EQ(r.plan->path.front().x, r.robot.x);
                    EXPECT_EQ(r.plan->path.front().y, r.robot.y);
                    for (std::size_t i = 1; i < r.plan->path.size(); ++i)
                      EXPECT_LE(distance(r.plan->path[i - 1], r.plan->path[i]), step * (1 + 1e-9))
                          << "point " << i;
                    // The GA's best cost never rises within a cycle.
                    for (std::size_t g = 1; g < r.plan->history.size(); ++g)
                      EXPECT_LE(r.plan->history[g].min, r.plan->history[g - 1].min)
                          << "generation " << g;
                  });
      EXPECT_FALSE(steps.empty());
    }
  }
}

TEST(Properties, GaCellsAreConnectedAndStartAtTheCentre) {
  for (int k = 0; k < kScenarios; ++k) {
    const Scenario s = randomScenario(100 + k);
    std::vector<ObservedObstacle> seen;
    for (const auto& o : s.obstacles) {
      const auto st = stateAt(o, s.world, 0.0);
      if (st) seen.push_back({o.id, st->p, st->v, o.radius});
    }
    PlanningProblem pr;
    pr.robot = s.robot.start;
    pr.robot_radius = s.robot.radius;
    pr.max_speed = s.robot.max_speed;
    pr.time_step = s.time_step;
    pr.sensor_range = s.robot.sensor_range;
    pr.bounds = s.world.bounds;
    pr.goal.position = s.robot.goal;
    pr.obstacles = seen;
    GaParams p;
    p.population = 12;
    GaPlanner ga(p, k);
    ga.initialise(pr);
    const Cell centre = ga.localMap()->centre();
    const int size = ga.localMap()->size();
    double best = ga.best().cost;
    for (int g = 0; g <= 8; ++g) {
      if (g > 0) ga.generation();
      SCOPED_TRACE("scenario " + std::to_string(k) + " generation " + std::to_string(g));
      for (const auto& ind : ga.population()) {
        ASSERT_FALSE(ind.cells.empty());
        EXPECT_EQ(ind.cells.front(), centre);
        for (std::size_t i = 1; i < ind.cells.size(); ++i) {
          EXPECT_LE(chebyshev(ind.cells[i - 1], ind.cells[i]), 1) << "cell " << i;  // 0: a wait
          EXPECT_TRUE(ind.cells[i].x >= 0 && ind.cells[i].y >= 0 && ind.cells[i].x < size &&
                      ind.cells[i].y < size);
        }
      }
      EXPECT_LE(ga.best().cost, best);
      best = ga.best().cost;
    }
  }
}

// Contact episodes by sampling every step at kSub instants: a contact is a centre
// distance below the sum of the radii, or a disc that reaches the world's boundary
// (its gap to a wall at most its radius); an episode starts each time one begins.
struct Brute {
  int collisions = 0, collision_steps = 0;
};
Brute bruteContacts(const Scenario& s, const std::vector<Step>& steps) {
  constexpr int kSub = 1000;
  Brute b;
  std::vector<char> was(s.obstacles.size(), 0);
  char was_wall = 0;
  const Bounds& w = s.world.bounds;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    bool any = false;
    for (int j = 0; j <= kSub; ++j) {
      const double f = static_cast<double>(j) / kSub;
      const double t = (static_cast<double>(k) + f) * s.time_step;
      const Vec2 r = steps[k].robot + (steps[k].next - steps[k].robot) * f;
      const double gap = std::min({r.x - w.min.x, w.max.x - r.x, r.y - w.min.y, w.max.y - r.y});
      const bool wall = s.robot.radius > 0 && gap <= s.robot.radius;
      if (wall && !was_wall) ++b.collisions;
      if (wall) any = true;
      if (j < kSub || k + 1 == steps.size()) was_wall = wall;
      for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
        const auto st = stateAt(s.obstacles[i], s.world, t);
        const bool c = st && distance(st->p, r) < s.robot.radius + s.obstacles[i].radius;
        if (c && !was[i]) ++b.collisions;
        if (c) any = true;
        // The instant shared with the next step is sampled again there.
        if (j < kSub || k + 1 == steps.size()) was[i] = c;
      }
    }
    if (any) ++b.collision_steps;
  }
  return b;
}

TEST(Properties, ContactCountingAgreesWithFineSteps) {
  int with_contacts = 0;
  for (const std::string planner : {"straight", "ga"}) {
    for (int k = 0; k < kScenarios; ++k) {
      Scenario s = randomScenario(200 + k);
      s.max_steps = 25;
      std::vector<Step> steps;
      const RunResult r =
          runRecorded(s, planner, planner == "straight" ? ParamSet{} : smallGa(), steps);
      const Brute b = bruteContacts(s, steps);
      SCOPED_TRACE(planner + " scenario " + std::to_string(200 + k));
      EXPECT_EQ(r.collisions, b.collisions);
      EXPECT_EQ(r.collision_steps, b.collision_steps);
      with_contacts += r.collisions > 0;
    }
  }
  EXPECT_GT(with_contacts, 5);  // the check must see contacts to mean anything
}

}  // namespace
}  // namespace gaplan
