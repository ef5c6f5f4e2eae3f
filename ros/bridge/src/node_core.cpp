#include "gaplan_ros/node_core.hpp"

#include <fmt/format.h>

#include <mutex>

#include "gaplan/sim/simulator.hpp"
#include "gaplan/world/laser_perception.hpp"
#include "gaplan_ros/messages.hpp"
#include "gaplan_ros/settings.hpp"

namespace gaplan::ros_bridge {

struct NodeCore::Impl {
  NodeSettings settings;
  std::unique_ptr<Planner> planner;  // used by cycle() only (one planning thread)
  std::mutex mutex;                  // guards inputs and goal_id
  Inputs inputs;
  std::uint64_t goal_id = 0;
  CycleProblem problem;  // cycle()'s own, reused
  Plan plan;
  int zeros_left = 0;  // cycle()'s: zero commands still to send before silence

  // Clears the goal unless another has come since the cycle read it.
  void clearGoalIf(std::uint64_t id) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (goal_id == id) inputs.goal.reset();
  }
  // setScan's own (one subscription thread): the scan in the planning frame and what the
  // perception makes of it; sized for beams_ beams of range_max_.
  std::mutex scan_mutex;
  LaserScan scan;
  LaserPerception perception;
  std::size_t beams = 0;
  double range_max = 0.0, last_scan = 0.0;
  // What the planner was last prepared for (held, so a new map cannot reuse its address).
  std::shared_ptr<const StaticMap> prepared_map;
  Vec2 prepared_goal;
};

NodeCore::NodeCore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NodeCore::~NodeCore() = default;

std::unique_ptr<NodeCore> NodeCore::create(const std::vector<NamedValue>& values,
                                           const std::string& ns, std::string& error) {
  ReadSettings r = readSettings(values, ns);
  if (!r.error.empty()) {
    error = r.error;
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->settings = std::move(r.settings);
  MadePlanner made = makeNodePlanner(impl->settings);
  if (!made.planner) {
    error = made.error;
    return nullptr;
  }
  impl->planner = std::move(made.planner);
  return std::unique_ptr<NodeCore>(new NodeCore(std::move(impl)));
}

const NodeSettings& NodeCore::settings() const { return impl_->settings; }
double NodeCore::timeStep() const { return impl_->settings.timeStep(); }
double NodeCore::cycleBudget() const {
  return impl_->settings.cycle_budget * impl_->settings.timeStep();
}

std::string NodeCore::setMap(const GridMessage& map, const Pose2& frame) {
  Converted<StaticMap> m = staticMapInFrame(map, frame, impl_->settings.occupied_threshold);
  if (!m.value) return m.error;
  auto shared = std::make_shared<const StaticMap>(std::move(*m.value));
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.map = std::move(shared);
  return {};
}

std::string NodeCore::setObstacles(const CloudMessage& cloud, const Pose2& frame) {
  Converted<std::vector<ObservedObstacle>> o = obstaclesFromCloud(cloud);
  if (!o.value) return o.error;
  intoFrame(frame, *o.value);
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.obstacles = std::move(*o.value);
  impl_->inputs.obstacles_stamp = cloud.stamp;
  return {};
}

std::string NodeCore::setScan(const ScanMessage& msg, const Pose2& frame) {
  Impl& m = *impl_;
  const std::lock_guard<std::mutex> scan_lock(m.scan_mutex);
  if (auto e = scanInFrame(msg, frame, m.scan); !e.empty()) return e;
  const NodeSettings& s = m.settings;
  if (msg.ranges.size() != m.beams || msg.range_max != m.range_max || msg.stamp < m.last_scan) {
    LaserSpec spec;
    spec.beams = static_cast<int>(msg.ranges.size());
    spec.range_noise = s.scan_range_noise;
    spec.max_range = msg.range_max;
    m.perception.reset(msg.ranges.size(),
                       laserPerceptionParamsFor(spec, s.max_speed, s.timeStep()));
    m.beams = msg.ranges.size();
    m.range_max = msg.range_max;
  }
  m.last_scan = msg.stamp;
  std::shared_ptr<const StaticMap> map;
  {
    const std::lock_guard<std::mutex> lock(m.mutex);
    map = m.inputs.map;
  }
  m.perception.update(m.scan, msg.stamp, map && !map->empty() ? map.get() : nullptr);
  const auto tracks = m.perception.obstacles();
  const auto points = m.perception.staticPoints();
  const std::lock_guard<std::mutex> lock(m.mutex);
  m.inputs.scan_obstacles.assign(tracks.begin(), tracks.end());
  m.inputs.static_points.assign(points.begin(), points.end());
  m.inputs.scan_stamp = msg.stamp;
  return {};
}

void NodeCore::setRobot(const Pose2& pose, double stamp) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.robot = Vec2{pose.x, pose.y};
  impl_->inputs.robot_yaw = pose.yaw;
  impl_->inputs.robot_stamp = stamp;
}

