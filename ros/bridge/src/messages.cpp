#include "gaplan_ros/messages.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "gaplan/planning/problem_check.hpp"
#include "gaplan/planning/pursuit.hpp"

namespace gaplan::ros_bridge {

double yawOf(const Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Quaternion quaternionOfYaw(double yaw) {
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

Converted<StaticMap> staticMapFromGrid(const GridMessage& grid, int occupied_threshold) {
  Converted<StaticMap> out;
  if (!std::isfinite(grid.resolution) || !(grid.resolution > 0)) {
    out.error =
        fmt::format("map: info.resolution must be a positive number (got {})", grid.resolution);
    return out;
  }
  const std::uint64_t cells = std::uint64_t{grid.width} * grid.height;
  if (cells == 0 || cells > kMaxMapCells) {
    out.error = fmt::format("map: {} x {} cells; must be between 1 and {}", grid.width, grid.height,
                            kMaxMapCells);
    return out;
  }
  if (grid.data.size() != cells) {
    out.error = fmt::format("map: data holds {} cells; info says {} x {}", grid.data.size(),
                            grid.width, grid.height);
    return out;
  }
  // A rotated map would need every query rotated; map_server never rotates, so refuse it.
  const double yaw = yawOf(grid.orientation);
  if (!std::isfinite(yaw) || std::abs(yaw) > 1e-9) {
    out.error =
        fmt::format("map: info.origin is rotated (yaw {}); only unrotated maps are supported", yaw);
    return out;
  }
  const Vec2 origin = vec(grid.origin);
  const Vec2 far = origin + Vec2{grid.width * grid.resolution, grid.height * grid.resolution};
  if (!isFinite(origin) ||
      std::max({std::abs(grid.origin.x), std::abs(grid.origin.y), std::abs(far.x),
                std::abs(far.y)}) > ProblemLimits::kMaxCoordinate) {
    out.error =
        fmt::format("map: its extent [{}, {}] to [{}, {}] passes |coordinate| <= {}", grid.origin.x,
                    grid.origin.y, far.x, far.y, ProblemLimits::kMaxCoordinate);
    return out;
  }
  StaticMap m;
  m.grid.origin = origin;
  m.grid.resolution = grid.resolution;
  m.grid.width = static_cast<int>(grid.width);
  m.grid.height = static_cast<int>(grid.height);
  m.grid.occupied.resize(grid.data.size());
  // Both are row-major from the lower-left cell, rows going up: a copy, cell for cell.
  std::transform(grid.data.begin(), grid.data.end(), m.grid.occupied.begin(), [&](std::int8_t v) {
    return static_cast<std::uint8_t>(v < 0 || v >= occupied_threshold);
  });
  out.value = std::move(m);
  return out;
}

GridMessage gridFromStaticMap(const OccupancyGrid& grid, const std::string& frame_id) {
  GridMessage g;
  g.frame_id = frame_id;
  g.resolution = grid.resolution;
  g.width = static_cast<std::uint32_t>(std::max(grid.width, 0));
  g.height = static_cast<std::uint32_t>(std::max(grid.height, 0));
  g.origin = point(grid.origin);
  g.data.resize(grid.occupied.size());
  std::transform(grid.occupied.begin(), grid.occupied.end(), g.data.begin(),
                 [](std::uint8_t o) { return static_cast<std::int8_t>(o ? 100 : 0); });
  return g;
}

namespace {

// PointField datatypes (sensor_msgs/PointField.msg).
enum : std::uint8_t { kInt8 = 1, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

std::size_t sizeOf(std::uint8_t datatype) {
  switch (datatype) {
    case kInt8:
    case kUint8:
      return 1;
    case kInt16:
    case kUint16:
      return 2;
    case kInt32:
    case kUint32:
    case kFloat32:
      return 4;
    case kFloat64:
      return 8;
    default:
      return 0;
  }
}

template <class T>
double readAs(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // unaligned in general
  return static_cast<double>(v);
}

double readValue(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case kInt8:
      return readAs<std::int8_t>(p);
    case kUint8:
      return readAs<std::uint8_t>(p);
    case kInt16:
      return readAs<std::int16_t>(p);
    case kUint16:
      return readAs<std::uint16_t>(p);
    case kInt32:
      return readAs<std::int32_t>(p);
    case kUint32:
      return readAs<std::uint32_t>(p);
    case kFloat32:
      return readAs<float>(p);
    default:
      return readAs<double>(p);
  }
}

}  // namespace

Converted<std::vector<ObservedObstacle>> obstaclesFromCloud(const CloudMessage& c) {
  Converted<std::vector<ObservedObstacle>> out;
  auto fail = [&](std::string e) {
    out.error = "obstacles: " + std::move(e);
    return out;
  };
  if (c.is_bigendian) return fail("a big-endian cloud is not supported");
  // The id is read through a double: exact up to 2^53, which trackers' ids stay below.
  const std::uint64_t n = std::uint64_t{c.width} * c.height;
  if (n > ProblemLimits::kMaxObstacles)
    return fail(fmt::format("{} points, more than the limit {}", n, ProblemLimits::kMaxObstacles));
  if (std::uint64_t{c.row_step} < std::uint64_t{c.point_step} * c.width)
    return fail(fmt::format("row_step {} is less than point_step {} x width {}", c.row_step,
                            c.point_step, c.width));
  if (c.data.size() < std::uint64_t{c.row_step} * c.height)
    return fail(fmt::format("data holds {} bytes; row_step {} x height {} needs more",
                            c.data.size(), c.row_step, c.height));
  struct Slot {
    const char* name;
    bool required;
    bool floating;  // a position, velocity or radius must be float32 or float64
    const PointField* field = nullptr;
  };
  Slot slots[] = {{"x", true, true},  {"y", true, true},      {"vx", true, true},
                  {"vy", true, true}, {"radius", true, true}, {"id", false, false}};
  for (Slot& s : slots) {
    for (const PointField& f : c.fields)
      if (f.name == s.name) s.field = &f;
    if (!s.field) {
      if (s.required)
        return fail(
            fmt::format("the cloud has no field \"{}\" (needs x, y, vx, vy, radius)", s.name));
      continue;
    }
    const std::size_t size = sizeOf(s.field->datatype);
    if (size == 0 || (s.floating && s.field->datatype != kFloat32 && s.field->datatype != kFloat64))
      return fail(
          fmt::format("field \"{}\" has datatype {}; must be {}", s.name, s.field->datatype,
                      s.floating ? "FLOAT32 (7) or FLOAT64 (8)" : "a number type (1 to 8)"));
    if (s.field->count != 1 || std::uint64_t{s.field->offset} + size > c.point_step)
      return fail(fmt::format("field \"{}\" (offset {}, count {}) does not fit a point of {} bytes",
                              s.name, s.field->offset, s.field->count, c.point_step));
  }
  std::vector<ObservedObstacle> obs(static_cast<std::size_t>(n));
  std::size_t i = 0;
  for (std::uint32_t row = 0; row < c.height; ++row)
    for (std::uint32_t col = 0; col < c.width; ++col, ++i) {
      const std::uint8_t* p =
          c.data.data() + std::size_t{row} * c.row_step + std::size_t{col} * c.point_step;
      auto get = [&](const Slot& s) { return readValue(p + s.field->offset, s.field->datatype); };
      ObservedObstacle& o = obs[i];
      o.position = {get(slots[0]), get(slots[1])};
      o.velocity = {get(slots[2]), get(slots[3])};
      o.radius = get(slots[4]);
      // Without ids the points are numbered: the planners use ids only to tell obstacles apart.
      o.id =
          slots[5].field ? static_cast<std::int64_t>(get(slots[5])) : static_cast<std::int64_t>(i);
    }
  // Every value by the rules a planner's problem has (finite, radius > 0, speed
  // limit): a broken tracker is refused here, not dropped as out of range later.
  PlanningProblem probe;
  probe.obstacles = obs;
  probe.goal.position = probe.robot;
  if (auto e = validateProblem(probe); !e.empty()) return fail(std::move(e));
  out.value = std::move(obs);
  return out;
}

CloudMessage cloudFromObstacles(const std::vector<ObservedObstacle>& obstacles,
                                const std::string& frame_id, double stamp) {
  CloudMessage c;
  c.frame_id = frame_id;
  c.stamp = stamp;
  c.width = static_cast<std::uint32_t>(obstacles.size());
  const char* names[] = {"x", "y", "vx", "vy", "radius", "id"};
  for (std::uint32_t k = 0; k < 6; ++k) c.fields.push_back({names[k], 8 * k, kFloat64, 1});
  c.point_step = 48;
  c.row_step = c.point_step * c.width;
  c.data.resize(c.row_step);
  std::uint8_t* p = c.data.data();
  for (const ObservedObstacle& o : obstacles) {
    const double v[] = {o.position.x, o.position.y, o.velocity.x,
                        o.velocity.y, o.radius,     static_cast<double>(o.id)};
    std::memcpy(p, v, sizeof v);
    p += sizeof v;
  }
  return c;
}

std::string scanInFrame(const ScanMessage& m, const Pose2& frame, LaserScan& out) {
  const std::size_t n = m.ranges.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxLaserBeams))
    return fmt::format("scan: {} ranges; must be between 1 and {}", n, kMaxLaserBeams);
  if (!std::isfinite(m.angle_increment) || m.angle_increment == 0.0 || !std::isfinite(m.angle_min))
    return fmt::format(
        "scan: angle_min {} and angle_increment {} must be finite, the increment not 0",
        m.angle_min, m.angle_increment);
  if (!std::isfinite(m.range_max) || !(m.range_max > 0.0))
    return fmt::format("scan: range_max must be a positive number (got {})", m.range_max);
  if (!(m.range_min >= 0.0 && m.range_min <= m.range_max))
    return fmt::format("scan: range_min {} must be in [0, range_max {}]", m.range_min, m.range_max);
  out.origin = {frame.x, frame.y};
  out.heading = frame.yaw;
  out.angle_min = m.angle_min;
  out.increment = m.angle_increment;
  out.max_range = m.range_max;
  // The message's increment is a float: a full circle's beams miss 2 pi by rounding.
  const double span = static_cast<double>(n) * std::abs(m.angle_increment);
  out.full_circle = n > 1 && span >= 2.0 * std::numbers::pi - 0.5 * std::abs(m.angle_increment);
  out.ranges.resize(n);
  out.points.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = m.ranges[k];
    const bool hit = std::isfinite(r) && r >= m.range_min && r <= m.range_max;
    out.ranges[k] = hit ? r : std::numeric_limits<double>::infinity();
    out.points[k] = hit ? out.origin + out.direction(k) * r : out.origin;
  }
  return {};
}

