#pragma once
// Where the files gaplan ships are (data/pedestrians, data/maps, data/barn), in this order:
//   1. the folder a flag names (--data, --maps);
//   2. beside the installed executable: <exe dir>/../share/gaplan/data/<name> (the relative
//      path from the install's bin to its share/gaplan, as `make install` lays them out);
//   3. the source tree the executable sits in: data/<name> in the first folder at or above
//      the executable's own (build/release/apps/gaplan finds the clone's data/).
// Never the current folder: a run means the same wherever it is started from.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/suite/barn.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan::cli {

// The folder data/<name> ("pedestrians", "maps") found as above. `given` is the flag's value
// (`flag` its name, for messages), "" when not given. Throws InputError when `given` is not a
// folder, or when nothing is given and nothing is found: the message names every place searched.
std::string shippedDataDir(std::string_view name, const std::string& given, std::string_view flag);

// The folder holding the pedestrian .txt files: --data DIR (DIR itself, or DIR/pedestrians
// when it holds one, as share/gaplan/data does), else shippedDataDir("pedestrians").
std::string pedestrianDataDir(const std::string& given);

// A recording named by path, or by file name (with or without ".txt") inside
// pedestrianDataDir(given). Throws InputError when it is neither.
std::string pedestrianFile(const std::string& file, const std::string& given_data);

// The rooms suite's floor plan: DIR/rooms.yaml for DIR = --maps or shippedDataDir("maps").
struct RoomsMap {
  std::string path;  // of rooms.yaml
  std::shared_ptr<const StaticMap> map;
};
// Throws InputError when nothing is found or the map does not load.
RoomsMap loadRoomsMap(const std::string& given);

// The barn suite's worlds: DIR/barn/worlds.json or DIR/worlds.json for DIR = --data, else
// shippedDataDir("barn")/worlds.json. Throws InputError when nothing is found or the file
// does not load.
std::shared_ptr<const std::vector<BarnWorld>> loadBarn(const std::string& given);

}  // namespace gaplan::cli
