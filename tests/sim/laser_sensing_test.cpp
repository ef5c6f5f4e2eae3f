#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

struct Seen {
  std::vector<std::vector<ObservedObstacle>> steps;
  RunResult result;
};

Seen drive(const Scenario& s) {
  Seen out;
  RunOptions opt;
  opt.on_step = [&](const StepRecord& r) {
    out.steps.emplace_back(r.visible.begin(), r.visible.end());
  };
  MadePlanner m = makePlanner(s);
  EXPECT_TRUE(m.planner) << m.error;
  out.result = simulate(s, *m.planner, opt);
  return out;
}

Scenario laserCrossing(std::uint64_t sensing_seed, int obstacles = 200) {
  Scenario s = table1Scenario(obstacles, 1, 3);
  s.planner.name = "ga";
  s.max_steps = 40;
  s.sensing = laserSensing(s, 4711);
  s.sensing->seed = sensing_seed;
  return s;
}

TEST(LaserSensing, SameSeedSameRunBitForBit) {
  const Seen a = drive(laserCrossing(5)), b = drive(laserCrossing(5)), c = drive(laserCrossing(6));
  ASSERT_EQ(a.steps.size(), b.steps.size());
  EXPECT_EQ(std::memcmp(&a.result.path_length, &b.result.path_length, sizeof(double)), 0);
  EXPECT_EQ(a.result.collisions, b.result.collisions);
  bool other = false;
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    ASSERT_EQ(a.steps[k].size(), b.steps[k].size()) << k;
    for (std::size_t i = 0; i < a.steps[k].size(); ++i) {
      EXPECT_EQ(a.steps[k][i].position, b.steps[k][i].position) << k;
      EXPECT_EQ(a.steps[k][i].velocity, b.steps[k][i].velocity) << k;
    }
    if (k < c.steps.size() && !c.steps[k].empty() && !a.steps[k].empty())
      other = other || !(c.steps[k][0].position == a.steps[k][0].position);
  }
  EXPECT_TRUE(other);  // another sensing seed, another scan
}

TEST(LaserSensing, ThePlannerSeesTracksNotTheTruth) {
  // The file's obstacles have exact states; the planner is told of tracks: never exactly
  // where an obstacle is, every one with a covariance, and most within a fraction of a
  // disc's radius (1.26 in this row) of one. The tail (BENCHMARKS.md, "Laser sensing")
  // comes from discs cut by max_range or by each other and from tracks that coast.
  const Scenario s = laserCrossing(5, 20);
  const Seen a = drive(s);
  std::size_t told = 0;
  std::vector<double> errs;
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    const double t = static_cast<double>(k) * s.time_step;
    for (const ObservedObstacle& o : a.steps[k]) {
      ++told;
      EXPECT_FALSE(o.exact());
      // Nearest true obstacle: close (it is a track of one) but not exactly there.
      double best = 1e300;
      for (const Obstacle& ob : s.obstacles) {
        const auto st = stateAt(ob, s.world, t);
        if (st) best = std::min(best, distance(st->p, o.position));
      }
      errs.push_back(best);
    }
  }
  EXPECT_GT(told, 20u);
  std::sort(errs.begin(), errs.end());
  EXPECT_GT(errs.front(), 0.0);
  EXPECT_LT(errs[errs.size() / 2], 0.1);  // the median (0.061 when written)
}

}  // namespace
}  // namespace gaplan
