// Laser sensing: one 720-beam scan among 20 walking people (discs of radius 0.3 m within
// 6 m, walking circles round the robot at 0.6 to 1.4 m/s), then its extraction (clusters)
// and association (tracks): the ROS node's per-cycle work, whose budget is 5 ms for
// everything. Arg 1 adds the rooms map (a 0.05 m grid, data/maps) around the robot.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "gaplan/gaplan.hpp"

namespace gaplan {
namespace {

struct Crowd {
  std::vector<double> radius, omega, phase;  // each walker's circle round the robot
  std::vector<ScanDisc> discs;
  Vec2 robot{14.0, 6.0};  // in the rooms map's corridor
  std::shared_ptr<const StaticMap> map;

  explicit Crowd(bool with_map) {
    Rng rng(26);
    for (int i = 0; i < 20; ++i) {
      radius.push_back(rng.uniform(1.0, 5.5));
      const double speed = rng.uniform(0.6, 1.4);
      omega.push_back((rng.uniform() < 0.5 ? -1 : 1) * speed / radius.back());
      phase.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
    }
    discs.resize(radius.size());
    if (with_map) {
      LoadedMap m = loadRosMap(std::string(GAPLAN_MAPS_DIR) + "/rooms.yaml");
      auto sm = std::make_shared<StaticMap>();
      if (m.grid) sm->grid = std::move(*m.grid);
      map = sm;
    }
  }
  void at(double t) {
    for (std::size_t i = 0; i < discs.size(); ++i) {
      const double a = phase[i] + omega[i] * t;
      discs[i] = {robot + Vec2{std::cos(a), std::sin(a)} * radius[i], 0.3};
    }
  }
};

LaserSpec lidar() {
  LaserSpec spec;  // 720 beams over 360 degrees, 0.01 m noise
  spec.max_range = 6.0;
  return spec;
}

LaserPerceptionParams perceptionParams() {
  // As the simulator's for the crowds' robot (laserPerceptionParamsOf: 1.5 m/s, 0.4 s).
  Scenario s;
  s.time_step = 0.4;
  s.robot.max_speed = 1.5;
  s.robot.sensor_range = 6.0;
  s.sensing = SensingSpec{};
  s.sensing->model = SensingModel::kLaser;
  s.sensing->laser = lidar();
  return laserPerceptionParamsOf(s);
}

void BM_LaserScan(benchmark::State& state) {
  Crowd crowd(state.range(0) != 0);
  LaserScanner scanner;
  scanner.reset(lidar());
  SensingNoise noise;
  LaserScan scan;
  double t = 0.0;
  for (auto _ : state) {
    crowd.at(t += 0.1);
    scanner.scan(crowd.robot, 0.0, crowd.discs, crowd.map.get(), noise, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}
BENCHMARK(BM_LaserScan)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Extraction and association alone, on scans cast outside the timing.
void BM_LaserPerception(benchmark::State& state) {
  Crowd crowd(state.range(0) != 0);
  LaserScanner scanner;
  scanner.reset(lidar());
  SensingNoise noise;
  constexpr int kScans = 64;
  std::vector<LaserScan> scans(kScans);
  for (int k = 0; k < kScans; ++k) {
    crowd.at(0.1 * k);
    scanner.scan(crowd.robot, 0.0, crowd.discs, crowd.map.get(), noise, scans[k]);
  }
  LaserPerception per;
  per.reset(720, perceptionParams());
  int k = 0;
  double t = 0.0;
  std::size_t tracks = 0;
  for (auto _ : state) {
    if (k == kScans) {  // start again: the tracks would not follow a jump back in time
      state.PauseTiming();
      per.reset(720, perceptionParams());
      k = 0;
      state.ResumeTiming();
    }
    per.update(scans[k++], t += 0.1, crowd.map.get());
    tracks = per.obstacles().size();
    benchmark::DoNotOptimize(per.staticPoints().data());
  }
  state.counters["moving_tracks"] = static_cast<double>(tracks);
}
BENCHMARK(BM_LaserPerception)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The whole cycle: scan, extraction, association.
void BM_LaserCycle(benchmark::State& state) {
  Crowd crowd(state.range(0) != 0);
  LaserScanner scanner;
  scanner.reset(lidar());
  SensingNoise noise;
  LaserScan scan;
  LaserPerception per;
  per.reset(720, perceptionParams());
  double t = 0.0;
  for (auto _ : state) {
    crowd.at(t += 0.1);
    scanner.scan(crowd.robot, 0.0, crowd.discs, crowd.map.get(), noise, scan);
    per.update(scan, t, crowd.map.get());
    benchmark::DoNotOptimize(per.obstacles().data());
  }
  state.counters["moving_tracks"] = static_cast<double>(per.obstacles().size());
}
BENCHMARK(BM_LaserCycle)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gaplan
