// gaplan.Robot, gaplan.StaticMap and gaplan.LaserPerception (robot_py.hpp).

#include "robot_py.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "gaplan/io/map_io.hpp"
#include "gaplan/planning/problem_check.hpp"
#include "gaplan/sim/simulator.hpp"
#include "py_args.hpp"

namespace gaplan {
namespace {

using namespace py_args;
using L = ProblemLimits;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Beams that close the circle within this relative error are a full circle (a lidar's
// increment is rounded to a float in its message).
constexpr double kCircleSlack = 1e-6;

// validateRobot's field names in the words of gaplan.Robot's arguments.
std::string inRobotNames(std::string e) {
  for (auto [field, arg] : {std::pair{"robot_radius:", "radius:"},
                            {"robot:", "position:"},
                            {"goal.tolerance:", "goal_tolerance:"},
                            {"limits.", ""}})
    if (e.rfind(field, 0) == 0) return arg + e.substr(std::string_view(field).size());
  return e;
}

RobotModel modelFrom(const std::string& name) {
  if (name == "holonomic") return RobotModel::kHolonomic;
  if (name == "unicycle") return RobotModel::kUnicycle;
  throw py::value_error(
      fmt::format("model: must be \"holonomic\" or \"unicycle\" (got \"{}\")", name));
}

const char* modelName(RobotModel m) {
  return m == RobotModel::kUnicycle ? "unicycle" : "holonomic";
}

// "" when lo < v <= hi, else the message.
std::string checkOpen(const char* field, double v, double lo, double hi) {
  if (std::isfinite(v) && v > lo && v <= hi) return {};
  return fmt::format("{}: must be finite, > {} and <= {} (got {})", field, lo, hi, v);
}

void raiseIf(const std::string& e) {
  if (!e.empty()) throw py::value_error(e);
}

// A copy of `r` changed by `change`, kept only when it is still valid.
template <class F>
void changeRobot(PyRobot& r, F&& change) {
  PyRobot next = r;
  change(next);
  raiseIf(next.validate());
  r = std::move(next);
}

// ---- StaticMap ----

PyStaticMap mapFromCells(const py::object& cells, double resolution, const py::object& origin) {
  raiseIf(checkOpen("resolution", resolution, 0.0, L::kMaxCoordinate));
  const Vec2 o = point(origin, "origin");
  if (!isFinite(o) || std::abs(o.x) > L::kMaxCoordinate || std::abs(o.y) > L::kMaxCoordinate)
    throw py::value_error(fmt::format("origin: |x| and |y| must be finite and <= {} (got [{}, {}])",
                                      L::kMaxCoordinate, o.x, o.y));
  // Rows as given, [y][x]: a list of rows or a 2-D array.
  std::vector<double> v;
  std::int64_t h = 0, w = 0;
  if (isSequence(cells)) {
    h = static_cast<std::int64_t>(py::len(cells));
    std::int64_t y = 0;
    for (const auto& row : cells) {
      if (py::isinstance<py::str>(row) || !py::isinstance<py::sequence>(row))
        throw py::value_error("occupied: must be 2-D (rows of cells, [y][x])");
      const auto n = static_cast<std::int64_t>(py::len(row));
      if (y == 0) w = n;
      if (n != w) throw py::value_error("occupied: every row must have as many cells");
      if (h * w > MapLimits::kMaxCells) break;  // refused below, before reading it all
      std::int64_t x = 0;
      for (const auto& c : row) v.push_back(numberAt(c, fmt::format("occupied[{}][{}]", y, x++)));
      ++y;
    }
  } else {
    if (!haveNumpy()) throw py::type_error("occupied: must be a 2-D array or a list of rows");
    // The shape first: a view of a huge map is refused before it is converted.
    const auto any = py::array::ensure(cells);
    if (!any) throw py::type_error("occupied: must be a 2-D array of numbers");
    if (any.ndim() != 2) throw py::value_error("occupied: must be 2-D ([y, x])");
    h = any.shape(0);
    w = any.shape(1);
    if (h * w <= MapLimits::kMaxCells) {
      auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(any);
      if (!a) throw py::type_error("occupied: must be a 2-D array of numbers");
      v.assign(a.data(), a.data() + a.size());
    }
  }
  if (h < 1 || w < 1) throw py::value_error("occupied: must have at least one cell");
  if (h * w > MapLimits::kMaxCells)
    throw py::value_error(
        fmt::format("occupied: {} x {} cells, more than the limit {}", w, h, MapLimits::kMaxCells));
  const double far = std::max(std::abs(o.x + static_cast<double>(w) * resolution),
                              std::abs(o.y + static_cast<double>(h) * resolution));
  if (!(far <= L::kMaxCoordinate))
    throw py::value_error(
        fmt::format("resolution: the map's far corner lies beyond {} (origin + cells x resolution)",
                    L::kMaxCoordinate));
  auto m = std::make_shared<StaticMap>();
  OccupancyGrid& g = m->grid;
  g.origin = o;
  g.resolution = resolution;
  g.width = static_cast<int>(w);
  g.height = static_cast<int>(h);
  g.occupied.resize(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw py::value_error(fmt::format("occupied[{}][{}]: must be finite (got {})",
                                        i / static_cast<std::size_t>(w),
                                        i % static_cast<std::size_t>(w), v[i]));
    g.occupied[i] = v[i] != 0.0 ? 1 : 0;  // ROS's -1 (unknown) is occupied, as files read it
  }
  return PyStaticMap{std::move(m)};
}

PyStaticMap mapFromYaml(const py::object& path) {
  const py::object fs = py::module_::import("os").attr("fspath")(path);
  const std::string p =
      py::isinstance<py::bytes>(fs) ? fs.cast<std::string>() : py::str(fs).cast<std::string>();
  if (p.find('\0') != std::string::npos)
    throw py::value_error("map: the path contains a NUL character");
  LoadedMap loaded;
  {
    py::gil_scoped_release release;  // a large image takes a while to decode
    loaded = loadRosMap(p);
  }
  if (!loaded.grid) throw py::value_error(loaded.error);
  auto m = std::make_shared<StaticMap>();
  m->grid = std::move(*loaded.grid);
  return PyStaticMap{std::move(m)};
}

const OccupancyGrid& gridOf(const PyStaticMap& m) { return m.map->grid; }

// The cell holding p, or nothing outside the grid.
std::optional<std::pair<int, int>> cellOf(const OccupancyGrid& g, Vec2 p) {
  const double x = std::floor((p.x - g.origin.x) / g.resolution);
  const double y = std::floor((p.y - g.origin.y) / g.resolution);
  if (!(x >= 0 && y >= 0 && x < g.width && y < g.height)) return std::nullopt;
  return std::pair{static_cast<int>(x), static_cast<int>(y)};
}

Vec2 finitePoint(const py::object& o, const char* what) {
  const Vec2 p = point(o, what);
  if (!isFinite(p) || std::abs(p.x) > L::kMaxCoordinate || std::abs(p.y) > L::kMaxCoordinate)
    throw py::value_error(fmt::format("{}: |x| and |y| must be finite and <= {} (got [{}, {}])",
                                      what, L::kMaxCoordinate, p.x, p.y));
  return p;
}

double mapDistance(const PyStaticMap& m, const py::object& p, const py::object& limit) {
  const Vec2 q = finitePoint(p, "point");
  const OccupancyGrid& g = gridOf(m);
  if (!limit.is_none()) {
    const double l = numberAt(limit, "limit");
    raiseIf(checkOpen("limit", l, 0.0, L::kMaxCoordinate));
    return m.map->distance(q, l);
  }
  // Far enough to reach every cell from q: to the grid's box, then across it.
  const Vec2 lo = g.origin, hi = g.origin + Vec2{g.width * g.resolution, g.height * g.resolution};
  const Vec2 in{std::clamp(q.x, lo.x, hi.x), std::clamp(q.y, lo.y, hi.y)};
  const double reach = distance(q, in) + distance(lo, hi) + g.resolution;
  const double d = m.map->distance(q, reach);
  return d < reach ? d : kInf;  // no occupied cell at all
}

py::object occupiedArray(const PyStaticMap& m) {
  const OccupancyGrid& g = gridOf(m);
  if (haveNumpy()) {
    py::array_t<std::uint8_t> a(
        {static_cast<py::ssize_t>(g.height), static_cast<py::ssize_t>(g.width)});
    std::copy(g.occupied.begin(), g.occupied.end(), a.mutable_data());
    return a;
  }
  py::list rows;
  for (int y = 0; y < g.height; ++y) {
    py::list row;
    for (int x = 0; x < g.width; ++x) row.append(static_cast<int>(g.at(x, y)));
    rows.append(row);
  }
  return rows;
}

// ---- LaserPerception's results ----

py::dict obstaclesOf(const PyLaserPerception& p) {
  const auto seen = p.perception().obstacles();
  std::vector<std::int64_t> ids;
  std::vector<Vec2> pos, vel;
  std::vector<double> rad;
  for (const auto& o : seen) {
    ids.push_back(o.id);
    pos.push_back(o.position);
    vel.push_back(o.velocity);
    rad.push_back(o.radius);
  }
  py::dict out;
  out["ids"] = numbersOut(ids);
  out["positions"] = pointsOut(pos);
  out["velocities"] = pointsOut(vel);
  out["radii"] = numbersOut(rad);
  return out;
}

py::object staticPointsOf(const PyLaserPerception& p) {
  const auto s = p.perception().staticPoints();
  return pointsOut(std::vector<Vec2>(s.begin(), s.end()));
}

}  // namespace

// ---- Robot ----

PlanningProblem PyRobot::problem() const {
  PlanningProblem pr;
  pr.robot = pose.position;
  pr.robot_radius = spec.radius;
  pr.max_speed = spec.max_speed;
  pr.sensor_range = spec.sensor_range;
  pr.goal.tolerance = std::max(spec.goal_tolerance, 0.0);  // < 0: half a step, set per cycle
  pr.model = spec.model;
  pr.limits = spec.limits;
  pr.heading = pose.heading;
  pr.velocity = velocity;
  return pr;
}

std::string PyRobot::validate() const { return inRobotNames(validateRobot(problem())); }

void PyRobot::setVelocity(Vec2 pair) {
  velocity = {};
  if (spec.model == RobotModel::kUnicycle) {
    velocity.v = pair.x;
    velocity.w = pair.y;
  } else {
    velocity.velocity = pair;
  }
}

Vec2 PyRobot::velocityPair() const {
  return spec.model == RobotModel::kUnicycle ? Vec2{velocity.v, velocity.w} : velocity.velocity;
}

// ---- LaserPerception ----

PyLaserPerception::PyLaserPerception(const PyRobot& robot, double time_step, int beams,
                                     double angle_min, double angle_increment, double range_max,
                                     double range_min, double range_noise) {
  raiseIf(checkOpen("time_step", time_step, 0.0, L::kMaxTimeStep));
  LaserSpec spec;
  spec.beams = beams;
  spec.range_noise = range_noise;
  spec.max_range = range_max;
  raiseIf(spec.validate());  // beams, range_noise, max_range (as range_max below)
  if (!(std::isfinite(angle_min) && std::abs(angle_min) <= kTwoPi))
    throw py::value_error(
        fmt::format("angle_min: must be finite and within [-2 pi, 2 pi] (got {})", angle_min));
  const double span = std::abs(angle_increment) * (beams - 1);
  if (!std::isfinite(angle_increment) || (beams > 1 && angle_increment == 0.0) ||
      span > kTwoPi * (1.0 + kCircleSlack))
    throw py::value_error(fmt::format(
        "angle_increment: must be finite and non-zero, the beams spanning at most 2 pi (got {} "
        "for {} beams)",
        angle_increment, beams));
  if (!(std::isfinite(range_min) && range_min >= 0.0))
    throw py::value_error(fmt::format("range_min: must be finite and >= 0 (got {})", range_min));
  if (!(range_max > range_min) || !(range_max <= L::kMaxCoordinate))
    throw py::value_error(fmt::format("range_max: must be finite, > range_min and <= {} (got {})",
                                      L::kMaxCoordinate, range_max));
  beams_ = beams;
  angle_min_ = angle_min;
  increment_ = angle_increment;
  range_min_ = range_min;
  range_max_ = range_max;
  // The simulator's perception for a laser of this range and noise on this robot.
  Scenario s;
  s.time_step = time_step;
  s.robot = robot.spec;
  s.sensing = SensingSpec{};
  s.sensing->model = SensingModel::kLaser;
  s.sensing->laser = spec;
  params_ = laserPerceptionParamsOf(s);
  raiseIf(params_.validate());
  const auto n = static_cast<std::size_t>(beams);
  scan_.angle_min = angle_increment < 0 ? angle_min + angle_increment * (beams - 1) : angle_min;
  scan_.increment = std::abs(angle_increment);
  scan_.max_range = range_max;
  scan_.full_circle = beams > 1 && scan_.increment * beams >= kTwoPi * (1.0 - kCircleSlack);
  scan_.ranges.assign(n, kInf);
  scan_.points.assign(n, Vec2{});
  perception_.reset(n, params_);
}

void PyLaserPerception::reset() {
  perception_.reset(static_cast<std::size_t>(beams_), params_);
  time_.reset();
}

void PyLaserPerception::update(const py::object& ranges, const PyRobot& robot, double time,
                               const PyStaticMap* statics) {
  if (!(std::isfinite(time) && time >= 0.0 && time <= L::kMaxTime))
    throw py::value_error(
        fmt::format("time: must be finite, >= 0 and <= {} (got {})", L::kMaxTime, time));
  if (time_ && time < *time_)
    throw py::value_error(
        fmt::format("time: must not go back (got {}, the last scan was at {})", time, *time_));
  const std::vector<double> r = numbers(ranges, "ranges");
  if (r.size() != static_cast<std::size_t>(beams_))
    throw py::value_error(
        fmt::format("ranges: must have {} values, one a beam (got {})", beams_, r.size()));
  scan_.origin = robot.pose.position;
  scan_.heading = robot.pose.heading;
  const bool reversed = increment_ < 0;
  const std::size_t n = r.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double v = r[reversed ? n - 1 - k : k];
    // REP 117: outside [range_min, range_max], or not finite, no return.
    const bool hit = std::isfinite(v) && v >= range_min_ && v <= range_max_;
    scan_.ranges[k] = hit ? v : kInf;
    if (hit) scan_.points[k] = scan_.origin + scan_.direction(k) * v;
  }
  perception_.update(scan_, time, statics ? statics->map.get() : nullptr);
  time_ = time;
}

void bindRobot(py::module_& m) {
  using namespace pybind11::literals;

  py::class_<PyRobot>(m, "Robot",
                      "A robot: its model and limits (fixed), its pose and velocity (set each "
                      "cycle).")
      .def(py::init([](const std::string& model, double radius, double max_speed,
                       double sensor_range, const py::object& goal_tolerance,
                       double max_angular_speed, double max_accel, double max_angular_accel,
                       const py::object& position, double heading, const py::object& velocity) {
             PyRobot r;
             r.spec.model = modelFrom(model);
             r.spec.radius = radius;
             r.spec.max_speed = max_speed;
             r.spec.sensor_range = sensor_range;
             r.spec.goal_tolerance = -1.0;  // half a step, as in a scenario file
             if (!goal_tolerance.is_none()) {
               r.spec.goal_tolerance = numberAt(goal_tolerance, "goal_tolerance");
               if (!(r.spec.goal_tolerance >= 0.0))  // -1 would read as "half a step"
                 throw py::value_error(
                     fmt::format("goal_tolerance: must be finite and >= 0, or None (got {})",
                                 r.spec.goal_tolerance));
             }
             r.spec.limits = {max_angular_speed, max_accel, max_angular_accel};
             r.pose = {point(position, "position"), heading};
             r.setVelocity(point(velocity, "velocity"));
             raiseIf(r.validate());
             return r;
           }),
           "model"_a = "holonomic", py::kw_only(), "radius"_a = 0.0, "max_speed"_a = 1.0,
           "sensor_range"_a = 15.0, "goal_tolerance"_a = py::none(), "max_angular_speed"_a = kInf,
           "max_accel"_a = kInf, "max_angular_accel"_a = kInf,
           "position"_a = py::make_tuple(0.0, 0.0), "heading"_a = 0.0,
           "velocity"_a = py::make_tuple(0.0, 0.0))
      .def_property_readonly("model", [](const PyRobot& r) { return modelName(r.spec.model); })
      .def_property_readonly("radius", [](const PyRobot& r) { return r.spec.radius; })
      .def_property_readonly("max_speed", [](const PyRobot& r) { return r.spec.max_speed; })
      .def_property_readonly("sensor_range", [](const PyRobot& r) { return r.spec.sensor_range; })
      .def_property_readonly("goal_tolerance",
                             [](const PyRobot& r) -> py::object {
                               if (r.spec.goal_tolerance < 0) return py::none();
                               return py::float_(r.spec.goal_tolerance);
                             })
      .def_property_readonly("max_angular_speed",
                             [](const PyRobot& r) { return r.spec.limits.max_angular_speed; })
      .def_property_readonly("max_accel", [](const PyRobot& r) { return r.spec.limits.max_accel; })
      .def_property_readonly("max_angular_accel",
                             [](const PyRobot& r) { return r.spec.limits.max_angular_accel; })
      .def_property(
          "position",
          [](const PyRobot& r) { return py::make_tuple(r.pose.position.x, r.pose.position.y); },
          [](PyRobot& r, const py::object& p) {
            const Vec2 q = point(p, "position");
            changeRobot(r, [&](PyRobot& n) { n.pose.position = q; });
          })
      .def_property(
          "heading", [](const PyRobot& r) { return r.pose.heading; },
          [](PyRobot& r, double h) { changeRobot(r, [&](PyRobot& n) { n.pose.heading = h; }); })
      .def_property(
          "velocity",
          [](const PyRobot& r) {
            const Vec2 v = r.velocityPair();
            return py::make_tuple(v.x, v.y);
          },
          [](PyRobot& r, const py::object& v) {
            const Vec2 q = point(v, "velocity");
            changeRobot(r, [&](PyRobot& n) { n.setVelocity(q); });
          })
      .def("__repr__", [](const PyRobot& r) {
        return fmt::format(
            "gaplan.Robot('{}', radius={}, max_speed={}, position=({}, {}), "
            "heading={}, velocity=({}, {}))",
            modelName(r.spec.model), r.spec.radius, r.spec.max_speed, r.pose.position.x,
            r.pose.position.y, r.pose.heading, r.velocityPair().x, r.velocityPair().y);
      });

  py::class_<PyStaticMap>(m, "StaticMap",
                          "An occupancy grid the robot knows beforehand (immutable).")
      .def(py::init(&mapFromCells), "occupied"_a, "resolution"_a,
           "origin"_a = py::make_tuple(0.0, 0.0))
      .def_static("load", &mapFromYaml, "path"_a, "Reads a map_server YAML and its image.")
      .def_property_readonly("width", [](const PyStaticMap& s) { return gridOf(s).width; })
      .def_property_readonly("height", [](const PyStaticMap& s) { return gridOf(s).height; })
      .def_property_readonly("resolution",
                             [](const PyStaticMap& s) { return gridOf(s).resolution; })
      .def_property_readonly("origin",
                             [](const PyStaticMap& s) {
                               return py::make_tuple(gridOf(s).origin.x, gridOf(s).origin.y);
                             })
      .def_property_readonly("occupied", &occupiedArray)
      .def(
          "cell",
          [](const PyStaticMap& s, const py::object& p) -> py::object {
            const auto c = cellOf(gridOf(s), finitePoint(p, "point"));
            if (!c) return py::none();
            return py::make_tuple(c->first, c->second);
          },
          "point"_a)
      .def(
          "occupied_at",
          [](const PyStaticMap& s, const py::object& p) {
            const auto c = cellOf(gridOf(s), finitePoint(p, "point"));
            return c && gridOf(s).at(c->first, c->second);
          },
          "point"_a)
      .def("distance", &mapDistance, "point"_a, "limit"_a = py::none())
      .def("__repr__", [](const PyStaticMap& s) {
        const OccupancyGrid& g = gridOf(s);
        return fmt::format("gaplan.StaticMap({} x {} cells of {}, origin ({}, {}))", g.width,
                           g.height, g.resolution, g.origin.x, g.origin.y);
      });

  py::class_<PyLaserPerception>(
      m, "LaserPerception",
      "A laser's scans turned into tracked moving discs and static points (keep it across "
      "cycles).")
      .def(py::init<const PyRobot&, double, int, double, double, double, double, double>(),
           "robot"_a, "time_step"_a, py::kw_only(), "beams"_a, "angle_min"_a, "angle_increment"_a,
           "range_max"_a, "range_min"_a = 0.0, "range_noise"_a = 0.01)
      .def(
          "update",
          [](PyLaserPerception& p, const py::object& ranges, const PyRobot& robot, double time,
             const py::object& static_map) {
            const PyStaticMap* m = nullptr;
            if (!static_map.is_none()) {
              if (!py::isinstance<PyStaticMap>(static_map))
                throw py::type_error("static_map: must be a gaplan.StaticMap or None");
              m = &static_map.cast<const PyStaticMap&>();
            }
            p.update(ranges, robot, time, m);
          },
          "ranges"_a, "robot"_a, "time"_a, "static_map"_a = py::none())
      .def("reset", &PyLaserPerception::reset)
      .def_property_readonly("time", &PyLaserPerception::time)
      .def_property_readonly("beams", &PyLaserPerception::beams)
      .def("obstacles", &obstaclesOf)
      .def("static_points", &staticPointsOf);
}

}  // namespace gaplan
