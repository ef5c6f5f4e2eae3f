#pragma once
// `gaplan run --bag`: a simulated run into a ROS 1 bag (bag_writer.hpp has the
// topics). One message per topic per step, stamped 1 s + the step's time (a bag
// cannot hold time 0), so `rosbag play` replays the run at its own pace. The robot's
// pose carries its heading; /cmd_vel is the step's command as a base gets it
// (unicycle: v, w; holonomic: vx, vy in the robot's frame), /odom the same robot with
// the velocity it drove the step before; /scan the step's laser scan, in base_link, with
// laser sensing.

#include <string>
#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan_ros/bag_writer.hpp"

namespace gaplan::ros_bridge {

class RunBag {
 public:
  // Throws std::runtime_error (from BagWriter) when the bag cannot be written.
  RunBag(const std::string& path, const Scenario& s);
  // One step: the robot where the plan was made, the plan, the obstacles it saw, and
  // `map` (the planner's localMap() after that plan; null when it builds none).
  void operator()(const StepRecord& r, const LocalMap* map);
  void commit() { writer_.commit(); }
  const std::string& tempPath() const { return writer_.tempPath(); }

 private:
  BagWriter writer_;
  double time_step_;
  BagWriter::Step step_;    // reused: its vectors keep their storage
  VelocityCommand driven_;  // the command of the step before (at rest at the start)
  GridMessage grid_;
  ScanMessage scan_;
};

}  // namespace gaplan::ros_bridge
