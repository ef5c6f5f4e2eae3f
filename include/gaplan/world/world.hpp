#pragma once
// The world: a rectangle whose walls either reflect obstacles or let them go.

#include <algorithm>
#include <memory>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {

enum class Walls { kBounce, kOpen };

struct Bounds {
  Vec2 min{0.0, 0.0};
  Vec2 max{100.0, 100.0};

  bool contains(Vec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  Vec2 clamp(Vec2 p) const;
  Vec2 size() const { return max - min; }
  // How far p lies inside: its distance to the nearest wall (negative outside).
  double inset(Vec2 p) const {
    return std::min({p.x - min.x, max.x - p.x, p.y - min.y, max.y - p.y});
  }
};

struct World {
  Bounds bounds;
  Walls walls = Walls::kBounce;
  // Walls, shelves, clutter (scenario keys static_map, static_polygons); null when
  // none. Shared: scenarios are copied (bench, shards), the map is not.
  std::shared_ptr<const StaticMap> statics;

  bool hasStatics() const { return statics && !statics->empty(); }
};

}  // namespace gaplan
