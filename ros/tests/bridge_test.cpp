// The ROS-free conversions of gaplan_node and the bag writer: exact answers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <limits>
#include <numbers>

#include <cstdlib>

#include "gaplan_ros/bag_writer.hpp"
#include "gaplan_ros/messages.hpp"
#include "gaplan_ros/node_core.hpp"
#include "gaplan_ros/run_bag.hpp"
#include "gaplan_ros/settings.hpp"
#include "gaplan_ros/sim_core.hpp"

namespace gaplan::ros_bridge {
namespace {

NamedValue named(std::string key, ParamValue v, bool is_integer = false) {
  return {key, std::move(v), "/gaplan_node/" + key, is_integer};
}

TEST(RosSettings, DefaultsAreAScenarioFilesDefaults) {
  const ReadSettings r = readSettings({}, "/gaplan_node/");
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.settings.controller_frequency, 10.0);
  EXPECT_EQ(r.settings.max_speed, 1.0);
  EXPECT_EQ(r.settings.sensor_range, 15.0);
  EXPECT_DOUBLE_EQ(r.settings.goalTolerance(), 0.05);  // half a step, as a file's default
  EXPECT_EQ(r.settings.model, RobotModel::kHolonomic);
  EXPECT_EQ(r.settings.limits.max_accel, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.settings.planner, "ga");
  EXPECT_EQ(r.settings.global_frame, "map");
  EXPECT_EQ(r.settings.odom_frame, "odom");
  EXPECT_EQ(r.settings.base_frame, "base_link");
}

TEST(RosSettings, ReadsScenarioNames) {
  const ReadSettings r = readSettings(
      {named("controller_frequency", 10.0), named("robot/max_speed", 2.0),
       named("robot/radius", 0.3), named("robot/sensor_range", 4.0),
       named("robot/model", std::string("unicycle")), named("robot/max_angular_speed", 1.5),
       named("robot/max_accel", 0.8), named("robot/max_angular_accel", 3.0),
       named("input_timeout", 0.3), named("global_frame", std::string("world")),
       named("base_frame", std::string("base_footprint")), named("planner/name", std::string("vo")),
       named("planner/seed", 7.0, true)},
      "/gaplan_node/");
  ASSERT_EQ(r.error, "");
  EXPECT_DOUBLE_EQ(r.settings.step(), 0.2);
  EXPECT_EQ(r.settings.radius, 0.3);
  EXPECT_EQ(r.settings.model, RobotModel::kUnicycle);
  EXPECT_EQ(r.settings.limits.max_angular_speed, 1.5);
  EXPECT_EQ(r.settings.limits.max_accel, 0.8);
  EXPECT_EQ(r.settings.limits.max_angular_accel, 3.0);
  EXPECT_EQ(r.settings.input_timeout, 0.3);
  EXPECT_EQ(r.settings.global_frame, "world");
  EXPECT_EQ(r.settings.odom_frame, "odom");
  EXPECT_EQ(r.settings.base_frame, "base_footprint");
  EXPECT_EQ(r.settings.planner, "vo");
  EXPECT_EQ(r.settings.seed, 7u);
}

TEST(RosSettings, BadValuesNameTheParameter) {
  EXPECT_EQ(readSettings({named("robot/max_speed", -1.0)}, "/n/").error,
            "/gaplan_node/robot/max_speed: must be in (0, 1000000] (got -1)");
  EXPECT_EQ(readSettings({named("robot/max_speed", std::string("fast"))}, "/n/").error,
            "/gaplan_node/robot/max_speed: must be a number");
  // A typo is an error, never a default.
  EXPECT_EQ(readSettings({named("robot/max_sped", 1.0)}, "/n/").error,
            "/gaplan_node/robot/max_sped: unknown parameter (known: controller_frequency, "
            "robot/max_speed, robot/radius, robot/sensor_range, robot/goal_tolerance, "
            "robot/model, robot/max_angular_speed, robot/max_accel, robot/max_angular_accel, "
            "input_timeout, cycle_budget, scan/range_noise, map/occupied_threshold, global_frame, "
            "odom_frame, "
            "base_frame, planner/name, planner/seed, planner/params/KEY)");
  // The local map's size: 15 / 0.01 = 1500 half-cells, more than 500.
  EXPECT_EQ(readSettings({named("controller_frequency", 100.0)}, "/n/")
                .error.rfind("/n/robot/sensor_range: ", 0),
            0u);
  EXPECT_EQ(readSettings({named("controller_frequency", 0.0)}, "/n/").error,
            "/gaplan_node/controller_frequency: must be in (0, 1000] (got 0)");
  EXPECT_EQ(readSettings({named("robot/model", std::string("tank"))}, "/n/").error,
            "/gaplan_node/robot/model: must be \"holonomic\" or \"unicycle\"");
  // A turn limit means nothing to a holonomic robot: a mistake, as in a scenario file.
  EXPECT_EQ(readSettings({named("robot/max_angular_speed", 1.0)}, "/n/").error,
            "/gaplan_node/robot/max_angular_speed: applies to robot/model unicycle only");
  EXPECT_EQ(readSettings({named("robot/max_accel", -2.0)}, "/n/").error,
            "/gaplan_node/robot/max_accel: must be in (0, 1000000000] (got -2)");
  EXPECT_EQ(readSettings({named("input_timeout", 0.0)}, "/n/").error,
            "/gaplan_node/input_timeout: must be in (0, 1000000] (got 0)");
  EXPECT_EQ(readSettings({named("global_frame", std::string("/map"))}, "/n/").error,
            "/gaplan_node/global_frame: must not start with '/' (tf2 frame ids do not; got "
            "\"/map\")");
  EXPECT_EQ(readSettings({named("odom_frame", 3.0)}, "/n/").error,
            "/gaplan_node/odom_frame: must be a string (a tf frame id)");
  EXPECT_EQ(readSettings({named("base_frame", std::string("odom"))}, "/n/").error,
            "/n/base_frame: \"odom\" must differ from odom_frame \"odom\" and global_frame "
            "\"map\"");
  EXPECT_EQ(readSettings({named("planner/seed", -1.0, true)}, "/n/").error,
            "/gaplan_node/planner/seed: must be an integer in [0, 9223372036854775807]");
  EXPECT_EQ(readSettings({named("planner/seed", 1.5)}, "/n/").error,
            "/gaplan_node/planner/seed: must be an integer in [0, 9223372036854775807]");
  EXPECT_EQ(readSettings({named("planner/seed", std::string("9223372036854775807"))}, "/n/")
                .settings.seed,
            9223372036854775807u);
  EXPECT_EQ(readSettings({named("planner/name", std::string("nope"))}, "/n/")
                .error.rfind("/n/planner/name: unknown planner \"nope\"", 0),
            0u);
  // The planner's own parameters: the registry's table and message, with the server's name.
  EXPECT_EQ(readSettings({named("planner/params/population", 2.0, true)}, "/n/").error,
            "/gaplan_node/planner/params/population: must be in [4, 1000] (got 2)");
  // A planner that knows the future cannot run on a robot.
  EXPECT_NE(readSettings({named("planner/name", std::string("oracle"))}, "/n/").error, "");
}

GridMessage grid3x2() {
  GridMessage g;
  g.resolution = 0.5;
  g.width = 3;
  g.height = 2;
  g.origin = {10, 20};               // Point2
  g.data = {0, 100, -1, 64, 65, 0};  // row 0 (bottom): free, occupied, unknown
  return g;
}

TEST(RosStaticMapFromGrid, CopiesCellForCellUnknownIsOccupied) {
  const auto m = staticMapFromGrid(grid3x2(), 65);
  ASSERT_TRUE(m.value) << m.error;
  const OccupancyGrid& g = m.value->grid;
  EXPECT_EQ(g.origin, (Vec2{10, 20}));
  EXPECT_FALSE(g.at(0, 0));
  EXPECT_TRUE(g.at(1, 0));
  EXPECT_TRUE(g.at(2, 0));   // -1
  EXPECT_FALSE(g.at(0, 1));  // 64 < 65
  EXPECT_TRUE(g.at(1, 1));   // 65
  // Cell (1, 0) is [10.5, 11] x [20, 20.5]: its centre is inside, 0.25 to its left edge is not.
  EXPECT_EQ(m.value->distance({10.75, 20.25}, 5), 0.0);
  EXPECT_DOUBLE_EQ(m.value->distance({10.25, 20.25}, 5), 0.25);
  // Back again: occupied 100, free 0.
  const GridMessage back = gridFromStaticMap(g, "map");
  EXPECT_EQ(back.data, (std::vector<std::int8_t>{0, 100, 100, 0, 100, 0}));
}

TEST(RosStaticMapFromGrid, RefusesBrokenMaps) {
  GridMessage g = grid3x2();
  g.data.pop_back();
  EXPECT_EQ(staticMapFromGrid(g, 65).error, "map: data holds 5 cells; info says 3 x 2");
  g = grid3x2();
  g.orientation = quaternionOfYaw(0.5);
  EXPECT_NE(staticMapFromGrid(g, 65).error.find("rotated"), std::string::npos);
  g = grid3x2();
  g.resolution = 0;
  EXPECT_EQ(staticMapFromGrid(g, 65).error,
            "map: info.resolution must be a positive number (got 0)");
  g = grid3x2();
  g.width = 100000;
  g.height = 100000;
  EXPECT_NE(staticMapFromGrid(g, 65).error.find("must be between 1 and"), std::string::npos);
}

TEST(RosCloud, RoundTripAndFloat32Fields) {
  const std::vector<ObservedObstacle> obs{{4, {1, 2}, {0.5, -0.5}, 0.3}, {9, {-3, 7}, {0, 0}, 1.0}};
  const auto back = obstaclesFromCloud(cloudFromObstacles(obs, "odom", 1.0));
  ASSERT_TRUE(back.value) << back.error;
  ASSERT_EQ(back.value->size(), 2u);
  EXPECT_EQ((*back.value)[1].id, 9);
  EXPECT_EQ((*back.value)[1].position, (Vec2{-3, 7}));
  EXPECT_EQ((*back.value)[0].velocity, (Vec2{0.5, -0.5}));
  // float32 x, y, vx, vy, radius packed in 20 bytes with 4 of padding, no id: numbered.
  CloudMessage c;
  c.width = 1;
  c.point_step = 24;
  c.row_step = 24;
  const char* names[] = {"x", "y", "vx", "vy", "radius"};
  for (std::uint32_t k = 0; k < 5; ++k) c.fields.push_back({names[k], 4 * k, 7, 1});
  const float v[] = {1.5f, -2.0f, 0.25f, 0.0f, 0.5f};
  c.data.resize(24);
  std::memcpy(c.data.data(), v, sizeof v);
  const auto f = obstaclesFromCloud(c);
  ASSERT_TRUE(f.value) << f.error;
  EXPECT_EQ((*f.value)[0].position, (Vec2{1.5, -2.0}));
  EXPECT_EQ((*f.value)[0].radius, 0.5);
  EXPECT_EQ((*f.value)[0].id, 0);
}

TEST(RosCloud, RefusesWhatDoesNotHoldThePoints) {
  CloudMessage c = cloudFromObstacles({{1, {1, 2}, {0, 0}, 0.3}}, "odom", 0);
  CloudMessage no_radius = c;
  no_radius.fields.erase(no_radius.fields.begin() + 4);
  EXPECT_EQ(obstaclesFromCloud(no_radius).error,
            "obstacles: the cloud has no field \"radius\" (needs x, y, vx, vy, radius)");
  CloudMessage short_data = c;
  short_data.data.resize(47);
  EXPECT_EQ(obstaclesFromCloud(short_data).error,
            "obstacles: data holds 47 bytes; row_step 48 x height 1 needs more");
  CloudMessage int_x = c;
  int_x.fields[0].datatype = 5;
  EXPECT_EQ(obstaclesFromCloud(int_x).error,
            "obstacles: field \"x\" has datatype 5; must be FLOAT32 (7) or FLOAT64 (8)");
  CloudMessage past_point = c;
  past_point.fields[5].offset = 44;  // 44 + 8 > 48
  EXPECT_NE(obstaclesFromCloud(past_point).error.find("does not fit a point of 48 bytes"),
            std::string::npos);
  // Values by validateProblem's rules, named by the point.
  const auto bad = obstaclesFromCloud(
      cloudFromObstacles({{1, {1, 2}, {0, 0}, 0.3}, {2, {1, 2}, {0, 0}, -1}}, "", 0));
  EXPECT_EQ(bad.error, "obstacles: obstacles[1].radius: must be > 0 and <= 1000000000 (got -1)");
  CloudMessage big = c;
  big.is_bigendian = true;
  EXPECT_EQ(obstaclesFromCloud(big).error, "obstacles: a big-endian cloud is not supported");
}

TEST(RosBounds, MapExtentOrABoxAroundRobotAndGoal) {
  const auto m = staticMapFromGrid(grid3x2(), 65);
  const auto b = planningBounds(&*m.value, {10.1, 20.1}, {11.4, 20.9}, 5);
  ASSERT_TRUE(b.value);
  EXPECT_EQ(b.value->min, (Vec2{10, 20}));
  EXPECT_EQ(b.value->max, (Vec2{11.5, 21}));
  EXPECT_EQ(planningBounds(&*m.value, {10.1, 20.1}, {12, 20.5}, 5).error,
            "goal at [12, 20.5] is outside the map ([10, 20] to [11.5, 21])");
  const auto box = planningBounds(nullptr, {1, 5}, {-2, 3}, 2);
  EXPECT_EQ(box.value->min, (Vec2{-4, 1}));
  EXPECT_EQ(box.value->max, (Vec2{3, 7}));
}

TEST(RosCycleProblem, AgesObstaclesDropsFarOnesAndValidates) {
  NodeSettings s;
  s.sensor_range = 5;
  Inputs in;
  CycleProblem cp;
  EXPECT_EQ(cp.build(s, in, 0), "no robot pose yet");
  in.robot = Vec2{0, 0};
  EXPECT_EQ(cp.build(s, in, 0), "no goal yet");
  in.goal = Vec2{10, 0};
  in.obstacles = {{1, {3, 0}, {1, 0}, 0.5}, {2, {20, 0}, {0, 0}, 0.5}};
  in.obstacles_stamp = 1.0;
  ASSERT_EQ(cp.build(s, in, 3.0), "");  // seen 2 s ago: now at x = 5
  const PlanningProblem& pr = cp.problem();
  ASSERT_EQ(pr.obstacles.size(), 1u);
  EXPECT_EQ(pr.obstacles[0].position, (Vec2{5, 0}));
  EXPECT_EQ(pr.bounds.min, (Vec2{-5, -5}));  // margin: sensor range + radius 0
  EXPECT_EQ(pr.bounds.max, (Vec2{15, 5}));
  EXPECT_EQ(pr.statics, nullptr);
  in.goal = Vec2{std::nan(""), 0};  // a broken goal message: refused, never planned on
  EXPECT_EQ(cp.build(s, in, 3.0), "goal.position: must be finite (got [nan, 0])");
}

TEST(RosFrames, ComposeApplyAndObstaclesIntoTheGlobalFrame) {
  // odom at (1.5, -0.7) turned by pi/2 in map: odom's +x is map's +y.
  const double q = std::acos(0.0);
  const Pose2 odom{1.5, -0.7, q};
  const Vec2 p = apply(odom, {2, 0});
  EXPECT_NEAR(p.x, 1.5, 1e-12);
  EXPECT_NEAR(p.y, 1.3, 1e-12);
  const Pose2 base = compose(odom, {2, 0, q});  // the robot at (2, 0) in odom, facing odom's +y
  EXPECT_NEAR(base.x, 1.5, 1e-12);
  EXPECT_NEAR(base.y, 1.3, 1e-12);
  EXPECT_NEAR(base.yaw, 2 * q, 1e-12);                        // pi: facing map's -x
  EXPECT_NEAR(compose(odom, {0, 0, 3 * q}).yaw, 0.0, 1e-12);  // wrapped into (-pi, pi]
  std::vector<ObservedObstacle> obs{{1, {2, 0}, {1, 0}, 0.5}};
  intoFrame(odom, obs);
  EXPECT_NEAR(obs[0].position.x, 1.5, 1e-12);
  EXPECT_NEAR(obs[0].position.y, 1.3, 1e-12);
  EXPECT_NEAR(obs[0].velocity.x, 0.0, 1e-12);  // turned, not moved
  EXPECT_NEAR(obs[0].velocity.y, 1.0, 1e-12);
  // A map in a frame shifted by (1, 2): its origin moves; a turned one is refused.
  const auto m = staticMapInFrame(grid3x2(), {1, 2, 0}, 65);
  ASSERT_TRUE(m.value) << m.error;
  EXPECT_EQ(m.value->grid.origin, (Vec2{11, 22}));
  EXPECT_NE(staticMapInFrame(grid3x2(), {1, 2, 0.1}, 65).error.find("rotated by 0.1 rad"),
            std::string::npos);
}

TEST(RosCommand, TwistsOfBothModels) {
  // Holonomic: the world velocity in the robot's frame. Facing +y (yaw pi/2), world +x is
  // the robot's right (-y in its frame); and back.
  const double q = std::acos(0.0);
  VelocityCommand c;
  c.velocity = {1, 0};
  const BodyTwist b = twistOf(RobotModel::kHolonomic, c, q);
  EXPECT_NEAR(b.vx, 0.0, 1e-12);
  EXPECT_NEAR(b.vy, -1.0, 1e-12);
  EXPECT_EQ(b.w, 0.0);
  const VelocityCommand back = velocityOf(RobotModel::kHolonomic, b, q);
  EXPECT_NEAR(back.velocity.x, 1.0, 1e-12);
  EXPECT_NEAR(back.velocity.y, 0.0, 1e-12);
  // Unicycle: (v, 0, w) whatever the heading; the odometry's vy is dropped.
  c = {};
  c.v = 0.4;
  c.w = -0.3;
  const BodyTwist u = twistOf(RobotModel::kUnicycle, c, q);
  EXPECT_EQ(u.vx, 0.4);
  EXPECT_EQ(u.vy, 0.0);
  EXPECT_EQ(u.w, -0.3);
  const VelocityCommand uv = velocityOf(RobotModel::kUnicycle, {0.4, 0.2, -0.3}, q);
  EXPECT_EQ(uv.v, 0.4);
  EXPECT_EQ(uv.w, -0.3);
  EXPECT_NEAR(yawOf(quaternionOfYaw(2.0)), 2.0, 1e-12);
}

TEST(RosCommand, ThePlansCommandWithinTheLimits) {
  PlanningProblem pr;
  pr.robot = {1, 1};
  pr.time_step = 0.5;
  pr.max_speed = 1.0;
  Plan p;
  p.path = {{1, 1}, {1.3, 1.4}};
  // Holonomic, no limit: the velocity that reaches path[1] in one cycle, (0.3, 0.4) / 0.5.
  VelocityCommand c = commandOf(pr, p);
  EXPECT_NEAR(c.velocity.x, 0.6, 1e-12);
  EXPECT_NEAR(c.velocity.y, 0.8, 1e-12);
  p.path.resize(1);  // a plan that stays
  EXPECT_EQ(commandOf(pr, p).velocity, (Vec2{}));
  // A unicycle at rest with max_accel 0.2 m/s^2: at most 0.1 m/s after one 0.5 s cycle;
  // a plan's own command is clamped the same way.
  pr.model = RobotModel::kUnicycle;
  pr.limits.max_accel = 0.2;
  pr.limits.max_angular_speed = 0.5;
  p.command = VelocityCommand{{}, 1.0, 2.0};
  c = commandOf(pr, p);
  EXPECT_DOUBLE_EQ(c.v, 0.1);
  EXPECT_DOUBLE_EQ(c.w, 0.5);
  // The plan as poses: the robot's heading first, then along each segment; a wait keeps it.
  const auto poses = posesOf({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, 0.3);
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_EQ(poses[0].yaw, 0.3);
  EXPECT_EQ(poses[1].yaw, 0.0);
  EXPECT_EQ(poses[2].yaw, 0.0);
  EXPECT_DOUBLE_EQ(poses[3].yaw, std::acos(0.0));
}

TEST(RosLocalMap, GridOfTheCostMap) {
  PlanningProblem pr;
  pr.robot = {50, 50};
  pr.sensor_range = 5;
  pr.goal.position = {60, 50};
  const std::vector<ObservedObstacle> obs{{1, {53, 50}, {0, 0}, 1.0}};
  pr.obstacles = obs;
  LocalMap map;
  map.build(pr, CostMapParams{});
  const GridMessage g = gridFromLocalMap(map, "odom");
  const int n = map.size();
  ASSERT_GT(n, 0);
  EXPECT_EQ(g.width, static_cast<std::uint32_t>(n));
  EXPECT_EQ(g.data.size(), static_cast<std::size_t>(n) * n);
  // Cell (0, 0)'s centre is toWorld({0, 0}); the message wants its corner, half a cell down-left.
  EXPECT_DOUBLE_EQ(g.origin.x, map.toWorld({0, 0}).x - 0.5 * map.resolution());
  // The obstacle's cell carries the largest cost: 100; every value within 0..100.
  const Cell c = map.toCell({53, 50});
  EXPECT_EQ(g.data[static_cast<std::size_t>(c.y) * n + c.x], 100);
  for (const std::int8_t v : g.data) EXPECT_TRUE(v >= 0 && v <= 100);
}

TEST(RosNodeCore, OneCycleFromMessages) {
  std::string error;
  EXPECT_EQ(NodeCore::create({named("robot/radius", -1.0)}, "/n/", error), nullptr);
  EXPECT_EQ(error, "/gaplan_node/robot/radius: must be in [0, 1000000000] (got -1)");
  auto core = NodeCore::create(
      {named("controller_frequency", 2.0), named("robot/goal_tolerance", 0.2)}, "/n/", error);
  ASSERT_NE(core, nullptr) << error;
  EXPECT_EQ(core->timeStep(), 0.5);
  EXPECT_EQ(core->cycleBudget(), 0.25);  // half the cycle by default
  const auto far = std::chrono::steady_clock::now() + std::chrono::hours(1);
  using St = NodeCore::Status;
  // Nothing is sent while there is no goal: not even zeros.
  NodeCore::Cycle c = core->cycle(0, far);
  EXPECT_EQ(c.status, St::kIdle);
  EXPECT_FALSE(c.send);
  core->setGoal({10, 0}, 7);
  c = core->cycle(0, far);
  EXPECT_EQ(c.status, St::kWaiting);
  EXPECT_EQ(c.why, "no robot pose yet (tf map -> odom -> base_link)");
  EXPECT_FALSE(c.send);
  core->setRobot({0, 0, 0}, 0.0);
  EXPECT_EQ(core->cycle(0, far).why, "no odometry yet");
  core->setOdometry({}, 0.0);
  // A disc on the straight line, still (its cloud in a frame 1 m left of the global one):
  // the plan goes round, one step (0.5) a cycle at most.
  EXPECT_EQ(
      core->setObstacles(cloudFromObstacles({{1, {4, 0}, {0, 0}, 0.5}}, "odom", 0), {-1, 0, 0}),
      "");
  EXPECT_NE(core->setObstacles(CloudMessage{}, {}), "");  // no fields: refused, the disc stays
  c = core->cycle(0.1, far);
  ASSERT_EQ(c.status, St::kPlanned) << c.why;
  EXPECT_EQ(c.goal_id, 7u);
  EXPECT_TRUE(c.send);
  ASSERT_GE(c.path.size(), 2u);
  EXPECT_EQ(c.path[0].x, 0.0);
  EXPECT_LE(std::hypot(c.command.vx, c.command.vy), 1.0 + 1e-12);
  EXPECT_EQ(c.command.w, 0.0);  // holonomic
  for (const Pose2& p : c.path) EXPECT_GT(std::hypot(p.x - 3, p.y), 0.5);
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_EQ(c.obstacles[0].position.x, 3.0);
  ASSERT_TRUE(c.has_costmap);
  EXPECT_EQ(c.costmap.data.size(), std::size_t{c.costmap.width} * c.costmap.height);
  // Odometry older than input_timeout (0.5 s): stopped; a zero command on the next
  // kStopCycles cycles, then silence, while it lasts.
  for (int k = 0; k < NodeCore::kStopCycles + 2; ++k) {
    c = core->cycle(0.6 + k, far);
    EXPECT_EQ(c.status, St::kStale);
    EXPECT_EQ(c.send, k < NodeCore::kStopCycles) << k;
    EXPECT_EQ(c.command.vx, 0.0);
    EXPECT_EQ(c.command.vy, 0.0);
  }
  EXPECT_EQ(c.why.rfind("the robot's pose (tf) is 4.600 s old", 0), 0u) << c.why;
  // Fresh again: planned; and once the obstacles' cloud is old, stopped for it.
  core->setRobot({0, 0, 0}, 10.0);
  core->setOdometry({}, 10.0);
  EXPECT_EQ(core->cycle(10.0, far).why,
            "the obstacles is 10.000 s old, more than input_timeout 0.5 s");
  EXPECT_EQ(core->setObstacles(cloudFromObstacles({}, "map", 10.0), {}), "");
  EXPECT_EQ(core->cycle(10.0, far).status, St::kPlanned);
  // Within the tolerance: reached, the goal cleared, zeros then silence.
  core->setRobot({9.9, 0, 0}, 10.0);
  c = core->cycle(10.0, far);
  EXPECT_EQ(c.status, St::kReached);
  EXPECT_EQ(c.goal_id, 7u);
  EXPECT_TRUE(c.send);
  EXPECT_EQ(c.command.vx, 0.0);
  c = core->cycle(10.0, far);
  EXPECT_EQ(c.status, St::kIdle);
  EXPECT_EQ(c.goal_id, 0u);
  // A goal off the map: refused, and cleared (the action is aborted with the reason).
  EXPECT_EQ(core->setMap(grid3x2(), {-10, -20, 0}), "");  // [0, 1.5] x [0, 1] in map
  core->setRobot({0.25, 0.25, 0}, 10.0);
  core->setGoal({5, 0.5}, 8);
  c = core->cycle(10.0, far);
  EXPECT_EQ(c.status, St::kRefused);
  EXPECT_EQ(c.why, "goal at [5, 0.5] is outside the map ([0, 0] to [1.5, 1])");
  EXPECT_EQ(core->cycle(10.0, far).status, St::kIdle);
}

TEST(RosScan, IntoThePlanningFrame) {
  // Four beams a quarter turn apart from the sensor's frame at (1, 2), turned by pi/2.
  ScanMessage m;
  m.angle_min = 0.0;
  m.angle_increment = static_cast<float>(std::numbers::pi / 2);  // a float, as in the message
  m.range_min = 0.1;
  m.range_max = 2.0;
  m.ranges = {1.0f, std::numeric_limits<float>::quiet_NaN(), 0.05f, 2.0f};
  LaserScan s;
  ASSERT_EQ(scanInFrame(m, {1, 2, std::numbers::pi / 2}, s), "");
  EXPECT_TRUE(s.full_circle);  // 4 x (pi / 2 as a float) is 2 pi within half a beam
  EXPECT_EQ(s.max_range, 2.0);
  // Beam 0 points along the frame's x, which is the planning frame's y: (1, 2 + 1).
  EXPECT_NEAR(s.points[0].x, 1.0, 1e-7);
  EXPECT_NEAR(s.points[0].y, 3.0, 1e-7);
  EXPECT_EQ(s.ranges[0], 1.0);
  EXPECT_FALSE(s.hit(1));  // NaN: no return
  EXPECT_FALSE(s.hit(2));  // below range_min
  // Beam 3 at 3 pi / 2 + pi / 2 = 2 pi, at range_max exactly (a return): (1 + 2, 2).
  ASSERT_TRUE(s.hit(3));
  EXPECT_NEAR(s.points[3].x, 3.0, 1e-6);
  EXPECT_NEAR(s.points[3].y, 2.0, 1e-6);
  // Three beams of a half turn's span are not a circle.
  m.ranges.resize(3);
  ASSERT_EQ(scanInFrame(m, {}, s), "");
  EXPECT_FALSE(s.full_circle);
  ScanMessage bad = m;
  bad.angle_increment = 0.0;
  EXPECT_EQ(scanInFrame(bad, {}, s),
            "scan: angle_min 0 and angle_increment 0 must be finite, the increment not 0");
  bad = m;
  bad.range_max = 0.0;
  EXPECT_EQ(scanInFrame(bad, {}, s), "scan: range_max must be a positive number (got 0)");
  bad = m;
  bad.range_min = 3.0;
  EXPECT_EQ(scanInFrame(bad, {}, s), "scan: range_min 3 must be in [0, range_max 2]");
  bad.ranges.clear();
  EXPECT_EQ(scanInFrame(bad, {}, s), "scan: 0 ranges; must be between 1 and 36000");
}

TEST(RosScan, MessageOfACastScanReadsBack) {
  LaserSpec spec;
  spec.beams = 8;
  spec.range_noise = 0.0;
  spec.max_range = 5.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  LaserScan cast;
  const ScanDisc disc{{2.0, 0.0}, 0.5};
  scanner.scan({0, 0}, 0.0, {&disc, 1}, nullptr, noise, cast);
  const ScanMessage m = scanMessageOf(cast, "base_link", 3.0, 0.1);
  EXPECT_EQ(m.frame_id, "base_link");
  EXPECT_EQ(m.stamp, 3.0);
  EXPECT_EQ(m.angle_min, -std::numbers::pi);
  EXPECT_DOUBLE_EQ(m.angle_max, -std::numbers::pi + 7 * std::numbers::pi / 4);
  EXPECT_EQ(m.range_max, 5.0);
  // Beam 4 (angle 0) meets the disc's near side at 2 - 0.5; the others see nothing.
  ASSERT_EQ(m.ranges.size(), 8u);
  EXPECT_EQ(m.ranges[4], 1.5f);
  for (int k : {0, 1, 2, 3, 5, 6, 7})
    EXPECT_TRUE(std::isinf(m.ranges[static_cast<std::size_t>(k)]));
  LaserScan back;
  ASSERT_EQ(scanInFrame(m, {}, back), "");
  EXPECT_TRUE(back.full_circle);
  EXPECT_NEAR(back.points[4].x, 1.5, 1e-12);
}

// A person crossing in front of a wall, as a laser sees them: the wall's returns become
// static points, the person a tracked disc once three scans confirm it.
TEST(RosNodeCore, AScanBecomesTracksAndStaticPoints) {
  std::string error;
  auto core = NodeCore::create({named("robot/sensor_range", 6.0)}, "/n/", error);
  ASSERT_NE(core, nullptr) << error;
  LaserSpec spec;
  spec.beams = 360;
  spec.range_noise = 0.0;
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  // The wall: y in [2, 2.2], x in [-2, 6]; the person: radius 0.3 from (2, -1) at 1 m/s in x.
  StaticMap wall;
  wall.polygons.push_back({{{-2, 2}, {6, 2}, {6, 2.2}, {-2, 2.2}}});
  const Pose2 sensor{0, 0, 0.3};  // the scan's frame, turned in the planning frame
  auto scanAt = [&](double t) {
    const ScanDisc person{{2.0 + t, -1.0}, 0.3};
    LaserScan cast;
    scanner.scan({0, 0}, sensor.yaw, {&person, 1}, &wall, noise, cast);
    return scanMessageOf(cast, "laser", t, 0.1);
  };
  const auto far = std::chrono::steady_clock::now() + std::chrono::hours(1);
  core->setGoal({-5, 0}, 1);
  core->setRobot({0, 0, 0}, 0.0);
  core->setOdometry({}, 0.0);
  ASSERT_EQ(core->setScan(scanAt(0.0), sensor), "");
  NodeCore::Cycle c = core->cycle(0.0, far);
  ASSERT_EQ(c.status, NodeCore::Status::kPlanned) << c.why;
  // One scan: the person's track is tentative, so their returns are static too.
  EXPECT_TRUE(c.obstacles.empty());
  int on_person = 0;
  for (const Point2 p : c.static_points)
    if (std::hypot(p.x - 2.0, p.y + 1.0) <= 0.3 + 1e-9) ++on_person;
  EXPECT_GT(on_person, 0);
  for (int k = 1; k <= 4; ++k) ASSERT_EQ(core->setScan(scanAt(0.1 * k), sensor), "");
  core->setRobot({0, 0, 0}, 0.4);
  core->setOdometry({}, 0.4);
  c = core->cycle(0.4, far);
  ASSERT_EQ(c.status, NodeCore::Status::kPlanned) << c.why;
  // Confirmed and faster than static_speed (0.1 of max_speed 1): a disc where the person
  // is at 0.4 s, (2.4, -1), moving about (1, 0).
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_NEAR(c.obstacles[0].position.x, 2.4, 0.05);
  EXPECT_NEAR(c.obstacles[0].position.y, -1.0, 0.05);
  EXPECT_NEAR(c.obstacles[0].velocity.x, 1.0, 0.25);
  EXPECT_NEAR(c.obstacles[0].velocity.y, 0.0, 0.25);
  // Every static point is on the wall's face y = 2 now. Of the 360 one-degree beams, those
  // from atan2(2, sqrt(6^2 - 2^2)) = 19.5 to atan2(2, -2) = 135 degrees hit it (115); the
  // returns are 2 / sin^2(a) x 1 degree apart along it, 0.035 m or more, and those closer
  // than point_spacing 0.06 (0.01 of the range) to the last one kept are left out: at least
  // half are kept.
  EXPECT_GE(c.static_points.size(), 58u);
  EXPECT_LE(c.static_points.size(), 116u);
  // (the message's ranges are floats: a return is off by 6e-8 of its range at most).
  for (const Point2 p : c.static_points) EXPECT_NEAR(p.y, 2.0, 6e-8 * 6.0) << p.x;
  // The scan's age counts once one has come.
  core->setRobot({0, 0, 0}, 1.0);
  core->setOdometry({}, 1.0);
  c = core->cycle(1.0, far);
  EXPECT_EQ(c.status, NodeCore::Status::kStale);
  EXPECT_EQ(c.why, "the scan is 0.600 s old, more than input_timeout 0.5 s");
  EXPECT_NE(core->setScan(ScanMessage{}, sensor), "");  // no beams: refused, the last stays
}

// A unicycle in an open world with one still disc ahead: time_step 0.1 s, ticks of 0.01 s.
Scenario simScenario() {
  Scenario s;
  s.name = "sim";
  s.world.bounds = {{-10, -10}, {10, 10}};
  s.time_step = 0.1;
  s.max_steps = 100;
  s.robot.start = {0, 0};
  s.robot.goal = {3, 0};
  s.robot.max_speed = 1.0;
  s.robot.radius = 0.2;
  s.robot.goal_tolerance = 0.05;
  s.robot.model = RobotModel::kUnicycle;
  Obstacle o;
  o.id = 1;
  o.radius = 0.1;
  o.position = {1.0, 0.0};
  s.obstacles.push_back(o);
  SensingSpec laser;
  laser.model = SensingModel::kLaser;
  laser.laser.beams = 8;
  laser.laser.range_noise = 0.0;
  laser.laser.max_range = 5.0;
  s.sensing = laser;
  return s;
}

TEST(RosSimCore, DrivesTheNewestCommandAndCountsContacts) {
  SimSettings set;
  set.map_to_odom_x = 1.5;
  set.map_to_odom_y = -0.7;
  set.map_to_odom_yaw = 0.4;
  SimCore sim(set, simScenario());
  EXPECT_EQ(sim.ticksPerStep(), 10);
  EXPECT_DOUBLE_EQ(sim.tick(), 0.01);
  // Before the first command the world stands; the clock runs from kClockStart.
  for (int k = 0; k < 5; ++k) sim.advance();
  EXPECT_FALSE(sim.started());
  EXPECT_DOUBLE_EQ(sim.now(), 1.05);
  EXPECT_EQ(sim.robotInMap().x, 0.0);
  // The scan at the clock's step: beam 4 (angle 0) meets the disc at 1 - 0.1.
  for (int k = 0; k < 5; ++k) sim.advance();
  ASSERT_TRUE(sim.scanDue());
  const ScanMessage scan = sim.scan();
  EXPECT_EQ(scan.frame_id, "base_link");
  EXPECT_DOUBLE_EQ(scan.stamp, 1.1);
  EXPECT_FLOAT_EQ(scan.ranges[4], 0.9f);
  // 0.5 m/s straight on: after 40 ticks (0.4 s) the robot is at 0.2, with no limits.
  sim.setCommand({0.5, 0.0, 0.0});
  for (int k = 0; k < 40; ++k) sim.advance();
  EXPECT_TRUE(sim.started());
  EXPECT_NEAR(sim.robotInMap().x, 0.2, 1e-12);
  // In odom, through map -> odom (1.5, -0.7, 0.4): R(-0.4) ((0.2, 0) - (1.5, -0.7)) =
  // (cos 0.4 (-1.3) + sin 0.4 (0.7), sin 0.4 (1.3) + cos 0.4 (0.7)) = (-0.924786, 1.150987),
  // heading -0.4; its twist (v, 0, w) in base_link.
  const OdomMessage o = sim.odom();
  EXPECT_EQ(o.frame_id, "odom");
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_NEAR(o.pose.x, -0.924786, 1e-6);
  EXPECT_NEAR(o.pose.y, 1.150987, 1e-6);
  EXPECT_NEAR(o.pose.yaw, -0.4, 1e-12);
  EXPECT_EQ(o.twist.vx, 0.5);
  EXPECT_EQ(o.twist.vy, 0.0);
  // The command is not renewed: after cmd_timeout (0.5 s) the watchdog stops the robot.
  // Its stamp is 1.10; ticks up to ROS time 1.60 drive it: 50 ticks of 0.005 m from 0
  // (51 when 1.60 - 1.10 rounds to 0.5 or below).
  for (int k = 0; k < 60; ++k) sim.advance();
  const double stopped = sim.robotInMap().x;
  EXPECT_NEAR(stopped, 0.25, 0.005 + 1e-9);
  EXPECT_EQ(sim.odom().twist.vx, 0.0);
  // On towards the disc: the discs touch when the robot's centre passes 1 - 0.3 = 0.7,
  // one contact episode that lasts while they overlap.
  sim.setCommand({1.0, 0.0, 0.0});
  for (int k = 0; k < 50; ++k) sim.advance();  // to x = 0.75 (or 0.755)
  RunResult r = sim.result();
  EXPECT_EQ(r.collisions, 1);
  EXPECT_EQ(r.collisions_moving, 1);
  EXPECT_FALSE(sim.finished());
  EXPECT_FALSE(r.reached);
  // Ticks since the start: 40 + 60 + 50 = 150, 15 steps; in contact over x in (0.7, 0.75],
  // ticks 146 to 150: step 15 only.
  EXPECT_EQ(r.steps, 15);
  EXPECT_EQ(r.collision_steps, 1);
  // The gap at the end: 1 - 0.3 - x, overlapping by 0.05 (0.055).
  EXPECT_NEAR(r.min_clearance, 0.7 - (stopped + 0.5), 1e-9);
}

TEST(RosSimCore, EndsAtTheGoalAndHolds) {
  Scenario s = simScenario();
  s.obstacles.clear();
  s.robot.goal = {0.5, 0};
  SimSettings set;
  set.hold = 0.2;
  SimCore sim(set, std::move(s));
  sim.setCommand({1.0, 0.0, 0.0});
  // At 1 m/s the robot is within 0.05 of 0.5 after 45 ticks (0.45 m).
  int ticks = 0;
  while (!sim.finished() && ticks < 1000) {
    sim.advance();
    ++ticks;
  }
  EXPECT_EQ(ticks, 45);
  const RunResult r = sim.result();
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 5);  // 4.5 steps, the last one begun
  EXPECT_NEAR(r.final_position.x, 0.45, 1e-12);
  EXPECT_NEAR(r.path_length, 0.45, 1e-12);
  // The last state stays (the command still comes) for hold = 0.2 s: 20 ticks.
  for (int k = 0; k < 19; ++k) sim.advance();
  EXPECT_FALSE(sim.holdOver());
  sim.advance();
  EXPECT_TRUE(sim.holdOver());
  EXPECT_NEAR(sim.robotInMap().x, 0.45, 1e-12);
  EXPECT_NE(sim.resultJson().find("\"reached\":true"), std::string::npos);
}

TEST(RosSimCore, BadParametersNameTheParameter) {
  std::string error;
  EXPECT_EQ(SimCore::create({}, "/sim/", error), nullptr);
  EXPECT_EQ(error,
            "/sim/scenario: not set; give a scenario file (gaplan gen -o FILE.json makes one)");
  EXPECT_EQ(SimCore::create({{"rate", -1.0, "/sim/rate", false}}, "/sim/", error), nullptr);
  EXPECT_EQ(error, "/sim/rate: must be in (0, 100] (got -1)");
  EXPECT_EQ(
      SimCore::create({{"scenario", std::string("/nonexistent.json"), "/sim/scenario", false}},
                      "/sim/", error),
      nullptr);
  EXPECT_EQ(error.rfind("/sim/scenario: /nonexistent.json", 0), 0u) << error;
  EXPECT_EQ(SimCore::create({{"base_frame", std::string("/base"), "/sim/base_frame", false}},
                            "/sim/", error),
            nullptr);
  EXPECT_EQ(error, "/sim/base_frame: must be a tf frame id (a string, not empty, no leading '/')");
}

TEST(RosNodeCore, AUnicycleTurnsWithinItsLimits) {
  std::string error;
  auto core = NodeCore::create(
      {named("controller_frequency", 10.0), named("robot/model", std::string("unicycle")),
       named("robot/max_angular_speed", 1.0), named("robot/max_angular_accel", 2.0),
       named("robot/max_accel", 1.0), named("global_frame", std::string("odom")),
       named("odom_frame", std::string("odom"))},
      "/n/", error);
  ASSERT_NE(core, nullptr) << error;
  const auto far = std::chrono::steady_clock::now() + std::chrono::hours(1);
  // The goal behind the robot's left: it turns (w > 0) and creeps; linear.y is 0.
  core->setRobot({0, 0, 0}, 0.0);
  core->setOdometry({0.0, 0.0, 0.0}, 0.0);
  core->setGoal({-3, 3}, 1);
  NodeCore::Cycle c = core->cycle(0.0, far);
  ASSERT_EQ(c.status, NodeCore::Status::kPlanned) << c.why;
  EXPECT_EQ(c.command.vy, 0.0);
  EXPECT_GT(c.command.w, 0.0);
  EXPECT_LE(c.command.w, 0.2 + 1e-12);  // from rest: 2 rad/s^2 x 0.1 s
  EXPECT_LE(std::abs(c.command.vx), 0.1 + 1e-12);
  // Turning at 0.9 rad/s already: at most 1.0 (the speed limit), at least 0.7.
  core->setOdometry({0.0, 0.0, 0.9}, 0.0);
  c = core->cycle(0.0, far);
  EXPECT_LE(c.command.w, 1.0 + 1e-12);
  EXPECT_GE(c.command.w, 0.7 - 1e-12);
}

// ros/config/params.yaml, as launch/gaplan.launch loads it: every parameter is there
// (set, or commented out where its default is no number), and what it sets are the
// defaults. Read by hand: a line is "key: value  # comment", a "key:" alone opens a
// section for the lines indented under it, "# key: value" is a parameter left unset.
TEST(RosParamsFile, ListsEveryParameterAtItsDefault) {
  std::ifstream f(GAPLAN_ROS_PARAMS_YAML);
  ASSERT_TRUE(f) << GAPLAN_ROS_PARAMS_YAML;
  std::vector<NamedValue> set;
  std::vector<std::string> listed;
  std::vector<std::pair<std::size_t, std::string>> sections;  // (indent, name)
  const std::regex line_re(R"(^( *)(# )?([a-z_]+):(?: +([^ #][^#]*?))? *(#.*)?$)");
  std::string line;
  while (std::getline(f, line)) {
    std::smatch m;
    if (line.empty() || !std::regex_match(line, m, line_re)) continue;  // prose, blank
    const std::size_t indent = m[1].length();
    while (!sections.empty() && sections.back().first >= indent) sections.pop_back();
    std::string key;
    for (const auto& sec : sections) key += sec.second + "/";
    key += m[3].str();
    const bool commented = m[2].matched;
    if (!m[4].matched) {  // a section
      if (!commented) sections.emplace_back(indent, m[3].str());
      continue;
    }
    listed.push_back(key);
    if (commented) continue;
    const std::string text = m[4].str();
    char* end = nullptr;
    const double d = std::strtod(text.c_str(), &end);
    NamedValue v = named(key, ParamValue(text));
    if (end && *end == '\0') {
      v.value = d;
      v.is_integer = text.find('.') == std::string::npos;
    }
    set.push_back(v);
  }
  std::vector<std::string> want{"global_frame", "odom_frame", "base_frame", "planner/name",
                                "planner/seed"};
  for (const auto& d : nodeSettingsTable()) want.emplace_back(d.info.key);
  for (const std::string& k : want)
    EXPECT_NE(std::find(listed.begin(), listed.end(), k), listed.end()) << k << " is not listed";
  for (const std::string& k : listed)
    EXPECT_NE(std::find(want.begin(), want.end(), k), want.end()) << k << " is no parameter";
  const ReadSettings r = readSettings(set, "/gaplan_node/");
  ASSERT_EQ(r.error, "");
  const NodeSettings defaults;
  for (const auto& d : nodeSettingsTable())
    EXPECT_EQ(valueText(d.get(r.settings)), valueText(d.get(defaults))) << d.info.key;
  EXPECT_EQ(r.settings.global_frame, defaults.global_frame);
  EXPECT_EQ(r.settings.odom_frame, defaults.odom_frame);
  EXPECT_EQ(r.settings.base_frame, defaults.base_frame);
  EXPECT_EQ(r.settings.planner, defaults.planner);
  EXPECT_EQ(r.settings.seed, defaults.seed);
  EXPECT_EQ(set.size(), want.size() - 4);  // all but the three limits and goal_tolerance
}

TEST(RosNodeCore, AMapIsPreparedOnceAndAgainForANewGoalOrMap) {
  // A 10 m x 4 m room at 0.1 m with a wall in its middle (x in [4.5, 5], y < 3).
  GridMessage room;
  room.resolution = 0.1;
  room.width = 100;
  room.height = 40;
  room.data.assign(4000, 0);
  for (int y = 0; y < 30; ++y)
    for (int x = 45; x < 50; ++x) room.data[static_cast<std::size_t>(y) * 100 + x] = 100;
  std::string error;
  auto core = NodeCore::create({named("controller_frequency", 2.0)}, "/n/", error);
  ASSERT_NE(core, nullptr) << error;
  const auto far = std::chrono::steady_clock::now() + std::chrono::hours(1);
  using St = NodeCore::Status;
  core->setRobot({2, 1, 0}, 0.0);
  core->setOdometry({}, 0.0);
  core->setGoal({8, 1}, 1);
  EXPECT_EQ(core->setMap(room, {}), "");
  const NodeCore::Cycle first = core->cycle(0, far);
  ASSERT_EQ(first.status, St::kPlanned) << first.why;
  EXPECT_TRUE(first.prepared);
  const NodeCore::Cycle second = core->cycle(0, far);  // the same map and goal
  EXPECT_EQ(second.status, St::kPlanned);
  EXPECT_FALSE(second.prepared);
  EXPECT_EQ(second.prepare_ms, 0.0);
  core->setGoal({8, 3.5}, 2);
  EXPECT_TRUE(core->cycle(0, far).prepared);
  EXPECT_FALSE(core->cycle(0, far).prepared);
  EXPECT_EQ(core->setMap(room, {}), "");  // the same cells, a new map
  EXPECT_TRUE(core->cycle(0, far).prepared);
  // Without a map there is no field to prepare.
  auto open = NodeCore::create({named("controller_frequency", 2.0)}, "/n/", error);
  ASSERT_NE(open, nullptr) << error;
  open->setRobot({2, 1, 0}, 0.0);
  open->setOdometry({}, 0.0);
  open->setGoal({8, 1}, 1);
  const NodeCore::Cycle plain = open->cycle(0, far);
  EXPECT_EQ(plain.status, St::kPlanned) << plain.why;
  EXPECT_FALSE(plain.prepared);
}

// Writes GAPLAN_BAG_DIR/static.bag for run_bag_test.py, which reads it back with the
// rosbag API: a scenario with a static map, built in code so the cells are known, and
// three hand-made steps. Skipped when run alone (no directory) or built without rosbag.
TEST(RosRunBag, StaticMapOnceStepsEach) {
  const char* dir = std::getenv("GAPLAN_BAG_DIR");
  if (!dir || !BagWriter::available())
    GTEST_SKIP() << "GAPLAN_BAG_DIR unset or no rosbag: run by ros_bag";
  Scenario s;
  s.time_step = 0.5;
  auto map = staticMapFromGrid(grid3x2(), 65);
  ASSERT_TRUE(map.value);
  s.world.statics = std::make_shared<const StaticMap>(std::move(*map.value));
  RunBag bag(std::string(dir) + "/static.bag", s);
  Plan plan;
  const std::vector<ObservedObstacle> seen{{7, {3, 4}, {0, 0}, 0.5}};
  for (int k = 0; k < 3; ++k) {
    StepRecord r;
    r.step = k;
    r.time = 0.5 * k;
    r.robot = {1.0 + k, 2.0};
    plan.path = {r.robot, r.robot + Vec2{0.5, 0}};
    r.plan = &plan;
    r.visible = seen;
    bag(r, nullptr);
  }
  bag.commit();
}

}  // namespace
}  // namespace gaplan::ros_bridge
