#pragma once
// How the robot's sensor lies: Gaussian noise on each detected position, detections
// dropped at random, reports that arrive late, and velocities given or estimated (by
// the tracker, world/tracker.hpp); or a laser scanner whose scan the planner's side
// turns into tracks and static points (world/laser.hpp, world/laser_perception.hpp). A
// scenario without it sees exactly.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "gaplan/geometry/random.hpp"
#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

enum class VelocitySource {
  kGiven,      // the sensor reports each obstacle's true velocity (with its noisy position)
  kEstimated,  // a constant-velocity Kalman filter per obstacle estimates it from positions
};

// The most beams a scan may have (a 0.01 degree lidar over 360 degrees).
inline constexpr int kMaxLaserBeams = 36000;

struct LaserSpec {
  // Beams per scan, [1, kMaxLaserBeams]. Casting costs about beams x (the discs and edges
  // a beam's sector holds + the grid cells up to its hit).
  int beams = 720;
  // Field of view, rad, (0, 2 pi], centred on the heading. At 2 pi the beams are 2 pi /
  // beams apart and none repeats; below it the first and last lie on its edges.
  double fov = 2.0 * std::numbers::pi;
  // Sigma of the Gaussian noise on each range, world units, >= 0.
  double range_noise = 0.01;
  // Longest range that returns, world units, > 0 (a scenario file's default: the robot's
  // sensor range).
  double max_range = 15.0;

  // "" or "field: what is wrong" (the first bad field).
  std::string validate() const;  // world/laser.cpp
  bool fullCircle() const { return fov >= 2.0 * std::numbers::pi; }
  // Angle between neighbouring beams, rad (0 for a single beam).
  double increment() const {
    if (fullCircle()) return fov / beams;
    return beams > 1 ? fov / (beams - 1) : 0.0;
  }
  // The first beam's angle from the heading, rad.
  double angleMin() const { return beams > 1 ? -0.5 * fov : 0.0; }
};

enum class SensingModel {
  kDetections,  // the obstacles' positions, with noise, dropout and latency (below)
  kLaser,       // a laser scan (`laser`); the detection fields do not apply
};

struct SensingSpec {
  // Sigma of the Gaussian noise on each axis of a detected position, world units, >= 0:
  // larger scatters the detections (and, estimated, the velocities) more.
  double position_noise = 0.0;
  // Probability that an obstacle in range is missed in a cycle, in [0, 1): a missed
  // obstacle is not reported that cycle (a tracker predicts it on).
  double dropout = 0.0;
  // Cycles a detection takes to reach the planner, 0 to kMaxSensingLatency: the planner
  // at t gets what the sensor saw at t - latency x time_step (and predicts it to t).
  int latency = 0;
  // Where the reported velocities come from (VelocitySource).
  VelocitySource velocity = VelocitySource::kGiven;
  // Seeds the sensor's own generator, any value (the planner's seed is another): the
  // same seed gives the same noise and dropouts.
  std::uint64_t seed = 0;
  SensingModel model = SensingModel::kDetections;
  LaserSpec laser;  // the laser's, with model kLaser
};

// The most cycles a detection may be late.
inline constexpr int kMaxSensingLatency = 100;

// The sensor's random draws, from one generator seeded once: whether a detection is
// dropped and the noise on its position. The same seed and the same calls give the
// same draws, bit for bit.
class SensingNoise {
 public:
  void reset(std::uint64_t seed) { rng_.reseed(seed); }
  // True with probability p (no draw when p <= 0).
  bool dropped(double p) { return p > 0.0 && rng_.uniform() < p; }
  // Two independent N(0, sigma^2) values (Marsaglia's polar method; no draw when
  // sigma <= 0).
  Vec2 jitter(double sigma) {
    if (!(sigma > 0.0)) return {};
    double u = 0.0, v = 0.0, s = 0.0;
    do {
      u = rng_.uniform(-1.0, 1.0);
      v = rng_.uniform(-1.0, 1.0);
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = sigma * std::sqrt(-2.0 * std::log(s) / s);
    return {u * f, v * f};
  }

 private:
  Rng rng_;
};

}  // namespace gaplan
