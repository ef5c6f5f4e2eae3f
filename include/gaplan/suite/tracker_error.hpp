#pragma once
// How well the tracker (world/tracker.hpp) estimates recorded pedestrians' velocities,
// beside the last-sighting difference it replaced: both see the same positions,
// sampled every `step` seconds along each track (noisy if asked), and each estimate
// at a sample is compared with the track's true velocity there (stateAt: the segment
// it is on, as exact sensing gives it).

#include <cstdint>
#include <string>

#include "gaplan/suite/pedestrians.hpp"
#include "gaplan/world/tracker.hpp"

namespace gaplan {

// The size of the velocity error |v_est - v_true| over the samples, world units / s.
struct VelocityError {
  double rms = 0.0;
  double median = 0.0;
  std::size_t samples = 0;
};

struct TrackerErrorRow {
  std::string scene;
  VelocityError tracker;        // the Kalman filter's estimate
  VelocityError last_sighting;  // (z_k - z_{k-1}) / step
};

// Every track of `rec` sampled at its first time and every `step` s after (each
// track's first sample is its birth, not scored), with Gaussian noise of `noise` on each
// axis from a generator seeded by `seed`, filtered with `params`.
TrackerErrorRow trackerError(const PedestrianRecording& rec, double step, double noise,
                             std::uint64_t seed, const TrackerParams& params);

// The tracker the crowds suite's runs use for position noise `noise` (sim's
// trackerParamsOf on a crowd scenario).
TrackerParams crowdTrackerParams(double noise);

}  // namespace gaplan
