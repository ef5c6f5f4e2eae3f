// gaplan_node: gaplan as a ROS 1 local planner (docs/ros.md). C++17: it sees ROS
// messages and NodeCore (wire.hpp types) only; everything it decides is NodeCore's.
//
// Subscribes odom (nav_msgs/Odometry), move_base_simple/goal (geometry_msgs/
// PoseStamped, RViz's goal tool), map (nav_msgs/OccupancyGrid, latched) and
// obstacles (sensor_msgs/PointCloud2 with fields x, y, vx, vy, radius); publishes
// cmd_vel (geometry_msgs/Twist), plan (nav_msgs/Path) and local_costmap
// (nav_msgs/OccupancyGrid). Callbacks run on their own spinner thread; the main
// thread plans at 1 / time_step Hz.

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gaplan_ros/node_core.hpp"

namespace gr = gaplan::ros_bridge;

namespace {

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// Every value under the private namespace, flattened to "robot/max_speed" keys.
void collect(const XmlRpc::XmlRpcValue& v, const std::string& key, const std::string& ns,
             std::vector<gr::NamedValue>& out) {
  gr::NamedValue n;
  n.key = key;
  n.origin = ns + key;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeStruct:
      for (auto it = v.begin(); it != v.end(); ++it)
        collect(it->second, key.empty() ? it->first : key + "/" + it->first, ns, out);
      return;
    case XmlRpc::XmlRpcValue::TypeInt:
      n.value = static_cast<double>(static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(v)));
      n.is_integer = true;
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      n.value = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    case XmlRpc::XmlRpcValue::TypeBoolean:
      n.value = static_cast<bool>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      n.value = static_cast<std::string>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    default:
      n.value = std::string("<a list or binary value>");
      break;  // refused by the checks as a mistyped value
  }
  out.push_back(std::move(n));
}

gr::GridMessage toWire(const nav_msgs::OccupancyGrid& m) {
  gr::GridMessage g;
  g.frame_id = m.header.frame_id;
  g.resolution = m.info.resolution;
  g.width = m.info.width;
  g.height = m.info.height;
  g.origin = {m.info.origin.position.x, m.info.origin.position.y};
  g.orientation = {m.info.origin.orientation.x, m.info.origin.orientation.y,
                   m.info.origin.orientation.z, m.info.origin.orientation.w};
  g.data = m.data;
  return g;
}

gr::CloudMessage toWire(const sensor_msgs::PointCloud2& m) {
  gr::CloudMessage c;
  c.frame_id = m.header.frame_id;
  c.stamp = m.header.stamp.toSec();
  c.height = m.height;
  c.width = m.width;
  for (const auto& f : m.fields) c.fields.push_back({f.name, f.offset, f.datatype, f.count});
  c.is_bigendian = m.is_bigendian;
  c.point_step = m.point_step;
  c.row_step = m.row_step;
  c.data = m.data;
  return c;
}

