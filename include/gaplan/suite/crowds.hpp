#pragma once
// Real crowds: recorded pedestrian tracks (ETH / UCY text files, rows
// "frame  pedestrian_id  x  y") turned into scenarios with track obstacles, and
// the `crowds` suite that crosses each scene against its main walking direction
// in many windows of its recording.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/sim/scenario.hpp"

namespace gaplan {

// How a recording's frame numbers map to seconds: t = frame / frame_step x frame_seconds.
struct RecordingClock {
  // Seconds between two annotated frames (frame numbers frame_step apart), > 0.
  // 0.4 for the UCY files and biwi_hotel, 10 / 15 (about 0.667) for biwi_eth.
  double frame_seconds = 0.4;
  // Frame numbers between two annotated frames, > 0 (10 in every ETH / UCY file).
  double frame_step = 10.0;

  std::string validate() const;  // "" when valid, else the bad field and why
};

// The clock of a file of the ETH / UCY set, known by its base name ("biwi_eth.txt"),
// or nothing for a file this project does not know.
std::optional<RecordingClock> knownClock(std::string_view file_name);

struct PedestrianTrack {
  std::int64_t id = 0;
  std::vector<TrackPoint> points;  // seconds on the recording's clock, strictly ascending
};

struct Recording {
  std::string name;  // the scene: the file's base name without extension
  RecordingClock clock;
  std::vector<PedestrianTrack> tracks;  // by ascending id
  Bounds extent;                        // of every position in the file
  double begin = 0.0, end = 0.0;        // first and last time in the file, s
};

struct LoadedRecording {
  std::optional<Recording> recording;
  std::string error;  // "" when loaded; else "FILE:LINE: message" or "FILE: message"
};

// Parses the text of a pedestrian file; `name` is the file name used in messages and
// (its base name without extension) as the scene name. Empty lines are skipped; any
// other line must be four numbers, frame and id integral, separated by tabs or spaces.
LoadedRecording parseRecording(std::string_view text, std::string_view name, const RecordingClock& clock);
// Reads and parses a file (a regular file of at most 1 GiB).
LoadedRecording loadRecording(const std::string& path, const RecordingClock& clock);

// A time window of a recording, and optionally where the robot starts and ends.
struct CrowdWindow {
  double from = 0.0;  // T0, s on the recording's clock
  double to = 0.0;    // T1 > T0
  std::optional<Vec2> start, goal;  // both or neither; default: crossing against the flow
};

// "" when the window can be turned into a scenario, else why not.
std::string validateWindow(const Recording& rec, const CrowdWindow& w);

// A pedestrian's track clipped to [from, to] (closed), endpoints interpolated, times
// shifted so `from` is t = 0; empty when the pedestrian is absent from the window.
std::vector<TrackPoint> clipTrack(const std::vector<TrackPoint>& track, double from, double to);

// The dominant walking direction in a window: the principal axis of the pedestrians'
// net displacements over the window (sign-free), oriented towards the side most
// pedestrians walk to. `walkers` counts pedestrians that moved at all.
struct FlowDirection {
  Vec2 axis{1.0, 0.0};  // unit; the majority walks along +axis
  int with = 0;         // pedestrians whose displacement has a positive component on axis
  int against = 0;      // ... a negative one
  int walkers = 0;
};
FlowDirection flowDirection(const Recording& rec, double from, double to);

// The robot, the world and the constants every crowd scenario shares.
struct CrowdParams {
  static constexpr double kPedestrianRadius = 0.3;  // m
  static constexpr double kRobotRadius = 0.3;       // m
  static constexpr double kMaxSpeed = 1.5;          // m/s
  static constexpr double kSensorRange = 6.0;       // m
  static constexpr double kTimeStep = 0.4;          // s
  static constexpr double kWorldMargin = 2.0;       // m around the scene's extent
  static constexpr double kEndMargin = 0.5;         // m between start / goal and the extent's edge
  static constexpr double kTimeSlack = 3.0;         // max_steps = this x the straight-line steps;
                                                    // the default crossing takes at most
                                                    // window / kTimeSlack at max speed
};

// The scenario of a window: the pedestrians present in it as track obstacles (clipped,
// shifted to start at t = 0), world = the scene's extent plus kWorldMargin (walls open),
// and, unless the window gives them, a start and goal that cross the busy middle of the
// scene along its main axis against the majority flow. Planner "ga", seed 1.
// Call validateWindow first; an invalid window gives an unspecified scenario.
Scenario crowdScenario(const Recording& rec, const CrowdWindow& w);

// ---- the crowds suite ----

// The five scenes of ../shared/data/pedestrians, in suite order, with their clocks.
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
CrowdWindow crowdsWindow(const Recording& rec, int run);
// Run `run` of a scene: crowdScenario of crowdsWindow, named, with its own planner seed.
Scenario crowdsRunScenario(const Recording& rec, int run);

struct CrowdsRow {
  std::string label;  // the scene name
  std::vector<Scenario> runs;
};
struct CrowdsSuite {
  std::vector<CrowdsRow> rows;  // one per scene, in crowdScenes() order
  std::string error;            // "" or the first file that could not be read
};

// The recordings of every scene from `data_dir` (the folder holding the .txt files).
struct LoadedCrowds {
  std::vector<Recording> recordings;  // in crowdScenes() order
  std::string error;
};
LoadedCrowds loadCrowds(const std::string& data_dir);
// One recording by scene name (error when the name is not a crowds scene).
LoadedRecording loadCrowdScene(const std::string& data_dir, std::string_view scene);

// Every scene with runs 0 .. runs_per_scene - 1.
CrowdsSuite crowdsSuite(const std::string& data_dir, int runs_per_scene);

}  // namespace gaplan
