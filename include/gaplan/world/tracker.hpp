#pragma once
// A constant-velocity Kalman filter per obstacle: what a robot's tracker makes of
// noisy, dropped and late position detections. State [x, y, vx, vy]; the process is a
// white-noise acceleration, the measurement the position with Gaussian noise on each
// axis. Both axes have the same noise, start alike and are measured together, so
// their 2 x 2 covariances are equal and x and y never correlate: one AxisCovariance
// holds the whole 4 x 4 matrix (diag(C, C)), exactly.

#include <cstdint>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

struct TrackerParams {
  // Sigma of a position detection on each axis, world units, > 0. The filter's R;
  // exact detections (pedestrian tracks without sensing noise) still use this floor,
  // which also stands for the annotation's own error.
  double measurement_sigma = 0.05;
  // Sigma of the white-noise acceleration, world units / s^2, >= 0 (the process noise
  // q = accel_sigma^2 per s). Larger follows turns sooner and smooths less.
  double accel_sigma = 1.0;
  // Sigma of the velocity of a track seen once (at rest, of unknown heading: its
  // predicted disc grows at about this speed, the reachable disc of an obstacle that may
  // walk anywhere), world units / s, > 0. The second detection replaces it.
  double birth_speed_sigma = 2.0;
  // Cycles a track coasts on its prediction without a detection; one missed more is
  // deleted. >= 0.
  int max_coast = 3;
};

// The filter of one obstacle. Times are absolute seconds; each call moves its state
// to the time it names (predict) or corrects it there (update).
class KalmanTrack {
 public:
  // Born on a first detection z at t: the position measured, at rest, its velocity
  // uncertain by birth_speed_sigma.
  void start(double t, Vec2 z, const TrackerParams& p);
  // The second detection z at t > the first's time: the two-point start. Position z,
  // velocity (z - z1) / dt, and that estimate's own covariance (r the measurement's
  // variance, q the process noise): pp = r, pv = r / dt, vv = 2 r / dt^2 + q dt / 3
  // (the velocity's error is the two detections' noise over dt, plus the acceleration
  // between them weighted by how late in the gap it came). At dt <= 0 it is an update.
  void startFromTwo(double t, Vec2 z, const TrackerParams& p);
  // Detections since start(): 1 after it, 2 after startFromTwo or an update.
  int detections() const { return detections_; }
  // The prediction to t >= time(): x += v dt, C = F C F' + Q with the white-noise
  // acceleration's Q = q [dt^3/3, dt^2/2; dt^2/2, dt].
  void predict(double t, const TrackerParams& p);
  // The correction by a detection z at time() (predict to its time first).
  void update(Vec2 z, const TrackerParams& p);

  double time() const { return t_; }
  Vec2 position() const { return p_; }
  Vec2 velocity() const { return v_; }
  const AxisCovariance& covariance() const { return c_; }

 private:
  double t_ = 0.0;
  Vec2 p_, v_;
  Vec2 first_;  // the first detection, for startFromTwo
  AxisCovariance c_;
  int detections_ = 0;
};

// What a tracker reports of one obstacle at a time.
struct TrackEstimate {
  std::int64_t id = 0;
  Vec2 position, velocity;
  AxisCovariance covariance;
};

// Tracks of a fixed set of obstacles, one slot each (the caller's index; ids are
// reported, not looked up). A cycle is: measure() the detections of the cycle in any
// order, then endCycle(), then read the live tracks predicted to the planning time.
// reset() sizes the buffers; nothing allocates after it.
class Tracker {
 public:
  void reset(std::size_t slots, const TrackerParams& params);

  // A detection of slot i (obstacle `id`) taken at t_meas (not before its last one):
  // birth on the first, the two-point start on the second, else predict to t_meas and
  // update.
  void measure(std::size_t slot, std::int64_t id, double t_meas, Vec2 z);
  // Ends the cycle: every live track not measured since the last endCycle() has missed
  // one more; past max_coast misses it is deleted. live() is in slot order after it.
  void endCycle();

  // The live tracks' slots, ascending.
  const std::vector<std::uint32_t>& live() const { return live_; }
  // Slot i's estimate predicted to t (>= its last detection); the track is unchanged.
  TrackEstimate estimate(std::size_t slot, double t) const;
  // Cycles since slot i's last detection (0: detected this cycle).
  int missed(std::size_t slot) const { return missed_[slot]; }
  bool alive(std::size_t slot) const { return alive_[slot] != 0; }
  const TrackerParams& params() const { return params_; }

 private:
  TrackerParams params_;
  std::vector<KalmanTrack> tracks_;
  std::vector<std::int64_t> ids_;
  std::vector<int> missed_;
  std::vector<std::uint8_t> alive_, seen_;
  std::vector<std::uint32_t> live_;
};

}  // namespace gaplan
