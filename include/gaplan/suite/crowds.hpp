#pragma once
// The `crowds` suite: each scene of the ETH / UCY recordings crossed against its
// main walking direction in many windows of its recording (the recordings are
// read by io's pedestrian_io.hpp; a window's scenario is crowd_scenario.hpp's).

#include <string>
#include <string_view>
#include <vector>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/crowd_scenario.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/pedestrians.hpp"

namespace gaplan {

// The five scenes of data/pedestrians, in suite order, with their clocks.
struct CrowdScene {
  std::string_view name;  // file name without ".txt"
  RecordingClock clock;
};
const std::vector<CrowdScene>& crowdScenes();

struct CrowdsSuiteParams {
  static constexpr double kWindowSeconds = 30.0;  // length of every window
  static constexpr int kMinPedestrians = 4;       // walkers a window must hold
};

// The window of run `run` (>= 0) of a scene: starts spread over the recording by a
// golden-ratio sequence (so the first N runs cover it evenly for any N), snapped to the
// frame grid, moved forward until the window holds kMinPedestrians walkers. Depends
// only on the recording and `run`.
CrowdWindow crowdsWindow(const PedestrianRecording& rec, int run);
// Run `run` of a scene: crowdScenario of crowdsWindow, named, with its own planner seed.
Scenario crowdsRunScenario(const PedestrianRecording& rec, int run);

struct CrowdsRow {
  std::string label;  // the scene name
  std::vector<Scenario> runs;
};
struct CrowdsSuite {
  std::vector<CrowdsRow> rows;  // one per scene, in crowdScenes() order
};

// Every scene (recordings in crowdScenes() order, as loadCrowds reads them) with
// runs 0 .. runs_per_scene - 1.
CrowdsSuite crowdsSuite(const std::vector<PedestrianRecording>& recordings, int runs_per_scene);
// The same suite for the bench harness: one row per recording. Windows depend on the
// run index only; `seed` is recorded, and does not change them.
SuiteDef crowdsSuiteDef(std::vector<PedestrianRecording> recordings, std::uint64_t seed);

}  // namespace gaplan
