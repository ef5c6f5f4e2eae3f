#pragma once
// Messages <-> gaplan: the conversions between the plain message structs of
// wire.hpp and gaplan's types, and the problem of one planning cycle. No ROS type
// appears here, so a ROS 2 node reuses all of it (docs/ros.md, "A ROS 2 port").

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/robot.hpp"
#include "gaplan/world/static_map.hpp"
#include "gaplan_ros/settings.hpp"
#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

inline Vec2 vec(Point2 p) { return {p.x, p.y}; }
inline Point2 point(Vec2 v) { return {v.x, v.y}; }

// The rotation about z of q (the planar robot's heading), and back.
double yawOf(const Quaternion& q);
Quaternion quaternionOfYaw(double yaw);

// The most cells a static map may have (100 M cells: 100 MB as a message, as much
// again as a gaplan::OccupancyGrid), so a broken publisher cannot exhaust memory.
inline constexpr std::uint64_t kMaxMapCells = 100'000'000;

template <class T>
struct Converted {
  std::optional<T> value;
  std::string error;  // "" when converted, else what is wrong with the message
};

// The static map: cells >= occupied_threshold, and unknown ones, are occupied.
// Refused: a rotated origin, a resolution that is not a positive finite number, data
// of another size than width x height, more than kMaxMapCells cells.
Converted<StaticMap> staticMapFromGrid(const GridMessage& grid, int occupied_threshold);
GridMessage gridFromStaticMap(const OccupancyGrid& grid, const std::string& frame_id);

// Tracked obstacles as a PointCloud2 with float32 or float64 fields x, y, vx, vy,
// radius (and optionally id, any integer or float type): one point per obstacle.
// Refused: a missing or mistyped field, a big-endian cloud, steps and sizes that
// do not hold the points, more points than ProblemLimits::kMaxObstacles. Values are
// checked later with the whole problem (validateProblem).
Converted<std::vector<ObservedObstacle>> obstaclesFromCloud(const CloudMessage& cloud);
// The inverse (float64 fields x, y, vx, vy, radius, id), for simulators and tests.
CloudMessage cloudFromObstacles(const std::vector<ObservedObstacle>& obstacles,
                                const std::string& frame_id, double stamp);

// A scan into gaplan's LaserScan in the planning frame, its frame's pose there at the
// scan's stamp being `frame` (the sensor's origin and heading): each return's point, and
// no return (an infinite range) where the message's range is not finite or outside
// [range_min, range_max]. A scan whose beams cover the circle to within half a beam is a
// full circle (its last beam neighbours its first). "" or what is wrong (then `out` is
// unspecified): no beams or more than kMaxLaserBeams, an angle_increment of 0 or not
// finite, a range_max that is not positive and finite, a range_min that is not in [0,
// range_max]. Allocates nothing once `out` has held a scan of as many beams.
std::string scanInFrame(const ScanMessage& scan, const Pose2& frame, LaserScan& out);
// The inverse, for simulators: a scan cast in frame `frame_id` (its ranges from the
// scan's origin, angles from its heading), no return as +inf; range_min 0, range_max
// the scan's max_range, time_increment 0 (every beam at once, as the simulator casts).
ScanMessage scanMessageOf(const LaserScan& scan, const std::string& frame_id, double stamp,
                          double scan_time);

// The local cost map (layer 0: now) as an OccupancyGrid for RViz: each cell's cost
// scaled to 0..100 by the map's largest finite cost (0 everywhere when the map is flat; an
// infinite cost is 100).
GridMessage gridFromLocalMap(const LocalMap& map, const std::string& frame_id);

// The rectangle the robot plans in (validateProblem wants robot and goal inside):
// the static map's extent when there is a grid, else the box around robot and goal
// grown by `margin` on every side. Refused: robot or goal outside the map.
Converted<Bounds> planningBounds(const StaticMap* map, Vec2 robot, Vec2 goal, double margin);