void NodeCore::setOdometry(const BodyTwist& twist, double stamp) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.twist = twist;
  impl_->inputs.odom_stamp = stamp;
}

void NodeCore::setGoal(Point2 goal, std::uint64_t id) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.goal = vec(goal);
  impl_->goal_id = id;
}

void NodeCore::clearGoal() {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.goal.reset();
}

NodeCore::Cycle NodeCore::cycle(double now, std::chrono::steady_clock::time_point deadline) {
  Impl& m = *impl_;
  const NodeSettings& s = m.settings;
  Cycle out;
  Inputs in;
  {
    const std::lock_guard<std::mutex> lock(m.mutex);
    in = m.inputs;  // the map is shared, not copied
    out.goal_id = in.goal ? m.goal_id : 0;
  }
  // Not planned: a zero command while the stop lasts, then nothing.
  auto stop = [&](Status status, std::string why) {
    out.status = status;
    out.why = std::move(why);
    if (m.zeros_left > 0) {
      out.send = true;
      --m.zeros_left;
    }
    return out;
  };
  if (!in.goal) return stop(Status::kIdle, "no goal");
  if (!in.robot)
    return stop(Status::kWaiting, fmt::format("no robot pose yet (tf {} -> {} -> {})",
                                              s.global_frame, s.odom_frame, s.base_frame));
  if (!in.twist) return stop(Status::kWaiting, "no odometry yet");
  // The newest of each input, by its stamp; one from the future (a clock ahead) is fresh.
  const struct {
    const char* what;
    bool present;
    double stamp;
  } ages[] = {{"the robot's pose (tf)", true, in.robot_stamp},
              {"the odometry", true, in.odom_stamp},
              {"the obstacles", in.obstacles_stamp.has_value(), in.obstacles_stamp.value_or(0)},
              {"the scan", in.scan_stamp.has_value(), in.scan_stamp.value_or(0)}};
  for (const auto& a : ages)
    if (a.present && now - a.stamp > s.input_timeout)
      return stop(Status::kStale, fmt::format("{} is {:.3f} s old, more than input_timeout {} s",
                                              a.what, now - a.stamp, s.input_timeout));
  if (distance(*in.robot, *in.goal) <= s.goalTolerance()) {
    m.clearGoalIf(out.goal_id);
    return stop(Status::kReached, "goal reached");
  }
  if (auto why = m.problem.build(s, in, now); !why.empty()) {
    m.clearGoalIf(out.goal_id);
    return stop(Status::kRefused, std::move(why));
  }
  const PlanningProblem& pr = m.problem.problem();
  if (in.map && (in.map != m.prepared_map || *in.goal != m.prepared_goal)) {
    // The map's field (and the way to a new goal) is built once, outside the cycle's budget.
    const auto t0 = std::chrono::steady_clock::now();
    m.planner->prepare(pr);
    const auto took = std::chrono::steady_clock::now() - t0;
    deadline += took;
    out.prepared = true;
    out.prepare_ms = std::chrono::duration<double, std::milli>(took).count();
    m.prepared_map = in.map;
    m.prepared_goal = *in.goal;
  }
  m.planner->plan(pr, Deadline::at(deadline), m.plan);
  out.status = Status::kPlanned;
  out.send = true;
  m.zeros_left = kStopCycles;
  out.command = twistOf(pr.model, commandOf(pr, m.plan), pr.heading);
  out.path = posesOf(m.plan.path, pr.heading);
  out.obstacles.reserve(pr.obstacles.size());
  for (const ObservedObstacle& o : pr.obstacles)
    out.obstacles.push_back({o.id, point(o.position), o.radius, point(o.velocity)});
  out.static_points.reserve(pr.static_points.size());
  for (const Vec2 p : pr.static_points) out.static_points.push_back(point(p));
  if (const LocalMap* map = m.planner->localMap(); map && map->size() > 0) {
    out.has_costmap = true;
    out.costmap = gridFromLocalMap(*map, "");
  }
  return out;
}

const char* statusName(NodeCore::Status s) {
  switch (s) {
    case NodeCore::Status::kIdle:
      return "idle";
    case NodeCore::Status::kWaiting:
      return "waiting";
    case NodeCore::Status::kStale:
      return "stale";
    case NodeCore::Status::kPlanned:
      return "planned";
    case NodeCore::Status::kReached:
      return "reached";
    case NodeCore::Status::kRefused:
      return "refused";
  }
  return "?";
}

}  // namespace gaplan::ros_bridge
