#pragma once
// ROS map_server maps (a YAML file naming a PGM or PNG image) read into an
// OccupancyGrid exactly as map_server reads them, and written back in the form
// map_saver writes. Every bad map becomes one message "FILE: key: what is wrong".

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/world/static_map.hpp"

namespace gaplan {

// Limits checked before memory is taken (docs/scenario-format.md#static-maps).
struct MapLimits {
  static constexpr std::size_t kMaxYamlBytes = std::size_t{1}
                                               << 20;  // 1 MiB: a map YAML has 7 keys
  static constexpr std::size_t kMaxImageBytes = std::size_t{1}
                                                << 28;  // 256 MiB: an ASCII PGM at the cell cap
  // 2^25 cells (a 290 m square at 0.05 m): the grid takes 32 MiB, an RGBA PNG of that
  // size 128 MiB while it is decoded. A header asking for more is refused unread.
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 25;
  // In a scenario, a map's side may be at most this many times the world's side
  // (a map of a whole building for a world of one room wastes memory and time in
  // every distance query; crop it), and the map must overlap the world.
  static constexpr double kMaxWorldRatio = 4.0;
};

enum class MapMode { kTrinary, kScale, kRaw };

// What the YAML file says.
struct RosMapHeader {
  std::string image;        // as written (relative to the YAML file's folder)
  std::string image_path;   // resolved
  double resolution = 0.0;  // metres per cell, > 0
  Vec2 origin;              // the lower-left corner of the bottom-left cell
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

struct LoadedMap {
  std::optional<OccupancyGrid> grid;  // unknown cells are occupied
  RosMapHeader header;
  // How map_server classified the cells (occupied + free + unknown = width x height).
  // In scale mode the graded cells (between the thresholds) are counted as unknown:
  // gaplan's grid is binary and keeps only what is surely free as free.
  std::int64_t occupied = 0, free = 0, unknown = 0;
  // With keep_states: per cell in the grid's order, 0 free, 1 occupied, 2 unknown.
  std::vector<std::uint8_t> states;
  std::string error;  // "" when loaded; else "FILE: key: message"
};

// Reads a map_server YAML file and its image (a PGM P2/P5 or a PNG, 8 or 16 bit,
// grey, grey + alpha, RGB or RGBA), the image path relative to the YAML file.
// Per pixel, as map_server: the mean of its colour channels c (the alpha channel
// is left out of the mean in scale and raw mode), c = 255 - c when negate, then
//   trinary, scale: p = (255 - c) / 255; occupied when p > occupied_thresh, free
//                   when p < free_thresh, else unknown (in scale mode a graded cost,
//                   unknown here; a transparent pixel is unknown either way);
//   raw:            c is the occupancy in per cent: free when c < 100 x free_thresh,
//                   occupied otherwise (100: occupied, 255: unknown).
// Image row 0 is the map's top row; the grid's row 0 is its bottom row.
LoadedMap loadRosMap(const std::string& yaml_path, bool keep_states = false);

// A picture of how the map was read, as PNG bytes: free white, occupied black,
// unknown grey (a map loaded with keep_states), the top row first; each cell a
// square of `scale` pixels (>= 1).
std::string mapPicturePng(const LoadedMap& map, int scale);

// A map as map_saver writes it: a P5 PGM (occupied 0, free 254; row 0 at the top)
// and the YAML naming it (`image_name`, written as given), trinary mode with
// map_saver's thresholds 0.65 and 0.196. loadRosMap reads them back to the same grid.
std::string occupancyPgm(const OccupancyGrid& grid);
std::string rosMapYaml(const OccupancyGrid& grid, std::string_view image_name);

}  // namespace gaplan
