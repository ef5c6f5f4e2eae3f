#include "gaplan/world/tracker.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan {

void KalmanTrack::start(double t, Vec2 z, const TrackerParams& p) {
  t_ = t;
  p_ = z;
  v_ = {};
  first_ = z;
  c_ = {p.measurement_sigma * p.measurement_sigma, 0.0, p.birth_speed_sigma * p.birth_speed_sigma};
  detections_ = 1;
}

void KalmanTrack::startFromTwo(double t, Vec2 z, const TrackerParams& p) {
  const double dt = t - t_;
  if (!(dt > 0.0)) {
    update(z, p);
    return;
  }
  const double r = p.measurement_sigma * p.measurement_sigma;
  const double q = p.accel_sigma * p.accel_sigma;
  const Vec2 v = (z - first_) * (1.0 / dt);
  const AxisCovariance c{r, r / dt, 2.0 * r / (dt * dt) + q * dt / 3.0};
  if (!isFinite(v) || !std::isfinite(c.vv)) {  // a gap too short for a double
    update(z, p);
    return;
  }
  t_ = t;
  p_ = z;
  v_ = v;
  c_ = c;
  detections_ = 2;
}

void KalmanTrack::predict(double t, const TrackerParams& p) {
  const double dt = t - t_;
  if (!(dt > 0.0)) return;
  const double q = p.accel_sigma * p.accel_sigma;
  p_ = p_ + v_ * dt;
  // F C F' with F = [1 dt; 0 1], then + Q.
  const AxisCovariance c = c_;
  c_.pp = c.pp + 2.0 * dt * c.pv + dt * dt * c.vv + q * dt * dt * dt / 3.0;
  c_.pv = c.pv + dt * c.vv + q * dt * dt / 2.0;
  c_.vv = c.vv + q * dt;
  t_ = t;
}

void KalmanTrack::update(Vec2 z, const TrackerParams& p) {
  // H = [1 0]: S = pp + r, K = [pp, pv] / S, C = (I - K H) C.
  const double r = p.measurement_sigma * p.measurement_sigma;
  const double s = c_.pp + r;
  const double kp = c_.pp / s, kv = c_.pv / s;
  const Vec2 innovation = z - p_;
  p_ = p_ + innovation * kp;
  v_ = v_ + innovation * kv;
  const AxisCovariance c = c_;
  c_.pp = (1.0 - kp) * c.pp;
  c_.pv = (1.0 - kp) * c.pv;
  c_.vv = c.vv - kv * c.pv;
  detections_ = 2;
  // A state that overflowed (a process noise near the double's range over a long
  // coast) says nothing: the track starts again from the detection.
  if (!isFinite(p_) || !isFinite(v_) || !std::isfinite(c_.pp) || !std::isfinite(c_.pv) ||
      !std::isfinite(c_.vv))
    start(t_, z, p);
}

void Tracker::reset(std::size_t slots, const TrackerParams& params) {
  params_ = params;
  tracks_.assign(slots, KalmanTrack{});
  ids_.assign(slots, 0);
  missed_.assign(slots, 0);
  alive_.assign(slots, 0);
  seen_.assign(slots, 0);
  live_.clear();
  live_.reserve(slots);
}

void Tracker::measure(std::size_t i, std::int64_t id, double t_meas, Vec2 z) {
  if (!alive_[i]) {
    tracks_[i].start(t_meas, z, params_);
    alive_[i] = 1;
    ids_[i] = id;
    live_.push_back(static_cast<std::uint32_t>(i));
  } else if (tracks_[i].detections() == 1) {
    tracks_[i].startFromTwo(t_meas, z, params_);
  } else {
    tracks_[i].predict(t_meas, params_);
    tracks_[i].update(z, params_);
  }
  seen_[i] = 1;
  missed_[i] = 0;
}

void Tracker::endCycle() {
  auto gone = [this](std::uint32_t i) {
    if (seen_[i]) {
      seen_[i] = 0;
      return false;
    }
    if (++missed_[i] <= params_.max_coast) return false;
    alive_[i] = 0;
    missed_[i] = 0;
    return true;
  };
  live_.erase(std::remove_if(live_.begin(), live_.end(), gone), live_.end());
  std::sort(live_.begin(), live_.end());
}

TrackEstimate Tracker::estimate(std::size_t i, double t) const {
  KalmanTrack k = tracks_[i];
  k.predict(t, params_);
  return {ids_[i], k.position(), k.velocity(), k.covariance()};
}

}  // namespace gaplan
