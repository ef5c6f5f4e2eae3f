#include "gaplan_ros/run_bag.hpp"

#include "gaplan_ros/messages.hpp"

namespace gaplan::ros_bridge {

namespace {
constexpr double kEpoch = 1.0;  // s added to every stamp: ros::Time 0 is refused by rosbag
}

RunBag::RunBag(const std::string& path, const Scenario& s)
    : writer_(path), time_step_(s.time_step) {
  if (s.world.statics && !s.world.statics->grid.empty())
    writer_.writeStaticMap(kEpoch, gridFromStaticMap(s.world.statics->grid, "map"));
}

void RunBag::operator()(const StepRecord& r, const LocalMap* map) {
  plan_.clear();
  if (r.plan)
    for (const Vec2& p : r.plan->path) plan_.push_back(point(p));
  markers_.clear();
  for (const ObservedObstacle& o : r.visible)
    markers_.push_back({o.id, point(o.position), o.radius, point(o.velocity)});
  GridMessage grid;
  if (map && map->size() > 0) grid = gridFromLocalMap(*map, "map");
  writer_.writeStep(kEpoch + r.time, point(r.robot), plan_, markers_, time_step_,
                    map && map->size() > 0 ? &grid : nullptr);
}

}  // namespace gaplan::ros_bridge
