#include "gaplan_ros/settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "gaplan/planning/problem_check.hpp"

namespace gaplan::ros_bridge {
namespace {

using S = NodeSettings;
using L = ProblemLimits;
constexpr std::string_view kParamsPrefix = "planner/params/";

constexpr double kMaxFrequency = 1000.0;  // Hz: a cycle of 1 ms at most
constexpr double kMaxRate = 1e9;          // a scenario file's bound on the robot's limits
constexpr std::string_view kModels[] = {"holonomic", "unicycle"};

// The robot's ranges are a scenario file's (docs/scenario-format.md), from the same limits.
// clang-format off
const ParamTable<NodeSettings> kTable{
  numberParam<S>("controller_frequency", [](S& s) -> double& { return s.controller_frequency; }, 0,
                 kMaxFrequency, "Hz", "the control loop's rate on ROS time: one plan and one command a cycle; "
                 "the plan's step is max_speed / controller_frequency", true),
  numberParam<S>("robot/max_speed", [](S& s) -> double& { return s.max_speed; }, 0, L::kMaxSpeed, "m/s",
                 "the fastest the robot goes; one step is max_speed / controller_frequency", true),
  numberParam<S>("robot/radius", [](S& s) -> double& { return s.radius; }, 0, L::kMaxCoordinate, "m",
                 "the robot's disc"),
  numberParam<S>("robot/sensor_range", [](S& s) -> double& { return s.sensor_range; }, 0, L::kMaxCoordinate, "m",
                 "obstacles farther than this are not planned around; sets the local map's size (cost O(S^2))",
                 true),
  numberParam<S>("robot/goal_tolerance", [](S& s) -> double& { return s.goal_tolerance; }, 0, L::kMaxCoordinate,
                 "m", "the goal is reached within this distance (default half a step)"),
  choiceParam<S>("robot/model", kModels, [](const S& s) { return static_cast<int>(s.model); },
                 [](S& s, int i) { s.model = static_cast<RobotModel>(i); },
                 "holonomic: cmd_vel (vx, vy); unicycle (differential drive): cmd_vel (v, w)"),
  numberParam<S>("robot/max_angular_speed", [](S& s) -> double& { return s.limits.max_angular_speed; }, 0,
                 kMaxRate, "rad/s", "the largest |w| (unicycle only; default none)", true),
  numberParam<S>("robot/max_accel", [](S& s) -> double& { return s.limits.max_accel; }, 0, kMaxRate, "m/s^2",
                 "the largest change of velocity per second (default none)", true),
  numberParam<S>("robot/max_angular_accel", [](S& s) -> double& { return s.limits.max_angular_accel; }, 0,
                 kMaxRate, "rad/s^2", "the largest change of turn rate per second (unicycle only; default none)",
                 true),
  numberParam<S>("input_timeout", [](S& s) -> double& { return s.input_timeout; }, 0, L::kMaxTimeStep, "s",
                 "an input older than this (pose, odometry, obstacles) stops the robot", true),
  numberParam<S>("cycle_budget", [](S& s) -> double& { return s.cycle_budget; }, 0, 1, "",
                 "share of a cycle the planner may take before it returns its best plan so far", true),
  numberParam<S>("scan/range_noise", [](S& s) -> double& { return s.scan_range_noise; }, 0, L::kMaxCoordinate,
                 "m", "sigma of the laser's range noise: how far apart returns of one object may lie"),
  intParam<S>("map/occupied_threshold", [](S& s) -> int& { return s.occupied_threshold; }, 0, 100, "",
              "OccupancyGrid cells at or above this are occupied (unknown ones always are)"),
};
// clang-format on

// The frame parameters, by key.
struct FrameParam {
  std::string_view key;
  std::string S::*field;
};
constexpr FrameParam kFrames[] = {{"global_frame", &S::global_frame},
                                  {"odom_frame", &S::odom_frame},
                                  {"base_frame", &S::base_frame}};

// "" or why `name` is no tf2 frame id (tf2 refuses a leading '/'; a space is a typo).
std::string frameError(const ParamValue& v) {
  const auto* name = std::get_if<std::string>(&v);
  if (!name) return "must be a string (a tf frame id)";
  if (name->empty()) return "must not be empty";
  if ((*name)[0] == '/')
    return fmt::format("must not start with '/' (tf2 frame ids do not; got \"{}\")", *name);
  if (name->find_first_of(" \t\n") != std::string::npos)
    return fmt::format("must not hold white space (got \"{}\")", *name);
  return {};
}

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
    } else if (const auto* f = std::find_if(std::begin(kFrames), std::end(kFrames),
                                            [&](const FrameParam& p) { return p.key == v.key; });
               f != std::end(kFrames)) {
      if (auto e = frameError(v.value); !e.empty()) {
        out.error = v.origin + ": " + e;
        return out;
      }
      s.*(f->field) = std::get<std::string>(v.value);
    } else {
      bool known = false;
      std::string names;
      for (const auto& d : kTable) {
        known = known || d.info.key == v.key;
        names += fmt::format("{}, ", d.info.key);
      }
      for (const FrameParam& p : kFrames) names += fmt::format("{}, ", p.key);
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
  // A unicycle's turn limits mean nothing to a holonomic robot (as in a scenario file).
  if (s.model != RobotModel::kUnicycle)
    for (const Param& p : table_values)
      if (p.key == "robot/max_angular_speed" || p.key == "robot/max_angular_accel") {
        out.error = p.origin + ": applies to robot/model unicycle only";
        return out;
      }
  if (s.base_frame == s.odom_frame || s.base_frame == s.global_frame) {
    out.error = fmt::format(
        "{}base_frame: \"{}\" must differ from odom_frame \"{}\" and global_frame \"{}\"", ns,
        s.base_frame, s.odom_frame, s.global_frame);
    return out;
  }
  // The rest of a scenario file's checks, as validateProblem makes them for one
  // cycle: the local map's size (sensor range over the step) above all.
  PlanningProblem probe;
  probe.robot_radius = s.radius;
  probe.max_speed = s.max_speed;
  probe.time_step = s.timeStep();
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
