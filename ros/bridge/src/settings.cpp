#include "gaplan_ros/settings.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "gaplan/planning/problem_check.hpp"

namespace gaplan::ros_bridge {
namespace {

using S = NodeSettings;
using L = ProblemLimits;
constexpr std::string_view kParamsPrefix = "planner/params/";

// The robot's ranges are a scenario file's (docs/scenario-format.md), from the same limits.
// clang-format off
const ParamTable<NodeSettings> kTable{
  numberParam<S>("time_step", [](S& s) -> double& { return s.time_step; }, 0, L::kMaxTimeStep, "s",
                 "seconds per plan-and-move cycle: the node plans at 1 / time_step Hz", true),
  numberParam<S>("robot/max_speed", [](S& s) -> double& { return s.max_speed; }, 0, L::kMaxSpeed, "m/s",
                 "one step is max_speed x time_step", true),
  numberParam<S>("robot/radius", [](S& s) -> double& { return s.radius; }, 0, L::kMaxCoordinate, "m",
                 "the robot's disc"),
  numberParam<S>("robot/sensor_range", [](S& s) -> double& { return s.sensor_range; }, 0, L::kMaxCoordinate, "m",
                 "obstacles farther than this are not planned around; sets the local map's size (cost O(S^2))",
                 true),
  numberParam<S>("robot/goal_tolerance", [](S& s) -> double& { return s.goal_tolerance; }, 0, L::kMaxCoordinate,
                 "m", "the goal is reached within this distance (default half a step)"),
  numberParam<S>("cycle_budget", [](S& s) -> double& { return s.cycle_budget; }, 0, 1, "",
                 "share of a cycle the planner may take before it returns its best plan so far", true),
  intParam<S>("map/occupied_threshold", [](S& s) -> int& { return s.occupied_threshold; }, 0, 100, "",
              "OccupancyGrid cells at or above this are occupied (unknown ones always are)"),
};
// clang-format on

}  // namespace

const ParamTable<NodeSettings>& nodeSettingsTable() { return kTable; }

ReadSettings readSettings(const std::vector<NamedValue>& values, std::string_view ns) {
  ReadSettings out;
  NodeSettings& s = out.settings;
  ParamSet table_values;
  for (const NamedValue& v : values) {
    if (v.key == "planner/name") {
      const auto* name = std::get_if<std::string>(&v.value);
      if (!name) {
        out.error = v.origin + ": must be a string (a planner name)";
        return out;
      }
      s.planner = *name;
    } else if (v.key == "planner/seed") {
      // As in a scenario file: an integer in [0, 2^63 - 1] (the server's ints are 32-bit;
      // a larger seed comes as a string of digits).
      const auto* d = std::get_if<double>(&v.value);
      const auto* text = std::get_if<std::string>(&v.value);
      std::uint64_t seed = 0;
      bool ok = false;
      if (d && v.is_integer && *d >= 0) {
        seed = static_cast<std::uint64_t>(*d);
        ok = true;
      } else if (text && !text->empty() && text->size() <= 19 &&
                 text->find_first_not_of("0123456789") == std::string::npos) {
        seed = std::stoull(*text);
        ok = seed <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
      }
      if (!ok) {
        out.error = v.origin + ": must be an integer in [0, 9223372036854775807]";
        return out;
      }
      s.seed = seed;
    } else if (v.key.rfind(kParamsPrefix, 0) == 0) {
      s.planner_params.push_back({v.key.substr(kParamsPrefix.size()), v.value, v.origin});
    } else {
      bool known = false;
      std::string names;
      for (const auto& d : kTable) {
        known = known || d.info.key == v.key;
        names += fmt::format("{}, ", d.info.key);
      }
      if (!known) {
        out.error = fmt::format(
            "{}: unknown parameter (known: {}planner/name, planner/seed, planner/params/KEY)",
            v.origin, names);
        return out;
      }
      table_values.push_back({v.key, v.value, v.origin});
    }
  }
  if (auto e = applyParams(kTable, table_values, s, "gaplan_node"); !e.empty()) {
    out.error = std::move(e);
    return out;
  }
  // The rest of a scenario file's checks, as validateProblem makes them for one
  // cycle: the local map's size (sensor range over the step) above all.
  PlanningProblem probe;
  probe.robot_radius = s.radius;
  probe.max_speed = s.max_speed;
  probe.time_step = s.time_step;
  probe.sensor_range = s.sensor_range;
  probe.goal.position = probe.robot;
  if (auto e = validateProblem(probe); !e.empty()) {
    out.error =
        fmt::format("{}robot/{}", ns, e);  // its fields are the robot's (sensor_range, max_speed)
    return out;
  }
  // The planner is made once here, so its name and parameters are checked at start.
  MadePlanner made = makeNodePlanner(s);
  if (!made.planner) {
    const bool known = findPlanner(s.planner) != nullptr;
    out.error = known ? made.error : fmt::format("{}planner/name: {}", ns, made.error);
  }
  return out;
}

MadePlanner makeNodePlanner(const NodeSettings& s) {
  PlannerContext context;
  context.seed = s.seed;  // no truth: a robot does not know the future (the oracle is refused)
  MadePlanner made = makePlanner(s.planner, s.planner_params, context);
  if (made.planner) made.planner->reset(s.seed);
  return made;
}

}  // namespace gaplan::ros_bridge
