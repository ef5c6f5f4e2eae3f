#pragma once
// Everything gaplan_node does but talk to ROS: it keeps the newest robot pose,
// odometry, goal, map and obstacles (in the planning frame: the node transforms them
// with tf), and plans one cycle on demand: what to command, whether to send it at
// all. Only wire.hpp types, so a ROS 2 node drives the same class. Thread-safe: the
// set* calls (from subscription callbacks) take a mutex only to copy their input in,
// and cycle() copies the inputs out under it and plans without it, so planning never
// blocks a callback.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

struct NodeSettings;

class NodeCore {
 public:
  // After the last motion command, the cycles that send a zero command before the
  // node falls silent (a stop sent three times, so one lost message or a base that
  // connects late does not leave it moving; then silence, so teleop and a base's
  // cmd_vel watchdog are not fought).
  static constexpr int kStopCycles = 3;

  // Reads and checks the settings (gaplan_ros/settings.hpp) and makes the planner.
  // Null, with `error` set to one line naming the parameter, when a value is bad.
  static std::unique_ptr<NodeCore> create(const std::vector<NamedValue>& values,
                                          const std::string& ns, std::string& error);
  ~NodeCore();
  NodeCore(const NodeCore&) = delete;
  NodeCore& operator=(const NodeCore&) = delete;

  const NodeSettings& settings() const;
  double timeStep() const;     // s: the node's cycle, 1 / controller_frequency
  double cycleBudget() const;  // s the planner may take in a cycle

  // Each returns "" or why the message was refused (the previous input stays). `frame`
  // is the pose of the message's frame in the planning frame.
  std::string setMap(const GridMessage& map, const Pose2& frame);
  std::string setObstacles(const CloudMessage& cloud, const Pose2& frame);
  // A laser scan; `frame` is the pose of its frame in the planning frame at the scan's
  // stamp. Its returns go through the laser perception (world/laser_perception.hpp:
  // clusters, the tracker with birth and death, static or moving): the moving tracks
  // are planned around as obstacles, the static returns (not on the map) as lethal
  // points; its stamp's age counts from the first scan on. A scan of another beam count
  // or range_max, or older than the last, starts the tracks afresh. Called from one
  // thread at a time (one subscription); the perception runs without the inputs' lock.
  std::string setScan(const ScanMessage& scan, const Pose2& frame);
  // The robot's pose in the planning frame and the stamp (s) of what it was made from.
  void setRobot(const Pose2& pose, double stamp);
  // The odometry's twist (in the robot's frame) and its stamp.
  void setOdometry(const BodyTwist& twist, double stamp);
  // A goal in the planning frame, with the caller's id for it (Cycle::goal_id).
  void setGoal(Point2 goal, std::uint64_t id);
  void clearGoal();

  enum class Status {
    kIdle,     // no goal
    kWaiting,  // a goal, but no pose or odometry yet
    kStale,    // an input older than input_timeout: stopped
    kPlanned,  // command is the plan's
    kReached,  // within the goal tolerance: the goal is done (cleared)
    kRefused,  // the problem is refused (a goal off the map, ...): the goal is cleared
  };
  struct Cycle {
    Status status = Status::kIdle;
    std::string why;            // kWaiting, kStale, kRefused: what is wrong
    std::uint64_t goal_id = 0;  // the goal this cycle was about (0: none)
    bool send = false;          // publish `command` this cycle (else nothing at all)
    BodyTwist command;          // in the robot's frame; zero unless planned
    // kPlanned: the plan, pose k where the robot means to be k cycles from now.
    std::vector<Pose2> path;
    std::vector<DiscMarker> obstacles;  // what was planned around, at this cycle's time
    std::vector<Point2> static_points;  // the scan's static returns planned around (lethal)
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

// "idle", "waiting", ... for logs and tests.
const char* statusName(NodeCore::Status s);

}  // namespace gaplan::ros_bridge
