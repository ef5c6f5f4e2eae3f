#include "gaplan/render/recorder.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan {

MapSnapshot snapshotOf(const LocalMap& map, int step) {
  MapSnapshot m;
  m.step = step;
  m.size = map.size();
  m.resolution = map.resolution();
  m.origin = map.toWorld(Cell{0, 0});
  m.cost.resize(static_cast<std::size_t>(m.size) * m.size);
  for (int y = 0; y < m.size; ++y)
    for (int x = 0; x < m.size; ++x)
      m.cost[static_cast<std::size_t>(y) * m.size + x] = map.cost(0, {x, y});
  return m;
}

void Recorder::operator()(const StepRecord& r) {
  RecordedStep s;
  s.step = r.step;
  s.time = r.time;
  s.robot = r.robot;
  s.next = r.next;
  s.heading = r.heading;
  s.next_heading = r.next_heading;
  s.command = r.command;
  s.contact = r.contact;
  if (r.plan) {
    s.cost = std::isfinite(r.plan->cost) ? r.plan->cost : 0.0;
    if (options_.plans) s.plan = r.plan->path;
  }
  s.visible.reserve(r.visible.size());
  for (const auto& o : r.visible) s.visible.push_back(o.id);
  if (!std::all_of(r.visible.begin(), r.visible.end(),
                   [](const ObservedObstacle& o) { return o.exact(); }))
    s.believed.assign(r.visible.begin(), r.visible.end());
  rec_.steps.push_back(std::move(s));

  const LocalMap* map = planner_->localMap();
  if (!map || map->size() == 0) return;
  if (options_.map_budget > 0 && map_every_ == 0) {
    const long long per_map = static_cast<long long>(map->size()) * map->size();
    const long long steps = std::max(1, options_.expected_steps);
    map_every_ = static_cast<int>(
        std::max<long long>(1, (per_map * steps + options_.map_budget - 1) / options_.map_budget));
  }
  const bool every = map_every_ > 0 && r.step % map_every_ == 0;
  if (every || r.step == options_.map_step) rec_.maps.push_back(snapshotOf(*map, r.step));
}

}  // namespace gaplan
