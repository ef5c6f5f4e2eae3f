#include "gaplan/suite/rooms.hpp"

#include <iterator>

#include <fmt/format.h>

#include "gaplan/geometry/random.hpp"
#include "gaplan/suite/clutter.hpp"
#include "gaplan/suite/moving_discs.hpp"

namespace gaplan {
namespace {

// Free spots in the six rooms of data/maps/rooms.pgm, away from the furniture:
// north rooms west to east, then south rooms.
constexpr Vec2 kRoomGoals[6] = {{10.0, 10.5}, {14.0, 11.2}, {18.0, 10.0},
                                {10.0, 2.0},  {14.0, 2.5},  {19.0, 2.0}};

}  // namespace

Scenario roomsScenario(std::shared_ptr<const StaticMap> map, const std::string& map_file, int discs,
                       std::uint64_t seed, int run) {
  using L = ClutterLayout;
  Scenario s;
  s.name = fmt::format("rooms-n{}-seed{}-run{}", discs, seed, run);
  const OccupancyGrid& g = map->grid;
  s.world.bounds = {g.origin, g.origin + Vec2{g.width * g.resolution, g.height * g.resolution}};
  s.world.walls = Walls::kBounce;
  s.world.statics = std::move(map);
  s.static_map = map_file;
  s.time_step = L::kTimeStep;
  s.max_steps = 1500;  // the way round is about 25 m: 250 steps
  s.robot.max_speed = L::kSpeed;
  s.robot.radius = L::kRobotRadius;
  s.robot.sensor_range = L::kSensorRange;
  s.robot.goal_tolerance = 0.5 * s.step();
  s.planner.seed = Rng::mix(seed, 0x4005, static_cast<std::uint64_t>(run)) >> 16;
  Rng rng(
      Rng::mix(seed, 0x4005 + static_cast<std::uint64_t>(discs), static_cast<std::uint64_t>(run)));
  s.robot.start = {1.2, rng.uniform(5.5, 6.5)};
  s.robot.goal = kRoomGoals[run % 6];
  MovingDiscSpec spec;
  spec.count = discs;
  spec.radius = 0.25;
  spec.min_speed = 0.3;
  spec.max_speed = 0.8;
  addMovingDiscs(s, spec, rng);
  return s;
}

Scenario roomsCorridorScenario(std::shared_ptr<const StaticMap> map, const std::string& map_file,
                               std::uint64_t seed, int run) {
  // The discs' scenario without discs: the same start, goal and robot.
  Scenario s = roomsScenario(std::move(map), map_file, 0, seed, run);
  s.name = fmt::format("rooms-corridor-seed{}-run{}", seed, run);
  Rng rng(Rng::mix(seed, 0xc0441d04, static_cast<std::uint64_t>(run)));
  constexpr double kLanes[] = {5.4, 6.0, 6.6};
  constexpr double kEast = 19.6, kWest = 8.3;
  double t0 = rng.uniform(0.0, 1.5);
  for (int k = 0; k < kRoomsWalkers; ++k) {
    Obstacle o;
    o.id = k + 1;
    o.radius = 0.3;
    const double y = kLanes[rng.below(3)];
    const double speed = rng.uniform(1.0, 1.4);
    o.track.push_back({t0, {kEast, y}});
    o.track.push_back({t0 + (kEast - kWest) / speed, {kWest, y}});
    o.position = o.track.front().p;
    s.obstacles.push_back(std::move(o));
    t0 += rng.uniform(0.0, 3.0);
  }
  return s;
}

SuiteDef roomsSuite(std::shared_ptr<const StaticMap> map, const std::string& map_file,
                    std::uint64_t seed) {
  SuiteDef s;
  s.name = "rooms";
  s.seed = seed;
  for (const int n : kRoomsDiscs) s.rows.push_back({std::to_string(n), n, 0.0});
  s.rows.push_back({"corridor", kRoomsWalkers, 0.0});
  s.noisy_position_noise = 0.05;  // m, as a lidar tracker among people
  s.make = [map = std::move(map), map_file, seed](std::size_t row, int run) {
    if (row == std::size(kRoomsDiscs)) return roomsCorridorScenario(map, map_file, seed, run);
    return roomsScenario(map, map_file, kRoomsDiscs[row], seed, run);
  };
  s.unicycle = kJackalLimits;
  return s;
}

}  // namespace gaplan
