#pragma once
// The rooms suite's floor plan: --maps DIR, or data/maps found by walking up from the
// current directory and from the executable's directory (as the pedestrian data).

#include <memory>
#include <string>

#include "gaplan/world/static_map.hpp"

namespace gaplan::cli {

struct RoomsMap {
  std::string path;  // of rooms.yaml
  std::shared_ptr<const StaticMap> map;
};

// Reads DIR/rooms.yaml (`given`: --maps DIR) or the data/maps/rooms.yaml found. Throws
// InputError when nothing is found or the map does not load.
RoomsMap loadRoomsMap(const std::string& given);

}  // namespace gaplan::cli
