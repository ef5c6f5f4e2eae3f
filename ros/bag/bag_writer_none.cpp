// BagWriter in a build without rosbag: there is nothing to write with, so the
// constructor refuses and `gaplan run --bag` reports it (exit 2).

#include <stdexcept>

#include "gaplan_ros/bag_writer.hpp"

namespace gaplan::ros_bridge {

struct BagWriter::Impl {};

bool BagWriter::available() { return false; }

BagWriter::BagWriter(const std::string&) {
  throw std::runtime_error(
      "this gaplan was built without ROS bag support (install librosbag-dev with scripts/setup.sh, "
      "then "
      "rebuild)");
}

BagWriter::~BagWriter() = default;
void BagWriter::writeStaticMap(double, const GridMessage&) {}
void BagWriter::writeStaticFrames(double) {}
void BagWriter::writeStep(const Step&) {}
void BagWriter::commit() {}
const std::string& BagWriter::tempPath() const {
  throw std::logic_error("BagWriter: never constructed without rosbag");
}

}  // namespace gaplan::ros_bridge
