#include "gaplan/suite/tracker_error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/crowd_scenario.hpp"
#include "gaplan/world/sensing.hpp"

namespace gaplan {
namespace {

VelocityError summary(std::vector<double>& e) {
  VelocityError out;
  out.samples = e.size();
  if (e.empty()) return out;
  double ss = 0.0;
  for (const double x : e) ss += x * x;
  out.rms = std::sqrt(ss / static_cast<double>(e.size()));
  std::sort(e.begin(), e.end());
  const std::size_t n = e.size();
  out.median = n % 2 ? e[n / 2] : 0.5 * (e[n / 2 - 1] + e[n / 2]);
  return out;
}

}  // namespace

TrackerParams crowdTrackerParams(double noise) {
  Scenario s;
  s.time_step = CrowdParams::kTimeStep;
  s.robot.max_speed = CrowdParams::kMaxSpeed;
  if (noise > 0) {
    s.sensing = SensingSpec{};
    s.sensing->position_noise = noise;
  }
  return trackerParamsOf(s);
}

TrackerErrorRow trackerError(const PedestrianRecording& rec, double step, double noise,
                             std::uint64_t seed, const TrackerParams& params) {
  TrackerErrorRow row;
  row.scene = rec.name;
  SensingNoise draw;
  draw.reset(seed);
  std::vector<double> kf, diff;
  const World world;  // open walls are irrelevant to tracks
  for (const auto& tr : rec.tracks) {
    if (tr.points.size() < 2) continue;
    Obstacle o;
    o.id = tr.id;
    o.track = tr.points;
    const double t0 = tr.points.front().t, t1 = tr.points.back().t;
    KalmanTrack k;
    Vec2 last;
    for (int i = 0;; ++i) {
      const double t = t0 + i * step;
      if (t > t1 + 1e-9) break;
      const auto s = stateAt(o, world, std::min(t, t1));
      if (!s) break;
      const Vec2 z = s->p + draw.jitter(noise);
      if (i == 0) {
        k.start(t, z, params);
      } else {
        k.predict(t, params);
        k.update(z, params);
        kf.push_back(norm(k.velocity() - s->v));
        diff.push_back(norm((z - last) / step - s->v));
      }
      last = z;
    }
  }
  row.tracker = summary(kf);
  row.last_sighting = summary(diff);
  return row;
}

}  // namespace gaplan
