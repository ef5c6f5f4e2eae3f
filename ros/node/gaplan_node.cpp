// gaplan_node: gaplan as a ROS 1 local planner, as a navigation stack expects one
// (docs/ros.md). It sees ROS messages and NodeCore (wire.hpp types) only; everything
// it decides is NodeCore's.
//
// Goals: the move_base action (move_base_msgs/MoveBaseAction) and move_base_simple/goal
// (geometry_msgs/PoseStamped, RViz's goal tool, sent on to the action as move_base
// does), in any tf frame. Inputs: odom (nav_msgs/Odometry: its twist), the robot's pose
// from tf, map (nav_msgs/OccupancyGrid, latched), scan (sensor_msgs/LaserScan: tracked
// discs and static points by the library's laser perception) and obstacles
// (sensor_msgs/PointCloud2 with fields x, y, vx, vy, radius). Outputs: cmd_vel
// (geometry_msgs/Twist), plan (nav_msgs/Path), obstacle_markers (visualization_msgs/MarkerArray),
// local_costmap (nav_msgs/OccupancyGrid). Callbacks run on their own spinner thread and only copy
// their message in; the main thread runs the loop at controller_frequency on ROS time,
// and it alone talks to the action server.

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/exceptions.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gaplan_ros/messages.hpp"
#include "gaplan_ros/node_core.hpp"
#include "gaplan_ros/ros_msgs.hpp"
#include "gaplan_ros/settings.hpp"
#include "ros_params.hpp"

namespace gr = gaplan::ros_bridge;

