<!-- gaplan_node as a local planner (docs/ros.md):
       roslaunch gaplan_ros gaplan.launch
       roslaunch gaplan_ros gaplan.launch params:=my_robot.yaml cmd_vel:=/base/cmd_vel
     The parameters are config/params.yaml's (every one at its default, with its unit)
     unless `params` names another file; any one may then be set after it with
     <param> or on the command line as _name:=value. -->
<launch>
  <arg name="params" default="$(find gaplan_ros)/config/params.yaml"/>
  <arg name="cmd_vel" default="cmd_vel"/>
  <arg name="odom" default="odom"/>
  <arg name="map" default="map"/>
  <arg name="obstacles" default="obstacles"/>
  <arg name="scan" default="scan"/>
  <!-- required: a node that stops (a bad parameter exits 2) ends the launch, with its one error line. -->
  <node pkg="gaplan_ros" type="gaplan_node" name="gaplan_node" output="screen" required="true">
    <rosparam command="load" file="$(arg params)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="map" to="$(arg map)"/>
    <remap from="obstacles" to="$(arg obstacles)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