ScanMessage scanMessageOf(const LaserScan& scan, const std::string& frame_id, double stamp,
                          double scan_time) {
  ScanMessage m;
  m.frame_id = frame_id;
  m.stamp = stamp;
  m.angle_min = scan.angle_min;
  m.angle_increment = scan.increment;
  m.angle_max =
      scan.angle_min +
      static_cast<double>(std::max<std::size_t>(scan.ranges.size(), 1) - 1) * scan.increment;
  m.scan_time = scan_time;
  m.range_min = 0.0;
  m.range_max = scan.max_range;
  m.ranges.resize(scan.ranges.size());
  std::transform(scan.ranges.begin(), scan.ranges.end(), m.ranges.begin(),
                 [](double r) { return static_cast<float>(r); });
  return m;
}

GridMessage gridFromLocalMap(const LocalMap& map, const std::string& frame_id) {
  GridMessage g;
  g.frame_id = frame_id;
  const int n = map.size();
  g.resolution = map.resolution();
  g.width = g.height = static_cast<std::uint32_t>(std::max(n, 0));
  // toWorld gives a cell's centre; the message wants the corner of cell (0, 0).
  g.origin = point(map.toWorld(Cell{0, 0}) - Vec2{0.5 * g.resolution, 0.5 * g.resolution});
  g.data.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);
  // Scaled by the largest finite cost; an infinite (lethal) cell is 100.
  float top = 0.0f;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (const float c = map.cost(0, {x, y}); std::isfinite(c)) top = std::max(top, c);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float c = map.cost(0, {x, y});
      const double v = !std::isfinite(c) ? (c > 0 ? 100.0 : 0.0)
                       : top > 0.0f      ? 100.0 * std::max(0.0f, c) / top
                                         : 0.0;
      g.data[static_cast<std::size_t>(y) * static_cast<std::size_t>(n) +
             static_cast<std::size_t>(x)] = static_cast<std::int8_t>(std::lround(v));
    }
  return g;
}