namespace {

using Status = gr::NodeCore::Status;

gr::Pose2 pose2Of(const geometry_msgs::Transform& t) {
  return {t.translation.x, t.translation.y,
          gr::yawOf({t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w})};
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

gr::ScanMessage toWire(const sensor_msgs::LaserScan& m) {
  gr::ScanMessage s;
  s.frame_id = m.header.frame_id;
  s.stamp = m.header.stamp.toSec();
  s.angle_min = m.angle_min;
  s.angle_max = m.angle_max;
  s.angle_increment = m.angle_increment;
  s.time_increment = m.time_increment;
  s.scan_time = m.scan_time;
  s.range_min = m.range_min;
  s.range_max = m.range_max;
  s.ranges = m.ranges;
  return s;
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

// The topics this node uses, with their types: one advertised with another type is a
// wiring mistake that roscpp would only log on every connection.
struct TopicUse {
  const char* name;
  std::string type;
};

class GaplanNode {
 public:
  GaplanNode(ros::NodeHandle& nh, std::unique_ptr<gr::NodeCore> core)
      : core_(std::move(core)),
        s_(core_->settings()),
        tf_listener_(tf_),
        server_(nh, "move_base", false) {
    cmd_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    path_ = nh.advertise<nav_msgs::Path>("plan", 1);
    markers_ = nh.advertise<visualization_msgs::MarkerArray>("obstacle_markers", 1);
    costmap_ = nh.advertise<nav_msgs::OccupancyGrid>("local_costmap", 1);
    // move_base's way: a simple goal becomes an action goal, so it preempts the current
    // one through the action server like any other.
    action_goal_ = nh.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
    odom_sub_ = nh.subscribe("odom", 10, &GaplanNode::onOdom, this);
    goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &GaplanNode::onSimpleGoal, this);
    map_sub_ = nh.subscribe("map", 1, &GaplanNode::onMap, this);
    obstacles_sub_ = nh.subscribe("obstacles", 10, &GaplanNode::onObstacles, this);
    scan_sub_ = nh.subscribe("scan", 5, &GaplanNode::onScan, this);
    server_.start();
    ROS_INFO("gaplan_node: planner %s, %s robot, %g Hz; frames %s -> %s -> %s", s_.planner.c_str(),
             s_.model == gaplan::RobotModel::kUnicycle ? "unicycle" : "holonomic",
             s_.controller_frequency, s_.global_frame.c_str(), s_.odom_frame.c_str(),
             s_.base_frame.c_str());
  }

  // The loop, on the calling thread, until shutdown: one cycle every 1 /
  // controller_frequency s of ROS time (simulated time under use_sim_time); the planner
  // stops at the cycle budget of wall time (Deadline).
  void run() {
    ros::Time::waitForValid();
    ros::Rate rate(s_.controller_frequency);
    const auto budget = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(core_->cycleBudget()));
    while (ros::ok()) {
      const auto start = std::chrono::steady_clock::now();
      const ros::Time now = ros::Time::now();
      takeGoals();
      takeMap();
      lookupRobot();
      const gr::NodeCore::Cycle c = core_->cycle(now.toSec(), start + budget);
      publish(c, now);
      reportGoal(c);
      if (c.prepared) ROS_INFO("gaplan_node: new map or goal prepared in %.1f ms", c.prepare_ms);
      logStatus(c);
      if (!rate.sleep())
        ROS_WARN_THROTTLE(5.0, "gaplan_node: late cycle: %.1f ms for a %.1f ms cycle",
                          rate.cycleTime().toSec() * 1e3, 1e3 / s_.controller_frequency);
    }
    if (server_.isActive()) server_.setAborted(move_base_msgs::MoveBaseResult(), "shut down");
  }

 private:
  // --- goals: the action server, on the loop's thread only ---

  void takeGoals() {
    if (server_.isNewGoalAvailable()) {
      const auto goal = server_.acceptNewGoal();  // the current one, if any, is preempted
      std::string error;
      const std::optional<gr::Point2> p = inGlobalFrame(goal->target_pose, error);
      if (!p) {
        ROS_ERROR("gaplan_node: goal refused: %s", error.c_str());
        server_.setAborted(move_base_msgs::MoveBaseResult(), error);
        core_->clearGoal();
        return;
      }
      core_->setGoal(*p, ++goal_id_);
      ROS_INFO("gaplan_node: goal [%.3f, %.3f] in %s (given in %s)", p->x, p->y,
               s_.global_frame.c_str(), goal->target_pose.header.frame_id.c_str());
    } else if (server_.isActive() && server_.isPreemptRequested()) {
      server_.setPreempted(move_base_msgs::MoveBaseResult(), "canceled");
      core_->clearGoal();
      ROS_INFO("gaplan_node: goal canceled");
    }
  }

  // The goal's position in the global frame, at the newest transform (a goal is a
  // place in its frame, as move_base takes it).
  std::optional<gr::Point2> inGlobalFrame(const geometry_msgs::PoseStamped& in,
                                          std::string& error) {
    geometry_msgs::PoseStamped p = in;
    if (p.header.frame_id.empty()) p.header.frame_id = s_.global_frame;
    p.header.stamp = ros::Time(0);
    try {
      const geometry_msgs::PoseStamped out =
          tf_.transform(p, s_.global_frame, ros::Duration(kTfWait));
      return gr::Point2{out.pose.position.x, out.pose.position.y};
    } catch (const tf2::TransformException& e) {
      error = "cannot transform the goal from \"" + p.header.frame_id + "\" to \"" +
              s_.global_frame + "\": " + e.what();
      return std::nullopt;
    }
  }

  void reportGoal(const gr::NodeCore::Cycle& c) {
    if (!server_.isActive() || c.goal_id != goal_id_) return;
    move_base_msgs::MoveBaseResult result;
    switch (c.status) {
      case Status::kPlanned: {
        move_base_msgs::MoveBaseFeedback f;
        f.base_position.header.stamp = robot_stamp_;
        f.base_position.header.frame_id = s_.global_frame;
        f.base_position.pose.position.x = robot_.x;
        f.base_position.pose.position.y = robot_.y;
        f.base_position.pose.orientation = gr::quaternionMsg(robot_.yaw);
        server_.publishFeedback(f);
        break;
      }
      case Status::kReached:
        server_.setSucceeded(result, "goal reached");
        ROS_INFO("gaplan_node: goal reached at [%.3f, %.3f]", robot_.x, robot_.y);
        break;
      case Status::kRefused:
        server_.setAborted(result, c.why);
        break;
      default:
        break;
    }
  }

  // --- inputs ---

  // The robot's pose: global -> odom at its newest (localization may be slow), then
  // odom -> base at its newest, whose stamp is the pose's (its age stops the robot).
  void lookupRobot() {
    try {
      gr::Pose2 odom_in_global;
      if (s_.global_frame != s_.odom_frame)
        odom_in_global =
            pose2Of(tf_.lookupTransform(s_.global_frame, s_.odom_frame, ros::Time(0)).transform);
      const geometry_msgs::TransformStamped base =
          tf_.lookupTransform(s_.odom_frame, s_.base_frame, ros::Time(0));
      robot_ = gr::compose(odom_in_global, pose2Of(base.transform));
      robot_stamp_ = base.header.stamp;
      core_->setRobot(robot_, robot_stamp_.toSec());
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "gaplan_node: no robot pose: %s", e.what());
    }
  }

