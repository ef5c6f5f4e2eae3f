#pragma once
// Reading the BARN worlds (data/barn/worlds.json, data/barn/README.md) into
// BarnWorld (suite/barn.hpp). Every bad file becomes one message "FILE: where: what".

#include <string>
#include <string_view>
#include <vector>

#include "gaplan/suite/barn.hpp"

namespace gaplan {

struct LoadedBarn {
  std::vector<BarnWorld> worlds;  // by BARN index
  std::string error;              // "" when loaded
};

// The file is one JSON object whose "worlds" maps a BARN index ("0" to "299") to its
// occupied cells, each [col, row] with 0 <= col < BarnLayout::kCols and
// 0 <= row < BarnLayout::kRows, the start and goal clear. Other keys are ignored.
LoadedBarn parseBarnWorlds(std::string_view text, std::string_view name);
// Reads and parses a file (a regular file of at most 64 MiB).
LoadedBarn loadBarnWorlds(const std::string& path);

}  // namespace gaplan
