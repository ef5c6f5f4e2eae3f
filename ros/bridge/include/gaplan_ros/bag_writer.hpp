#pragma once
// Writes a run into a ROS 1 bag with Debian's rosbag library (librosbag-storage),
// in wire.hpp types only (see wire.hpp for why). Once per step: /gaplan/robot
// (geometry_msgs/PoseStamped, with the heading), /gaplan/plan (nav_msgs/Path, each pose
// facing along the path), /gaplan/obstacles (visualization_msgs/MarkerArray),
// /gaplan/costmap (nav_msgs/OccupancyGrid, when the planner builds one), /cmd_vel
// (geometry_msgs/Twist: the command of the step), /odom (nav_msgs/Odometry, frame odom,
// child base_link) and /tf (odom -> base_link); once: /tf_static (map -> odom, the
// identity) and /map (nav_msgs/OccupancyGrid, as map_server serves it) when the run has
// a static map, both latched. Built without rosbag, constructing one throws: the
// caller says so.

#include <memory>
#include <string>
#include <vector>

#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

class BagWriter {
 public:
  // Whether this build can write bags at all.
  static bool available();
  // Starts writing a temporary file beside `path` (a regular file or a new path:
  // a bag is written with seeks). Throws std::runtime_error with what is wrong.
  explicit BagWriter(const std::string& path);
  // Uncommitted: the temporary file is removed, `path` is untouched.
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // What one step writes. Stamps are in s and must be > 0 (a bag cannot hold time 0).
  struct Step {
    double stamp = 0.0;
    Pose2 robot;         // where the robot was when it planned, in map (= odom)
    BodyTwist velocity;  // the odometry's twist: what it drove over the step before
    BodyTwist command;   // cmd_vel: what it drives over this step
    std::vector<Pose2> plan;
    std::vector<DiscMarker> obstacles;
    double marker_lifetime = 0.0;          // s
    const GridMessage* costmap = nullptr;  // null: none this step
    const ScanMessage* scan = nullptr;     // /scan, in base_link; null: no laser
  };

  void writeStaticMap(double stamp, const GridMessage& map);
  // /tf_static: map -> odom, the identity (a simulated robot's odometry does not drift).
  void writeStaticFrames(double stamp);
  void writeStep(const Step& step);
  // Closes the bag and renames it into place.
  void commit();
  // The temporary file being written (for a caller's signal cleanup).
  const std::string& tempPath() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaplan::ros_bridge
