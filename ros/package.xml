<?xml version="1.0"?>
<!-- gaplan_ros: gaplan_node, a local planner for ROS 1 (docs/ros.md). Built with plain
     CMake as part of gaplan (no catkin workspace); `make install` puts this file, the
     launch file and the parameters under PREFIX/share/gaplan_ros, where rospack and
     roslaunch find them once ROS_PACKAGE_PATH names PREFIX/share. -->
<package format="3">
  <name>gaplan_ros</name>
  <version>0.1.0</version>
  <description>gaplan's planners (a genetic algorithm among moving obstacles, and its
    baselines) as a ROS 1 local planner: goals through the move_base action, the robot's
    pose from tf, cmd_vel for a differential drive or a holonomic base.</description>
  <maintainer email="maintainers@users.noreply.gaplan.example">gaplan maintainers</maintainer>
  <!-- gaplan declares no licence yet; this says so rather than guessing one. -->
  <license>unspecified</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>rosbag_storage</depend>
  <exec_depend>roslaunch</exec_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
