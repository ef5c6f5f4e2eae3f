#include "gaplan_ros/run_bag.hpp"

#include "gaplan_ros/messages.hpp"

namespace gaplan::ros_bridge {

namespace {
constexpr double kEpoch = 1.0;  // s added to every stamp: ros::Time 0 is refused by rosbag
}

RunBag::RunBag(const std::string& path, const Scenario& s)
    : writer_(path), time_step_(s.time_step) {
  writer_.writeStaticFrames(kEpoch);
  if (s.world.statics && !s.world.statics->grid.empty())
    writer_.writeStaticMap(kEpoch, gridFromStaticMap(s.world.statics->grid, "map"));
}

void RunBag::operator()(const StepRecord& r, const LocalMap* map) {
  BagWriter::Step& st = step_;
  st.stamp = kEpoch + r.time;
  st.robot = {r.robot.x, r.robot.y, r.heading};
  st.velocity = twistOf(r.model, driven_, r.heading);
  st.command = twistOf(r.model, r.command, r.heading);
  st.plan.clear();
  if (r.plan) st.plan = posesOf(r.plan->path, r.heading);
  st.obstacles.clear();
  for (const ObservedObstacle& o : r.visible)
    st.obstacles.push_back({o.id, point(o.position), o.radius, point(o.velocity)});
  st.marker_lifetime = time_step_;
  st.costmap = nullptr;
  if (map && map->size() > 0) {
    grid_ = gridFromLocalMap(*map, "map");
    st.costmap = &grid_;
  }
  st.scan = nullptr;
  if (r.scan) {
    scan_ = scanMessageOf(*r.scan, "base_link", st.stamp, time_step_);
    st.scan = &scan_;
  }
  writer_.writeStep(st);
  driven_ = r.command;
}

}  // namespace gaplan::ros_bridge
