#include "gaplan/suite/table1.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gaplan/geometry/random.hpp"

namespace gaplan {
namespace {

// n discs of one radius, centres uniform in the world but not within radius + 2 of
// the start or the goal, heading uniform, speed uniform in [0.2, 0.6].
void addMovingDiscs(Scenario& s, int n, double radius, Rng& rng) {
  const Bounds& b = s.world.bounds;
  s.obstacles.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Vec2 c;
    do {
      c = {rng.uniform(b.min.x, b.max.x), rng.uniform(b.min.y, b.max.y)};
    } while (distance(c, s.robot.start) < radius + 2.0 || distance(c, s.robot.goal) < radius + 2.0);
    const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double speed = rng.uniform(0.2, 0.6);
    Obstacle o;
    o.id = i + 1;
    o.radius = radius;
    o.position = c;
    o.velocity = {speed * std::cos(heading), speed * std::sin(heading)};
    s.obstacles.push_back(o);
  }
}

}  // namespace

double table1Density(int obstacles) {
  switch (obstacles) {
    case 20:
      return 0.01;
    case 200:
      return 0.12;
    default:
      return 0.04;
  }
}

Scenario table1Scenario(int obstacles, std::uint64_t seed, int run) {
  Scenario s;
  s.name = fmt::format("table1-n{}-seed{}-run{}", obstacles, seed, run);
  s.world.bounds = {{0.0, 0.0}, {100.0, 100.0}};
  s.world.walls = Walls::kBounce;
  s.time_step = 1.0;
  s.max_steps = 400;
  s.robot.start = {5.5, 50.0};
  s.robot.goal = {94.5, 50.0};
  s.robot.max_speed = 1.0;
  s.robot.radius = 0.0;
  s.robot.sensor_range = 15.0;
  s.robot.goal_tolerance = 0.5;
  s.planner.seed = Rng::mix(seed, 0x7ab1e1, static_cast<std::uint64_t>(run)) >> 16;
  const double density = table1Density(obstacles);
  // Total disc area over world area is the density.
  const double radius = std::sqrt(density * 10000.0 / (obstacles * std::numbers::pi));
  Rng rng(Rng::mix(seed, static_cast<std::uint64_t>(obstacles), static_cast<std::uint64_t>(run)));
  addMovingDiscs(s, obstacles, radius, rng);
  return s;
}

Scenario scaleScenario(int obstacles, std::uint64_t seed, int run) {
  Scenario s = table1Scenario(0, seed, run);
  s.name = fmt::format("scale-n{}-seed{}-run{}", obstacles, seed, run);
  constexpr double kDensity = 0.04;
  const double radius =
      std::sqrt(kDensity * 10000.0 / (80 * std::numbers::pi));  // table1's medium row
  const double side =
      std::max(100.0, std::sqrt(obstacles * std::numbers::pi * radius * radius / kDensity));
  s.world.bounds = {{0.0, 0.0}, {side, side}};
  const Vec2 mid{side / 2, side / 2};
  s.robot.start = mid - Vec2{44.5, 0.0};
  s.robot.goal = mid + Vec2{44.5, 0.0};
  Rng rng(Rng::mix(seed, 0x5ca1e, static_cast<std::uint64_t>(run)));
  addMovingDiscs(s, obstacles, radius, rng);
  return s;
}

}  // namespace gaplan
