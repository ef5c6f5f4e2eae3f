// gaplan tracker-error: the tracker's velocity error on the ETH/UCY tracks, beside the
// last-sighting difference it replaced (BENCHMARKS.md, "Sensing (issue 11)").

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "data_lookup.hpp"
#include "gaplan/io/pedestrian_io.hpp"
#include "gaplan/suite/crowd_scenario.hpp"
#include "gaplan/suite/tracker_error.hpp"

namespace gaplan::cli {

void addTrackerError(CLI::App& app, Action& action) {
  struct Opts {
    std::string data;
    double step = CrowdParams::kTimeStep;
    std::vector<double> noise{0.0, 0.05};
    std::uint64_t seed = 1;
    double accel_sigma = -1.0;
    double measurement_sigma = -1.0;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand(
      "tracker-error",
      "The Kalman tracker's velocity error on the recorded pedestrians, beside the last-sighting "
      "difference (RMS and median, m/s, per scene)");
  sub->add_option(
      "--data", o->data,
      "Folder of the pedestrian recordings (default: the install's or the source tree's "
      "data/pedestrians)");
  sub->add_option("--step", o->step, "Seconds between two sightings")
      ->check(numberRange(1e-3, 100.0));
  sub->add_option("--noise", o->noise, "Position noise sigmas to measure at, m a axis")
      ->delimiter(',')
      ->check(numberRange(0.0, 100.0));
  sub->add_option("--seed", o->seed, "Seed of the position noise")->check(seedRange());
  sub->add_option("--accel-sigma", o->accel_sigma,
                  "The tracker's acceleration sigma, m/s^2 (default: the crowds suite's)")
      ->check(numberRange(0.0, 1e6));
  sub->add_option("--measurement-sigma", o->measurement_sigma,
                  "The tracker's detection sigma, m (default: the crowds suite's for each noise)")
      ->check(numberRange(1e-9, 1e6));
  sub->callback([o, &action] {
    action = [o] {
      LoadedCrowds crowds = loadCrowds(pedestrianDataDir(o->data));
      if (!crowds.error.empty()) throw InputError(crowds.error);
      fmt::print("sighting every {} s; velocity error |v_est - v_true|, m/s\n\n", o->step);
      fmt::print(
          "| scene | noise (m) | sightings | tracker RMS | tracker median | last-sighting RMS | "
          "last-sighting median |\n|---|---|---|---|---|---|---|\n");
      for (const double noise : o->noise) {
        TrackerParams p = crowdTrackerParams(noise);
        if (o->accel_sigma >= 0) p.accel_sigma = o->accel_sigma;
        if (o->measurement_sigma > 0) p.measurement_sigma = o->measurement_sigma;
        for (const auto& rec : crowds.recordings) {
          const TrackerErrorRow r = trackerError(rec, o->step, noise, o->seed, p);
          fmt::print("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", r.scene, noise,
                     r.tracker.samples, r.tracker.rms, r.tracker.median, r.last_sighting.rms,
                     r.last_sighting.median);
        }
      }
      return 0;
    };
  });
}

}  // namespace gaplan::cli
