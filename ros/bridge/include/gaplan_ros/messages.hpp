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
#include "gaplan/world/observation.hpp"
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

// The local cost map (layer 0: now) as an OccupancyGrid for RViz: each cell's cost
// scaled to 0..100 by the map's largest finite cost (0 everywhere when the map is flat; an
// infinite cost is 100).
GridMessage gridFromLocalMap(const LocalMap& map, const std::string& frame_id);

// The rectangle the robot plans in (validateProblem wants robot and goal inside):
// the static map's extent when there is a grid, else the box around robot and goal
// grown by `margin` on every side. Refused: robot or goal outside the map.
Converted<Bounds> planningBounds(const StaticMap* map, Vec2 robot, Vec2 goal, double margin);

// What the callbacks have collected, in one fixed frame (the odometry's).
struct Inputs {
  std::optional<Vec2> robot;
  double robot_yaw = 0.0;
  std::optional<Vec2> goal;
  std::vector<ObservedObstacle> obstacles;
  double obstacles_stamp = 0.0;          // s: when the obstacles were where they are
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

  // Builds the problem of time `now` (s): obstacles moved on from their stamp along
  // their velocity (the tracker saw them then; a stamp in the future moves none),
  // those beyond the sensor range dropped, bounds from planningBounds with a margin
  // of the sensor range (room to go round). "" or what is wrong (then not planned).
  std::string build(const NodeSettings& s, const Inputs& in, double now);

 private:
  PlanningProblem problem_;
  std::vector<ObservedObstacle> obstacles_;
  std::shared_ptr<const StaticMap> map_;
};

// The velocity that takes the robot to the plan's next point in one cycle, in the
// world frame (zero for a plan that stays), and the same in the robot's frame
// (geometry_msgs/Twist on cmd_vel is in the base frame: rotated by -yaw).
Vec2 commandVelocity(const Plan& plan, Vec2 robot, double time_step);
Vec2 toBodyFrame(Vec2 world_velocity, double yaw);

}  // namespace gaplan::ros_bridge
