"""A kinematic robot base for the ROS tests: it integrates cmd_vel as a unicycle (v =
linear.x, w = angular.z) or a holonomic base (linear.x, linear.y in its own frame),
publishes nav_msgs/Odometry (frame odom, child base_link, its twist) and the tf
odom -> base_link, and drops a command older than its watchdog (0.5 s), as bases do.
A static map -> odom is published once (latched on /tf_static). Wall time, as a robot."""
import math
import threading

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import Odometry


def yaw_quaternion(yaw):
    return 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)


def transform(parent, child, x, y, yaw, stamp):
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y = x, y
    q = t.transform.rotation
    q.x, q.y, q.z, q.w = yaw_quaternion(yaw)
    return t


class FakeBase:
    def __init__(self, model, x=0.0, y=0.0, yaw=0.0, map_to_odom=(0.0, 0.0, 0.0), watchdog=0.5):
        self.model = model
        self.x, self.y, self.yaw = x, y, yaw
        self.map_to_odom = map_to_odom
        self.watchdog = watchdog
        self.lock = threading.Lock()
        self.cmd = (0.0, 0.0, 0.0)
        self.cmd_time = -math.inf
        self.cmds = []  # (rospy time of arrival, Twist)
        self.publishing = True
        self.last_stamp = None  # the stamp of the last odometry and tf sent
        self.odom_pub = rospy.Publisher("/odom", Odometry, queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        mx, my, myaw = map_to_odom
        self.static_tf.sendTransform(transform("map", "odom", mx, my, myaw, rospy.Time.now()))
        self.cmd_sub = rospy.Subscriber("/cmd_vel", Twist, self.on_cmd)

    def on_cmd(self, m):
        now = rospy.get_time()
        with self.lock:
            self.cmds.append((now, m))
            self.cmd = (m.linear.x, m.linear.y, m.angular.z)
            self.cmd_time = now

    def velocity(self, now):
        """The command in force: the last one, unless the watchdog dropped it."""
        with self.lock:
            return self.cmd if now - self.cmd_time <= self.watchdog else (0.0, 0.0, 0.0)

    def step(self, h, now, stamp=None):
        vx, vy, w = self.velocity(now)
        if self.model == "unicycle":
            vy = 0.0  # a differential drive cannot move sideways
            if abs(w) < 1e-9:
                self.x += vx * math.cos(self.yaw) * h
                self.y += vx * math.sin(self.yaw) * h
            else:  # the exact arc
                self.x += vx / w * (math.sin(self.yaw + w * h) - math.sin(self.yaw))
                self.y -= vx / w * (math.cos(self.yaw + w * h) - math.cos(self.yaw))
            self.yaw += w * h
        else:
            c, s = math.cos(self.yaw), math.sin(self.yaw)
            self.x += (c * vx - s * vy) * h
            self.y += (s * vx + c * vy) * h
        if self.publishing:
            self.publish((vx, vy, w), stamp)

    def publish(self, v, stamp=None):
        stamp = stamp or rospy.Time.now()
        m = Odometry()
        m.header.stamp = stamp
        m.header.frame_id, m.child_frame_id = "odom", "base_link"
        m.pose.pose.position.x, m.pose.pose.position.y = self.x, self.y
        q = m.pose.pose.orientation
        q.x, q.y, q.z, q.w = yaw_quaternion(self.yaw)
        m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.angular.z = v
        self.tf.sendTransform(transform("odom", "base_link", self.x, self.y, self.yaw, stamp))
        self.odom_pub.publish(m)
        self.last_stamp = stamp.to_sec()

    def in_map(self):
        """The robot's pose in map (through the static map -> odom)."""
        mx, my, myaw = self.map_to_odom
        c, s = math.cos(myaw), math.sin(myaw)
        return mx + c * self.x - s * self.y, my + s * self.x + c * self.y, self.yaw + myaw

    def run(self, seconds, until=None, dt=0.02):
        """Steps at 1 / dt Hz of wall time for `seconds`, or until `until()` holds."""
        start = rospy.get_time()
        last = start
        while not rospy.is_shutdown():
            rospy.sleep(max(0.0, last + dt - rospy.get_time()))
            now = rospy.get_time()
            self.step(now - last, now)
            last = now
            if until is not None and until():
                return True
            if now - start >= seconds:
                return until is None
        return False