Converted<Bounds> planningBounds(const StaticMap* map, Vec2 robot, Vec2 goal, double margin) {
  Converted<Bounds> out;
  if (map && !map->grid.empty()) {
    const OccupancyGrid& g = map->grid;
    const Bounds b{g.origin, g.origin + Vec2{g.width * g.resolution, g.height * g.resolution}};
    for (auto [what, p] : {std::pair{"robot", robot}, std::pair{"goal", goal}})
      if (!b.contains(p)) {
        out.error = fmt::format("{} at [{}, {}] is outside the map ([{}, {}] to [{}, {}])", what,
                                p.x, p.y, b.min.x, b.min.y, b.max.x, b.max.y);
        return out;
      }
    out.value = b;
    return out;
  }
  const Vec2 lo{std::min(robot.x, goal.x) - margin, std::min(robot.y, goal.y) - margin};
  const Vec2 hi{std::max(robot.x, goal.x) + margin, std::max(robot.y, goal.y) + margin};
  out.value = Bounds{lo, hi};
  return out;
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const Vec2 p = apply(a, {b.x, b.y});
  return {p.x, p.y, wrapAngle(a.yaw + b.yaw)};
}

Vec2 apply(const Pose2& frame, Vec2 p) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  return {frame.x + c * p.x - s * p.y, frame.y + s * p.x + c * p.y};
}