class GaplanNode {
 public:
  GaplanNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, std::unique_ptr<gr::NodeCore> core)
      : core_(std::move(core)) {
    ROS_INFO("gaplan_node: planner %s, one cycle every %g s", core_->plannerName().c_str(),
             core_->timeStep());
    cmd_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    path_ = nh.advertise<nav_msgs::Path>("plan", 1);
    costmap_ = nh.advertise<nav_msgs::OccupancyGrid>("local_costmap", 1);
    odom_sub_ = nh.subscribe("odom", 10, &GaplanNode::onOdom, this);
    goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &GaplanNode::onGoal, this);
    map_sub_ = nh.subscribe("map", 1, &GaplanNode::onMap, this);
    obstacles_sub_ = nh.subscribe("obstacles", 10, &GaplanNode::onObstacles, this);
    (void)pnh;
  }

  // The planning loop, on the calling thread, until shutdown: one cycle every
  // time_step s of steady time; the planner stops at the cycle budget (Deadline).
  void run() {
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(core_->timeStep()));
    const auto budget = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(core_->cycleBudget()));
    auto start = Clock::now();
    std::string last_why;
    while (ros::ok()) {
      const gr::NodeCore::Cycle c = core_->cycle(ros::Time::now().toSec(), start + budget);
      publish(c);
      if (c.prepared) ROS_INFO("gaplan_node: new map or goal prepared in %.1f ms", c.prepare_ms);
      if (!c.planned && c.why != last_why) ROS_INFO("gaplan_node: not planning: %s", c.why.c_str());
      last_why = c.planned ? "" : c.why;
      const auto end = Clock::now();
      if (end > start + period) {
        // A late cycle is logged and the next starts now: cycles never pile up.
        ROS_WARN("gaplan_node: late cycle: %.1f ms for a %.1f ms cycle",
                 std::chrono::duration<double, std::milli>(end - start).count(),
                 std::chrono::duration<double, std::milli>(period).count());
        start = end;
      } else {
        start += period;
        std::this_thread::sleep_until(start);
      }
    }
  }

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    {
      const std::lock_guard<std::mutex> lock(frame_mutex_);
      frame_ = m->header.frame_id;
    }
    core_->setOdometry({m->pose.pose.position.x, m->pose.pose.position.y},
                       yawOf(m->pose.pose.orientation));
  }
  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& m) {
    if (!sameFrame(m->header.frame_id, "goal")) return;
    core_->setGoal({m->pose.position.x, m->pose.position.y});
    ROS_INFO("gaplan_node: goal [%g, %g]", m->pose.position.x, m->pose.position.y);
  }
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& m) {
    if (!sameFrame(m->header.frame_id, "map")) return;
    if (auto e = core_->setMap(toWire(*m)); !e.empty())
      ROS_ERROR("gaplan_node: refused: %s", e.c_str());
    else
      ROS_INFO("gaplan_node: static map %u x %u at %g m", m->info.width, m->info.height,
               m->info.resolution);
  }
  void onObstacles(const sensor_msgs::PointCloud2::ConstPtr& m) {
    if (!sameFrame(m->header.frame_id, "obstacles")) return;
    if (auto e = core_->setObstacles(toWire(*m)); !e.empty())
      ROS_ERROR_THROTTLE(5.0, "gaplan_node: refused: %s", e.c_str());
  }
  // No tf here: every input must be in the odometry's frame (docs/ros.md).
  bool sameFrame(const std::string& got, const char* what) {
    const std::string odom = frame();
    if (odom.empty() || got.empty() || got == odom) return true;
    ROS_ERROR_THROTTLE(
        5.0,
        "gaplan_node: refused %s in frame \"%s\": inputs must be in the odometry's frame \"%s\"",
        what, got.c_str(), odom.c_str());
    return false;
  }

  void publish(const gr::NodeCore::Cycle& c) {
    const ros::Time now = ros::Time::now();
    std::string frame = this->frame();
    if (frame.empty()) frame = "odom";
    geometry_msgs::Twist t;  // zero unless planned: a robot that cannot plan stops
    t.linear.x = c.command.x;
    t.linear.y = c.command.y;
    cmd_.publish(t);
    if (!c.planned) return;
    nav_msgs::Path path;
    path.header.stamp = now;
    path.header.frame_id = frame;
    for (const auto& p : c.path) {
      geometry_msgs::PoseStamped ps;
      ps.header = path.header;
      ps.pose.position.x = p.x;
      ps.pose.position.y = p.y;
      ps.pose.orientation.w = 1.0;
      path.poses.push_back(ps);
    }
    path_.publish(path);
    if (!c.has_costmap) return;
    nav_msgs::OccupancyGrid g;
    g.header = path.header;
    g.info.map_load_time = now;
    g.info.resolution = static_cast<float>(c.costmap.resolution);
    g.info.width = c.costmap.width;
    g.info.height = c.costmap.height;
    g.info.origin.position.x = c.costmap.origin.x;
    g.info.origin.position.y = c.costmap.origin.y;
    g.info.origin.orientation.w = 1.0;
    g.data = c.costmap.data;
    costmap_.publish(g);
  }

  std::unique_ptr<gr::NodeCore> core_;
  // The odometry's frame: written by the callbacks' thread, read by the loop too.
  std::string frame() {
    const std::lock_guard<std::mutex> lock(frame_mutex_);
    return frame_;
  }
  std::mutex frame_mutex_;
  std::string frame_;
  ros::Publisher cmd_, path_, costmap_;
  ros::Subscriber odom_sub_, goal_sub_, map_sub_, obstacles_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "gaplan_node");
  ros::NodeHandle nh, pnh("~");
  std::vector<gr::NamedValue> values;
  XmlRpc::XmlRpcValue all;
  const std::string ns = pnh.getNamespace() + "/";
  if (pnh.getParam(pnh.getNamespace(), all)) collect(all, "", ns, values);
  std::string error;
  std::unique_ptr<gr::NodeCore> core = gr::NodeCore::create(values, ns, error);
  if (!core) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 2;
  }
  GaplanNode node(nh, pnh, std::move(core));
  ros::AsyncSpinner spinner(1);  // the callbacks' thread; the loop below never blocks it
  spinner.start();
  node.run();
  spinner.stop();
  return 0;
}
