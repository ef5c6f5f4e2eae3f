#pragma once
// Recorded pedestrian tracks (ETH / UCY): the data, without the reading (io's
// pedestrian_io.hpp reads the text files) or the scenarios made of them
// (crowd_scenario.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/world.hpp"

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

// A recording's scene name: the file's base name without its extension.
std::string sceneName(std::string_view path);

// The clock of a file of the ETH / UCY set, known by its base name ("biwi_eth.txt"),
// or nothing for a file this project does not know.
std::optional<RecordingClock> knownClock(std::string_view file_name);

struct PedestrianTrack {
  std::int64_t id = 0;
  std::vector<TrackPoint> points;  // seconds on the recording's clock, strictly ascending
};

struct PedestrianRecording {
  std::string name;  // the scene: the file's base name without extension
  RecordingClock clock;
  std::vector<PedestrianTrack> tracks;  // by ascending id
  Bounds extent;                        // of every position in the file
  double begin = 0.0, end = 0.0;        // first and last time in the file, s
};

}  // namespace gaplan
