#include "gaplan/suite/barn.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "gaplan/geometry/random.hpp"
#include "gaplan/suite/clutter.hpp"

namespace gaplan {

Scenario barnScenario(const BarnWorld& world, std::uint64_t seed) {
  using L = BarnLayout;
  using C = ClutterLayout;
  Scenario s;
  s.name = fmt::format("barn-{}", world.index);
  s.world.bounds = {{L::kOriginX, 0.0}, {L::kOriginX + L::kCols * L::kCell, L::kRows * L::kCell}};
  s.world.walls = Walls::kBounce;
  s.time_step = C::kTimeStep;
  s.max_steps = L::kMaxSteps;
  s.robot.start = {L::kStartX, L::kStartY};
  s.robot.goal = {L::kGoalX, L::kGoalY};
  s.robot.max_speed = C::kSpeed;
  s.robot.radius = C::kRobotRadius;
  s.robot.sensor_range = C::kSensorRange;
  s.robot.goal_tolerance = 0.5 * s.step();
  s.planner.seed = Rng::mix(seed, 0xba7, static_cast<std::uint64_t>(world.index)) >> 16;
  auto map = freeGridMap(s.world.bounds.min, L::kCell, L::kCols, L::kRows);
  OccupancyGrid& g = map->grid;
  for (const auto& [col, row] : world.cells)
    g.occupied[static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width) +
               static_cast<std::size_t>(col)] = 1;
  s.world.statics = std::move(map);
  return s;
}

SuiteDef barnSuite(const std::shared_ptr<const std::vector<BarnWorld>>& worlds,
                   std::uint64_t seed) {
  std::vector<const BarnWorld*> split[2];
  for (const BarnWorld& w : *worlds)
    for (const BarnSplit b : {BarnSplit::kTune, BarnSplit::kReport})
      if (inBarnSplit(w.index, b)) split[static_cast<int>(b)].push_back(&w);
  for (auto& v : split) {
    if (v.empty()) throw std::invalid_argument("barn: a split holds no world");
    std::sort(v.begin(), v.end(),
              [](const BarnWorld* a, const BarnWorld* b) { return a->index < b->index; });
  }
  SuiteDef s;
  s.name = "barn";
  s.seed = seed;
  s.rows = {{"tune", 0, 0.0}, {"report", 0, 0.0}};
  s.noisy_position_noise = 0.05;  // m, as a lidar tracker
  s.make = [worlds, split0 = split[0], split1 = split[1], seed](std::size_t row, int run) {
    const auto& v = row == 0 ? split0 : split1;
    return barnScenario(*v[static_cast<std::size_t>(run) % v.size()], seed);
  };
  s.unicycle = kJackalLimits;
  return s;
}

}  // namespace gaplan
