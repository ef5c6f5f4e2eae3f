#pragma once
// Everything gaplan_sim_node does but talk to ROS: it plays a scenario file as a robot
// and its world would be seen through ROS. The robot drives the newest cmd_vel with the
// scenario's model and limits, the obstacles move as the scenario says, contacts are
// counted, and a laser is cast, all by the simulator's own code (sim/episode.hpp), in
// ticks of at most 10 ms so a command acts within one tick of its arrival, whatever the
// navigation stack's rate. Only wire.hpp types out, so it is tested without ROS.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gaplan/sim/episode.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

struct SimSettings {
  std::string scenario;  // the scenario file (gaplan-scenario/1), required
  std::string result;    // where the result JSON goes when the episode ends ("": nowhere)
  std::string planner = "gaplan_node";  // the result's "planner": who drove
  // map -> odom (odometry's drift, or a map placed anywhere): the scenario's coordinates
  // are the map's, odometry is published in odom.
  double map_to_odom_x = 0.0, map_to_odom_y = 0.0, map_to_odom_yaw = 0.0;  // m, m, rad
  // Simulated seconds per wall second, (0, 100]: above 1 the test runs faster than the world.
  double rate = 1.0;
  // A command older than this, s of simulated time, is dropped (a base's watchdog): the
  // robot brakes within its limits.
  double cmd_timeout = 0.5;
  // After the episode, s of simulated time its last state is still published (so a planner
  // sees its arrival) before the node exits.
  double hold = 2.0;
  std::string global_frame = "map", odom_frame = "odom", base_frame = "base_link";
};

// The simulated clock: ROS time 0 means "unset", so the first tick is at kClockStart.
inline constexpr double kClockStart = 1.0;

class SimCore {
 public:
  // Reads the settings (private parameters, as NodeCore's) and loads the scenario. Null,
  // with `error` set to one line naming the parameter or the file, when one is bad.
  static std::unique_ptr<SimCore> create(const std::vector<NamedValue>& values,
                                         const std::string& ns, std::string& error);
  // The same from settings and a loaded scenario (tests).
  SimCore(SimSettings settings, Scenario scenario);
  SimCore(const SimCore&) = delete;
  SimCore& operator=(const SimCore&) = delete;

  const SimSettings& settings() const { return settings_; }
  const Scenario& scenario() const { return scenario_; }
  const LaserSpec& laser() const { return scanner_.spec(); }
  double tick() const { return tick_; }  // s: time_step / ticksPerStep()
  int ticksPerStep() const { return ticks_per_step_; }

  // The newest cmd_vel, in the robot's frame (unicycle: linear.x and angular.z; a
  // holonomic base: linear.x and .y), received at now(). Thread-safe: from a callback.
  // The first command starts the episode: until it the world stands still at time 0.
  void setCommand(const BodyTwist& command);

  // One tick: the robot drives the newest command (zero once it is older than
  // cmd_timeout) within its limits, the obstacles move, contacts are counted; the clock
  // advances (also before the episode starts and after it ended, when nothing moves).
  void advance();
  double now() const { return kClockStart + clock_ticks_ * tick_; }  // ROS time, s
  bool started() const { return started_; }
  // The episode's time, s (0 until started).
  double episodeTime() const { return static_cast<double>(episode_ticks_) * tick_; }
  // Ended: the goal reached (within its tolerance, at any tick) or max_steps' time passed.
  bool finished() const { return finished_; }
  // The hold after the end is over: time to exit.
  bool holdOver() const;

  // A scan is due on each step of the scenario's time_step (the clock's multiples).
  bool scanDue() const { return clock_ticks_ % ticks_per_step_ == 0; }
  // The laser from the robot now (the scenario's laser, or LaserSpec's defaults with the
  // sensor range), in base_frame.
  ScanMessage scan();
  OdomMessage odom() const;  // the robot in odom_frame, its twist in base_frame
  Pose2 mapToOdom() const;
  // The static map's grid in global_frame (polygons are not in it); none without one.
  std::optional<GridMessage> map() const;
  // The robot in the scenario's (the map's) frame.
  Pose2 robotInMap() const { return {world_.robot().x, world_.robot().y, world_.heading()}; }

  // The run so far, as gaplan run reports it (collision_steps: the scenario's steps with
  // a contact; no planning times: the planner is another process).
  RunResult result() const;
  std::string resultJson() const;  // what `gaplan run --json` prints

 private:
  SimSettings settings_;
  Scenario scenario_;
  Episode world_;
  LaserScanner scanner_;
  SensingNoise noise_;
  LaserScan scan_;
  double tick_ = 0.01;
  int ticks_per_step_ = 1;
  long long clock_ticks_ = 0, episode_ticks_ = 0, end_tick_ = 0;
  int drives_ = 0;
  bool started_ = false, finished_ = false, reached_ = false;
  bool step_contact_ = false;
  int contact_steps_ = 0;
  mutable std::mutex command_mutex_;
  BodyTwist command_;
  double command_stamp_ = -1.0;  // ROS time; < 0: none yet
  bool commanded_ = false;
};

}  // namespace gaplan::ros_bridge
