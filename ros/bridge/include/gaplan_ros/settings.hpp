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
#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

struct NodeSettings {
  double time_step = 1.0;      // s per cycle: the node plans at 1 / time_step Hz
  double max_speed = 1.0;      // world units per s
  double radius = 0.0;         // the robot's disc, world units
  double sensor_range = 15.0;  // obstacles farther than this are not planned around
  double goal_tolerance = -1;  // < 0: half a step (as in a scenario file)
  // The part of a cycle the planner may take (Deadline), in (0, 1]: the rest is
  // left for converting and publishing, so a cycle ends before the next starts.
  double cycle_budget = 0.5;
  // nav_msgs/OccupancyGrid cells at or above this value are occupied; unknown
  // cells (-1) are occupied too (a robot does not plan through what it has not seen).
  int occupied_threshold = 65;  // map_server's occupied_thresh 0.65
  std::string planner = "ga";
  std::uint64_t seed = 1;
  ParamSet planner_params;  // planner/params/KEY, checked by the registry

  double step() const { return max_speed * time_step; }
  double goalTolerance() const { return goal_tolerance >= 0 ? goal_tolerance : 0.5 * step(); }
};

// The table of the numeric settings above (planner, seed and planner/params are
// read separately: a string, a 63-bit integer, a free set of keys).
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