void intoFrame(const Pose2& frame, std::vector<ObservedObstacle>& obstacles) {
  const Pose2 turn{0.0, 0.0, frame.yaw};
  for (ObservedObstacle& o : obstacles) {
    o.position = apply(frame, o.position);
    o.velocity = apply(turn, o.velocity);
  }
}

Converted<StaticMap> staticMapInFrame(const GridMessage& grid, const Pose2& frame,
                                      int occupied_threshold) {
  // tf's quaternions carry rounding: a yaw of 1e-9 rad moves a cell 1 um at 1 km.
  if (!(std::abs(frame.yaw) <= 1e-9)) {
    Converted<StaticMap> out;
    out.error = fmt::format(
        "map: its frame is rotated by {} rad in the planning frame; only unrotated maps are "
        "supported",
        frame.yaw);
    return out;
  }
  GridMessage moved = grid;
  moved.origin = {grid.origin.x + frame.x, grid.origin.y + frame.y};
  return staticMapFromGrid(moved, occupied_threshold);
}

VelocityCommand velocityOf(RobotModel model, const BodyTwist& t, double heading) {
  VelocityCommand c;
  if (model == RobotModel::kUnicycle) {
    c.v = t.vx;
    c.w = t.w;
  } else {
    c.velocity = apply({0.0, 0.0, heading}, {t.vx, t.vy});
  }
  return c;
}

BodyTwist twistOf(RobotModel model, const VelocityCommand& c, double heading) {
  if (model == RobotModel::kUnicycle) return {c.v, 0.0, c.w};
  const Vec2 b = toBodyFrame(c.velocity, heading);
  return {b.x, b.y, 0.0};
}

std::string CycleProblem::build(const NodeSettings& s, const Inputs& in, double now) {
  if (!in.robot) return "no robot pose yet";
  if (!in.goal) return "no goal yet";
  map_ = in.map;
  obstacles_.clear();
  auto add = [&](const std::vector<ObservedObstacle>& from, std::optional<double> stamp) {
    const double age = stamp ? std::max(0.0, now - *stamp) : 0.0;
    for (ObservedObstacle o : from) {
      o.position += o.velocity * age;
      // Seen as the simulator's sensor sees: the disc within range of the robot's centre.
      if (distance(o.position, *in.robot) - o.radius <= s.sensor_range) obstacles_.push_back(o);
    }
  };
  add(in.obstacles, in.obstacles_stamp);
  add(in.scan_obstacles, in.scan_stamp);
  static_points_.assign(in.static_points.begin(), in.static_points.end());
  const Converted<Bounds> bounds =
      planningBounds(map_.get(), *in.robot, *in.goal, s.sensor_range + s.radius);
  if (!bounds.value) return bounds.error;
  problem_ = PlanningProblem{};
  problem_.time = std::max(0.0, now);
  problem_.robot = *in.robot;
  problem_.robot_radius = s.radius;
  problem_.max_speed = s.max_speed;
  problem_.time_step = s.timeStep();
  problem_.sensor_range = s.sensor_range;
  problem_.bounds = *bounds.value;
  problem_.goal.knowledge = GoalKnowledge::kPosition;
  problem_.goal.position = *in.goal;
  problem_.goal.tolerance = s.goalTolerance();
  problem_.obstacles = obstacles_;
  problem_.static_points = static_points_;
  problem_.statics = map_ && !map_->empty() ? map_.get() : nullptr;
  problem_.model = s.model;
  problem_.limits = s.limits;
  problem_.heading = in.robot_yaw;
  if (in.twist) problem_.velocity = velocityOf(s.model, *in.twist, in.robot_yaw);
  return validateProblem(problem_);
}

VelocityCommand commandOf(const PlanningProblem& pr, const Plan& plan) {
  const VelocityCommand wanted = plan.command ? *plan.command : trackPath(pr, plan.path);
  return clampCommand(pr.model, pr.max_speed, pr.limits, pr.velocity, wanted, pr.time_step);
}

Vec2 toBodyFrame(Vec2 v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

std::vector<Pose2> posesOf(const std::vector<Vec2>& path, double heading) {
  std::vector<Pose2> out;
  out.reserve(path.size());
  double yaw = heading;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k > 0 && path[k] != path[k - 1]) {
      const Vec2 d = path[k] - path[k - 1];
      yaw = std::atan2(d.y, d.x);
    }
    out.push_back({path[k].x, path[k].y, yaw});
  }
  return out;
}

}  // namespace gaplan::ros_bridge