// Frames and velocities. compose(a, b): the pose b (in a's frame) in the frame a is in;
// apply: a point of the frame into the outer one.
Pose2 compose(const Pose2& a, const Pose2& b);
Vec2 apply(const Pose2& frame, Vec2 p);
// Obstacles seen in a frame whose pose in the planning frame is `frame`: positions
// moved, velocities turned (the frame taken at rest in the planning frame, as a
// tracker's odom or map frame is).
void intoFrame(const Pose2& frame, std::vector<ObservedObstacle>& obstacles);
// The static map of a grid whose frame's pose in the planning frame is `frame`: moved
// by its translation; refused when it is rotated (a StaticMap's cells are axis-aligned).
Converted<StaticMap> staticMapInFrame(const GridMessage& grid, const Pose2& frame,
                                      int occupied_threshold);

// The odometry's twist (in the robot's frame) as the velocity the robot drove over the
// last cycle (PlanningProblem::velocity): holonomic, (vx, vy) turned into the planning
// frame by the heading; unicycle, v = vx and w.
VelocityCommand velocityOf(RobotModel model, const BodyTwist& twist, double heading);
// A command as geometry_msgs/Twist in the robot's frame: holonomic, the world velocity
// turned by -heading (angular.z 0); unicycle, (v, 0, w).
BodyTwist twistOf(RobotModel model, const VelocityCommand& command, double heading);

// What the callbacks have collected, in the planning frame (settings' global_frame).
struct Inputs {
  std::optional<Vec2> robot;
  double robot_yaw = 0.0;
  double robot_stamp = 0.0;        // s: the stamp of the pose (tf odom -> base)
  std::optional<BodyTwist> twist;  // the odometry's velocity, in the robot's frame
  double odom_stamp = 0.0;
  std::optional<Vec2> goal;
  std::vector<ObservedObstacle> obstacles;
  std::optional<double> obstacles_stamp;  // s: when they were where they are; none: no cloud yet
  // From the scan (laser perception, world/laser_perception.hpp): the moving tracks, at the
  // scan's stamp, and the static returns (lethal points).
  std::vector<ObservedObstacle> scan_obstacles;
  std::vector<Vec2> static_points;
  std::optional<double> scan_stamp;      // s; none: no scan yet
  std::shared_ptr<const StaticMap> map;  // null: none received
};

// One cycle's problem and the storage its spans point into (not copyable: the
// problem's obstacle span and map pointer refer to members).
class CycleProblem {
 public:
  CycleProblem() = default;
  CycleProblem(const CycleProblem&) = delete;
  CycleProblem& operator=(const CycleProblem&) = delete;

  const PlanningProblem& problem() const { return problem_; }

  // Builds the problem of time `now` (s): the robot's model, limits, heading and
  // velocity (from the odometry's twist; at rest without one), obstacles (the cloud's and
  // the scan's tracks) moved on from their stamp along their velocity (the tracker saw
  // them then; a stamp in the future moves none), those beyond the sensor range dropped,
  // the scan's static points as they are, bounds from
  // planningBounds with a margin of the sensor range (room to go round). "" or what
  // is wrong (then not planned).
  std::string build(const NodeSettings& s, const Inputs& in, double now);

 private:
  PlanningProblem problem_;
  std::vector<ObservedObstacle> obstacles_;
  std::vector<Vec2> static_points_;
  std::shared_ptr<const StaticMap> map_;
};

// The command of a plan: its own (Plan::command) or the shared tracker's on its path
// (planning/pursuit.hpp), clamped to the robot's limits from pr.velocity over one
// cycle (clampCommand), as the simulator executes it.
VelocityCommand commandOf(const PlanningProblem& pr, const Plan& plan);
Vec2 toBodyFrame(Vec2 world_velocity, double yaw);

// The plan as poses: path[0] with the robot's heading, each later point facing along
// the segment that reaches it (a wait keeps the heading before it).
std::vector<Pose2> posesOf(const std::vector<Vec2>& path, double heading);

}  // namespace gaplan::ros_bridge
