#pragma once
// The robot a Python caller keeps between cycles (gaplan.Robot), its static map
// (gaplan.StaticMap) and what its laser sees (gaplan.LaserPerception): the library's own
// structs (RobotSpec, StaticMap, LaserPerception) behind checks that turn every bad
// argument into one ValueError. Planner.plan (gaplan_py.cpp) reads them.

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/laser_perception.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/robot.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {

namespace py = pybind11;

// The robot: what it is (spec: model, radius, max_speed, sensor_range, goal_tolerance,
// limits; start and goal unused) and where it is now (pose, and the velocity it drove
// over the last cycle). Valid at every moment: each setter checks before it changes.
struct PyRobot {
  RobotSpec spec;
  RobotPose pose;
  VelocityCommand velocity;

  // The robot's part of a problem (validateRobot's fields); goal_tolerance < 0 stays 0.
  PlanningProblem problem() const;
  // "" or the first bad field, in the words of the constructor's arguments.
  std::string validate() const;
  // The velocity as Python gives and gets it: (v, w) for a unicycle, (vx, vy) for a
  // holonomic robot.
  void setVelocity(Vec2 pair);
  Vec2 velocityPair() const;
};

// An immutable static map: shared, so that a planner's pointer (its static field is
// matched by the map's address) never outlives it and no other map takes its address.
struct PyStaticMap {
  std::shared_ptr<const StaticMap> map;
};

// A laser's scans in the robot's frame, turned by the library's perception into tracked
// moving discs and static points, with the history tracking needs.
class PyLaserPerception {
 public:
  PyLaserPerception(const PyRobot& robot, double time_step, int beams, double angle_min,
                    double angle_increment, double range_max, double range_min, double range_noise);
  // One scan taken at `time` from the robot's pose now.
  void update(const py::object& ranges, const PyRobot& robot, double time,
              const PyStaticMap* statics);
  void reset();

  std::optional<double> time() const { return time_; }
  const LaserPerception& perception() const { return perception_; }
  int beams() const { return beams_; }

 private:
  int beams_ = 0;
  double angle_min_ = 0.0, increment_ = 0.0;  // as given (the increment may be negative)
  double range_min_ = 0.0, range_max_ = 0.0;
  LaserPerceptionParams params_;
  LaserPerception perception_;
  LaserScan scan_;  // in beam order of ascending angle
  std::optional<double> time_;
};

void bindRobot(py::module_& m);

}  // namespace gaplan
