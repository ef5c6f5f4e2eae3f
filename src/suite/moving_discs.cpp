#include "gaplan/suite/moving_discs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace gaplan {

void addMovingDiscs(Scenario& s, const MovingDiscSpec& spec, Rng& rng) {
  const Bounds& b = s.world.bounds;
  const double r = spec.radius;
  const double away = spec.keep_away + r + s.robot.radius;
  std::int64_t id = 0;
  for (const auto& o : s.obstacles) id = std::max(id, o.id);
  for (int i = 0; i < spec.count; ++i) {
    Vec2 c;
    int draws = 0;
    for (;; ++draws) {
      if (draws >= spec.max_draws)
        throw std::runtime_error(fmt::format("{}: no free space for moving disc {} in {} draws",
                                             s.name, i, spec.max_draws));
      c = {rng.uniform(b.min.x + r, b.max.x - r), rng.uniform(b.min.y + r, b.max.y - r)};
      if (distance(c, s.robot.start) < away || distance(c, s.robot.goal) < away) continue;
      const double need = r + spec.clearance;
      if (s.world.hasStatics() && s.world.statics->distance(c, need) < need) continue;
      break;
    }
    double heading = 0.0;
    if (spec.across) {  // within 30 degrees of +x, or of -x
      heading = rng.uniform(-std::numbers::pi / 6, std::numbers::pi / 6);
      if (rng.uniform() < 0.5) heading += std::numbers::pi;
    } else {
      heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
    }
    const double speed = rng.uniform(spec.min_speed, spec.max_speed);
    Obstacle o;
    o.id = ++id;
    o.radius = r;
    o.position = c;
    o.velocity = {speed * std::cos(heading), speed * std::sin(heading)};
    s.obstacles.push_back(o);
  }
  // They bounce off the static geometry over the run, as a loaded scenario's do
  // (io applies the same when it reads one back).
  bounceOffStatics(s.obstacles, s.world, (s.max_steps + 1.0) * s.time_step);
}

}  // namespace gaplan
