#pragma once
// Writes a run into a ROS 1 bag with Debian's rosbag library (librosbag-storage),
// in wire.hpp types only (see wire.hpp for why). Topics, all in frame
// "map": /gaplan/robot (geometry_msgs/PoseStamped), /gaplan/plan (nav_msgs/Path),
// /gaplan/obstacles (visualization_msgs/MarkerArray), /gaplan/costmap
// (nav_msgs/OccupancyGrid, when the planner builds one) once per step, and /map
// (nav_msgs/OccupancyGrid, latched, as map_server serves it) once when the run has
// a static map. Built without rosbag, constructing one throws: the caller says so.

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

  // `stamp` is in s and must be > 0 (a bag cannot hold time 0).
  void writeStaticMap(double stamp, const GridMessage& map);
  void writeStep(double stamp, Point2 robot, const std::vector<Point2>& plan,
                 const std::vector<DiscMarker>& obstacles, double marker_lifetime,
                 const GridMessage* costmap);
  // Closes the bag and renames it into place.
  void commit();
  // The temporary file being written (for a caller's signal cleanup).
  const std::string& tempPath() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaplan::ros_bridge
