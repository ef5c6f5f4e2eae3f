#include "gaplan/suite/clutter.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "gaplan/suite/moving_discs.hpp"
#include "gaplan/suite/shortest_path.hpp"

namespace gaplan {

void clutterSmooth(std::vector<std::uint8_t>& f, int cols, int rows) {
  const auto at = [cols](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(cols) + x;
  };
  std::vector<std::uint8_t> next(f.size());
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      int filled = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || nx >= cols)
            ++filled;  // beyond a side wall
          else if (ny >= 0 && ny < rows)
            filled += f[at(nx, ny)];  // beyond an open end: empty
        }
      next[at(x, y)] = filled > 4 ? 1 : filled < 2 ? 0 : f[at(x, y)];
    }
  f.swap(next);
}

std::vector<std::uint8_t> clutterField(int cols, int rows, double fill, int smoothing, Rng& rng) {
  std::vector<std::uint8_t> f(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      f[static_cast<std::size_t>(y) * static_cast<std::size_t>(cols) + x] =
          (x == 0 || x == cols - 1 || rng.uniform() < fill) ? 1 : 0;
  for (int pass = 0; pass < smoothing; ++pass) clutterSmooth(f, cols, rows);
  return f;
}

std::shared_ptr<StaticMap> freeGridMap(Vec2 origin, double cell, int cols, int rows) {
  auto map = std::make_shared<StaticMap>();
  OccupancyGrid& g = map->grid;
  g.origin = origin;
  g.resolution = cell;
  g.width = cols;
  g.height = rows;
  g.occupied.assign(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
  return map;
}

Scenario clutterScenario(int level, std::uint64_t seed, int run, int moving) {
  using L = ClutterLayout;
  constexpr int kLevels = static_cast<int>(std::size(kClutterFills));
  if (level < 0 || level >= kLevels) throw std::invalid_argument("clutterScenario: no such level");
  const double fill = kClutterFills[level];
  const int smoothing = 2 + run % 3;
  Scenario s;
  s.name = fmt::format("clutter{}-fill{:.0f}-seed{}-run{}", moving > 0 ? "-dynamic" : "",
                       fill * 100, seed, run);
  s.world.bounds = {{0.0, 0.0}, {L::kCols * L::kCell, L::kRows * L::kCell}};
  s.world.walls = Walls::kBounce;
  s.time_step = L::kTimeStep;
  s.max_steps = L::kMaxSteps;
  s.robot.start = {L::kCols * L::kCell / 2, 0.55};
  s.robot.goal = {L::kCols * L::kCell / 2, 10.55};
  s.robot.max_speed = L::kSpeed;
  s.robot.radius = L::kRobotRadius;
  s.robot.sensor_range = L::kSensorRange;
  s.robot.goal_tolerance = 0.5 * s.step();
  s.planner.seed = Rng::mix(seed, 0xc1077e4, static_cast<std::uint64_t>(run)) >> 16;
  for (int attempt = 0; attempt < L::kMaxAttempts; ++attempt) {
    Rng rng(Rng::mix(seed,
                     static_cast<std::uint64_t>(level) << 32 | static_cast<std::uint64_t>(attempt),
                     static_cast<std::uint64_t>(run)));
    const auto field = clutterField(L::kCols, L::kFieldRows, fill, smoothing, rng);
    auto map = freeGridMap(s.world.bounds.min, L::kCell, L::kCols, L::kRows);
    OccupancyGrid& g = map->grid;
    std::copy(field.begin(), field.end(),
              g.occupied.begin() + static_cast<std::ptrdiff_t>(L::kFieldRow * L::kCols));
    s.world.statics = map;
    if (!shortestPath(s.world, s.robot.start, s.robot.goal, s.robot.radius).found) continue;
    if (moving > 0) {
      MovingDiscSpec spec;
      spec.count = moving;
      spec.radius = 0.2;
      spec.min_speed = 0.3;
      spec.max_speed = 0.8;
      spec.across = true;
      addMovingDiscs(s, spec, rng);
    }
    return s;
  }
  throw std::runtime_error(
      fmt::format("clutter: no field with a path in {} attempts (fill {}, run {})", L::kMaxAttempts,
                  fill, run));
}

SuiteDef clutterSuite(std::uint64_t seed, bool dynamic) {
  SuiteDef s;
  s.name = dynamic ? "clutter-dynamic" : "clutter";
  s.seed = seed;
  const int moving = dynamic ? kClutterDynamicDiscs : 0;
  for (const double fill : kClutterFills)
    s.rows.push_back({fmt::format("fill{:.0f}", fill * 100), moving, fill});
  s.noisy_position_noise = 0.05;  // m, as a lidar tracker among people
  s.make = [seed, moving](std::size_t row, int run) {
    return clutterScenario(static_cast<int>(row), seed, run, moving);
  };
  s.unicycle = kJackalLimits;
  return s;
}

}  // namespace gaplan
