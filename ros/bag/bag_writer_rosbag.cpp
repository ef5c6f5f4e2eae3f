// BagWriter with rosbag (librosbag-storage).

#include <fcntl.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <sys/stat.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "gaplan_ros/bag_writer.hpp"
#include "gaplan_ros/ros_msgs.hpp"

namespace gaplan::ros_bridge {
namespace {

const char* const kFrame = "map";
const char* const kOdomFrame = "odom";
const char* const kBaseFrame = "base_link";

// A given connection header is the whole header: the type's fields go in too.
template <class M>
boost::shared_ptr<ros::M_string> latchedHeader() {
  const auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::datatype<M>();
  (*header)["md5sum"] = ros::message_traits::md5sum<M>();
  (*header)["message_definition"] = ros::message_traits::definition<M>();
  (*header)["latching"] = "1";
  return header;
}

nav_msgs::OccupancyGrid toMessage(const GridMessage& g, const ros::Time& t) {
  nav_msgs::OccupancyGrid m = gridMsg(g, t);
  if (g.frame_id.empty()) m.header.frame_id = kFrame;
  return m;
}

geometry_msgs::PoseStamped poseAt(const Pose2& p, const ros::Time& t) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = t;
  m.header.frame_id = kFrame;
  m.pose.position.x = p.x;
  m.pose.position.y = p.y;
  m.pose.orientation = quaternionMsg(p.yaw);
  return m;
}

}  // namespace

struct BagWriter::Impl {
  std::string path, tmp;
  rosbag::Bag bag;
  bool open = false;
};

bool BagWriter::available() { return true; }

BagWriter::BagWriter(const std::string& path) : impl_(std::make_unique<Impl>()) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error("must be a regular file or a new path (a bag is written with seeks)");
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  // A unique name beside the target, made with O_EXCL (mkstemp), renamed over it on commit.
  std::string tmpl = dir + "." + base + ".tmp.XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    throw std::runtime_error(std::string("cannot create a file beside it: ") +
                             std::strerror(errno));
  // mkstemp makes it 0600; the bag gets the mode a new file would (0666 less the umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  impl_->path = path;
  impl_->tmp = tmpl;
  try {
    impl_->bag.open(impl_->tmp, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    ::unlink(impl_->tmp.c_str());
    throw std::runtime_error(e.what());
  }
  impl_->open = true;
}

BagWriter::~BagWriter() {
  if (!impl_->open) return;
  try {
    impl_->bag.close();
  } catch (...) {  // a destructor reports nothing: the file goes anyway
  }
  ::unlink(impl_->tmp.c_str());
}

void BagWriter::writeStaticMap(double stamp, const GridMessage& map) {
  const ros::Time t(stamp);
  // Latched, as map_server publishes it: `rosbag play` latches it again.
  impl_->bag.write("/map", t, toMessage(map, t), latchedHeader<nav_msgs::OccupancyGrid>());
}

void BagWriter::writeStaticFrames(double stamp) {
  const ros::Time t(stamp);
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transformMsg(Pose2{}, kFrame, kOdomFrame, t));
  impl_->bag.write("/tf_static", t, tf, latchedHeader<tf2_msgs::TFMessage>());
}

void BagWriter::writeStep(const Step& st) {
  const ros::Time t(st.stamp);
  rosbag::Bag& bag = impl_->bag;
  bag.write("/gaplan/robot", t, poseAt(st.robot, t));
  nav_msgs::Path path;
  path.header.stamp = t;
  path.header.frame_id = kFrame;
  for (const Pose2& p : st.plan) path.poses.push_back(poseAt(p, t));
  bag.write("/gaplan/plan", t, path);
  visualization_msgs::MarkerArray markers;
  // DELETEALL first: a viewer drops the last step's discs, also of obstacles gone from view.
  visualization_msgs::Marker clear;
  clear.header = path.header;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  for (const DiscMarker& o : st.obstacles) {
    visualization_msgs::Marker m;
    m.header = path.header;
    m.ns = "obstacles";
    m.id =
        static_cast<std::int32_t>(o.id);  // a marker id is 32-bit; ids beyond wrap (display only)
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
    m.lifetime = ros::Duration(st.marker_lifetime);
    markers.markers.push_back(m);
  }
  bag.write("/gaplan/obstacles", t, markers);
  if (st.costmap) bag.write("/gaplan/costmap", t, toMessage(*st.costmap, t));
  // The robot as a base and its driver would show it: the command it is given, its
  // odometry (map and odom coincide) and the transform odom -> base_link.
  bag.write("/cmd_vel", t, twistMsg(st.command));
  bag.write("/odom", t, odomMsg(st.robot, st.velocity, kOdomFrame, kBaseFrame, t));
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transformMsg(st.robot, kOdomFrame, kBaseFrame, t));
  bag.write("/tf", t, tf);
  if (st.scan) bag.write("/scan", t, scanMsg(*st.scan, t));
}

const std::string& BagWriter::tempPath() const { return impl_->tmp; }

void BagWriter::commit() {
  impl_->bag.close();
  impl_->open = false;
  if (std::rename(impl_->tmp.c_str(), impl_->path.c_str()) != 0) {
    const int err = errno;
    ::unlink(impl_->tmp.c_str());
    throw std::runtime_error(std::string("cannot rename the bag into place: ") +
                             std::strerror(err));
  }
}

}  // namespace gaplan::ros_bridge