  // The pose of `frame` in the global frame, at the newest transform.
  std::optional<gr::Pose2> frameInGlobal(const std::string& frame, std::string& error) {
    if (frame.empty() || frame == s_.global_frame) return gr::Pose2{};
    try {
      return pose2Of(tf_.lookupTransform(s_.global_frame, frame, ros::Time(0)).transform);
    } catch (const tf2::TransformException& e) {
      error = e.what();
      return std::nullopt;
    }
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    // Its twist is in child_frame_id: it must be the robot's frame.
    if (!m->child_frame_id.empty() && m->child_frame_id != s_.base_frame) {
      ROS_ERROR_THROTTLE(5.0,
                         "gaplan_node: refused odometry: its child_frame_id \"%s\" is not "
                         "~base_frame \"%s\"",
                         m->child_frame_id.c_str(), s_.base_frame.c_str());
      return;
    }
    const auto& t = m->twist.twist;
    core_->setOdometry({t.linear.x, t.linear.y, t.angular.z}, m->header.stamp.toSec());
  }

  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& m) {
    move_base_msgs::MoveBaseActionGoal g;
    g.header.stamp = ros::Time::now();
    g.goal_id.stamp = g.header.stamp;
    g.goal.target_pose = *m;
    action_goal_.publish(g);
  }

  // A latched map may come before its frame's transform: kept until the loop can place it.
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& m) {
    const std::lock_guard<std::mutex> lock(map_mutex_);
    pending_map_ = m;
  }
  void takeMap() {
    nav_msgs::OccupancyGrid::ConstPtr m;
    {
      const std::lock_guard<std::mutex> lock(map_mutex_);
      m = pending_map_;
    }
    if (!m) return;
    std::string error;
    const std::optional<gr::Pose2> frame = frameInGlobal(m->header.frame_id, error);
    if (!frame) {
      ROS_WARN_THROTTLE(5.0, "gaplan_node: map waits for its frame: %s", error.c_str());
      return;
    }
    {
      const std::lock_guard<std::mutex> lock(map_mutex_);
      if (pending_map_ == m) pending_map_.reset();
    }
    if (auto e = core_->setMap(toWire(*m), *frame); !e.empty())
      ROS_ERROR("gaplan_node: refused: %s", e.c_str());
    else
      ROS_INFO("gaplan_node: static map %u x %u at %g m", m->info.width, m->info.height,
               m->info.resolution);
  }

  void onObstacles(const sensor_msgs::PointCloud2::ConstPtr& m) {
    std::string error;
    const std::optional<gr::Pose2> frame = frameInGlobal(m->header.frame_id, error);
    if (!frame) {
      ROS_ERROR_THROTTLE(5.0, "gaplan_node: refused obstacles: %s", error.c_str());
      return;
    }
    if (auto e = core_->setObstacles(toWire(*m), *frame); !e.empty())
      ROS_ERROR_THROTTLE(5.0, "gaplan_node: refused: %s", e.c_str());
  }

  // A scan is placed by its frame's pose at its stamp (the robot moved while it came):
  // the transform may come a little after the scan, so it is waited for briefly.
  void onScan(const sensor_msgs::LaserScan::ConstPtr& m) {
    gr::Pose2 frame;
    if (!m->header.frame_id.empty() && m->header.frame_id != s_.global_frame) {
      try {
        frame = pose2Of(tf_.lookupTransform(s_.global_frame, m->header.frame_id, m->header.stamp,
                                            ros::Duration(kScanTfWait))
                            .transform);
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(5.0, "gaplan_node: scan dropped: %s", e.what());
        return;
      }
    }
    if (auto e = core_->setScan(toWire(*m), frame); !e.empty())
      ROS_ERROR_THROTTLE(5.0, "gaplan_node: refused: %s", e.c_str());
  }

  // --- outputs ---

  void publish(const gr::NodeCore::Cycle& c, const ros::Time& now) {
    if (c.send) {
      cmd_.publish(gr::twistMsg(c.command));  // zero unless planned
    }
    if (c.status != Status::kPlanned) return;
    std_msgs::Header header;
    header.stamp = now;
    header.frame_id = s_.global_frame;
    nav_msgs::Path path;
    path.header = header;
    const ros::Duration dt(core_->timeStep());
    for (std::size_t k = 0; k < c.path.size(); ++k) {
      geometry_msgs::PoseStamped ps;
      ps.header.frame_id = header.frame_id;
      ps.header.stamp = now + dt * static_cast<double>(k);  // when the robot means to be there
      ps.pose.position.x = c.path[k].x;
      ps.pose.position.y = c.path[k].y;
      ps.pose.orientation = gr::quaternionMsg(c.path[k].yaw);
      path.poses.push_back(ps);
    }
    path_.publish(path);
    if (markers_.getNumSubscribers() > 0)
      markers_.publish(markersOf(c.obstacles, c.static_points, header));
    if (!c.has_costmap) return;
    nav_msgs::OccupancyGrid g = gr::gridMsg(c.costmap, now);
    g.header = header;
    costmap_.publish(g);
  }

  // A DELETEALL (the last cycle's discs go, also of obstacles gone from view), then a
  // cylinder per obstacle and an arrow of its velocity over one second.
  // The scan's static points are one POINTS marker (ns static_points).
  visualization_msgs::MarkerArray markersOf(const std::vector<gr::DiscMarker>& obstacles,
                                            const std::vector<gr::Point2>& static_points,
                                            const std_msgs::Header& header) {
    visualization_msgs::MarkerArray a;
    visualization_msgs::Marker clear;
    clear.header = header;
    clear.action = visualization_msgs::Marker::DELETEALL;
    a.markers.push_back(clear);
    if (!static_points.empty()) {
      visualization_msgs::Marker pts;
      pts.header = header;
      pts.ns = "static_points";
      pts.type = visualization_msgs::Marker::POINTS;
      pts.action = visualization_msgs::Marker::ADD;
      pts.pose.orientation.w = 1.0;
      pts.scale.x = pts.scale.y = 0.05;
      pts.color.r = pts.color.g = pts.color.b = 0.2f;
      pts.color.a = 1.0f;
      for (const gr::Point2& p : static_points) {
        geometry_msgs::Point q;
        q.x = p.x;
        q.y = p.y;
        pts.points.push_back(q);
      }
      a.markers.push_back(pts);
    }
    for (const gr::DiscMarker& o : obstacles) {
      visualization_msgs::Marker m;
      m.header = header;
      m.ns = "obstacles";
      m.id = static_cast<std::int32_t>(o.id);  // 32-bit; larger ids wrap (display only)
      m.type = visualization_msgs::Marker::CYLINDER;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.position.x = o.position.x;
      m.pose.position.y = o.position.y;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = 2.0 * o.radius;
      m.scale.z = 0.1;
      m.color.r = 0.85f;
      m.color.g = 0.3f;
      m.color.b = 0.2f;
      m.color.a = 0.8f;
      a.markers.push_back(m);
      visualization_msgs::Marker v = m;
      v.ns = "velocities";
      v.type = visualization_msgs::Marker::ARROW;
      v.pose = geometry_msgs::Pose();
      v.pose.orientation.w = 1.0;
      geometry_msgs::Point from, to;
      from.x = o.position.x;
      from.y = o.position.y;
      to.x = o.position.x + o.velocity.x;
      to.y = o.position.y + o.velocity.y;
      v.points = {from, to};
      v.scale.x = 0.05;  // shaft diameter
      v.scale.y = 0.1;   // head diameter
      v.scale.z = 0.0;
      a.markers.push_back(v);
    }
    return a;
  }

  void logStatus(const gr::NodeCore::Cycle& c) {
    const bool changed =
        c.status != last_status_ || (c.why != last_why_ && c.status != Status::kStale);
    last_status_ = c.status;
    last_why_ = c.why;
    switch (c.status) {
      case Status::kStale:
        // While it lasts, every 5 s: a robot stopped by a silent sensor says so.
        ROS_WARN_THROTTLE(5.0, "gaplan_node: stopped: %s", c.why.c_str());
        break;
      case Status::kRefused:
        ROS_ERROR("gaplan_node: goal aborted: %s", c.why.c_str());
        break;
      case Status::kWaiting:
        if (changed) ROS_INFO("gaplan_node: waiting: %s", c.why.c_str());
        break;
      default:
        break;
    }
  }

  static constexpr double kTfWait = 0.2;  // s a goal's transform is waited for
  // s a scan's transform at its stamp is waited for (a base's tf at 50 Hz is 0.02 s apart)
  static constexpr double kScanTfWait = 0.1;

  std::unique_ptr<gr::NodeCore> core_;
  const gr::NodeSettings& s_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction> server_;
  std::uint64_t goal_id_ = 0;  // the loop's: the id of the goal given to core_
  gr::Pose2 robot_;            // the loop's: the last pose from tf
  ros::Time robot_stamp_;
  std::mutex map_mutex_;
  nav_msgs::OccupancyGrid::ConstPtr pending_map_;
  Status last_status_ = Status::kIdle;
  std::string last_why_;
  ros::Publisher cmd_, path_, markers_, costmap_, action_goal_;
  ros::Subscriber odom_sub_, goal_sub_, map_sub_, obstacles_sub_, scan_sub_;
};

