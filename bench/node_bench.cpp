// gaplan_node's cycle without ROS: what NodeCore does each cycle of 0.1 s (10 Hz) with a
// 720-beam scan among 20 walking people (bench/laser_bench.cpp's crowd: discs of radius
// 0.3 m walking circles round the robot at 0.6 to 1.4 m/s, within 6 m): the scan's
// conversion into the planning frame, the laser perception (clusters, tracker, static or
// moving), the problem and the GA's plan, for the crowds' unicycle (1.5 m/s, its limits).
// The scan is cast outside the timing (a lidar's work, not the node's). Arg 1 adds the
// rooms map (a 0.05 m grid, data/maps) around the robot. Each cycle is timed alone:
// median_ms and p99_ms are over cycles, the budget is a 5 ms median.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "gaplan/gaplan.hpp"
#include "gaplan_ros/messages.hpp"
#include "gaplan_ros/node_core.hpp"

namespace gaplan {
namespace {

using ros_bridge::NamedValue;

struct Crowd {
  std::vector<double> radius, omega, phase;  // each walker's circle round the robot
  std::vector<ScanDisc> discs;
  Vec2 robot{14.0, 6.0};  // in the rooms map's corridor

  Crowd() {
    Rng rng(26);  // laser_bench.cpp's crowd
    for (int i = 0; i < 20; ++i) {
      radius.push_back(rng.uniform(1.0, 5.5));
      const double speed = rng.uniform(0.6, 1.4);
      omega.push_back((rng.uniform() < 0.5 ? -1 : 1) * speed / radius.back());
      phase.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
    }
    discs.resize(radius.size());
  }
  void at(double t) {
    for (std::size_t i = 0; i < discs.size(); ++i) {
      const double a = phase[i] + omega[i] * t;
      discs[i] = {robot + Vec2{std::cos(a), std::sin(a)} * radius[i], 0.3};
    }
  }
};

NamedValue named(const char* key, ParamValue v) { return {key, std::move(v), key, false}; }

void BM_NodeCycle(benchmark::State& state) {
  const bool with_map = state.range(0) != 0;
  std::string error;
  auto core = ros_bridge::NodeCore::create(
      {named("controller_frequency", 10.0), named("robot/model", std::string("unicycle")),
       named("robot/max_speed", 1.5), named("robot/max_angular_speed", 2.0),
       named("robot/max_accel", 1.0), named("robot/max_angular_accel", 5.0),
       named("robot/radius", 0.3), named("robot/sensor_range", 6.0),
       named("robot/goal_tolerance", 0.3)},
      "/gaplan_node/", error);
  if (!core) {
    state.SkipWithError(error.c_str());
    return;
  }
  Crowd crowd;
  std::shared_ptr<StaticMap> map;
  if (with_map) {
    LoadedMap m = loadRosMap(std::string(GAPLAN_MAPS_DIR) + "/rooms.yaml");
    if (!m.grid) {
      state.SkipWithError(m.error.c_str());
      return;
    }
    map = std::make_shared<StaticMap>();
    map->grid = std::move(*m.grid);
    core->setMap(ros_bridge::gridFromStaticMap(map->grid, "map"), {});
  }
  LaserSpec spec;  // 720 beams over 360 degrees, 0.01 m noise
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  LaserScan cast;
  core->setGoal({crowd.robot.x + 5.0, crowd.robot.y}, 1);
  std::vector<double> ms;
  double t = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    t += 0.1;
    crowd.at(t);
    scanner.scan(crowd.robot, 0.0, crowd.discs, map.get(), noise, cast);
    const ros_bridge::ScanMessage msg = ros_bridge::scanMessageOf(cast, "base_link", t, 0.1);
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    core->setScan(msg, {crowd.robot.x, crowd.robot.y, 0.0});
    core->setRobot({crowd.robot.x, crowd.robot.y, 0.0}, t);
    core->setOdometry({}, t);
    // The node's deadline: the cycle budget (half the cycle) after the cycle starts.
    const ros_bridge::NodeCore::Cycle c = core->cycle(
        t, t0 + std::chrono::microseconds(static_cast<long>(core->cycleBudget() * 1e6)));
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    benchmark::DoNotOptimize(c.command);
    if (c.status != ros_bridge::NodeCore::Status::kPlanned) {
      state.SkipWithError(c.why.c_str());
      return;
    }
  }
  const Timing timing = timingOf(ms);
  state.counters["median_ms"] = timing.median;
  state.counters["p99_ms"] = timing.p99;
}
BENCHMARK(BM_NodeCycle)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gaplan
BENCHMARK_MAIN();
