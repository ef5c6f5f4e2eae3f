#pragma once
// Everything gaplan_node does but talk to ROS: it keeps the newest odometry, goal,
// map and obstacles, and plans one cycle on demand. C++17 and only wire.hpp types
// (the ROS side cannot include gaplan's C++20 headers); a ROS 2 node drives the
// same class. Thread-safe: the set* calls (from subscription callbacks) take a
// mutex only to copy their input in, and cycle() copies the inputs out under it and
// plans without it, so planning never blocks a callback.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

class NodeCore {
 public:
  // Reads and checks the settings (gaplan_ros/settings.hpp) and makes the planner.
  // Null, with `error` set to one line naming the parameter, when a value is bad.
  static std::unique_ptr<NodeCore> create(const std::vector<NamedValue>& values,
                                          const std::string& ns, std::string& error);
  ~NodeCore();
  NodeCore(const NodeCore&) = delete;
  NodeCore& operator=(const NodeCore&) = delete;

  double timeStep() const;     // s: the node's cycle
  double cycleBudget() const;  // s the planner may take in a cycle
  std::string plannerName() const;

  // Each returns "" or why the message was refused (the previous input stays).
  std::string setMap(const GridMessage& map);
  std::string setObstacles(const CloudMessage& cloud);
  void setOdometry(Point2 position, double yaw);
  void setGoal(Point2 goal);

  struct Cycle {
    bool planned = false;      // false: nothing to plan (why says so) or the goal is reached
    bool reached = false;      // within the goal tolerance: the command is zero
    std::string why;           // when not planned: "no goal yet", a refused problem, ...
    Point2 command;            // the velocity in the robot's frame (Twist linear x, y), m/s
    std::vector<Point2> path;  // the plan: path[0] the robot, then one point a cycle
    bool has_costmap = false;
    GridMessage costmap;  // the local cost map of this cycle (frame_id left empty)
    // Whether the planner was prepared for a new map or goal before it planned
    // (Planner::prepare), and how long that took, ms; it does not count against the
    // cycle's deadline.
    bool prepared = false;
    double prepare_ms = 0.0;
  };
  // Plans the cycle of time `now` (s, the inputs' clock) until `deadline` (later by
  // the time prepare_ms took, when the map or the goal is new).
  Cycle cycle(double now, std::chrono::steady_clock::time_point deadline);

 private:
  struct Impl;
  explicit NodeCore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaplan::ros_bridge
