#pragma once
// Plain mirrors of the ROS messages gaplan_node and the bag writer read and write,
// without any gaplan or ROS header: the code that decides (NodeCore, the bag's
// content) sees no ROS type, so it is tested without ROS and a ROS 2 node, whose
// messages have the same fields, copies into these too (docs/ros.md, "A ROS 2 port").

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace gaplan::ros_bridge {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};

// A planar pose: the robot's in the planning frame, or one frame's in another (a
// transform from tf, its rotation about z only): a point p of the frame is at
// (x, y) + R(yaw) p in the other.
struct Pose2 {
  double x = 0.0, y = 0.0;
  double yaw = 0.0;  // rad
};

// geometry_msgs/Twist in the robot's frame, its planar part: linear.x, linear.y (m/s),
// angular.z (rad/s). A unicycle's (v, w) is (vx, w) with vy = 0.
struct BodyTwist {
  double vx = 0.0, vy = 0.0;
  double w = 0.0;
};

// nav_msgs/OccupancyGrid: row-major from cell (0, 0) at `origin`, rows going up.
struct GridMessage {
  std::string frame_id;
  double resolution = 0.0;
  std::uint32_t width = 0, height = 0;
  Point2 origin;  // the lower-left corner of cell (0, 0)
  Quaternion orientation;
  std::vector<std::int8_t> data;  // -1 unknown, 0 free .. 100 occupied
};

// sensor_msgs/PointField and PointCloud2.
struct PointField {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;  // 1 INT8 .. 8 FLOAT64, as in the message definition
  std::uint32_t count = 1;
};
struct CloudMessage {
  std::string frame_id;
  double stamp = 0.0;  // s
  std::uint32_t height = 1, width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0, row_step = 0;
  std::vector<std::uint8_t> data;
};

// sensor_msgs/LaserScan: ranges[k] (m) along angle_min + k angle_increment (rad) from the
// origin of frame_id, taken at stamp (the first beam's time; time_increment apart).
// A range outside [range_min, range_max], or not finite, is no return (REP 117).
struct ScanMessage {
  std::string frame_id;
  double stamp = 0.0;  // s
  double angle_min = 0.0, angle_max = 0.0, angle_increment = 0.0;
  double time_increment = 0.0, scan_time = 0.0;
  double range_min = 0.0, range_max = 0.0;
  std::vector<float> ranges;
};

// nav_msgs/Odometry, its planar part: the pose of child_frame_id in frame_id, the twist in
// child_frame_id.
struct OdomMessage {
  std::string frame_id, child_frame_id;
  double stamp = 0.0;
  Pose2 pose;
  BodyTwist twist;
};

// One obstacle as a marker (visualization_msgs/MarkerArray): a disc, and its velocity.
struct DiscMarker {
  std::int64_t id = 0;
  Point2 position;
  double radius = 0.0;
  Point2 velocity;  // m/s
};

// One value of the parameter server under the node's private namespace. The variant
// is gaplan's ParamValue (planning/params.hpp); integers arrive as doubles.
struct NamedValue {
  std::string key;  // relative to the private namespace: "robot/max_speed"
  std::variant<double, bool, std::string> value;
  std::string origin;       // what messages start with: "/gaplan_node/robot/max_speed"
  bool is_integer = false;  // the server held an int (planner/seed must be one)
};

}  // namespace gaplan::ros_bridge
