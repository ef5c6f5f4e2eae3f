// The bridge's wire types as ROS 1 messages, for the targets built with ROS's message
// headers (the nodes and the rosbag writer); the bridge itself has no ROS in it. One
// conversion a message, so the nodes and the bag publish the same fields.
#pragma once

#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include <cmath>
#include <string>

#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

// A rotation by yaw about z.
inline geometry_msgs::Quaternion quaternionMsg(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

inline geometry_msgs::Twist twistMsg(const BodyTwist& b) {
  geometry_msgs::Twist t;
  t.linear.x = b.vx;
  t.linear.y = b.vy;
  t.angular.z = b.w;
  return t;
}

// The transform parent -> child that places the child at `p` in the parent.
inline geometry_msgs::TransformStamped transformMsg(const Pose2& p, const std::string& parent,
                                                    const std::string& child,
                                                    const ros::Time& stamp) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = p.x;
  m.transform.translation.y = p.y;
  m.transform.rotation = quaternionMsg(p.yaw);
  return m;
}

inline nav_msgs::Odometry odomMsg(const Pose2& pose, const BodyTwist& twist,
                                  const std::string& frame, const std::string& child,
                                  const ros::Time& stamp) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.child_frame_id = child;
  m.pose.pose.position.x = pose.x;
  m.pose.pose.position.y = pose.y;
  m.pose.pose.orientation = quaternionMsg(pose.yaw);
  m.twist.twist = twistMsg(twist);
  return m;
}

// Stamped `stamp`, not the scan's own: the bag stamps each step's messages alike.
inline sensor_msgs::LaserScan scanMsg(const ScanMessage& s, const ros::Time& stamp) {
  sensor_msgs::LaserScan m;
  m.header.stamp = stamp;
  m.header.frame_id = s.frame_id;
  m.angle_min = static_cast<float>(s.angle_min);
  m.angle_max = static_cast<float>(s.angle_max);
  m.angle_increment = static_cast<float>(s.angle_increment);
  m.time_increment = static_cast<float>(s.time_increment);
  m.scan_time = static_cast<float>(s.scan_time);
  m.range_min = static_cast<float>(s.range_min);
  m.range_max = static_cast<float>(s.range_max);
  m.ranges = s.ranges;
  return m;
}

// The map as loaded at `stamp`.
inline nav_msgs::OccupancyGrid gridMsg(const GridMessage& g, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid m;
  m.header.stamp = stamp;
  m.header.frame_id = g.frame_id;
  m.info.map_load_time = stamp;
  m.info.resolution = static_cast<float>(g.resolution);
  m.info.width = g.width;
  m.info.height = g.height;
  m.info.origin.position.x = g.origin.x;
  m.info.origin.position.y = g.origin.y;
  m.info.origin.orientation.x = g.orientation.x;
  m.info.origin.orientation.y = g.orientation.y;
  m.info.origin.orientation.z = g.orientation.z;
  m.info.origin.orientation.w = g.orientation.w;
  m.data = g.data;
  return m;
}

}  // namespace gaplan::ros_bridge
