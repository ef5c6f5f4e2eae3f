#pragma once
// Reading recorded pedestrian tracks: ETH / UCY text files, rows
// "frame  pedestrian_id  x  y", into PedestrianRecording (suite/pedestrians.hpp).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/suite/pedestrians.hpp"

namespace gaplan {

struct LoadedRecording {
  std::optional<PedestrianRecording> recording;
  std::string error;  // "" when loaded; else "FILE:LINE: message" or "FILE: message"
};

// Parses the text of a pedestrian file; `name` is the file name used in messages and
// (its base name without extension) as the scene name. Empty lines are skipped; any
// other line must be four numbers, frame and id integral, separated by tabs or spaces.
LoadedRecording parseRecording(std::string_view text, std::string_view name,
                               const RecordingClock& clock);
// Reads and parses a file (a regular file of at most 1 GiB).
LoadedRecording loadRecording(const std::string& path, const RecordingClock& clock);

// The recordings of every scene from `data_dir` (the folder holding the .txt files).
struct LoadedCrowds {
  std::vector<PedestrianRecording> recordings;  // in crowdScenes() order
  std::string error;
};
LoadedCrowds loadCrowds(const std::string& data_dir);
// One recording by scene name (error when the name is not a crowds scene).
LoadedRecording loadCrowdScene(const std::string& data_dir, std::string_view scene);

}  // namespace gaplan
