<!-- A scenario file played by gaplan_sim_node, driven by gaplan_node with only its laser
     (docs/ros.md, "gaplan_sim_node"), under simulated time:
       gaplan gen (suite rooms, row 12, robot unicycle, sensing laser, out rooms.json)
       roslaunch gaplan_ros sim.launch scenario:=$PWD/rooms.json result:=$PWD/result.json
     then send the scenario's goal (in map) on move_base_simple/goal or the move_base action
     (RViz's 2D Nav Goal). gaplan_node's robot parameters must be the scenario's: `params`
     names a file with them (config/params.yaml's defaults otherwise); the simulator
     prints the episode's result and ends the launch 2 s after it. -->
<launch>
  <arg name="scenario"/>
  <arg name="result" default=""/>
  <arg name="params" default="$(find gaplan_ros)/config/params.yaml"/>
  <arg name="rate" default="1.0"/>
  <arg name="map_to_odom_x" default="0.0"/>
  <arg name="map_to_odom_y" default="0.0"/>
  <arg name="map_to_odom_yaw" default="0.0"/>
  <param name="use_sim_time" value="true"/>
  <node pkg="gaplan_ros" type="gaplan_sim_node" name="gaplan_sim_node" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="result" value="$(arg result)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="map_to_odom/x" value="$(arg map_to_odom_x)"/>
    <param name="map_to_odom/y" value="$(arg map_to_odom_y)"/>
    <param name="map_to_odom/yaw" value="$(arg map_to_odom_yaw)"/>
  </node>
  <node pkg="gaplan_ros" type="gaplan_node" name="gaplan_node" output="screen" required="true">
    <rosparam command="load" file="$(arg params)"/>
  </node>
</launch>
