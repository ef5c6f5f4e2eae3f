#pragma once
// How the robot's sensor lies: Gaussian noise on each detected position, detections
// dropped at random, reports that arrive late, and velocities given or estimated (by
// the tracker, world/tracker.hpp). A scenario without it sees exactly.

#include <cmath>
#include <cstdint>

#include "gaplan/geometry/random.hpp"
#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

enum class VelocitySource {
  kGiven,      // the sensor reports each obstacle's true velocity (with its noisy position)
  kEstimated,  // a constant-velocity Kalman filter per obstacle estimates it from positions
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
