#include "gaplan_ros/sim_core.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "gaplan/io/result_io.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/planning/params.hpp"
#include "gaplan/planning/pursuit.hpp"
#include "gaplan_ros/messages.hpp"

namespace gaplan::ros_bridge {
namespace {

using S = SimSettings;

// The longest tick, s: a command acts within it of its arrival (a base's own control loop
// is faster still; a stack's 10 to 20 Hz is slower).
constexpr double kMaxTick = 0.01;

// clang-format off
const ParamTable<SimSettings> kTable{
  numberParam<S>("map_to_odom/x", [](S& s) -> double& { return s.map_to_odom_x; }, -1e6, 1e6, "m",
                 "odom's origin in map"),
  numberParam<S>("map_to_odom/y", [](S& s) -> double& { return s.map_to_odom_y; }, -1e6, 1e6, "m",
                 "odom's origin in map"),
  numberParam<S>("map_to_odom/yaw", [](S& s) -> double& { return s.map_to_odom_yaw; }, -10, 10, "rad",
                 "odom's rotation in map"),
  numberParam<S>("rate", [](S& s) -> double& { return s.rate; }, 0, 100, "",
                 "simulated seconds per wall second", true),
  numberParam<S>("cmd_timeout", [](S& s) -> double& { return s.cmd_timeout; }, 0, 1e6, "s",
                 "a command older than this is dropped (the base's watchdog)", true),
  numberParam<S>("hold", [](S& s) -> double& { return s.hold; }, 0, 1e6, "s",
                 "the last state is published this long after the episode, then the node exits"),
};
// clang-format on

struct TextParam {
  std::string_view key;
  std::string S::*field;
  bool frame;  // a tf frame id: not empty, no leading '/'
};
constexpr TextParam kTexts[] = {
    {"scenario", &S::scenario, false},    {"result", &S::result, false},
    {"planner", &S::planner, false},      {"global_frame", &S::global_frame, true},
    {"odom_frame", &S::odom_frame, true}, {"base_frame", &S::base_frame, true}};

// The scenario's laser, or the default one reaching the robot's sensor range.
LaserSpec laserOf(const Scenario& s) {
  if (s.sensing && s.sensing->model == SensingModel::kLaser) return s.sensing->laser;
  LaserSpec l;
  l.max_range = s.robot.sensor_range;
  return l;
}

}  // namespace

std::unique_ptr<SimCore> SimCore::create(const std::vector<NamedValue>& values,
                                         const std::string& ns, std::string& error) {
  SimSettings s;
  ParamSet numbers;
  for (const NamedValue& v : values) {
    const auto* t = std::find_if(std::begin(kTexts), std::end(kTexts),
                                 [&](const TextParam& p) { return p.key == v.key; });
    if (t == std::end(kTexts)) {
      numbers.push_back({v.key, v.value, v.origin});
      continue;
    }
    const auto* text = std::get_if<std::string>(&v.value);
    if (!text || (t->frame && (text->empty() || (*text)[0] == '/'))) {
      error = v.origin + (t->frame ? ": must be a tf frame id (a string, not empty, no leading '/')"
                                   : ": must be a string (a path)");
      return nullptr;
    }
    s.*(t->field) = *text;
  }
  if (auto e = applyParams(kTable, numbers, s, "gaplan_sim_node"); !e.empty()) {
    error = std::move(e);
    return nullptr;
  }
  if (s.scenario.empty()) {
    error = ns + "scenario: not set; give a scenario file (gaplan gen -o FILE.json makes one)";
    return nullptr;
  }
  if (s.odom_frame == s.global_frame || s.base_frame == s.odom_frame ||
      s.base_frame == s.global_frame) {
    error =
        fmt::format("{}base_frame, odom_frame, global_frame: must differ (\"{}\", \"{}\", \"{}\")",
                    ns, s.base_frame, s.odom_frame, s.global_frame);
    return nullptr;
  }
  LoadedScenario loaded = loadScenario(s.scenario);
  if (!loaded.scenario) {
    error = ns + "scenario: " + loaded.error;
    return nullptr;
  }
  return std::make_unique<SimCore>(std::move(s), std::move(*loaded.scenario));
}

SimCore::SimCore(SimSettings settings, Scenario scenario)
    : settings_(std::move(settings)),
      scenario_(std::move(scenario)),
      world_(scenario_, laserOf(scenario_).max_range) {
  ticks_per_step_ = std::max(1, static_cast<int>(std::ceil(scenario_.time_step / kMaxTick - 1e-9)));
  tick_ = scenario_.time_step / ticks_per_step_;
  scanner_.reset(laserOf(scenario_));
  noise_.reset(scenario_.sensing ? scenario_.sensing->seed : 0);
  // A robot that starts at its goal has arrived.
  reached_ = finished_ =
      distance(world_.robot(), scenario_.robot.goal) <= scenario_.goalTolerance();
}

void SimCore::setCommand(const BodyTwist& command) {
  const std::lock_guard<std::mutex> lock(command_mutex_);
  command_ = command;
  command_stamp_ = now();
  commanded_ = true;
}

bool SimCore::holdOver() const {
  return finished_ && static_cast<double>(clock_ticks_ - end_tick_) * tick_ >= settings_.hold;
}

void SimCore::advance() {
  BodyTwist twist;
  {
    const std::lock_guard<std::mutex> lock(command_mutex_);
    started_ = started_ || commanded_;
    if (command_stamp_ >= 0 && now() - command_stamp_ <= settings_.cmd_timeout) twist = command_;
  }
  if (started_ && !finished_) {
    const double t = episodeTime();
    world_.look(t, t, tick_, 0.0);
    const VelocityCommand wanted = velocityOf(scenario_.robot.model, twist, world_.heading());
    world_.drive(wanted, tick_, {});
    step_contact_ = world_.countContacts(drives_++, t, tick_) || step_contact_;
    world_.commit();
    ++episode_ticks_;
    const bool step_end = episode_ticks_ % ticks_per_step_ == 0;
    if (step_end) {
      contact_steps_ += step_contact_ ? 1 : 0;
      step_contact_ = false;
    }
    reached_ = distance(world_.robot(), scenario_.robot.goal) <= scenario_.goalTolerance();
    if (reached_ ||
        episode_ticks_ >= static_cast<long long>(scenario_.max_steps) * ticks_per_step_) {
      if (!step_end) contact_steps_ += step_contact_ ? 1 : 0;  // the last, partial step
      finished_ = true;
      end_tick_ = clock_ticks_ + 1;
    }
  }
  ++clock_ticks_;
}

ScanMessage SimCore::scan() {
  const double t = episodeTime();
  world_.look(t, t, tick_, 0.0);
  world_.castScan(t, scanner_, noise_, scan_);
  return scanMessageOf(scan_, settings_.base_frame, now(), scenario_.time_step);
}

Pose2 SimCore::mapToOdom() const {
  return {settings_.map_to_odom_x, settings_.map_to_odom_y, settings_.map_to_odom_yaw};
}

OdomMessage SimCore::odom() const {
  const Pose2 m = mapToOdom();
  // The robot in odom: map -> odom inverted, then the robot in map.
  const Pose2 odom_from_map{0.0, 0.0, -m.yaw};
  const Vec2 p = apply(odom_from_map, world_.robot() - Vec2{m.x, m.y});
  OdomMessage o;
  o.frame_id = settings_.odom_frame;
  o.child_frame_id = settings_.base_frame;
  o.stamp = now();
  o.pose = {p.x, p.y, wrapAngle(world_.heading() - m.yaw)};
  o.twist = twistOf(scenario_.robot.model, world_.velocity(), world_.heading());
  return o;
}

std::optional<GridMessage> SimCore::map() const {
  const StaticMap* m = scenario_.world.statics.get();
  if (!m || m->grid.empty()) return std::nullopt;
  return gridFromStaticMap(m->grid, settings_.global_frame);
}

RunResult SimCore::result() const {
  RunResult r = world_.result();
  r.reached = reached_;
  const double steps = std::ceil(static_cast<double>(episode_ticks_) / ticks_per_step_ - 1e-9);
  r.steps = finished_ && !reached_ ? scenario_.max_steps : static_cast<int>(steps);
  r.collision_steps = contact_steps_ + (step_contact_ && !finished_ ? 1 : 0);
  r.final_position = world_.robot();
  return r;
}

std::string SimCore::resultJson() const {
  return runResultToJson(scenario_, settings_.planner, result());
}

}  // namespace gaplan::ros_bridge