// "" or one line naming a topic of this node that the master knows with another type.
std::string checkTopicTypes(const ros::NodeHandle& nh) {
  const TopicUse uses[] = {
      {"odom", ros::message_traits::datatype<nav_msgs::Odometry>()},
      {"move_base_simple/goal", ros::message_traits::datatype<geometry_msgs::PoseStamped>()},
      {"map", ros::message_traits::datatype<nav_msgs::OccupancyGrid>()},
      {"obstacles", ros::message_traits::datatype<sensor_msgs::PointCloud2>()},
      {"scan", ros::message_traits::datatype<sensor_msgs::LaserScan>()},
      {"cmd_vel", ros::message_traits::datatype<geometry_msgs::Twist>()},
      {"plan", ros::message_traits::datatype<nav_msgs::Path>()},
      {"obstacle_markers", ros::message_traits::datatype<visualization_msgs::MarkerArray>()},
      {"local_costmap", ros::message_traits::datatype<nav_msgs::OccupancyGrid>()},
  };
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return {};  // no master answer: roscpp will say so
  std::map<std::string, std::string> known;
  for (const auto& t : topics) known[t.name] = t.datatype;
  for (const TopicUse& u : uses) {
    const std::string name = nh.resolveName(u.name);
    const auto it = known.find(name);
    if (it != known.end() && it->second != u.type && it->second != "*")
      return name + ": published as " + it->second + "; gaplan_node uses " + u.type;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "gaplan_node");
  ros::NodeHandle nh, pnh("~");
  const std::string ns = pnh.getNamespace() + "/";
  std::string error;
  std::unique_ptr<gr::NodeCore> core = gr::NodeCore::create(gr::privateParams(pnh), ns, error);
  if (core) error = checkTopicTypes(nh);
  if (!error.empty()) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 2;
  }
  GaplanNode node(nh, std::move(core));
  ros::AsyncSpinner spinner(1);  // the callbacks' thread; the loop below never blocks it
  spinner.start();
  node.run();
  spinner.stop();
  return 0;
}
