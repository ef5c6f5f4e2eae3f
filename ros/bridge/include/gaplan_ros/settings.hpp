#pragma once
// What gaplan_node reads from the parameter server, in plain types (a ROS 2 node
// reads the same names from its own parameters). The names are the scenario
// format's JSON pointers without the leading slash (robot/max_speed, planner/name,
// planner/params/population), so a scenario file's values carry over by name.
// Ranges are declared once, as a ParamTable (planning/params.hpp), with the limits
// a scenario file has (ProblemLimits); the planner's own parameters go to the
// registry, which checks them with its table.

#include <cstdint>
#include <string>
#include <vector>

#include "gaplan/planning/params.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/registry/registry.hpp"
#include "gaplan/world/robot.hpp"
#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

struct NodeSettings {
  // The control loop's rate, Hz, on ROS time (use_sim_time honoured): the node plans,
  // and sends one command, every 1 / controller_frequency s, which is the planning
  // problem's time_step (move_base's name and meaning).
  double controller_frequency = 10.0;
  double max_speed = 1.0;      // m/s
  double radius = 0.0;         // the robot's disc, m
  double sensor_range = 15.0;  // m: obstacles farther than this are not planned around
  double goal_tolerance = -1;  // m; < 0: half a step (as in a scenario file)
  // The kinematics and limits of the robot (world/robot.hpp), as a scenario's robot has
  // them: the command is clamped to them from the velocity the odometry reports.
  RobotModel model = RobotModel::kHolonomic;
  RobotLimits limits;  // infinite: no limit (max_angular_* apply to a unicycle only)
  // An input (the robot's pose from tf, odometry, obstacles) older than this, s, stops
  // the robot: zero commands, then silence, until it is fresh again.
  double input_timeout = 0.5;
  // The part of a cycle the planner may take (Deadline), in (0, 1]: the rest is
  // left for converting and publishing, so a cycle ends before the next starts.
  double cycle_budget = 0.5;
  // nav_msgs/OccupancyGrid cells at or above this value are occupied; unknown
  // cells (-1) are occupied too (a robot does not plan through what it has not seen).
  int occupied_threshold = 65;  // map_server's occupied_thresh 0.65
  // Sigma of the laser's range noise, m (a LaserScan does not say it): what the scan's
  // clustering and tracker allow for (sim/simulator.hpp, laserPerceptionParamsFor), with
  // the scan's range_max.
  double scan_range_noise = 0.01;
  // tf frames (REP 105): the node plans in global_frame, reads the robot's pose as
  // global_frame -> odom_frame (localization, any age) then odom_frame -> base_frame
  // (odometry, whose age counts), and commands in base_frame.
  std::string global_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string planner = "ga";
  std::uint64_t seed = 1;
  ParamSet planner_params;  // planner/params/KEY, checked by the registry

  double timeStep() const { return 1.0 / controller_frequency; }
  double step() const { return max_speed * timeStep(); }
  double goalTolerance() const { return goal_tolerance >= 0 ? goal_tolerance : 0.5 * step(); }
};

// The table of the numeric and choice settings above (the frames, planner, seed and
// planner/params are read separately: names, a 63-bit integer, a free set of keys).
const ParamTable<NodeSettings>& nodeSettingsTable();

struct ReadSettings {
  NodeSettings settings;
  std::string error;  // "" when every value is valid, else "ORIGIN: what is wrong"
};

// Applies the values found (unknown keys outside planner/params are errors, so a
// typo never falls back to a default), then checks the whole: the sensor range
// against the step (the local map's size) and the planner made once through the
// registry, which checks them with its table. `ns` starts the messages of the checks
// that no single value names ("/gaplan_node/").
ReadSettings readSettings(const std::vector<NamedValue>& values, std::string_view ns);

// The planner for these settings (already checked by readSettings).
MadePlanner makeNodePlanner(const NodeSettings& s);

}  // namespace gaplan::ros_bridge
