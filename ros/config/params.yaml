# gaplan_node's parameters (docs/ros.md, "Parameters"), each at its default, with its unit
# and range. Loaded into the node's private namespace by launch/gaplan.launch. A line
# left commented out has no number for its default ("none", "half a step"): uncomment
# it to set one. Any bad value stops the node with one error line naming it (exit 2).
# A test (RosParamsFile) keeps this file listing every parameter at its default.

controller_frequency: 10.0   # Hz, (0, 1000]: the loop's rate on ROS time; one plan and one cmd_vel a cycle
input_timeout: 0.5           # s, (0, 1e6]: an input older than this (tf pose, odom, obstacles) stops the robot
cycle_budget: 0.5            # share of a cycle, (0, 1]: how long the planner may take before its best plan so far

# tf frames (REP 105): plans in global_frame; pose = global -> odom (any age) then odom -> base.
global_frame: map            # set to odom without localization
odom_frame: odom
base_frame: base_link        # cmd_vel is in this frame; odometry's child_frame_id must be it

robot:                       # named as in a scenario file's "robot" (docs/scenario-format.md)
  model: holonomic           # holonomic: cmd_vel (vx, vy); unicycle (differential drive): (v, w)
  max_speed: 1.0             # m/s, (0, 1e6]
  # max_angular_speed: 1.0   # rad/s, (0, 1e9], unicycle only; default none (no limit)
  # max_accel: 1.0           # m/s^2, (0, 1e9]; default none (no limit)
  # max_angular_accel: 2.0   # rad/s^2, (0, 1e9], unicycle only; default none (no limit)
  radius: 0.0                # m, [0, 1e9]: the robot's disc; pad it by speed x control latency
  sensor_range: 15.0         # m, (0, 1e9], sensor_range x controller_frequency / max_speed <= 500
  # goal_tolerance: 0.05     # m, [0, 1e9]: SUCCEEDED within this distance; default half a step

scan:                        # the laser (topic scan), when one is used
  range_noise: 0.01          # m, [0, 1e9]: sigma of its range noise; clusters and tracks allow for it

map:
  occupied_threshold: 65     # [0, 100]: OccupancyGrid cells at or above are occupied (unknown always)

planner:
  name: ga                   # any of `gaplan planners` but oracle
  seed: 1                    # [0, 2^63 - 1]; above 2^31 as a string of digits
  # params:                  # the planner's own, e.g. the GA's (docs/api.md): checked by its table
  #   population: 40
