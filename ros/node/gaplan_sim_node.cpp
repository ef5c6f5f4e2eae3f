// gaplan_sim_node: a scenario file played into ROS (docs/ros.md), for any navigation stack
// to drive: /clock (simulated time, at ~rate times the wall's pace), tf (map -> odom,
// static, offset by ~map_to_odom; odom -> base_link each tick), odom (nav_msgs/Odometry),
// scan (sensor_msgs/LaserScan, one each time_step) and map (nav_msgs/OccupancyGrid,
// latched) out; cmd_vel (geometry_msgs/Twist) in. Everything it decides is SimCore's:
// the robot's motion within its limits, the obstacles, the laser, the contacts. When the
// episode ends it writes ~result (gaplan run --json's object), publishes its last state
// ~hold s more and exits 0.

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "gaplan_ros/messages.hpp"
#include "gaplan_ros/ros_msgs.hpp"
#include "gaplan_ros/sim_core.hpp"
#include "ros_params.hpp"

namespace gr = gaplan::ros_bridge;

namespace {

// The result beside its target, then renamed: a reader never sees half of it.
std::string writeResult(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << text << "\n";
    if (!f.flush()) return "cannot write " + tmp;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return ec ? "cannot rename " + tmp + " to " + path + ": " + ec.message() : "";
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "gaplan_sim_node");
  ros::NodeHandle nh, pnh("~");
  std::string error;
  std::unique_ptr<gr::SimCore> core =
      gr::SimCore::create(gr::privateParams(pnh), pnh.getNamespace() + "/", error);
  if (!core) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 2;
  }
  const gr::SimSettings& s = core->settings();
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::Publisher odom = nh.advertise<nav_msgs::Odometry>("odom", 10);
  ros::Publisher scan = nh.advertise<sensor_msgs::LaserScan>("scan", 5);
  ros::Publisher map = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  tf2_ros::TransformBroadcaster tf;
  tf2_ros::StaticTransformBroadcaster tf_static;
  ros::Subscriber cmd = nh.subscribe<geometry_msgs::Twist>(
      "cmd_vel", 10, [&core](const geometry_msgs::Twist::ConstPtr& m) {
        core->setCommand({m->linear.x, m->linear.y, m->angular.z});
      });
  const ros::Time start(core->now());
  tf_static.sendTransform(gr::transformMsg(core->mapToOdom(), s.global_frame, s.odom_frame, start));
  if (const auto g = core->map()) map.publish(gr::gridMsg(*g, start));
  ROS_INFO("gaplan_sim_node: %s, %s robot, ticks of %.1f ms, laser %d beams to %g m, %gx real time",
           core->scenario().name.c_str(),
           core->scenario().robot.model == gaplan::RobotModel::kUnicycle ? "unicycle" : "holonomic",
           core->tick() * 1e3, core->laser().beams, core->laser().max_range, s.rate);
  ros::AsyncSpinner spinner(1);  // cmd_vel's thread
  spinner.start();
  // Paced by the wall clock (this node makes the simulated one): tick n at n tick / rate.
  const auto wall0 = std::chrono::steady_clock::now();
  const std::chrono::duration<double> wall_tick(core->tick() / s.rate);
  bool written = false;
  for (long long n = 0; ros::ok() && !core->holdOver(); ++n) {
    if (n > 0) core->advance();
    const ros::Time now(core->now());
    // The state of `now` goes out before the clock reaches it, so a node woken by the
    // clock finds it.
    const gr::OdomMessage o = core->odom();
    tf.sendTransform(gr::transformMsg(o.pose, s.odom_frame, s.base_frame, now));
    odom.publish(gr::odomMsg(o.pose, o.twist, o.frame_id, o.child_frame_id, ros::Time(o.stamp)));
    if (core->scanDue()) {
      const gr::ScanMessage m = core->scan();
      scan.publish(gr::scanMsg(m, ros::Time(m.stamp)));
    }
    rosgraph_msgs::Clock c;
    c.clock = now;
    clock.publish(c);
    if (core->finished() && !written) {
      written = true;
      const std::string json = core->resultJson();
      ROS_INFO("gaplan_sim_node: episode over: %s", json.c_str());
      if (!s.result.empty())
        if (auto e = writeResult(s.result, json); !e.empty()) {
          std::fprintf(stderr, "error: %sresult: %s\n", pnh.getNamespace().c_str(), e.c_str());
          return 1;
        }
    }
    std::this_thread::sleep_until(
        wall0 +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(wall_tick * (n + 1)));
  }
  spinner.stop();
  return 0;
}
