#include "gaplan_ros/node_core.hpp"

#include <mutex>

#include "gaplan_ros/messages.hpp"
#include "gaplan_ros/settings.hpp"

namespace gaplan::ros_bridge {

struct NodeCore::Impl {
  NodeSettings settings;
  std::unique_ptr<Planner> planner;  // used by cycle() only (one planning thread)
  std::mutex mutex;                  // guards inputs
  Inputs inputs;
  CycleProblem problem;  // cycle()'s own, reused
  Plan plan;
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

double NodeCore::timeStep() const { return impl_->settings.time_step; }
double NodeCore::cycleBudget() const {
  return impl_->settings.cycle_budget * impl_->settings.time_step;
}
std::string NodeCore::plannerName() const { return impl_->settings.planner; }

std::string NodeCore::setMap(const GridMessage& map) {
  Converted<StaticMap> m = staticMapFromGrid(map, impl_->settings.occupied_threshold);
  if (!m.value) return m.error;
  auto shared = std::make_shared<const StaticMap>(std::move(*m.value));
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.map = std::move(shared);
  return {};
}

std::string NodeCore::setObstacles(const CloudMessage& cloud) {
  Converted<std::vector<ObservedObstacle>> o = obstaclesFromCloud(cloud);
  if (!o.value) return o.error;
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.obstacles = std::move(*o.value);
  impl_->inputs.obstacles_stamp = cloud.stamp;
  return {};
}

void NodeCore::setOdometry(Point2 position, double yaw) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.robot = vec(position);
  impl_->inputs.robot_yaw = yaw;
}

void NodeCore::setGoal(Point2 goal) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->inputs.goal = vec(goal);
}

NodeCore::Cycle NodeCore::cycle(double now, std::chrono::steady_clock::time_point deadline) {
  Impl& m = *impl_;
  Cycle out;
  Inputs in;
  {
    const std::lock_guard<std::mutex> lock(m.mutex);
    in = m.inputs;  // the map is shared, not copied
  }
  if (in.robot && in.goal && distance(*in.robot, *in.goal) <= m.settings.goalTolerance()) {
    out.reached = true;
    out.why = "goal reached";
    return out;
  }
  out.why = m.problem.build(m.settings, in, now);
  if (!out.why.empty()) return out;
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
  out.planned = true;
  out.command = point(toBodyFrame(commandVelocity(m.plan, pr.robot, pr.time_step), in.robot_yaw));
  out.path.reserve(m.plan.path.size());
  for (const Vec2& p : m.plan.path) out.path.push_back(point(p));
  if (const LocalMap* map = m.planner->localMap(); map && map->size() > 0) {
    out.has_costmap = true;
    out.costmap = gridFromLocalMap(*map, "");
  }
  return out;
}

}  // namespace gaplan::ros_bridge
